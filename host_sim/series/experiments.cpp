#include "host_sim/series/experiments.hpp"

#include "host_sim/plant/presets.hpp"

namespace mitpar::series {
namespace {

using learner::LearnerConfig;
using learner::StateSet;

// Test3 (§4.3.2): "I dropped the constraint on the number of discrete regions ... and
// simply set the range and the number of discrete states that spanned the range":
// measurements past the range get indices past the ends. Same ranges and levels as §4.2.
LearnerConfig flexible_range() {
    LearnerConfig c;
    c.flexible_range = true;
    return c;
}

// Z in the learner's grip frame (the Z axis): the NAP starts above the mouth, which is at
// -start_height, and the bottom is a hole depth below it. The LearnerConfig defaults (Z
// range 0..3, finish at 0) would put every branch point in Z bin 0 and accept |Fz| > 10
// anywhere below Z = 0.05, above the mouth.
void fit_z_to_cell(Experiment& e) {
    const plant::PlantConfig p = plant::preset(e.plant_preset);
    const double mouth = -p.start_height;
    const double bottom = mouth - p.model.hole.depth;
    e.learner.z_finish_position = bottom;
    learner::StateRange& z = e.learner.ranges[static_cast<std::size_t>(learner::StateQuantity::kZ)];
    z.min = bottom;
    z.max = mouth;
}

// App. D moves X by 4 in per rad of every Θ step, so that the peg follows the mouth as the
// table turns about its axis 4 in below it: the coupling is the plant's tilt axis depth, and
// a bold move's Θ per inch of stored X minus its inverse (config.hpp).
void fit_coupling_to_table(Experiment& e) {
    const double depth = plant::preset(e.plant_preset).tilt_axis_depth;
    e.learner.x_theta_coupling = depth;
    e.learner.bold_theta_per_x = depth > 0.0 ? -1.0 / depth : 0.0;
}

std::vector<Experiment> make_table() {
    std::vector<Experiment> t;
    {
        // §4.2: coke can, clearance ratio 0.04, ±5° initial errors; "no force state/
        // corrective move information was collected from the first thirty assemblies".
        Experiment e;
        e.name = "basic";
        e.thesis = "§4.2, Figures 4.2-4.4";
        e.description = "basic algorithm, coke can; first 30 assemblies a no-learning baseline";
        e.thesis_result = "converges (Figures 4.2-4.4); about 300 states over 200 assemblies";
        e.plant_preset = "coke_can";
        e.baseline = 30;
        t.push_back(e);
    }
    {
        Experiment e;
        e.name = "flexible-range";
        e.thesis = "Test3, §4.3.2, Figures 4.7/4.8";
        e.description = "state indices continue past the ends of the ranges";
        e.thesis_result = "more states than basic (252 vs 103), slower convergence";
        e.learner = flexible_range();
        e.plant_preset = "coke_can";
        t.push_back(e);
    }
    {
        // §4.3.3: "corrective moves were continued until a lower force limit threshold
        // was reached ... The force limits were set at 2 and 0.5."
        Experiment e;
        e.name = "hysteresis";
        e.thesis = "Test4, §4.3.3, Figures 4.9/4.10";
        e.description = "correct until the force falls below 0.5 (limit 2)";
        e.thesis_result = "slower convergence per assembly";
        e.learner.hysteresis = true;
        e.learner.force_limit = 2.0;
        e.learner.lower_force_limit = 0.5;
        e.plant_preset = "coke_can";
        t.push_back(e);
    }
    {
        // §4.3.4: "using only F_x, F_t, and Z", with the initial X error on.
        Experiment e;
        e.name = "force-states";
        e.thesis = "Test5, §4.3.4, Figures 4.12/4.13";
        e.description = "states Fx, Ftheta, Z only";
        e.thesis_result = "lower convergence than with the derivatives";
        e.learner.state_set = StateSet::kTest5;
        e.plant_preset = "coke_can";
        t.push_back(e);
    }
    {
        // §4.3.5: "the force derivative states and the Z position".
        Experiment e;
        e.name = "derivative-states";
        e.thesis = "Test6, §4.3.5, Figures 4.14/4.15";
        e.description = "states dFx/dZ, dFtheta/dZ, Z only";
        e.thesis_result = "\"enough\"";
        e.learner.state_set = StateSet::kTest6;
        e.plant_preset = "coke_can";
        t.push_back(e);
    }
    {
        // §4.3.6: peg stiffness 5 lb/in and 1 in·lb/deg (the test7_wrist preset); "it was
        // necessary to set the incremental move length in Z to 0.200 inch". The adjusted
        // state ranges are not given in the thesis: the §4.2 ranges are kept.
        Experiment e;
        e.name = "compliant-wrist";
        e.thesis = "Test7, §4.3.6, Figures 4.16/4.17";
        e.description = "passive compliant wrist, 0.200 in Z increments";
        e.thesis_result = "poor (\"my intuition was very wrong\")";
        e.learner.increment_z = 0.200;
        e.plant_preset = "test7_wrist";
        t.push_back(e);
    }
    {
        // §4.3.7: "a state discretization of 2" for every state.
        Experiment e;
        e.name = "two-levels";
        e.thesis = "Test9, §4.3.7, Figures 4.19/4.20";
        e.description = "2 discretisation levels per state";
        e.thesis_result = "converges, then wrong moves";
        for (learner::StateRange& r : e.learner.ranges) {
            r.levels = 2;
        }
        e.plant_preset = "coke_can";
        t.push_back(e);
    }
    {
        // §4.3.1: the bold move "was run using data collected by the series of runs that
        // was used to produce Figure 4.7" (Test3, whose series was "the 100 assembly
        // trials", §4.3.2): 100 Test3 learning assemblies, then the rest bold.
        Experiment e;
        e.name = "bold-move";
        e.thesis = "Test10, §4.3.1, Figure 4.5 (learning phase: Test3, §4.3.2)";
        e.description = "100 flexible-range learning assemblies, then bold moves";
        e.thesis_result = "often one branch point (Figure 4.5)";
        e.learner = flexible_range();
        e.plant_preset = "coke_can";
        e.learning_before_bold = 100;
        t.push_back(e);
    }
    {
        // §4.4: 1 in steel peg at clearance ratio 0.005 (steel_peg preset). Corrective
        // moves at the robot's smallest reliable move: 0.002 in (§3, "a minimum move size
        // of 0.002 inch") and "one commanded 0.002 radian corrective move in Θ" (§4.4).
        Experiment e;
        e.name = "low-clearance";
        e.thesis = "§4.4, Figures 4.21/4.22";
        e.description = "1.000 in steel peg, clearance ratio 0.005, 0.002 in/rad moves";
        e.thesis_result = "poor: sensor overloads near the bottom";
        e.learner.increment_x = 0.002;
        e.learner.increment_theta = 0.002;
        e.plant_preset = "steel_peg";
        t.push_back(e);
    }
    {
        // §4.4's remedy ("a robot capable of more precise motion and/or with more compliance
        // in the system should be able to assemble these parts"), not a thesis test. The
        // peg jams where the chamfer meets the bore with the Θ error still in it; there the
        // bore holds the peg, and two things make the forces jump past the limit's window:
        // a NAP step blocked by the jam (Z servo and peg, about 1460 lb/in in series: 29 lb
        // for 0.020 in, 15 lb for 0.010 in, which still passes the 10 lb finish force at the
        // bottom) and a Θ step against the stiff wrist (steel_peg_compliant says why 25
        // in·lb/deg). X steps (0.002 in at about 560 lb/in: 1.1 lb) already fit.
        Experiment e = t.back();
        e.name = "low-clearance-compliant";
        e.thesis = "§4.4 (its remedy)";
        e.description = "low-clearance on a 25 in·lb/deg wrist, 0.010 in NAP steps";
        e.thesis_result = "\"should be able to assemble these parts without difficulty\"";
        e.learner.increment_z = 0.010;
        e.plant_preset = "steel_peg_compliant";
        t.push_back(e);
    }
    for (Experiment& e : t) {
        fit_z_to_cell(e);
        fit_coupling_to_table(e);
    }
    return t;
}

const std::vector<Experiment>& table() {
    static const std::vector<Experiment> t = make_table();
    return t;
}

}  // namespace

std::vector<std::string> experiment_names() {
    std::vector<std::string> names;
    for (const Experiment& e : table()) {
        names.push_back(e.name);
    }
    return names;
}

const Experiment& find_experiment(const std::string& name) {
    std::string known;
    for (const Experiment& e : table()) {
        if (e.name == name) {
            return e;
        }
        known += (known.empty() ? "" : ", ") + e.name;
    }
    throw UnknownExperiment("unknown experiment '" + name + "' (known: " + known + ")");
}

std::vector<SeriesPhase> phases_for(const Experiment& experiment,
                                    const learner::LearnerConfig& learner, std::uint32_t assemblies,
                                    std::uint32_t baseline) {
    const std::uint32_t before_bold = experiment.learning_before_bold;
    if (baseline > assemblies || (before_bold > 0 && baseline + before_bold >= assemblies)) {
        throw std::invalid_argument(
            "experiment '" + experiment.name + "': " + std::to_string(assemblies) +
            " assemblies do not hold " + std::to_string(baseline) + " baseline" +
            (before_bold > 0 ? " + " + std::to_string(before_bold) +
                                   " learning assemblies and at least one bold one"
                             : "") +
            " (set the baseline with --baseline or the config's 'baseline')");
    }
    std::vector<SeriesPhase> phases;
    if (baseline > 0) {
        SeriesPhase p{"baseline", baseline, learner, false};
        p.learner.use_experience = false;
        p.learner.bold_move = false;
        phases.push_back(p);
    }
    const std::uint32_t learning = before_bold > 0 ? before_bold : assemblies - baseline;
    if (learning > 0) {
        phases.push_back({"learning", learning, learner, true});
        phases.back().learner.bold_move = false;
    }
    if (before_bold > 0) {
        phases.push_back({"bold", assemblies - baseline - before_bold, learner, true});
        phases.back().learner.bold_move = true;
    }
    return phases;
}

}  // namespace mitpar::series
