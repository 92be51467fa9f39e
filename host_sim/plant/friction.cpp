#include "host_sim/plant/friction.hpp"

#include <cmath>

namespace mitpar::plant {

FrictionForce friction_force(const FrictionParams& params, const FrictionState& state,
                             Surface surface, double slide, double normal_force,
                             double tangential_stiffness, bool force_slip) {
    FrictionForce out;
    if (!state.anchored || state.surface != surface) {
        return out;  // a new contact starts stuck where it is
    }
    const double trial = -tangential_stiffness * (slide - state.anchor);
    const double mu_s = params.mu_static * state.mu_scale;
    const double mu_k = params.mu_kinetic * state.mu_scale;
    const double limit = (state.slipping ? mu_k : mu_s) * normal_force;
    if (!force_slip && std::fabs(trial) <= limit) {
        out.tangential = trial;
        out.stiffness = -tangential_stiffness;
        return out;
    }
    const double sign = trial >= 0.0 ? 1.0 : -1.0;
    out.tangential = sign * mu_k * normal_force;
    out.slipping = true;
    out.d_normal = sign * mu_k;
    // A sliver of the stick slope keeps the Newton matrix regular when the compliance is soft
    // and a slipping contact leaves the peg free along the surface.
    out.stiffness = -1e-3 * tangential_stiffness;
    return out;
}

void commit_friction(const FrictionParams& params, FrictionState& state, Surface surface,
                     bool active, double slide, const FrictionForce& force,
                     double tangential_stiffness, Rng& rng) {
    if (!active) {
        state = FrictionState{};
        return;
    }
    const bool new_episode =
        !state.anchored || state.surface != surface || (state.slipping && !force.slipping);
    if (!state.anchored || state.surface != surface) {
        state.anchored = true;
        state.surface = surface;
        state.anchor = slide;
    } else if (force.slipping) {
        // Leave the tangential spring stretched by exactly the kinetic force.
        state.anchor = slide + force.tangential / tangential_stiffness;
    }
    state.slipping = force.slipping;
    if (new_episode) {
        state.mu_scale = params.stochastic
                             ? std::fmax(0.0, 1.0 + rng.clipped_gaussian(params.stochastic_sigma))
                             : 1.0;
    }
}

}  // namespace mitpar::plant
