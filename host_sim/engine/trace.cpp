#include "host_sim/engine/trace.hpp"

namespace mitpar::engine {

namespace {
const char* name_of(TraceKind kind) {
    switch (kind) {
        case TraceKind::kStart:
            return "start";
        case TraceKind::kPlantStep:
            return "plant";
        case TraceKind::kInterrupt:
            return "irq";
        case TraceKind::kBackground:
            return "background";
        case TraceKind::kFault:
            return "fault";
        case TraceKind::kCorruption:
            return "corrupt";
        case TraceKind::kImage:
            return "image";
    }
    return "?";
}
}  // namespace

std::ostream& operator<<(std::ostream& out, const TraceEvent& event) {
    return out << event.time << " ns " << name_of(event.kind) << " board " << unsigned{event.board}
               << " value " << event.value;
}

}  // namespace mitpar::engine
