#include "firmware/force_io/force_io_service.hpp"

namespace mitpar::firmware::force_io {

namespace {

bool all_positive(const Wrench& values) {
    for (const float value : values) {
        if (!(value > 0.0F)) {
            return false;
        }
    }
    return true;
}

}  // namespace

hal::Status validate(const ForceIoConfig& config) {
    const bool ok =
        validate(config.calibration) == hal::Status::kOk && config.lowpass_alpha > 0.0F &&
        config.lowpass_alpha <= 1.0F && config.offset_reset.samples > 0 &&
        all_positive(config.settle.band) && config.settle.run_samples > 0 &&
        config.settle.timeout_samples > config.settle.run_samples &&
        all_positive(config.overload.limits) && config.overload.saturation_counts > 0 &&
        config.min_dz_in > 0.0F && config.frame_period > 0 && config.disconnect_frames > 0;
    return ok ? hal::Status::kOk : hal::Status::kInvalidArgument;
}

const char* to_string(ForceEvent event) {
    switch (event) {
        case ForceEvent::kNone:
            return "none";
        case ForceEvent::kOffsetsReset:
            return "offsets reset";
        case ForceEvent::kOffsetResetFailed:
            return "offset reset failed";
        case ForceEvent::kSettled:
            return "settled";
        case ForceEvent::kSettleTimeout:
            return "settle timeout";
    }
    return "?";
}

void merge(StepResult& into, const StepResult& later) {
    into.sample = into.sample || later.sample;
    if (later.event != ForceEvent::kNone) {
        into.event = later.event;
        into.settled = later.settled;
    }
    if (later.abort) {
        into.abort = later.abort;
    }
}

ForceIoService::ForceIoService() {
    configure(ForceIoConfig{});
}

hal::Status ForceIoService::configure(const ForceIoConfig& config) {
    if (validate(config) != hal::Status::kOk) {
        return hal::Status::kInvalidArgument;
    }
    config_ = config;
    filter_.set_alpha(config.lowpass_alpha);
    filter_.reset();
    derivatives_ = DerivativeTracker(config.min_dz_in);
    liveness_.configure(config.frame_period, config.disconnect_frames);
    return hal::Status::kOk;
}

void ForceIoService::start(hal::Microseconds now) {
    liveness_.start(now);
}

StepResult ForceIoService::push_word(std::uint16_t word, hal::Microseconds now) {
    StepResult result{};
    push_word(word, now, result);
    return result;
}

void ForceIoService::push_word(std::uint16_t word, hal::Microseconds now, StepResult& merged) {
    const DecodeOutcome outcome = decoder_.push(word);
    if (outcome != DecodeOutcome::kNone) {
        liveness_.frame(now);
    }
    if (outcome == DecodeOutcome::kSample) {
        StepResult result{};
        result.sample = true;
        process_sample(result);
        merge(merged, result);
    }
}

StepResult ForceIoService::poll(hal::Microseconds now) {
    StepResult result{};
    if (liveness_.expired(now)) {
        raise(AbortEvent{AbortReason::kDisconnected, WrenchComponent::kFx, 0.0F}, result);
    }
    return result;
}

void ForceIoService::begin_offset_reset() {
    settle_.cancel();
    offset_averager_.begin(config_.offset_reset);
}

void ForceIoService::begin_settle(float dz_in) {
    offset_averager_.cancel();
    settle_dz_in_ = dz_in;
    settle_.begin(config_.settle);
}

ForceIoStatus ForceIoService::status() const {
    ForceIoStatus out{};
    out.forces = filter_.output();
    out.offsets = offsets_;
    out.abort = abort_;
    out.connected = liveness_.connected();
    out.offset_reset_active = offset_averager_.active();
    out.settle = settle_.state();
    out.settle_run = settle_.run_length();
    out.settle_run_needed = settle_.config().run_samples;
    out.stream = decoder_.counters();
    return out;
}

void ForceIoService::process_sample(StepResult& result) {
    const RawCounts& raw = decoder_.sample();
    const Wrench uncorrected = decouple(config_.calibration, raw);
    Wrench corrected{};
    for (std::size_t i = 0; i < kWrenchComponents; ++i) {
        corrected[i] = uncorrected[i] - offsets_[i];
    }
    const Wrench& filtered = filter_.update(corrected);

    const AbortEvent overload = check_overload(config_.overload, raw, corrected);
    if (overload) {
        raise(overload, result);
        return;
    }

    switch (offset_averager_.add(uncorrected)) {
        case OffsetOutcome::kDone:
            offsets_ = offset_averager_.offsets();
            filter_.reset();  // its state holds the old offsets
            derivatives_.reset();
            result.event = ForceEvent::kOffsetsReset;
            return;
        case OffsetOutcome::kFailed:
            result.event = ForceEvent::kOffsetResetFailed;
            return;
        case OffsetOutcome::kAveraging:
            return;
        case OffsetOutcome::kIdle:
            break;
    }

    const SettleState before = settle_.state();
    const SettleState after = settle_.add(filtered);
    if (before == SettleState::kSettling && after == SettleState::kSettled) {
        finish_settle(ForceEvent::kSettled, result);
    } else if (before == SettleState::kSettling && after == SettleState::kTimedOut) {
        finish_settle(ForceEvent::kSettleTimeout, result);
    }
}

// A timeout still hands over the current run's mean and its derivatives: the thesis'
// move driver goes on after its time limit too; the learner sees which case it was.
void ForceIoService::finish_settle(ForceEvent event, StepResult& result) {
    SettledForces& settled = result.settled;
    settled.wrench = settle_.mean();
    settled.task = task_forces(settled.wrench, config_.task_axes);
    settled.derivatives = derivatives_.update(settled.task, settle_dz_in_);
    settled.dz_in = settle_dz_in_;
    settled.samples = settle_.samples_seen();
    result.event = event;
}

// An abort stops whatever was being measured; it is reported once and stays latched.
void ForceIoService::raise(const AbortEvent& event, StepResult& result) {
    settle_.cancel();
    offset_averager_.cancel();
    if (!abort_) {
        abort_ = event;
        result.abort = event;
    }
}

}  // namespace mitpar::firmware::force_io
