#pragma once
// The thesis' state-resolution test (§4.1, Figure 4.1): tilt the hole, move the peg along the
// NAP in 0.025 in increments until the force limit (eq. 2.1), record the forces and their
// derivatives, withdraw; 10 times per angle from 1° to 5° in 0.5° steps. Until the system
// simulation exists the gripper pose is commanded directly (through the axis kinematics, the
// axes themselves are not servoed).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "host_sim/plant/geometry.hpp"
#include "host_sim/plant/plant_config.hpp"

namespace mitpar::sim {

struct ProbeOptions {
    double angle_from_deg = 1.0;
    double angle_to_deg = 5.0;
    double angle_step_deg = 0.5;
    int repeats = 10;
    double increment = 0.025;  // in along the NAP
    double force_limit = 2.0;  // eq. 2.1 with 1 in for the torque; Test4's 2
    double z_error = 0.003;    // in, uniform ±, per repetition (§4.1's "0.003 inch random")
    int substeps = 10;         // quasi-static solves per increment
    int settle_steps = 50;     // 1 ms sensor steps after each increment
    double max_travel = 8.0;   // in, give up beyond this
    std::uint64_t seed = 1;
};

struct ProbeSample {
    double angle_deg = 0.0;
    int repeat = 0;
    double z = 0.0;  // NAP coordinate, up positive (the thesis' sign: dZ < 0 going in)
    double fx = 0.0, fz = 0.0, ft = 0.0;
    double dfx = 0.0, dfz = 0.0, dft = 0.0;  // per inch of Z
    plant::ContactMode mode = plant::ContactMode::kNone;
    bool reached_limit = false;
};

struct ProbeResult {
    std::vector<ProbeSample> results;  // one per repetition: the sample over the limit
};

using ProbeTrace = std::function<void(const ProbeSample&)>;

ProbeResult run_probe(const plant::PlantConfig& config, const ProbeOptions& options,
                      const ProbeTrace& trace = nullptr);

}  // namespace mitpar::sim
