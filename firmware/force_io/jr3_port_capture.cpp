#include "firmware/force_io/jr3_port_capture.hpp"

namespace mitpar::firmware::force_io {

void Jr3PortCapture::on_word(void* context) {
    auto& self = *static_cast<Jr3PortCapture*>(context);
    std::uint16_t word = 0;
    // Bounded: the latch empties after each read; the ring bounds the rest.
    for (std::size_t i = 0; i < kCaptureWords && self.port_.read_word(word) == hal::Status::kOk;
         ++i) {
        self.ring_.push(word);
    }
}

StepResult Jr3PortCapture::drain(ForceIoService& service, hal::Microseconds now,
                                 std::size_t max_words) {
    StepResult merged{};
    ring_.pop_up_to(max_words, [&](std::uint16_t word) { service.push_word(word, now, merged); });
    merge(merged, service.poll(now));
    return merged;
}

}  // namespace mitpar::firmware::force_io
