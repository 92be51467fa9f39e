// An interrupt request output as the backplane sees it: its model drives it whenever the
// request may have changed, and the collector (the cage) reads all its lines as the bits
// of one word, so a look for a pending request is one load. Unconnected, it does nothing.
#pragma once

#include <cstdint>

namespace mitpar::devices {

class IrqLine {
  public:
    // Throws std::logic_error if the line is already connected (one collector bit each).
    // Out of line: driver tests built without exceptions include the models.
    void connect(std::uint32_t& requests, unsigned bit);

    void drive(bool up) const {
        if (requests_ != nullptr) {
            *requests_ = (*requests_ & ~mask_) | (up ? mask_ : 0);
        }
    }

  private:
    std::uint32_t* requests_ = nullptr;
    std::uint32_t mask_ = 0;
};

}  // namespace mitpar::devices
