#pragma once
// Coulomb friction with true stick and slip for one contact. The tangential force comes from
// an elastic "anchor" (the contact's stuck position, a tangential spring of stiffness k_t):
// while |k_t (s - anchor)| <= mu_s N the contact sticks and the anchor stays put, so there is
// no creep — jamming and wedging are held by static friction exactly as the issue demands.
// Past that limit it slips at mu_k N and the anchor is dragged along; a slipping contact keeps
// slipping while the trial force exceeds mu_k N, so the breakaway needs mu_s and sliding mu_k.
//
// The thesis' stochastic friction (App. C.2, Figure C.2: a clipped Gaussian whose width grows
// with the normal force and mu) is an option: each stick episode of a contact draws a factor
// 1 + g on both coefficients, g Gaussian clipped at ±2 sigma, so the friction force scatters
// by sigma mu N — wider with larger normal force and larger mu.

#include "host_sim/plant/geometry.hpp"
#include "host_sim/plant/rng.hpp"

namespace mitpar::plant {

struct FrictionParams {
    double mu_static = 0.25;
    double mu_kinetic = 0.20;
    bool stochastic = false;
    double stochastic_sigma = 0.10;  // relative width (thesis: ~10% force variation, §3.1.3)
};

struct FrictionState {
    bool anchored = false;
    Surface surface = Surface::kNone;
    double anchor = 0.0;
    bool slipping = false;
    double mu_scale = 1.0;
};

struct FrictionForce {
    double tangential = 0.0;  // along the contact tangent, on the peg
    double stiffness = 0.0;   // d(tangential)/d(slide) (stick: -k_t; slip: 0)
    double d_normal = 0.0;    // d(tangential)/d(normal force) (slip: -mu_k sign)
    bool slipping = false;
};

// Trial force for a contact at tangential coordinate `slide` pressing with `normal_force`.
// `force_slip` keeps a contact slipping once it slipped during a solve (see peg_equilibrium).
FrictionForce friction_force(const FrictionParams& params, const FrictionState& state,
                             Surface surface, double slide, double normal_force,
                             double tangential_stiffness, bool force_slip);

// Accepts the solved contact: moves the anchor of a slipping contact, starts a new stick
// episode (and, if stochastic, a new friction draw) when a contact forms or stops slipping.
void commit_friction(const FrictionParams& params, FrictionState& state, Surface surface,
                     bool active, double slide, const FrictionForce& force,
                     double tangential_stiffness, Rng& rng);

}  // namespace mitpar::plant
