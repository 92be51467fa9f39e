#include "host_sim/plant/geometry.hpp"

#include <cmath>

namespace mitpar::plant {
namespace {

struct Face {
    double distance;  // signed: negative inside the solid
    Vec2 normal;      // outward unit normal of the solid
    Surface surface;
};

Vec2 tangent_of(Vec2 n) {
    return {n.z, -n.x};
}

// Picks the exit face of a convex solid (the face nearest to an inside point, App. C.1).
template <int N>
const Face* nearest_exit(const Face (&faces)[N], int used) {
    const Face* best = &faces[0];
    for (int i = 0; i < used; ++i) {
        if (faces[i].distance >= 0.0) {
            return nullptr;  // outside this solid
        }
        if (faces[i].distance > best->distance) {
            best = &faces[i];
        }
    }
    return best;
}

// Peg tip corner p against the hole's solid (two side blocks and the bottom half-plane);
// chamfer_n is chamfer_normal(hole) when the hole has a chamfer.
void corner_in_hole(const HoleGeometry& hole, Vec2 chamfer_n, Vec2 p, ContactGeometry& out) {
    const double hw = hole.half_width();
    const double side = p.x < 0.0 ? -1.0 : 1.0;
    // Mirror the right side onto the left so one set of faces serves both.
    const Vec2 q{side * p.x, p.z};
    Face faces[3];
    int used = 0;
    faces[used++] = {-(q.x - hw), {-1.0, 0.0}, Surface::kHoleWall};  // solid is q.x > hw
    faces[used++] = {q.z, {0.0, 1.0}, Surface::kHoleTop};
    if (hole.has_chamfer()) {
        const Vec2 a{hw + hole.chamfer_width, 0.0};
        faces[used++] = {dot(chamfer_n, q - a), chamfer_n, Surface::kHoleChamfer};
    }
    const Face* exit = nearest_exit(faces, used);
    double best_pen = exit != nullptr ? -exit->distance : 0.0;
    Vec2 normal = exit != nullptr ? Vec2{side * exit->normal.x, exit->normal.z} : Vec2{};
    Surface surface = exit != nullptr ? exit->surface : Surface::kNone;
    const double below_bottom = -(p.z + hole.depth);
    if (below_bottom > 0.0 && (exit == nullptr || below_bottom < best_pen)) {
        best_pen = below_bottom;
        normal = {0.0, 1.0};
        surface = Surface::kHoleBottom;
    }
    if (surface == Surface::kNone) {
        return;
    }
    out.active = true;
    out.surface = surface;
    out.penetration = best_pen;
    out.point = p;
    out.normal = normal;
    out.tangent = tangent_of(normal);
    out.slide = dot(p, out.tangent);
}

// Hole mouth corner q against the peg's rectangle.
void hole_corner_in_peg(const PegGeometry& peg, const Pose2& pose, const Rot2& rot, Vec2 q,
                        ContactGeometry& out) {
    const Vec2 b = rot.inverse(q - Vec2{pose.x, pose.z});
    const double r = peg.radius();
    const Face faces[4] = {
        {-b.x - r, {-1.0, 0.0}, Surface::kPegSide},
        {b.x - r, {1.0, 0.0}, Surface::kPegSide},
        {-b.z, {0.0, -1.0}, Surface::kPegTip},
        {b.z - peg.length, {0.0, 1.0}, Surface::kPegTop},
    };
    const Face* exit = nearest_exit(faces, 4);
    if (exit == nullptr) {
        return;
    }
    const Vec2 m = rot.apply(exit->normal);
    out.active = true;
    out.surface = exit->surface;
    out.penetration = -exit->distance;
    out.point = q;
    out.normal = {-m.x, -m.z};  // the corner pushes the face inwards
    out.tangent = tangent_of(out.normal);
    out.slide = -dot(b, rot.inverse(out.tangent));
}

}  // namespace

Rot2 Rot2::of(double theta) {
    return {std::cos(theta), std::sin(theta)};
}

const char* to_string(ContactMode mode) {
    switch (mode) {
        case ContactMode::kNone:
            return "none";
        case ContactMode::kOnePoint:
            return "one-point";
        case ContactMode::kTwoPoint:
            return "two-point";
        case ContactMode::kBottom:
            return "bottom";
    }
    return "?";
}

void evaluate_contacts(const PegGeometry& peg, const HoleGeometry& hole, const Pose2& pose,
                       ContactSet& out) {
    evaluate_contacts(peg, hole, chamfer_normal(hole), pose, Rot2::of(pose.theta), out);
}

Vec2 chamfer_normal(const HoleGeometry& hole) {
    if (!hole.has_chamfer()) {
        return {};
    }
    const double len = std::hypot(hole.chamfer_width, hole.chamfer_depth);
    return {-hole.chamfer_depth / len, hole.chamfer_width / len};
}

void evaluate_contacts(const PegGeometry& peg, const HoleGeometry& hole, Vec2 chamfer_n,
                       const Pose2& pose, const Rot2& rot, ContactSet& out) {
    const Vec2 origin{pose.x, pose.z};
    const double r = peg.radius();
    for (auto& c : out.c) {
        c.active = false;
    }
    corner_in_hole(hole, chamfer_n, origin + rot.apply({-r, 0.0}), out.c[0]);
    corner_in_hole(hole, chamfer_n, origin + rot.apply({r, 0.0}), out.c[1]);
    const double hw = hole.half_width();
    if (hole.has_chamfer()) {
        const double ow = hw + hole.chamfer_width;
        hole_corner_in_peg(peg, pose, rot, {-ow, 0.0}, out.c[2]);
        hole_corner_in_peg(peg, pose, rot, {ow, 0.0}, out.c[3]);
        hole_corner_in_peg(peg, pose, rot, {-hw, -hole.chamfer_depth}, out.c[4]);
        hole_corner_in_peg(peg, pose, rot, {hw, -hole.chamfer_depth}, out.c[5]);
        out.count = 6;
    } else {
        hole_corner_in_peg(peg, pose, rot, {-hw, 0.0}, out.c[2]);
        hole_corner_in_peg(peg, pose, rot, {hw, 0.0}, out.c[3]);
        out.count = 4;
    }
}

ContactMode classify(const ContactSet& contacts) {
    // A peg corner meeting a hole corner shows up as two candidates at one place: count
    // distinct places, not candidates.
    Vec2 places[kMaxCandidates];
    int distinct = 0;
    bool bottom = false;
    for (int i = 0; i < contacts.count; ++i) {
        const ContactGeometry& c = contacts.c[i];
        if (!c.active) {
            continue;
        }
        bottom = bottom || c.surface == Surface::kHoleBottom;
        bool same = false;
        for (int j = 0; j < distinct; ++j) {
            const Vec2 d = places[j] - c.point;
            same = same || dot(d, d) < 1e-4;
        }
        if (!same) {
            places[distinct++] = c.point;
        }
    }
    if (bottom) {
        return ContactMode::kBottom;
    }
    if (distinct == 0) {
        return ContactMode::kNone;
    }
    return distinct == 1 ? ContactMode::kOnePoint : ContactMode::kTwoPoint;
}

}  // namespace mitpar::plant
