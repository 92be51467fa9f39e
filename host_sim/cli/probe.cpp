#include "host_sim/cli/probe.hpp"

#include <cmath>

#include "host_sim/plant/jr3_reader.hpp"
#include "host_sim/plant/plant.hpp"
#include "host_sim/plant/rng.hpp"
#include "host_sim/plant/units.hpp"

namespace mitpar::sim {
namespace {

using plant::AxisId;
using plant::Plant;

struct Reading {
    double fx, fz, ft;
};

Reading read(const plant::Jr3Reader& jr3) {
    const plant::Wrench6 w = jr3.wrench();
    return {w[0], w[2], w[4]};
}

// One 1 ms step; the JR3 scan it sends is read as the force/IO image reads it.
void move_to(Plant& p, plant::Jr3Reader& jr3, double z) {
    p.axis(AxisId::kZ).set_position(z);
    p.step_with_gripper(1e-3, p.gripper_from_axes());
    jr3.read(p.jr3_words());
}

ProbeSample one_approach(const plant::PlantConfig& config, const ProbeOptions& o, double deg,
                         int repeat, std::uint64_t seed, const ProbeTrace& trace) {
    Plant p(config, seed);
    plant::Rng rng(plant::derive_seed(seed, 7));
    // §4.1 measures contact with the hole's wall: the mouth is put under the peg, wherever
    // the tilt swung it.
    const double tilt = plant::deg_to_rad(deg);
    p.set_hole_error(tilt, -p.mouth_shift(tilt));
    double z = rng.uniform(-o.z_error, o.z_error);
    // Tare with the peg clear of the hole, as before each assembly (§3.1.3).
    plant::Jr3Reader jr3(config.sensor);
    plant::Wrench6 mean{};
    for (int i = 0; i < o.settle_steps; ++i) {
        move_to(p, jr3, z);
        const plant::Wrench6 w = jr3.untared();
        for (int c = 0; c < plant::kJr3Channels; ++c) {
            mean[c] += w[c] / o.settle_steps;
        }
    }
    jr3.tare(mean);
    Reading last = read(jr3);
    ProbeSample s;
    s.angle_deg = deg;
    s.repeat = repeat;
    const double start = z;
    while (start - z < o.max_travel) {
        const double from = z;
        for (int k = 1; k <= o.substeps; ++k) {
            move_to(p, jr3, from - o.increment * k / o.substeps);
        }
        z = from - o.increment;
        for (int i = 0; i < o.settle_steps; ++i) {
            move_to(p, jr3, z);
        }
        const Reading now = read(jr3);
        const double dz = -o.increment;
        s.z = z;
        s.fx = now.fx;
        s.fz = now.fz;
        s.ft = now.ft;
        s.dfx = (now.fx - last.fx) / dz;
        s.dfz = (now.fz - last.fz) / dz;
        s.dft = (now.ft - last.ft) / dz;
        s.mode = p.contact_mode();
        last = now;
        s.reached_limit =
            std::sqrt(now.fx * now.fx + now.fz * now.fz + now.ft * now.ft) >= o.force_limit;
        if (trace) {
            trace(s);
        }
        if (s.reached_limit) {
            break;
        }
    }
    return s;  // withdrawing is starting a fresh approach from the same place
}

}  // namespace

ProbeResult run_probe(const plant::PlantConfig& config, const ProbeOptions& o,
                      const ProbeTrace& trace) {
    ProbeResult r;
    int index = 0;
    for (double deg = o.angle_from_deg; deg <= o.angle_to_deg + 1e-9; deg += o.angle_step_deg) {
        for (int rep = 0; rep < o.repeats; ++rep) {
            const std::uint64_t seed = plant::derive_seed(o.seed, 1000 * index + rep);
            r.results.push_back(one_approach(config, o, deg, rep, seed, trace));
        }
        ++index;
    }
    return r;
}

}  // namespace mitpar::sim
