// The probe's summary beside Figure 4.1 on a hand-made result whose means, sds and ratios
// are worked out here.
#include "host_sim/cli/figure_4_1_comparison.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace mitpar::sim {
namespace {

using cell::ProbeResult;
using cell::ProbeSample;

ProbeSample reached(double deg, double fx, double ft, double dfx, double dft) {
    ProbeSample s;
    s.angle_deg = deg;
    s.fx = fx;
    s.ft = ft;
    s.dfx = dfx;
    s.dft = dft;
    s.outcome = protocol::ProbeOutcome::kReachedLimit;
    return s;
}

std::string comparison() {
    ProbeResult r;
    r.results = {reached(1.0, -0.5, 2.0, 6.0, -20.0), reached(1.0, -0.7, 2.4, 8.0, -24.0),
                 reached(1.5, -0.8, 2.8, 10.0, -33.0), reached(1.5, -0.8, 2.8, 11.0, -35.0)};
    ProbeSample aborted = reached(1.0, -5.0, 9.0, 100.0, -100.0);
    aborted.outcome = protocol::ProbeOutcome::kAborted;
    r.results.push_back(aborted);
    ProbeSample gave_up = reached(2.0, 0.0, 0.0, 0.0, 0.0);
    gave_up.outcome = protocol::ProbeOutcome::kGaveUp;
    r.results.push_back(gave_up);
    std::ostringstream out;
    print_figure_4_1_comparison(r, out);
    return out.str();
}

TEST(Figure41Comparison, MeanAndSdPerTiltBesideTheFiguresOwn) {
    const std::string text = comparison();
    // 1°: the aborted approach left out; Fx -0.6 +- 0.1, Ft 2.2 +- 0.2, dFx/dZ 7 +- 1,
    // dFt/dZ -22 +- 2 (population sd); Figure 4.1's ten rows beneath.
    EXPECT_NE(text.find("cell          1.0   2     -0.600 +-  0.100      2.200 +-  0.200      "
                        "7.000 +-  1.000    -22.000 +-  2.000\n"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("Figure 4.1    1.0  10     -0.539 +-  0.096      1.869 +-  0.323      "
                        "6.777 +-  0.728    -23.237 +-  2.189\n"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("cell          1.5   2     -0.800 +-  0.000      2.800 +-  0.000     "
                        "10.500 +-  0.500    -34.000 +-  1.000\n"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("Figure 4.1    1.5  10     -0.826 +-  0.020"), std::string::npos) << text;
    // 2°: no approach to average, and no figure rows.
    EXPECT_NE(text.find("cell          2.0   0  (no approach reached the limit)\n"),
              std::string::npos)
        << text;
    EXPECT_EQ(text.find("Figure 4.1    2.0"), std::string::npos) << text;
}

TEST(Figure41Comparison, TheDerivativesRatioOverHalfADegree) {
    const std::string text = comparison();
    // 10.5 / 7 and -34 / -22; Figure 4.1: 10.192567 / 6.777346 and 36.461040 / 23.236634.
    EXPECT_NE(text.find("DFx/DZ at 1.5 deg over 1.0 deg: 1.500 (Figure 4.1: 1.504)\n"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("DFt/DZ at 1.5 deg over 1.0 deg: 1.545 (Figure 4.1: 1.569)\n"),
              std::string::npos)
        << text;
}

}  // namespace
}  // namespace mitpar::sim
