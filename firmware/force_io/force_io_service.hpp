// The force/IO image's sensing service: JR3 words in, forces, settled averages, force
// derivatives and abort events out. Plain method calls and result structs; the messaging
// to servo and learner is wired around it by the image.
//
// Execution model: everything here runs in the background loop (floating point, 68881).
// The port interrupt only moves words into a ring (Jr3PortCapture, integers only), so the
// ISR needs no 68881 context save. Work per word is bounded: decoding is O(1); the frame
// that completes a sample adds one 6x6 decoupling, a filter step, the limit checks and
// one settle or offset step, none of which loops over history.
//
// Sequence the learner drives:
//   begin_offset_reset()  before each assembly, no contact  -> kOffsetsReset / kFailed
//   begin_settle(dz)      after each move (dz = that move's Z increment, in)
//                         -> kSettled with the averaged forces and dF/dZ, or
//                            kSettleTimeout with the best average there is
//   any time              -> StepResult::abort (overload, saturation, disconnected),
//                            latched until acknowledge_abort()
#pragma once

#include <cstdint>

#include "firmware/force_io/decoupling.hpp"
#include "firmware/force_io/jr3_stream.hpp"
#include "firmware/force_io/low_pass.hpp"
#include "firmware/force_io/offset_reset.hpp"
#include "firmware/force_io/overload_monitor.hpp"
#include "firmware/force_io/settle_detector.hpp"
#include "firmware/force_io/task_forces.hpp"
#include "firmware/force_io/wrench.hpp"
#include "hal/status.hpp"
#include "hal/time.hpp"

namespace mitpar::firmware::force_io {

struct ForceIoConfig {
    Jr3Calibration calibration{};
    float lowpass_alpha = 0.27F;  // about 50 Hz at 1000 samples/s
    OffsetResetConfig offset_reset{};
    SettleConfig settle{};
    TaskAxes task_axes{};
    float min_dz_in = 0.001F;
    OverloadConfig overload{};
    // Nominal frame (value) period: a 1000 samples/s scan of 7 values.
    hal::Microseconds frame_period = 143;
    // Frames of silence before "sensor disconnected" (10 scans).
    std::uint32_t disconnect_frames = 70;
};

// kInvalidArgument for a non-positive full scale or band, alpha outside (0, 1],
// zero sample counts, a timeout not longer than the settle run, a zero frame period.
hal::Status validate(const ForceIoConfig& config);

enum class ForceEvent { kNone, kOffsetsReset, kOffsetResetFailed, kSettled, kSettleTimeout };

const char* to_string(ForceEvent event);

struct SettledForces {
    Wrench wrench{};  // averaged over the settled run, offsets removed
    TaskForces task{};
    ForceDerivatives derivatives{};
    float dz_in = 0.0F;
    std::uint32_t samples = 0;  // samples from begin_settle() to the event
};

struct StepResult {
    bool sample = false;                   // a complete sample was processed
    ForceEvent event = ForceEvent::kNone;  // at most one per step
    SettledForces settled{};               // kSettled and kSettleTimeout
    AbortEvent abort{};                    // raised by this step: tell servo and learner
};

// Folds a later step into an earlier one (a batch of words). Each kind of event happens at
// most once between two begin_*() / acknowledge_abort() calls, so nothing is lost.
void merge(StepResult& into, const StepResult& later);

struct ForceIoStatus {
    Wrench forces{};  // filtered, offsets removed
    Wrench offsets{};
    AbortEvent abort{};  // latched
    bool connected = true;
    bool offset_reset_active = false;
    SettleState settle = SettleState::kIdle;
    std::uint32_t settle_run = 0;
    std::uint32_t settle_run_needed = 0;
    Jr3StreamCounters stream{};
    std::uint32_t port_overruns = 0;  // words lost before decoding (the capture's count)
};

class ForceIoService {
  public:
    ForceIoService();

    // kInvalidArgument leaves the running configuration as it was.
    hal::Status configure(const ForceIoConfig& config);
    const ForceIoConfig& config() const { return config_; }

    // Starts the liveness clock.
    void start(hal::Microseconds now);

    // now: when the word was taken (a decoded value resets the liveness clock).
    StepResult push_word(std::uint16_t word, hal::Microseconds now);
    // The same merged into a batch's result: only a completed sample builds a step of its
    // own (seven words in eight change nothing but the decoder).
    void push_word(std::uint16_t word, hal::Microseconds now, StepResult& merged);
    // The liveness check: call after each batch of words, and when none arrived.
    StepResult poll(hal::Microseconds now);

    // Each cancels the other if it is running.
    void begin_offset_reset();
    void begin_settle(float dz_in);

    void acknowledge_abort() { abort_ = AbortEvent{}; }
    const AbortEvent& latched_abort() const { return abort_; }

    const Wrench& forces() const { return filter_.output(); }
    const Wrench& offsets() const { return offsets_; }
    const Jr3StreamCounters& stream_counters() const { return decoder_.counters(); }
    ForceIoStatus status() const;

  private:
    void process_sample(StepResult& result);
    void raise(const AbortEvent& event, StepResult& result);
    void finish_settle(ForceEvent event, StepResult& result);

    ForceIoConfig config_{};
    Jr3Decoder decoder_{};
    LowPass filter_{};
    OffsetAverager offset_averager_{};
    SettleDetector settle_{};
    DerivativeTracker derivatives_{};
    LivenessMonitor liveness_{};
    Wrench offsets_{};
    AbortEvent abort_{};
    float settle_dz_in_ = 0.0F;
};

}  // namespace mitpar::firmware::force_io
