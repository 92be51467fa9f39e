#include "host_sim/cell/cell_probe.hpp"

#include <string>

#include "host_sim/cell/cell.hpp"
#include "host_sim/cell/cell_operator.hpp"
#include "host_sim/cell/cell_series_runner.hpp"
#include "host_sim/cell/native_engine.hpp"
#include "host_sim/plant/rng.hpp"
#include "host_sim/plant/units.hpp"

namespace mitpar::cell {

namespace fl = firmware::learner;

namespace {

// The learner's probe records of the approach under way, as samples; the result ends it.
class Collector final : public AssemblyLogListener {
  public:
    Collector(Cell& cell, const ProbeTrace& trace) : cell_(cell), trace_(trace) {}

    void on_assembly(const protocol::AssemblyRecord&) override {}
    void on_branch_point(const protocol::BranchPointRecord&) override {}
    void on_probe(const protocol::ProbeRecord& record) override {
        if (record.outcome == protocol::ProbeOutcome::kStarted) {
            return;
        }
        ProbeSample s;
        s.angle_deg = angle_deg_;
        s.repeat = repeat_;
        s.step = record.step;
        s.z = record.z_in;
        s.theta = record.theta_rad;
        s.fx = record.fx;
        s.fz = record.fz;
        s.ft = record.ftheta;
        s.dfx = record.dfx_dz;
        s.dfz = record.dfz_dz;
        s.dft = record.dftheta_dz;
        s.mode = cell_.cage().plant().contact_mode();
        s.outcome = record.outcome;
        s.reason = record.reason;
        if (trace_) {
            trace_(s);
        }
        if (record.outcome != protocol::ProbeOutcome::kStep) {
            result_ = s;
            done_ = true;
        }
    }

    void expect(double angle_deg, int repeat) {
        angle_deg_ = angle_deg;
        repeat_ = repeat;
        done_ = false;
    }
    bool done() const { return done_; }
    const ProbeSample& result() const { return result_; }

  private:
    Cell& cell_;
    const ProbeTrace& trace_;
    double angle_deg_ = 0.0;
    int repeat_ = 0;
    bool done_ = false;
    ProbeSample result_{};
};

std::string where(double deg, int repeat) {
    return "probe at " + std::to_string(deg) + " deg, repeat " + std::to_string(repeat);
}

}  // namespace

ProbeResult run_cell_probe(const plant::PlantConfig& plant, const ProbeOptions& o,
                           const ProbeTrace& trace) {
    CellConfig config;
    config.plant = plant;
    config.seed = o.seed;
    config.engine = o.engine ? o.engine : native_engine(series_scheduler());
    Cell cell(config);
    Collector collector(cell, trace);
    cell.set_log_listener(&collector);
    const engine::SimTime began = cell.now();

    fl::Parameters held{};  // what the learner boots with
    fl::Parameters want = held;
    want.config.increment_z = o.increment;
    want.config.force_limit = o.force_limit;
    want.settings.probe_travel = o.max_travel;
    want.settings.retract_z = o.start_z;

    ProbeResult r;
    int index = 0;
    for (double deg = o.angle_from_deg; deg <= o.angle_to_deg + 1e-9; deg += o.angle_step_deg) {
        const double tilt = plant::deg_to_rad(deg);
        cell.set_probe_hole({tilt, -cell.cage().plant().mouth_shift(tilt)});
        for (int rep = 0; rep < o.repeats; ++rep) {
            // The plant-only probe's draw for this repetition (plant::Rng is the plant's).
            const std::uint64_t seed = plant::derive_seed(o.seed, 1000 * index + rep);
            plant::Rng rng(plant::derive_seed(seed, 7));
            want.settings.start_z = o.start_z + rng.uniform(-o.z_error, o.z_error);
            configure(cell, want, held);
            collector.expect(deg, rep);
            type(cell, "probe 1");
            const engine::RunResult run =
                run_attended(cell, cell.now() + o.approach_limit, [&] { return collector.done(); });
            if (run.reason != engine::StopReason::kCondition) {
                throw CellError("cell: " + where(deg, rep) +
                                (run.reason == engine::StopReason::kTimeLimit
                                     ? ": no result within the approach limit (learner " +
                                           status_lines(cell, hal::BoardId::kLearner, "probe") + ")"
                                     : ": the cell stopped: " + run.message));
            }
            Stop stop;
            if (!await_idle(cell, o.approach_limit, stop)) {
                throw CellError("cell: " + where(deg, rep) + ": " + stop.message);
            }
            r.results.push_back(collector.result());
        }
        ++index;
    }
    r.sim_seconds = static_cast<double>(cell.now() - began) / engine::kSecond;
    cell.set_log_listener(nullptr);
    return r;
}

}  // namespace mitpar::cell
