#include "host_sim/devices/recording_bus.hpp"

#include <iomanip>

namespace mitpar::devices {

std::ostream& operator<<(std::ostream& out, const Access& access) {
    const auto flags = out.flags();
    out << (access.kind == Access::Kind::kRead ? "R" : "W") << static_cast<int>(access.size) * 8
        << " 0x" << std::hex << std::uppercase << std::setw(8) << std::setfill('0')
        << access.address << " = 0x" << access.value;
    out.flags(flags);
    return out;
}

}  // namespace mitpar::devices
