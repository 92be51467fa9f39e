// Geometry of the candidate contacts (App. C.1) and the onset of two-point contact.
#include "host_sim/plant/geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "host_sim/plant/units.hpp"

namespace mitpar::plant {
namespace {

PegGeometry peg_of(double d) {
    return PegGeometry{d, 40.0};
}
HoleGeometry hole_for(double d, double c) {
    return HoleGeometry{d / (1.0 - c), 40.0, 0.0, 0.0};
}

int active_count(const ContactSet& s) {
    int n = 0;
    for (int i = 0; i < s.count; ++i) {
        n += s.c[i].active ? 1 : 0;
    }
    return n;
}

TEST(Geometry, NoPenetrationNoContact) {
    const PegGeometry peg = peg_of(2.6);
    const HoleGeometry hole{2.7, 4.0, 0.0, 0.0};
    ContactSet s;
    evaluate_contacts(peg, hole, {0.0, 0.5, 0.0}, s);  // above the hole
    EXPECT_EQ(active_count(s), 0);
    evaluate_contacts(peg, hole, {0.0, -2.0, 0.0}, s);  // centred inside
    EXPECT_EQ(active_count(s), 0);
    EXPECT_EQ(classify(s), ContactMode::kNone);
    evaluate_contacts(peg, hole, {0.049, -2.0, 0.0}, s);  // 0.001 in from the right wall
    EXPECT_EQ(active_count(s), 0);
}

TEST(Geometry, NormalsPointOutOfTheOtherBody) {
    const PegGeometry peg = peg_of(2.6);
    const HoleGeometry hole{2.7, 4.0, 0.0, 0.0};
    ContactSet s;
    // Right tip corner 0.001 in the wall, top leaning left so the side clears the mouth.
    const double tilt = -0.01;
    evaluate_contacts(peg, hole, {0.051 - 1.3 * (std::cos(tilt) - 1.0), -2.0, tilt}, s);
    ASSERT_TRUE(s.c[1].active);
    EXPECT_EQ(s.c[1].surface, Surface::kHoleWall);
    EXPECT_NEAR(s.c[1].penetration, 0.001, 1e-12);
    EXPECT_DOUBLE_EQ(s.c[1].normal.x, -1.0);
    EXPECT_EQ(classify(s), ContactMode::kOnePoint);
    evaluate_contacts(peg, hole, {0.0, -4.002, 0.0}, s);  // on the bottom
    EXPECT_EQ(classify(s), ContactMode::kBottom);
    EXPECT_DOUBLE_EQ(s.c[0].normal.z, 1.0);
    evaluate_contacts(peg, hole, {1.3, -0.001, 0.0}, s);  // tip landed on the right edge
    EXPECT_TRUE(s.c[3].active);
    EXPECT_EQ(s.c[3].surface, Surface::kPegTip);
    EXPECT_NEAR(s.c[3].normal.z, 1.0, 1e-12);
}

TEST(Geometry, ChamferGuidesTheTip) {
    const PegGeometry peg = peg_of(2.6);
    const HoleGeometry hole{2.7, 4.0, 0.1, 0.1};
    ContactSet s;
    // Right tip corner just inside the 45° chamfer surface.
    evaluate_contacts(peg, hole, {0.05 + 0.05 + 0.001, -0.05, 0.0}, s);
    ASSERT_TRUE(s.c[1].active);
    EXPECT_EQ(s.c[1].surface, Surface::kHoleChamfer);
    EXPECT_NEAR(s.c[1].normal.x, -std::sqrt(0.5), 1e-12);
    EXPECT_NEAR(s.c[1].normal.z, std::sqrt(0.5), 1e-12);
}

// Depth of the peg tip centre below the mouth at which the right mouth corner first touches
// a peg tilted by theta whose left tip corner rests on the left wall.
double two_point_depth(double d, double c, double theta) {
    const PegGeometry peg = peg_of(d);
    const HoleGeometry hole = hole_for(d, c);
    const double r = 0.5 * d;
    auto touching = [&](double h) {
        ContactSet s;
        evaluate_contacts(peg, hole, {-hole.half_width() + r * std::cos(theta), -h, theta}, s);
        return s.c[3].active && s.c[3].surface == Surface::kPegSide;
    };
    double lo = 0.0;
    double hi = 2.0 * d * c / theta;  // bracket: twice the small-angle estimate
    EXPECT_TRUE(touching(hi));
    for (int i = 0; i < 80; ++i) {
        const double mid = 0.5 * (lo + hi);
        (touching(mid) ? hi : lo) = mid;
    }
    return hi;
}

TEST(Geometry, TwoPointOnsetMatchesAnalysis) {
    for (const double c : {0.04, 0.005}) {
        const double d = c > 0.01 ? 2.6 : 1.0;
        const double big_d = d / (1.0 - c);
        for (double deg = 0.5; deg <= 5.0 + 1e-9; deg += 0.5) {
            const double theta = deg_to_rad(deg);
            const double h = two_point_depth(d, c, theta);
            const double exact =
                (big_d - 0.5 * d * (std::cos(theta) + 1.0 / std::cos(theta))) / std::tan(theta);
            const double small_angle = d * c / theta;  // l/d = c/theta
            EXPECT_NEAR(h, exact, 0.05 * exact) << "c=" << c << " theta=" << deg;
            EXPECT_NEAR(h, exact, 1e-9) << "geometry is exact";
            EXPECT_NEAR(h, small_angle, 0.05 * small_angle) << "c=" << c << " theta=" << deg;
        }
    }
}

}  // namespace
}  // namespace mitpar::plant
