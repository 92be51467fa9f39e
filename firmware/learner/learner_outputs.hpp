// Everything the learner service sends, as one small interface: the image wires each call
// to a hal::messaging Sender (encode + send), a test captures them. Each returns the
// channel's verdict; the service counts failures and never blocks on them.
#pragma once

#include <cstdint>

#include "firmware/protocol/messages.hpp"
#include "hal/status.hpp"

namespace mitpar::firmware::learner {

class LearnerOutputs {
  public:
    // -> servo (force_io also needs it to settle after the move).
    virtual hal::Status send_set_point(const protocol::SetPoint& set_point) = 0;
    // -> force_io: zero the sensor now, no contact; answered by on_offsets_reset().
    virtual hal::Status request_offset_reset(std::uint32_t assembly) = 0;
    // -> memory board, for the host: kStarted before an assembly, its result after it.
    virtual hal::Status send_assembly_record(const protocol::AssemblyRecord& record) = 0;
    // -> memory board, after the assembly's result record, one per branch point.
    virtual hal::Status send_branch_point(const protocol::BranchPointRecord& point) = 0;
    // -> memory board, for the host: a probe approach's announcement, steps and result.
    virtual hal::Status send_probe_record(const protocol::ProbeRecord& record) = 0;
    // -> every board's heartbeat topic (the servo watchdog).
    virtual hal::Status send_heartbeat(const protocol::Heartbeat& heartbeat) = 0;

  protected:
    ~LearnerOutputs() = default;
};

}  // namespace mitpar::firmware::learner
