#pragma once
// Planar peg-and-hole geometry and the candidate contact points (thesis Appendix C.1,
// Figure C.1: "there are only 4 points that need to be checked for contact"). Improvements on
// the thesis: an optional chamfer (two more hole corners), contact with the hole's bottom, and
// the penetration measured to the nearest face of the other body, so the normal direction
// follows from geometry instead of being assumed.
//
// Frames. Hole frame: origin at the centre of the hole's mouth, x across the hole, z along
// the hole axis pointing out of the hole. Peg body frame: origin at the centre of the peg's
// tip, z along the peg axis towards the gripper. Angles are about +Y (right-handed X, Y, Z):
// a rotation by theta maps (x, z) to (x cos + z sin, -x sin + z cos); a moment about +Y of a
// force F at lever r is r.z F.x - r.x F.z.

#include <array>
#include <bit>
#include <cstdint>

namespace mitpar::plant {

struct Vec2 {
    double x = 0.0;
    double z = 0.0;
};

inline Vec2 operator+(Vec2 a, Vec2 b) {
    return {a.x + b.x, a.z + b.z};
}
inline Vec2 operator-(Vec2 a, Vec2 b) {
    return {a.x - b.x, a.z - b.z};
}
inline Vec2 operator*(double k, Vec2 a) {
    return {k * a.x, k * a.z};
}
inline double dot(Vec2 a, Vec2 b) {
    return a.x * b.x + a.z * b.z;
}
// Moment about +Y of force f applied at lever r.
inline double moment_y(Vec2 r, Vec2 f) {
    return r.z * f.x - r.x * f.z;
}

struct Rot2 {
    double c = 1.0;
    double s = 0.0;
    static Rot2 of(double theta);
    Vec2 apply(Vec2 v) const { return {c * v.x + s * v.z, -s * v.x + c * v.z}; }
    Vec2 inverse(Vec2 v) const { return {c * v.x - s * v.z, s * v.x + c * v.z}; }
};

// The rotation of the last angle asked for, kept: from one step to the next the peg, the
// gripper and the table mostly stand at the angle they had, and sincos is dear. Exact:
// the same bits in (compared as bits, so -0 and 0 stay apart), the same rotation out.
class RotationMemo {
  public:
    // The rotation of the angle last asked for (identity before the first).
    const Rot2& last() const { return rotation_; }
    const Rot2& of(double theta) {
        const auto bits = std::bit_cast<std::uint64_t>(theta);
        if (!valid_ || bits != bits_) {
            rotation_ = Rot2::of(theta);
            bits_ = bits;
            valid_ = true;
        }
        return rotation_;
    }

  private:
    Rot2 rotation_{};
    std::uint64_t bits_ = 0;
    bool valid_ = false;
};

// Rigid planar pose: a body point b maps to origin + R(theta) b.
struct Pose2 {
    double x = 0.0;
    double z = 0.0;
    double theta = 0.0;
};

struct PegGeometry {
    double width = 2.60;   // d
    double length = 4.83;  // tip to top (a 12 oz can)
    double radius() const { return 0.5 * width; }
};

struct HoleGeometry {
    double width = 2.70;         // D
    double depth = 4.0;          // mouth to bottom
    double chamfer_width = 0.0;  // horizontal extent of the chamfer at each side
    double chamfer_depth = 0.0;  // vertical extent of the chamfer
    double half_width() const { return 0.5 * width; }
    bool has_chamfer() const { return chamfer_width > 0.0 && chamfer_depth > 0.0; }
};

// Which face of which body a contact presses on. Friction anchors are kept per candidate and
// reset when the face changes, so a slide from the chamfer onto the wall starts a new contact.
enum class Surface : std::uint8_t {
    kNone,
    kHoleWall,     // peg tip corner on a hole side wall
    kHoleTop,      // peg tip corner on the surface around the mouth
    kHoleChamfer,  // peg tip corner on a chamfer
    kHoleBottom,   // peg tip corner on the bottom of the hole
    kPegSide,      // hole edge on a side of the peg
    kPegTip,       // hole edge on the peg's end face
    kPegTop,       // hole edge beyond the peg's top (the peg is far too low; still repelled)
};

enum class ContactMode : std::uint8_t { kNone, kOnePoint, kTwoPoint, kBottom };
const char* to_string(ContactMode mode);

// Candidate contact points: the two peg tip corners, then the hole's mouth corners (two
// without a chamfer, four with one).
inline constexpr int kMaxCandidates = 6;

// One penetrating candidate, everything in the hole frame.
struct ContactGeometry {
    bool active = false;
    Surface surface = Surface::kNone;
    double penetration = 0.0;  // > 0 when active
    Vec2 point;                // the contact point
    Vec2 normal;               // unit, direction of the normal force on the peg
    Vec2 tangent;              // unit, (normal.z, -normal.x)
    // Coordinate along the pressed face of the point that does not belong to that face, with
    // the sign chosen so that the peg moving along +tangent increases it.
    double slide = 0.0;
};

struct ContactSet {
    std::array<ContactGeometry, kMaxCandidates> c{};
    int count = 0;  // candidates evaluated (4 or 6)
};

// Evaluates all candidate contacts for a peg at pose `peg` (tip centre in the hole frame).
void evaluate_contacts(const PegGeometry& peg, const HoleGeometry& hole, const Pose2& peg_pose,
                       ContactSet& out);
// The outward normal of the hole's left chamfer face ({} without a chamfer): the same for
// every pose, so a caller evaluating many may work it out once and pass it here, with
// rot = Rot2::of(peg_pose.theta).
Vec2 chamfer_normal(const HoleGeometry& hole);
void evaluate_contacts(const PegGeometry& peg, const HoleGeometry& hole, Vec2 chamfer_n,
                       const Pose2& peg_pose, const Rot2& rot, ContactSet& out);

ContactMode classify(const ContactSet& contacts);

}  // namespace mitpar::plant
