// Presets and config validation.
#include <gtest/gtest.h>

#include <cmath>

#include "host_sim/plant/config_loader.hpp"
#include "host_sim/plant/initial_errors.hpp"
#include "host_sim/plant/presets.hpp"
#include "host_sim/plant/units.hpp"

namespace mitpar::plant {
namespace {

TEST(Presets, ThesisNumbers) {
    const PlantConfig can = preset("coke_can");
    const double c = (can.model.hole.width - can.model.peg.width) / can.model.hole.width;
    EXPECT_NEAR(c, 0.04, 0.005);
    EXPECT_DOUBLE_EQ(can.model.compliance.kx, 600.0);
    EXPECT_NEAR(can.model.compliance.ktheta * deg_to_rad(1.0), 300.0, 1e-9);
    const PlantConfig steel = preset("steel_peg");
    EXPECT_NEAR((steel.model.hole.width - steel.model.peg.width) / steel.model.hole.width, 0.005,
                1e-4);
    const PlantConfig t7 = preset("test7_wrist");
    EXPECT_DOUBLE_EQ(t7.model.compliance.kx, 5.0);
    EXPECT_NEAR(t7.model.compliance.ktheta * deg_to_rad(1.0), 1.0, 1e-9);
    EXPECT_THROW(preset("nope"), std::invalid_argument);
}

TEST(Config, OverridesAPreset) {
    const PlantConfig c = load_config_string(
        "preset = \"steel_peg\"\ntilt_axis_depth = 3.5\n[friction]\nmu_static = 0.4\n"
        "[compliance]\nktheta = 2\n[axes.tilt]\ncoulomb = 0.09\n",
        "t.toml");
    EXPECT_DOUBLE_EQ(c.model.peg.width, 1.0);
    EXPECT_DOUBLE_EQ(c.tilt_axis_depth, 3.5);
    EXPECT_DOUBLE_EQ(c.model.friction.mu_static, 0.4);
    EXPECT_NEAR(c.model.compliance.ktheta * deg_to_rad(1.0), 2.0, 1e-12);
    EXPECT_DOUBLE_EQ(c.axes[5].coulomb, 0.09);
}

std::string error_of(const std::string& text) {
    try {
        load_config_string(text, "bad.toml");
    } catch (const ConfigError& e) {
        return e.what();
    }
    return "";
}

TEST(Config, RejectsWithKeyAndRange) {
    EXPECT_EQ(error_of("[friction]\nmu_statik = 0.3\n"),
              "bad.toml:2:13: unknown key 'friction.mu_statik'");
    EXPECT_NE(error_of("[peg]\nwidth = \"wide\"\n").find("key 'peg.width': expected a number in"),
              std::string::npos);
    const std::string range = error_of("\n[friction]\nmu_static = 3.5\n");
    EXPECT_NE(range.find("bad.toml:3:"), std::string::npos) << range;
    EXPECT_NE(range.find("key 'friction.mu_static': value 3.5 out of range [0, 2]"),
              std::string::npos)
        << range;
    EXPECT_NE(error_of("[friction]\nstochastic = 1\n").find("expected true or false"),
              std::string::npos);
    EXPECT_NE(error_of("preset = \"x\"\n").find("unknown preset 'x'"), std::string::npos);
    EXPECT_NE(error_of("[hole]\nwidth = 2.5\n").find("hole.width must exceed peg.width"),
              std::string::npos);
    EXPECT_NE(error_of("[peg\n").find("bad.toml:1:"), std::string::npos);
}

TEST(InitialErrors, ClippedAndSeeded) {
    const InitialErrorParams p;
    double max_theta = 0.0;
    double sum2 = 0.0;
    const int n = 4000;
    for (int i = 0; i < n; ++i) {
        const InitialErrors e = draw_initial_errors(p, 0.1, 1000 + i);
        ASSERT_LE(std::fabs(e.theta), p.theta_limit);
        ASSERT_LE(std::fabs(e.x), 0.05);
        max_theta = std::fmax(max_theta, std::fabs(e.theta));
        sum2 += e.theta * e.theta;
    }
    EXPECT_GT(max_theta, 0.9 * p.theta_limit);
    // A Gaussian truncated at 2 sigma has std 0.88 sigma.
    EXPECT_NEAR(std::sqrt(sum2 / n), 0.88 * 0.5 * p.theta_limit, 0.05 * 0.5 * p.theta_limit);
    EXPECT_EQ(draw_initial_errors(p, 0.1, 5).theta, draw_initial_errors(p, 0.1, 5).theta);
}

}  // namespace
}  // namespace mitpar::plant
