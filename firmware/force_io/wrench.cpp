#include "firmware/force_io/wrench.hpp"

namespace mitpar::firmware::force_io {

const char* axis_name(Axis axis) {
    switch (axis) {
        case Axis::kFx:
            return "Fx";
        case Axis::kFy:
            return "Fy";
        case Axis::kFz:
            return "Fz";
        case Axis::kMx:
            return "Mx";
        case Axis::kMy:
            return "My";
        case Axis::kMz:
            return "Mz";
    }
    return "?";
}

}  // namespace mitpar::firmware::force_io
