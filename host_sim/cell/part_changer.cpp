#include "host_sim/cell/part_changer.hpp"

#include <cmath>

#include "host_sim/plant/rng.hpp"

namespace mitpar::cell {

namespace {

constexpr std::uint64_t kErrorStream = 0xE4404000;
constexpr double kClearMargin = 0.05;  // in between the tip and the highest mouth edge

}  // namespace

void PartChanger::begin_assembly() {
    ++assemblies_;
    const plant::PlantConfig& config = plant_.config();
    const double clearance = config.model.hole.width - config.model.peg.width;
    change({assemblies_,
            plant::draw_initial_errors(config.initial_errors, clearance,
                                       plant::derive_seed(seed_, kErrorStream + assemblies_))});
}

void PartChanger::begin_probe(const plant::InitialErrors& errors) {
    change({0, errors});
}

void PartChanger::change(const PartChange& next) {
    current_ = next;
    plant_.remove_hole();
    waiting_ = true;
}

bool PartChanger::present_if_clear() {
    if (!waiting_) {
        return false;
    }
    // World heights: the tip at start_height above the mouth with Z at zero; the new hole,
    // tilted by Θ about its mouth centre, raises one edge by half its width × sin Θ, and
    // the peg's lower corner sits half the peg's width × sin Θ under its tip.
    const plant::PlantConfig& config = plant_.config();
    const double tip = plant_.axis(hal::Axis::kZ).position() + config.start_height;
    const double edge = (config.model.hole.half_width() + config.model.peg.radius()) *
                        std::fabs(std::sin(current_.errors.theta));
    if (tip < edge + kClearMargin) {
        return false;
    }
    plant_.present_hole(current_.errors.theta, current_.errors.x);
    waiting_ = false;
    return true;
}

}  // namespace mitpar::cell
