// Engineering formulas (analysis/engineering_formulas.hpp) against the numbers
// docs/reference-data.md, Engineering formulas gives, and `bastion estimate`'s gathering of their
// inputs from a scenario (analysis/estimates.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "analysis/engineering_formulas.hpp"
#include "analysis/estimates.hpp"
#include "io/toml_params.hpp"
#include "support/harness.hpp"

using namespace bastion;

TEST(Forrestal, NStarAndTheSeedRow) {
  // The seed's Forrestal row: 13 kg, 76.2 mm, CRH 3, 332 m/s into 23 MPa, 2300 kg/m3 concrete:
  // about 0.52 m with S = 82.6 fc^-0.544 (docs/reference-data.md; the test measured 0.96 m).
  ForrestalInput in{13.0, 0.0762, 3.0, 332.0, 23e6, 2300.0};
  const ForrestalResult r = forrestal_penetration(in);
  std::printf("N* %.4f, S %.3f, V1 %.1f m/s, depth %.4f m\n", r.n_star, r.s, r.v1, r.depth);
  EXPECT_NEAR(r.n_star, 0.1065, 5e-5);                              // (8 psi - 1) / (24 psi^2), psi = 3
  EXPECT_NEAR(r.s, 82.6 * std::pow(23.0, -0.544), 1e-12);
  EXPECT_NEAR(r.depth, 0.515, 0.005);
  EXPECT_FALSE(r.in_crater);
  // Faster goes deeper; a given S replaces the fit.
  in.velocity = 600.0;
  EXPECT_GT(forrestal_penetration(in).depth, r.depth);
  in.s = 2.0 * r.s;
  EXPECT_LT(forrestal_penetration(in).depth, forrestal_penetration(ForrestalInput{13.0, 0.0762, 3.0, 600.0, 23e6, 2300.0}).depth);
}

TEST(Forrestal, SlowProjectileStopsInTheCraterRegion) {
  const ForrestalResult r = forrestal_penetration(ForrestalInput{13.0, 0.0762, 3.0, 50.0, 23e6, 2300.0});
  EXPECT_TRUE(r.in_crater);
  EXPECT_GT(r.depth, 0.0);
  EXPECT_LT(r.depth, 4.0 * 0.0381);
  EXPECT_THROW(forrestal_penetration(ForrestalInput{0.0, 0.0762, 3.0, 50.0, 23e6, 2300.0}), std::invalid_argument);
}

TEST(Tm5855, ScaledRangeOneGives160FeetPerSecond) {
  // R / W^(1/3) = 1 ft/lb^(1/3): V0 = 160 f ft/s for any n.
  const double W = 8.0 * 0.45359237, R = 2.0 * 0.3048;  // 8 lb at 2 ft
  for (double n : {1.5, 2.5, 3.0}) EXPECT_NEAR(tm5855_peak_velocity(R, W, 1.0, n), 160.0 * 0.3048, 1e-9);
  EXPECT_NEAR(tm5855_peak_velocity(2.0 * R, W, 0.5, 3.0), 0.5 * 160.0 * 0.3048 / 8.0, 1e-9);
}

TEST(Estimates, ChargeInSoilGivesTm5855AtEachGauge) {
  const Params root = test::load_example("charge-in-soil.toml");
  Model<2> model = build_model<2>(root);
  model.sim->initialize();
  const auto lines = scenario_estimates<2>(root, model);
  int tm = 0;
  for (const auto& l : lines)
    if (l.formula.find("TM 5-855-1") != std::string::npos) {
      ++tm;
      if (l.subject.find("fe_side_1.0m") != std::string::npos && l.formula.find("n = 3") != std::string::npos) {
        EXPECT_NEAR(l.value, tm5855_peak_velocity(1.0, 1.0, 1.0, 3.0), 1e-12);
      }
    }
  EXPECT_EQ(tm, 9);  // 3 gauges x 3 attenuation exponents
  EXPECT_NE(lines.front().note.find("0.3 m below the ground surface"), std::string::npos) << lines.front().note;
}

TEST(Estimates, QuarterOgiveCountsTheWholeProjectile) {
  const Params root = parse_toml_params(R"(
[run]
dimension = 3
end_time = 1.0e-4
[materials.concrete]
preset = "CONC-23MPA"
[materials.steel]
density = 7850.0
eos = { type = "linear", bulk_modulus = 1.6e11 }
[[bodies]]
name = "target"
material = "concrete"
spacing = 0.05
shape = { type = "box", min = [0.0, -0.3, 0.0], max = [0.3, 0.0, 0.3] }
[[rigid_bodies]]
name = "ogive"
material = "steel"
mesh = { type = "ogive", diameter = 0.0762, crh = 3.0, length = 0.53, tip = [0.0, 0.01, 0.0], axis = "-y", size = 0.01, quarter = true }
velocity = [0.0, -332.0, 0.0]
[[contacts]]
sph_body = "target"
body = "ogive"
)",
                                        "quarter.toml");
  Model<3> model = build_model<3>(root);
  model.sim->initialize();
  const auto lines = scenario_estimates<3>(root, model);
  ASSERT_EQ(lines.size(), 1u);
  std::printf("%s: %.4f m; %s\n", lines[0].subject.c_str(), lines[0].value, lines[0].note.c_str());
  // The full solid 0.53 m ogive is 16.9 kg (mesh_ogive_test); its depth by the same formula:
  EXPECT_NE(lines[0].note.find("m = 16."), std::string::npos) << lines[0].note;
  EXPECT_GT(lines[0].value, 0.5);
}
