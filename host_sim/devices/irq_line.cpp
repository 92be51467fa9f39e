#include "host_sim/devices/irq_line.hpp"

#include <stdexcept>

namespace mitpar::devices {

void IrqLine::connect(std::uint32_t& requests, unsigned bit) {
    if (requests_ != nullptr) {
        throw std::logic_error("IrqLine: already connected");
    }
    requests_ = &requests;
    mask_ = std::uint32_t{1} << bit;
}

}  // namespace mitpar::devices
