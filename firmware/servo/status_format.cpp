#include "firmware/servo/status_format.hpp"

#include <cinttypes>
#include <cstdarg>
#include <cstring>

#include "firmware/common/decimal_text.hpp"
#include "firmware/common/integer_printf.hpp"
#include "hal/status.hpp"

namespace mitpar::firmware::servo {

namespace {

// Appends with snprintf, remembering whether anything was cut.
class Writer {
  public:
    Writer(char* buffer, std::size_t size) : buffer_(buffer), size_(size) {
        if (size_ > 0) {
            buffer_[0] = '\0';
        }
    }

    __attribute__((format(printf, 2, 3))) void print(const char* format, ...) {
        if (full_) {
            return;
        }
        va_list args;
        va_start(args, format);
        const int n = vformat_text(buffer_ + length_, size_ - length_, format, args);
        va_end(args);
        if (n < 0 || static_cast<std::size_t>(n) >= size_ - length_) {
            full_ = true;
            length_ = size_ > 0 ? size_ - 1 : 0;
        } else {
            length_ += static_cast<std::size_t>(n);
        }
    }

    FormatResult finish() {
        if (full_ && size_ > 0) {
            const std::size_t room = size_ - 1;
            const std::size_t mark = sizeof(kTruncationMark) - 1;
            const std::size_t shown = room < mark ? room : mark;
            std::memcpy(buffer_ + room - shown, kTruncationMark, shown);
            buffer_[room] = '\0';
            length_ = room;
        }
        return {length_, full_};
    }

  private:
    char* buffer_;
    std::size_t size_;
    std::size_t length_ = 0;
    bool full_ = size_ == 0;
};

void print_trip(Writer& w, const Trip& trip, const ServoStatus& status) {
    if (trip.cause == TripCause::kNone) {
        w.print("trip: none\n");
        return;
    }
    w.print("trip: %s", to_string(trip.cause));
    if (trip.axis < kAxisCount) {
        w.print(" axis %s", status.axes[trip.axis].name);
    }
    if (trip.cause == TripCause::kHalError) {
        w.print(" (%s)", hal::to_string(trip.hal_status));
    }
    w.print(" at tick %" PRIu32 ", latched until reset\n", trip.tick);
}

}  // namespace

FormatResult format_status(const ServoStatus& status, char* buffer, std::size_t size) {
    Writer w(buffer, size);
    w.print("servo %s, amplifiers %s, tick %" PRIu32 "\n", to_string(status.state),
            to_string(status.amplifiers), status.tick);
    print_trip(w, status.trip, status);
    w.print("move %" PRIu32 " %s, heartbeat age %" PRIu32 " us\n", status.move_id,
            status.move_done ? "done" : "not done",
            static_cast<std::uint32_t>(
                status.heartbeat_age_us > 0xFFFFFFFFu ? 0xFFFFFFFFu : status.heartbeat_age_us));
    w.print(
        "axis  unit    position   set point      target   following error   velocity"
        "    drive V  dac\n");
    for (const AxisStatus& a : status.axes) {
        const float values[] = {a.position,        a.set_point, a.target,
                                a.following_error, a.velocity,  a.drive_volts};
        constexpr int kDecimals[] = {5, 5, 5, 5, 4, 3};
        char v[6][kDecimalTextCapacity];
        for (std::size_t i = 0; i < 6; ++i) {
            format_fixed(static_cast<double>(values[i]), kDecimals[i], v[i], sizeof v[i]);
        }
        w.print("%-5s %-4s %11s %11s %11s %17s %10s %10s %4d%s\n", a.name, a.unit, v[0], v[1], v[2],
                v[3], v[4], v[5], static_cast<int>(a.dac_counts),
                a.in_position ? " in position" : "");
    }
    return w.finish();
}

}  // namespace mitpar::firmware::servo
