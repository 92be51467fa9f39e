#include "firmware/force_io/jr3_stream.hpp"

namespace mitpar::firmware::force_io {

DecodeOutcome Jr3Decoder::push(std::uint16_t word) {
    if (is_header_word(word)) {
        return take_header(word);
    }
    return take_data(word);
}

DecodeOutcome Jr3Decoder::take_header(std::uint16_t word) {
    if (state_ == State::kDataExpected) {
        // The pending header's data word never came: that frame is lost. One fault, one
        // sync loss, even if this header turns out to be garbled too.
        ++counters_.sync_losses;
        ++counters_.missed_frames;
        drop_partial_sample();
        state_ = is_valid_header(word) ? State::kHeaderExpected : State::kHunting;
    }
    if (!is_valid_header(word)) {
        ++counters_.discarded_words;
        lose_sync();
        return DecodeOutcome::kNone;
    }
    const std::uint8_t counter = header_counter(word);
    if (counter_known_) {
        const unsigned gap = (counter + kCounterModulo - expected_counter_) % kCounterModulo;
        if (gap != 0) {
            counters_.missed_frames += gap;
            drop_partial_sample();
        }
    }
    counter_known_ = true;
    expected_counter_ = static_cast<std::uint8_t>((counter + 1) % kCounterModulo);
    header_ = word;
    state_ = State::kDataExpected;
    return DecodeOutcome::kNone;
}

DecodeOutcome Jr3Decoder::take_data(std::uint16_t word) {
    if (state_ != State::kDataExpected) {
        ++counters_.discarded_words;
        lose_sync();
        return DecodeOutcome::kNone;
    }
    state_ = State::kHeaderExpected;
    last_frame_ = Jr3Frame{header_channel(header_), header_counter(header_), decode_data(word)};
    ++counters_.frames;
    return assemble(last_frame_);
}

DecodeOutcome Jr3Decoder::assemble(const Jr3Frame& frame) {
    if (frame.channel == kChannelExcitation) {
        excitation_ = frame.value;
        return DecodeOutcome::kFrame;
    }
    if (frame.channel == kChannelCalibration) {
        calibration_ = frame.value;
        return DecodeOutcome::kFrame;
    }
    if (frame.channel < kChannelFx || frame.channel > kChannelMz) {
        return DecodeOutcome::kFrame;  // reserved channels 8-15
    }
    if (frame.channel == kChannelFx) {
        drop_partial_sample();  // a scan restarting early (stream out of order)
        next_channel_ = kChannelFx;
    }
    if (frame.channel != next_channel_) {
        drop_partial_sample();
        return DecodeOutcome::kFrame;
    }
    partial_[frame.channel - kChannelFx] = frame.value;
    if (frame.channel != kChannelMz) {
        ++next_channel_;
        return DecodeOutcome::kFrame;
    }
    next_channel_ = 0;
    sample_ = partial_;
    ++counters_.samples;
    return DecodeOutcome::kSample;
}

void Jr3Decoder::lose_sync() {
    if (state_ != State::kHunting) {
        ++counters_.sync_losses;
        drop_partial_sample();
        state_ = State::kHunting;
    }
}

void Jr3Decoder::drop_partial_sample() {
    if (next_channel_ > kChannelFx) {
        ++counters_.incomplete_samples;
    }
    next_channel_ = 0;
}

}  // namespace mitpar::firmware::force_io
