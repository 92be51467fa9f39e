// The force/IO image: the JR3 service on the force/IO board's port, answering the
// learner's offset-reset requests, settling after each move the servo reports done, and
// raising overload and sensor aborts to servo and learner (firmware/protocol/cell_channels.hpp).
//
// Contexts (host_sim/engine/image_runner.hpp):
//   JR3 port interrupt   Jr3PortCapture::on_word: words into the capture ring only.
//   on_tick()            (1 kHz) and on_doorbell(): only latch flags; no FPU in the ISRs.
//   run_background_once  everything else: the capture into ForceIoService, the receive
//                        rings (kForceCommands, kMoveEvents), the liveness poll, events,
//                        the heartbeat topic, attach retries, the console (`status`,
//                        `ack`, `exit`, `help`). `exit` leaves for the ROM monitor on the
//                        board (firmware/common/board_image.hpp); on the host it only
//                        answers.
//
// Settled (kForceEvents): mean and dF/dZ in the task frame as the learner reads them
// (mean.fx = Fx, mean.fz = Fz, mean.my = Fθ; the other components are the sensor's),
// z_in and the grip pose are the servo's measured pose from the MoveDone. dz for
// begin_settle is the move's commanded Z minus the previous move's commanded Z (0 for
// the first move after an offset reset).
#pragma once

#include <cstddef>
#include <cstdint>

#include "firmware/common/command_console.hpp"
#include "firmware/common/image_contract.hpp"
#include "firmware/common/links.hpp"
#include "firmware/common/send_failures.hpp"
#include "firmware/force_io/force_io_service.hpp"
#include "firmware/force_io/jr3_port_capture.hpp"
#include "firmware/protocol/messages.hpp"
#include "hal/messaging/channel.hpp"
#include "hal/platform.hpp"
#include "hal/status.hpp"
#include "hal/time.hpp"

namespace mitpar::firmware::force_io {

struct ForceIoImageConfig {
    ForceIoConfig service{};
    hal::Microseconds tick_period = 1000;
    hal::Microseconds heartbeat_period = 10'000;
    hal::Microseconds attach_period = 10'000;
    std::size_t words_per_pass = kCaptureWords;
    unsigned drain_budget = 8;
};

struct ForceIoImageCounters {
    std::uint32_t offset_requests = 0;
    std::uint32_t offset_replies = 0;
    std::uint32_t moves = 0;
    std::uint32_t settled = 0;  // Settled sent (timeouts included)
    std::uint32_t settle_timeouts = 0;
    std::uint32_t aborts = 0;  // raised by the service
    std::uint32_t bad_messages = 0;
    SendFailures send_failures{};
    std::uint32_t ticks = 0;
    std::uint32_t doorbells = 0;
};

class ForceIoImage {
  public:
    explicit ForceIoImage(hal::ForceIoPlatform& platform, const ForceIoImageConfig& config = {});
    ForceIoImage(const ForceIoImage&) = delete;
    ForceIoImage& operator=(const ForceIoImage&) = delete;

    hal::Status start();
    hal::Microseconds tick_period() const { return config_.tick_period; }
    void on_tick() { ++counters_.ticks; }
    void on_doorbell() { ++counters_.doorbells; }
    void run_background_once();
    std::uint64_t progress() const { return progress_; }
    bool exit_requested() const { return exit_requested_; }

    const ForceIoService& service() const { return service_; }
    const ForceIoImageCounters& counters() const { return counters_; }
    // The three links into the servo's and learner's blocks are attached.
    bool peers_attached() const { return peers_.attached(); }

  private:
    static void on_message(void* context, const hal::messaging::Message& message);
    static void on_command(void* context, const char* line, std::size_t length);
    void on_move_done(const protocol::MoveDone& done);
    void handle(const StepResult& result);
    void send_abort(const AbortEvent& event);

    hal::ForceIoPlatform& platform_;
    ForceIoImageConfig config_;
    ForceIoService service_{};
    Jr3PortCapture capture_;
    hal::messaging::ReceiveEndpoint endpoint_{};
    RingLink to_learner_{};  // kForceEvents
    RingLink to_servo_{};    // kServoAborts
    TopicOut heartbeat_topic_{};
    PeerLinks<3> peers_;  // the three above
    CommandConsole console_;

    hal::Microseconds last_heartbeat_ = 0;
    hal::Microseconds last_attach_ = 0;
    std::uint32_t heartbeat_counter_ = 0;
    std::uint32_t offset_assembly_ = 0;
    bool offset_pending_ = false;
    bool settle_pending_ = false;
    bool exit_requested_ = false;
    protocol::MoveDone move_{};
    bool have_last_z_ = false;
    float last_z_ = 0.0F;
    std::uint64_t progress_ = 0;
    ForceIoImageCounters counters_{};
    char text_[1024] = {};
};
static_assert(BoardImage<ForceIoImage>);

}  // namespace mitpar::firmware::force_io
