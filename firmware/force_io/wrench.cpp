#include "firmware/force_io/wrench.hpp"

namespace mitpar::firmware::force_io {

const char* component_name(WrenchComponent component) {
    switch (component) {
        case WrenchComponent::kFx:
            return "Fx";
        case WrenchComponent::kFy:
            return "Fy";
        case WrenchComponent::kFz:
            return "Fz";
        case WrenchComponent::kMx:
            return "Mx";
        case WrenchComponent::kMy:
            return "My";
        case WrenchComponent::kMz:
            return "Mz";
    }
    return "?";
}

}  // namespace mitpar::firmware::force_io
