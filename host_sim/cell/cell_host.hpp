// The host's side of the cell between the engine's steps, wherever the boards' consoles
// go (the Cell's operator, the virtual cage's pseudo-terminals): the reader of the
// learner's assembly log on the memory board and the part change it drives — on each
// kStarted the finished hole goes and the next is presented once the peg is clear
// (part_changer.hpp).
//
// serve() is asked after every step: it looks at the log ring's head word (a single load)
// and drains the ring only when it moved, so a kStarted reaches the plant before force/IO
// takes its first no-contact sample for the offset reset.
#pragma once

#include <cstdint>

#include "hal/shared_window.hpp"
#include "host_sim/cell/assembly_log_reader.hpp"
#include "host_sim/cell/part_changer.hpp"
#include "host_sim/plant/plant.hpp"

namespace mitpar::cell {

class CellHost final : private AssemblyLogListener {
  public:
    CellHost(hal::SharedWindow memory_board, plant::Plant& plant, std::uint64_t seed)
        : log_(memory_board), parts_(plant, seed) {}
    CellHost(const CellHost&) = delete;
    CellHost& operator=(const CellHost&) = delete;

    // Presents a waiting part if the peg is clear, then hands on what the log brought.
    // True when log messages arrived.
    bool serve();

    // Receives every assembly log message (after the part change on kStarted).
    void set_log_listener(AssemblyLogListener* listener) { listener_ = listener; }
    // The hole each probe approach's kStarted presents (PartChanger::begin_probe).
    void set_probe_hole(const plant::InitialErrors& errors) { probe_hole_ = errors; }

    const AssemblyLogReader& log() const { return log_; }
    const PartChanger& parts() const { return parts_; }

  private:
    void on_assembly(const protocol::AssemblyRecord& record) override;
    void on_branch_point(const protocol::BranchPointRecord& point) override;
    void on_probe(const protocol::ProbeRecord& record) override;

    AssemblyLogReader log_;
    PartChanger parts_;
    AssemblyLogListener* listener_ = nullptr;
    plant::InitialErrors probe_hole_{};
};

}  // namespace mitpar::cell
