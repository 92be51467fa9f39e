#include "host_sim/cell/cell_host.hpp"

namespace mitpar::cell {

bool CellHost::serve() {
    if (parts_.waiting()) {
        parts_.present_if_clear();
    }
    return log_.news() && log_.poll(*this) > 0;
}

void CellHost::on_assembly(const protocol::AssemblyRecord& record) {
    if (record.outcome == protocol::AssemblyOutcome::kStarted) {
        parts_.begin_assembly();
        parts_.present_if_clear();
    }
    if (listener_ != nullptr) {
        listener_->on_assembly(record);
    }
}

void CellHost::on_branch_point(const protocol::BranchPointRecord& point) {
    if (listener_ != nullptr) {
        listener_->on_branch_point(point);
    }
}

void CellHost::on_probe(const protocol::ProbeRecord& record) {
    if (record.outcome == protocol::ProbeOutcome::kStarted) {
        parts_.begin_probe(probe_hole_);
        parts_.present_if_clear();
    }
    if (listener_ != nullptr) {
        listener_->on_probe(record);
    }
}

}  // namespace mitpar::cell
