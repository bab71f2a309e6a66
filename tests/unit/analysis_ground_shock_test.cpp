// [ground_shock]'s fit (analysis/ground_shock.hpp): the log-log least squares recovers a power
// law exactly, reports its scatter, and against TM 5-855-1 gives back the coupling factor that
// made the points; what cannot be fitted is refused with the gauge named.
#include "analysis/ground_shock.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "analysis/engineering_formulas.hpp"

namespace bastion {
namespace {

TEST(GroundShockFit, RecoversAnExactPowerLaw) {
  // v = 40 R^-2.5 at 1.5, 3, 4.5, 5.5 m (the culvert's gauges 8-11), 80 kg.
  std::vector<GroundShockPoint> pts;
  for (double r : {1.5, 3.0, 4.5, 5.5}) pts.push_back({"g", r, 40.0 * std::pow(r, -2.5), 0.0});
  const GroundShockFit f = fit_ground_shock(pts, 80.0, 0.0, false);
  EXPECT_EQ(f.points, 4u);
  EXPECT_NEAR(f.n, 2.5, 1e-12);
  EXPECT_NEAR(f.amplitude, 40.0, 1e-10);
  EXPECT_NEAR(f.scaled_amplitude, 40.0 * std::pow(80.0, -2.5 / 3.0), 1e-10);  // v at R = W^(1/3)
  EXPECT_NEAR(f.r2, 1.0, 1e-12);
  EXPECT_EQ(f.manual_n, 0.0);  // none asked for
  EXPECT_TRUE(f.manual_velocity.empty());
}

TEST(GroundShockFit, ScatterLowersR2AndTheSlopeIsTheLeastSquaresOne) {
  // ln v = -2 ln R + 3 + e, e = +0.1, -0.1, +0.1, -0.1 at ln R = 0, 1, 2, 3: the slope of the
  // least squares line is -2 + sum(dx e) / sum(dx^2) = -2 + (-0.15 + 0.05 + 0.05 - 0.15) / 5
  // (dx = ln R - 1.5), so n = 2.04.
  std::vector<GroundShockPoint> pts;
  const double e[4] = {0.1, -0.1, 0.1, -0.1};
  for (int k = 0; k < 4; ++k) pts.push_back({"g", std::exp(double(k)), std::exp(-2.0 * k + 3.0 + e[k]), 0.0});
  const GroundShockFit f = fit_ground_shock(pts, 1.0, 0.0, false);
  EXPECT_NEAR(f.n, 2.04, 1e-12);
  EXPECT_LT(f.r2, 1.0);
  EXPECT_GT(f.r2, 0.99);
}

TEST(GroundShockFit, GivesBackTheCouplingFactorOfTm5855Points) {
  // Points made by TM 5-855-1 with f = 0.6, n = 2.75 for 80 kg: at the manual's n the apparent
  // coupling factor is 0.6 and the fitted slope is 2.75.
  std::vector<GroundShockPoint> pts;
  for (double r : {1.0, 2.0, 4.0, 8.0}) pts.push_back({"g", r, tm5855_peak_velocity(r, 80.0, 0.6, 2.75), 0.0});
  const GroundShockFit f = fit_ground_shock(pts, 80.0, 2.75, false);
  EXPECT_NEAR(f.n, 2.75, 1e-12);
  EXPECT_NEAR(f.apparent_coupling, 0.6, 1e-12);
  ASSERT_EQ(f.manual_velocity.size(), 4u);
  EXPECT_NEAR(f.manual_velocity[1], tm5855_peak_velocity(2.0, 80.0, 1.0, 2.75), 1e-12);
  // Plane strain: a line charge, no comparison with the point-charge formula.
  const GroundShockFit p = fit_ground_shock(pts, 80.0, 2.75, true);
  EXPECT_EQ(p.manual_n, 0.0);
  EXPECT_TRUE(p.manual_velocity.empty());
  EXPECT_NEAR(p.n, 2.75, 1e-12);
}

TEST(GroundShockFit, RefusesWhatHasNoSlope) {
  const std::vector<GroundShockPoint> one{{"a", 1.0, 2.0, 0.0}};
  EXPECT_THROW(fit_ground_shock(one, 1.0, 0.0, false), std::invalid_argument);
  const std::vector<GroundShockPoint> still{{"a", 1.0, 2.0, 0.0}, {"quiet", 2.0, 0.0, 0.0}};
  try {
    fit_ground_shock(still, 1.0, 0.0, false);
    FAIL() << "a gauge that saw no motion was fitted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("quiet"), std::string::npos) << e.what();
  }
  const std::vector<GroundShockPoint> same{{"a", 2.0, 2.0, 0.0}, {"b", 2.0, 1.0, 0.0}};
  EXPECT_THROW(fit_ground_shock(same, 1.0, 0.0, false), std::invalid_argument);
}

}  // namespace
}  // namespace bastion
