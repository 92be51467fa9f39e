#include "host_sim/plant/jr3_reader.hpp"

namespace mitpar::plant {

bool Jr3Reader::read(std::span<const std::uint16_t> words) {
    bool sample = false;
    for (const std::uint16_t w : words) {
        sample = decoder_.push(w) == firmware::force_io::DecodeOutcome::kSample || sample;
    }
    return sample;
}

Wrench6 Jr3Reader::untared() const {
    const firmware::force_io::Wrench f = firmware::force_io::decouple(calibration_, raw());
    Wrench6 out{};
    for (int i = 0; i < kJr3Channels; ++i) {
        out[i] = f[i];
    }
    return out;
}

Wrench6 Jr3Reader::wrench() const {
    Wrench6 w = untared();
    for (int i = 0; i < kJr3Channels; ++i) {
        w[i] -= tare_[i];
    }
    return w;
}

}  // namespace mitpar::plant
