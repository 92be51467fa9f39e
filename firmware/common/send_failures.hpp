// The sends an image or service could not make. None of them blocks on a full ring or a
// link not attached yet: it counts the failure and goes on (a peer that stops answering
// is its heartbeat's business).
#pragma once

#include <cstdint>

#include "hal/status.hpp"

namespace mitpar::firmware {

class SendFailures {
  public:
    // True if `status` says the message went; anything else is counted.
    bool went(hal::Status status) {
        if (status == hal::Status::kOk) {
            return true;
        }
        ++count_;
        return false;
    }
    void count(hal::Status status) { went(status); }
    std::uint32_t total() const { return count_; }

  private:
    std::uint32_t count_ = 0;
};

}  // namespace mitpar::firmware
