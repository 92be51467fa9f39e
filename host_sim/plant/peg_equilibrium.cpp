#include "host_sim/plant/peg_equilibrium.hpp"

#include <cmath>

namespace mitpar::plant {
namespace {

constexpr int kMaxIterations = 40;
constexpr int kFreezeSlipAfter = 12;  // iterations before a slip decision becomes final
constexpr double kTolerance = 1e-9;   // lb and in·lb, squared-norm basis below
constexpr double kMaxStep = 0.02;     // in or rad per Newton step (keeps active-set jumps sane)

// Solves k x = b for a 3x3 system (Cramer's rule; k is well conditioned: the compliance
// alone makes it positive definite).
bool solve3(const double (&k)[3][3], const double (&b)[3], double (&x)[3]) {
    const double c00 = k[1][1] * k[2][2] - k[1][2] * k[2][1];
    const double c01 = k[1][2] * k[2][0] - k[1][0] * k[2][2];
    const double c02 = k[1][0] * k[2][1] - k[1][1] * k[2][0];
    const double det = k[0][0] * c00 + k[0][1] * c01 + k[0][2] * c02;
    if (!(std::fabs(det) > 1e-300)) {
        return false;
    }
    const double inv = 1.0 / det;
    x[0] = (b[0] * c00 + b[1] * (k[0][2] * k[2][1] - k[0][1] * k[2][2]) +
            b[2] * (k[0][1] * k[1][2] - k[0][2] * k[1][1])) *
           inv;
    x[1] = (b[0] * c01 + b[1] * (k[0][0] * k[2][2] - k[0][2] * k[2][0]) +
            b[2] * (k[0][2] * k[1][0] - k[0][0] * k[1][2])) *
           inv;
    x[2] = (b[0] * c02 + b[1] * (k[0][1] * k[2][0] - k[0][0] * k[2][1]) +
            b[2] * (k[0][0] * k[1][1] - k[0][1] * k[1][0])) *
           inv;
    return true;
}

void add_outer(double (&k)[3][3], double w, const double (&a)[3], const double (&b)[3]) {
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            k[i][j] += w * a[i] * b[j];
        }
    }
}

}  // namespace

PegEquilibrium::PegEquilibrium(const PegModel& model, std::uint64_t seed)
    : model_(model), chamfer_n_(chamfer_normal(model.hole)), rng_(seed) {
    reset(Pose2{});
}

void PegEquilibrium::reset(const Pose2& gripper) {
    set_gripper(gripper);
    peg_ = gripper;
    friction_.fill(FrictionState{});
    force_.fill(Vec2{});
    evaluate_contacts(model_.peg, model_.hole, peg_, contacts_);
}

void PegEquilibrium::evaluate(const Pose2& q, Residual& out,
                              std::array<FrictionForce, kMaxCandidates>& ff) {
    ++evaluations_;
    const Rot2 rq = peg_rotations_.of(q.theta);
    evaluate_contacts(model_.peg, model_.hole, chamfer_n_, q, rq, contacts_);
    const Compliance& cm = model_.compliance;
    // Spring: the centre of compliance of the peg against its place on the gripper.
    const Rot2& rg = gripper_rotations_.last();
    const Vec2 vc = rq.apply({0.0, cm.centre});
    const Vec2 c = Vec2{q.x, q.z} + vc;
    const Vec2 c0 = Vec2{gripper_.x, gripper_.z} + rg.apply({0.0, cm.centre});
    const Vec2 e = rg.inverse(c - c0);
    const Vec2 f = rg.apply({-cm.kx * e.x, -cm.kz * e.z});
    const double m = -cm.ktheta * (q.theta - gripper_.theta);
    out.q[0] = f.x;
    out.q[1] = f.z;
    out.q[2] = m + moment_y(vc, f);
    // -dQ/dq of the spring: Jc^T A Jc + diag(0, 0, ktheta), A = R diag(kx, kz) R^T.
    const double a00 = cm.kx * rg.c * rg.c + cm.kz * rg.s * rg.s;
    const double a01 = (cm.kz - cm.kx) * rg.c * rg.s;
    const double a11 = cm.kx * rg.s * rg.s + cm.kz * rg.c * rg.c;
    const double j0[3] = {1.0, 0.0, vc.z};   // d(c.x)/dq
    const double j1[3] = {0.0, 1.0, -vc.x};  // d(c.z)/dq
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            out.k[i][j] =
                a00 * j0[i] * j0[j] + a01 * (j0[i] * j1[j] + j1[i] * j0[j]) + a11 * j1[i] * j1[j];
        }
    }
    out.k[2][2] += cm.ktheta;

    const double kn = model_.stiffness.normal;
    const double kt = model_.stiffness.tangential;
    for (int i = 0; i < contacts_.count; ++i) {
        const ContactGeometry& cg = contacts_.c[i];
        ff[i] = FrictionForce{};
        if (!cg.active) {
            continue;
        }
        const double fn = kn * cg.penetration;
        ff[i] = friction_force(model_.friction, friction_[i], cg.surface, cg.slide, fn, kt,
                               force_slip_[i]);
        const Vec2 lever = cg.point - Vec2{q.x, q.z};
        const double g[3] = {cg.normal.x, cg.normal.z, moment_y(lever, cg.normal)};
        const double h[3] = {cg.tangent.x, cg.tangent.z, moment_y(lever, cg.tangent)};
        for (int j = 0; j < 3; ++j) {
            out.q[j] += fn * g[j] + ff[i].tangential * h[j];
        }
        add_outer(out.k, kn, g, g);
        add_outer(out.k, -ff[i].stiffness, h, h);
        add_outer(out.k, kn * ff[i].d_normal, h, g);
    }
    out.norm2 = out.q[0] * out.q[0] + out.q[1] * out.q[1] + out.q[2] * out.q[2];
}

// Newton with a trust radius: a step that makes the residual grow (an active-set change
// overshoots, penalty contacts are 30x stiffer than the compliance) is retried shorter.
bool PegEquilibrium::newton(Pose2& q, Residual& r, std::array<FrictionForce, kMaxCandidates>& ff,
                            SolveStats& stats) {
    double radius = kMaxStep;
    Residual trial{};
    std::array<FrictionForce, kMaxCandidates> trial_ff{};
    for (int it = 0; it < kMaxIterations; ++it) {
        ++stats.iterations;
        if (r.norm2 < kTolerance * kTolerance) {
            return true;
        }
        if (it >= kFreezeSlipAfter) {
            for (int i = 0; i < contacts_.count; ++i) {
                force_slip_[i] = force_slip_[i] || ff[i].slipping;
            }
        }
        double dq[3];
        if (!solve3(r.k, r.q, dq)) {
            break;
        }
        const double big =
            std::fmax(std::fabs(dq[0]), std::fmax(std::fabs(dq[1]), std::fabs(dq[2])));
        const double scale = big > radius ? radius / big : 1.0;
        const Pose2 next{q.x + scale * dq[0], q.z + scale * dq[1], q.theta + scale * dq[2]};
        evaluate(next, trial, trial_ff);
        if (trial.norm2 < r.norm2) {
            q = next;
            r = trial;
            ff = trial_ff;
            radius = std::fmax(radius, 2.0 * scale * big);
            radius = std::fmin(radius, kMaxStep);
        } else {
            radius = 0.25 * scale * big;
            if (radius < 1e-15) {
                break;
            }
            evaluate(q, r, ff);  // restore the contact set of the accepted pose
        }
    }
    return r.norm2 < kTolerance * kTolerance;
}

SolveStats PegEquilibrium::solve(const Pose2& gripper) {
    SolveStats stats;
    evaluations_ = 0;
    force_slip_.fill(false);
    set_gripper(gripper);
    std::array<FrictionForce, kMaxCandidates> ff{};
    Residual r{};
    // Fast path: free of the hole at the undeflected pose, and not held by friction from the
    // last step (a wedged peg stays put while the gripper pulls), means no load at all.
    bool held = false;
    for (const FrictionState& fs : friction_) {
        held = held || fs.anchored;
    }
    evaluate(gripper_, r, ff);
    if (!held && classify(contacts_) == ContactMode::kNone) {
        peg_ = gripper_;
        commit(ff);
        stats.evaluations = evaluations_;
        return stats;
    }
    // Start from the last pose: stuck contacts keep the peg there, sliding ones are one
    // (nearly linear) Newton step away.
    Pose2 q = held ? peg_ : gripper_;
    if (held) {
        evaluate(q, r, ff);
    }
    stats.converged = newton(q, r, ff, stats);
    if (!stats.converged) {
        // Stuck contacts whose stick spring the Newton steps cannot get past (a kink at the
        // static limit): friction cannot hold more than mu N, so let every contact slip and
        // solve again from here, rather than leave the peg held while the spring stretches.
        for (int i = 0; i < contacts_.count; ++i) {
            force_slip_[i] = true;
        }
        evaluate(q, r, ff);
        stats.converged = newton(q, r, ff, stats);
    }
    peg_ = q;
    commit(ff);
    stats.evaluations = evaluations_;
    return stats;
}

void PegEquilibrium::commit(const std::array<FrictionForce, kMaxCandidates>& ff) {
    const double kn = model_.stiffness.normal;
    const double kt = model_.stiffness.tangential;
    for (int i = 0; i < kMaxCandidates; ++i) {
        const ContactGeometry& cg = contacts_.c[i];
        const bool active = i < contacts_.count && cg.active;
        commit_friction(model_.friction, friction_[i], cg.surface, active, cg.slide, ff[i], kt,
                        rng_);
        force_[i] =
            active ? (kn * cg.penetration) * cg.normal + ff[i].tangential * cg.tangent : Vec2{};
    }
}

Wrench2 PegEquilibrium::contact_wrench(Vec2 point) const {
    Wrench2 w;
    for (int i = 0; i < contacts_.count; ++i) {
        if (!contacts_.c[i].active) {
            continue;
        }
        const Vec2 f = force_[i];
        w.fx += f.x;
        w.fz += f.z;
        w.my += moment_y(contacts_.c[i].point - point, f);
    }
    return w;
}

}  // namespace mitpar::plant
