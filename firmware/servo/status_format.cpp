#include "firmware/servo/status_format.hpp"

#include <cinttypes>
#include <cstdarg>
#include <cstdio>
#include <cstring>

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
        const int n = std::vsnprintf(buffer_ + length_, size_ - length_, format, args);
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

// `value` right-aligned in `width` with `decimals` (at most 9) places, as %*.*f prints it
// but from integers: newlib's float conversion takes its big integers from the heap, which
// the board seals after start-up (board/ironics_iv3201a/syscalls.cpp), and asserts when a
// value needs more than its free list holds. A magnitude of 2^32 or more prints as
// "range", a NaN as "nan".
void print_fixed(Writer& w, float value, int width, int decimals) {
    char text[24];
    const double magnitude = value < 0.0f ? -static_cast<double>(value) : value;
    if (!(magnitude == magnitude)) {
        w.print("%*s", width, "nan");
        return;
    }
    if (magnitude >= 4294967296.0) {
        w.print("%*s", width, "range");
        return;
    }
    std::uint32_t one = 1;
    for (int i = 0; i < decimals; ++i) {
        one *= 10;
    }
    auto whole = static_cast<std::uint32_t>(magnitude);
    auto fraction =
        static_cast<std::uint32_t>((magnitude - static_cast<double>(whole)) * one + 0.5);
    if (fraction >= one) {
        fraction -= one;
        whole += 1;  // 2^32 - 1 rounding up wraps: within the "range" margin of a float
    }
    const char* sign = value < 0.0f ? "-" : "";
    if (decimals > 0) {
        std::snprintf(text, sizeof text, "%s%" PRIu32 ".%0*" PRIu32, sign, whole, decimals,
                      fraction);
    } else {
        std::snprintf(text, sizeof text, "%s%" PRIu32, sign, whole);
    }
    w.print("%*s", width, text);
}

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
        w.print("%-5s %-4s", a.name, a.unit);
        print_fixed(w, a.position, 12, 5);
        print_fixed(w, a.set_point, 12, 5);
        print_fixed(w, a.target, 12, 5);
        print_fixed(w, a.following_error, 18, 5);
        print_fixed(w, a.velocity, 11, 4);
        print_fixed(w, a.drive_volts, 11, 3);
        w.print(" %4d%s\n", static_cast<int>(a.dac_counts), a.in_position ? " in position" : "");
    }
    return w.finish();
}

}  // namespace mitpar::firmware::servo
