#include "host_sim/cell/assembly_log_reader.hpp"

#include "firmware/protocol/cell_channels.hpp"
#include "hal/messaging/shared_block.hpp"

namespace mitpar::cell {

namespace msg = hal::messaging;

bool AssemblyLogReader::attach() {
    ++stats_.attach_attempts;
    msg::SharedBlock block;
    if (!block.attach(board_).ok()) {
        return false;  // not formatted yet: the learner is still booting
    }
    hal::SharedWindow ring;
    if (!block.channel(protocol::kAssemblyLog, msg::ChannelKind::kRing, ring).ok() ||
        ring_.attach(ring) != hal::Status::kOk) {
        return false;
    }
    ring_window_ = ring;
    attached_ = true;
    return true;
}

unsigned AssemblyLogReader::poll(AssemblyLogListener& listener) {
    if (!attached_ && !attach()) {
        return 0;
    }
    last_head_word_ = ring_window_.load(msg::kRingHeadWord);
    return ring_.drain(
        [&](const msg::Message& m) {
            if (m.type == static_cast<std::uint16_t>(protocol::MessageType::kAssemblyRecord)) {
                protocol::AssemblyRecord record;
                if (protocol::decode(m, record) == hal::Status::kOk) {
                    ++stats_.records;
                    listener.on_assembly(record);
                    return;
                }
            } else if (m.type ==
                       static_cast<std::uint16_t>(protocol::MessageType::kBranchPointRecord)) {
                protocol::BranchPointRecord point;
                if (protocol::decode(m, point) == hal::Status::kOk) {
                    ++stats_.branch_points;
                    listener.on_branch_point(point);
                    return;
                }
            } else if (m.type == static_cast<std::uint16_t>(protocol::MessageType::kProbeRecord)) {
                protocol::ProbeRecord probe;
                if (protocol::decode(m, probe) == hal::Status::kOk) {
                    ++stats_.probe_records;
                    listener.on_probe(probe);
                    return;
                }
            }
            ++stats_.undecodable;
        },
        msg::kMaxRingCapacity);
}

}  // namespace mitpar::cell
