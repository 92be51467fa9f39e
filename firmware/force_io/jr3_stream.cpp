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
        // The scan came short: the values it still owed are lost. One fault, one sync
        // loss, even if this header turns out to be garbled too.
        ++counters_.sync_losses;
        counters_.missed_frames += static_cast<std::uint32_t>(kFramesPerScan - next_value_);
        drop_partial_scan();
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
        counters_.missed_frames += static_cast<std::uint32_t>(gap * kFramesPerScan);
    }
    counter_known_ = true;
    expected_counter_ = static_cast<std::uint8_t>((counter + 1) % kCounterModulo);
    header_ = word;
    next_value_ = 0;
    state_ = State::kDataExpected;
    return DecodeOutcome::kNone;
}

DecodeOutcome Jr3Decoder::take_data(std::uint16_t word) {
    if (state_ != State::kDataExpected) {
        ++counters_.discarded_words;
        lose_sync();
        return DecodeOutcome::kNone;
    }
    const std::int16_t value = decode_data(word);
    const bool raw = next_value_ < kRawChannels;
    const auto channel =
        raw ? static_cast<std::uint8_t>(kChannelFx + next_value_) : header_channel(header_);
    last_frame_ = Jr3Frame{channel, header_counter(header_), value};
    ++counters_.frames;
    if (raw) {
        partial_[next_value_] = value;
    } else {
        partial_aux_ = value;
    }
    if (++next_value_ < kFramesPerScan) {
        return DecodeOutcome::kFrame;
    }
    return complete_scan();
}

DecodeOutcome Jr3Decoder::complete_scan() {
    state_ = State::kHeaderExpected;
    next_value_ = 0;
    const std::uint8_t aux = header_channel(header_);
    if (aux == kChannelExcitation) {
        excitation_ = partial_aux_;
    } else if (aux == kChannelCalibration) {
        calibration_ = partial_aux_;
    }
    sample_ = partial_;
    ++counters_.samples;
    return DecodeOutcome::kSample;
}

void Jr3Decoder::lose_sync() {
    if (state_ != State::kHunting) {
        ++counters_.sync_losses;
        drop_partial_scan();
        state_ = State::kHunting;
    }
}

void Jr3Decoder::drop_partial_scan() {
    if (next_value_ > 0) {
        ++counters_.incomplete_samples;
    }
    next_value_ = 0;
}

}  // namespace mitpar::firmware::force_io
