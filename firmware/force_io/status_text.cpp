#include "firmware/force_io/status_text.hpp"

#include <cstdarg>

#include "firmware/common/decimal_text.hpp"
#include "firmware/common/integer_printf.hpp"

namespace mitpar::firmware::force_io {

namespace {

class TextBuffer {
  public:
    explicit TextBuffer(std::span<char> buffer) : buffer_(buffer) { buffer_[0] = '\0'; }

    __attribute__((format(printf, 2, 3))) void append(const char* format, ...) {
        if (overflow_) {
            return;
        }
        std::va_list args;
        va_start(args, format);
        const int written =
            vformat_text(buffer_.data() + used_, buffer_.size() - used_, format, args);
        va_end(args);
        if (written < 0 || static_cast<std::size_t>(written) >= buffer_.size() - used_) {
            overflow_ = true;
            used_ = buffer_.size() - 1;
            return;
        }
        used_ += static_cast<std::size_t>(written);
    }

    void wrench(const char* label, const Wrench& values) {
        append("%-8s", label);
        for (std::size_t i = 0; i < kWrenchComponents; ++i) {
            char value[kDecimalTextCapacity];
            format_fixed(static_cast<double>(values[i]), 3, value, sizeof value, true);
            append(" %s %8s", component_name(static_cast<WrenchComponent>(i)), value);
        }
        append("\n");
    }

    bool overflow() const { return overflow_; }
    std::size_t used() const { return used_; }

  private:
    std::span<char> buffer_;
    std::size_t used_ = 0;
    bool overflow_ = false;
};

void append_abort(TextBuffer& text, const AbortEvent& abort) {
    const char* axis = component_name(abort.component);
    char value[kDecimalTextCapacity];
    switch (abort.reason) {
        case AbortReason::kNone:
            text.append("overload none\n");
            return;
        case AbortReason::kOverload:
            format_fixed(static_cast<double>(abort.value), 3, value, sizeof value, true);
            text.append("overload ABORT: %s %s over its limit\n", axis, value);
            return;
        case AbortReason::kSaturation:
            format_fixed(static_cast<double>(abort.value), 0, value, sizeof value);
            text.append("overload ABORT: %s channel saturated at %s counts\n", axis, value);
            return;
        case AbortReason::kDisconnected:
            text.append("overload ABORT: sensor disconnected\n");
            return;
    }
}

}  // namespace

hal::Status format_status(const ForceIoStatus& status, std::span<char> buffer,
                          std::size_t& length) {
    length = 0;
    if (buffer.empty()) {
        return hal::Status::kInvalidArgument;
    }
    TextBuffer text(buffer);
    text.append("force_io: JR3 %s, lb and in.lb\n",
                status.connected ? "connected" : "DISCONNECTED");
    text.wrench("forces", status.forces);
    text.wrench("offsets", status.offsets);
    append_abort(text, status.abort);
    const Jr3StreamCounters& stream = status.stream;
    text.append(
        "stream   frames %lu samples %lu sync losses %lu missed frames %lu"
        " incomplete samples %lu discarded words %lu port overruns %lu\n",
        static_cast<unsigned long>(stream.frames), static_cast<unsigned long>(stream.samples),
        static_cast<unsigned long>(stream.sync_losses),
        static_cast<unsigned long>(stream.missed_frames),
        static_cast<unsigned long>(stream.incomplete_samples),
        static_cast<unsigned long>(stream.discarded_words),
        static_cast<unsigned long>(status.port_overruns));
    if (status.offset_reset_active) {
        text.append("settle   offset reset running\n");
    } else if (status.settle == SettleState::kSettling) {
        text.append("settle   settling, run %lu of %lu samples\n",
                    static_cast<unsigned long>(status.settle_run),
                    static_cast<unsigned long>(status.settle_run_needed));
    } else {
        text.append("settle   %s\n", to_string(status.settle));
    }
    length = text.used();
    return text.overflow() ? hal::Status::kOverflow : hal::Status::kOk;
}

}  // namespace mitpar::firmware::force_io
