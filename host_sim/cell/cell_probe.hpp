// `mitpar-sim probe` on the simulated cell: the thesis' state-resolution test (§4.1,
// Figure 4.1) through the three firmware images, as a lab engineer runs it at the learner's
// terminal. For each hole tilt (1° to 5° in 0.5° steps) and repeat the operator sets the
// learner's keys (increment_z, force_limit, probe_travel, and the start pose: start_z with
// §4.1's "0.003 inch random position error in Z", which the simulated servo does not make
// by itself), types `probe 1` and waits for its result on the assembly log: the learner
// zeroes force_io's offsets, moves the servo to the start pose, steps down the NAP in
// increment_z until eq. 2.1's force reaches the limit, each step measured from force_io's
// Settled mean and the servo's reported pose, and withdraws. On each approach's kStarted the
// part changer presents the hole at that tilt with its mouth under the peg and no X error
// (§4.1 measures contact with the wall), once the peg is clear of it.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "firmware/protocol/messages.hpp"
#include "host_sim/cell/cell_engine.hpp"
#include "host_sim/engine/sim_time.hpp"
#include "host_sim/plant/geometry.hpp"
#include "host_sim/plant/plant_config.hpp"

namespace mitpar::cell {

struct ProbeOptions {
    double angle_from_deg = 1.0;
    double angle_to_deg = 5.0;
    double angle_step_deg = 0.5;
    int repeats = 10;
    double increment = 0.025;  // in along the NAP (the learner's increment_z)
    double force_limit = 2.0;  // eq. 2.1 with 1 in for the torque; Test4's 2
    // Axis Z of the start pose and of the withdraw: the tip 0.30 in above the mouth, clear of
    // a 5° hole's raised edge so that the part changer can present it there (and a whole
    // number of increments above the plant-only probe's 0, so the contact comes at the same
    // point of an increment).
    double start_z = 0.05;
    double z_error = 0.003;   // in, uniform ± on start_z, per repetition
    double max_travel = 8.0;  // in, the learner's probe_travel
    std::uint64_t seed = 1;   // the cell's (plant noise, part changes) and the Z errors'
    engine::SimTime approach_limit = 600 * engine::kSecond;  // simulated, per approach
    EngineFactory engine;  // empty: the native engine with the series' scheduling
};

struct ProbeSample {
    double angle_deg = 0.0;
    int repeat = 0;
    std::uint32_t step = 0;  // NAP increments made
    double z = 0.0;          // grip Z the servo reported, up positive (dZ < 0 going in)
    double theta = 0.0;      // the Tilt the servo reported, rad (the table holding the hole)
    double fx = 0.0, fz = 0.0, ft = 0.0;
    double dfx = 0.0, dfz = 0.0, dft = 0.0;  // per inch of Z
    // The plant's contact when the record reached the host (the engineer looking at the
    // cage; the learner does not know it).
    plant::ContactMode mode = plant::ContactMode::kNone;
    protocol::ProbeOutcome outcome = protocol::ProbeOutcome::kStep;
    protocol::AssemblyReason reason = protocol::AssemblyReason::kNone;
    bool reached_limit() const { return outcome == protocol::ProbeOutcome::kReachedLimit; }
};

struct ProbeResult {
    std::vector<ProbeSample> results;  // one per repetition: the learner's result record
    double sim_seconds = 0.0;
};

// Every record of an approach as it arrives: its kStep records, then its result.
using ProbeTrace = std::function<void(const ProbeSample&)>;

// Throws CellError (cell.hpp) if the cell does not come up, the learner refuses a line, or
// an approach does not end within approach_limit.
ProbeResult run_cell_probe(const plant::PlantConfig& plant, const ProbeOptions& options,
                           const ProbeTrace& trace = nullptr);

}  // namespace mitpar::cell
