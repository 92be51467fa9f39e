#include "firmware/common/line_reader.hpp"

namespace mitpar::firmware {

LineReader::Event LineReader::push(char c) {
    if (delivered_) {
        length_ = 0;
        delivered_ = false;
    }
    const bool lf_after_cr = c == '\n' && after_cr_;
    after_cr_ = c == '\r';
    if (lf_after_cr) {
        return Event::kNone;
    }
    if (c == '\n' || c == '\r') {
        delivered_ = true;
        if (overlong_) {
            overlong_ = false;
            return Event::kOverlong;
        }
        buffer_[length_] = '\0';
        return Event::kLine;
    }
    if (overlong_) {
        return Event::kNone;
    }
    if (length_ == kCapacity) {
        overlong_ = true;
        return Event::kNone;
    }
    buffer_[length_++] = c;
    return Event::kNone;
}

}  // namespace mitpar::firmware
