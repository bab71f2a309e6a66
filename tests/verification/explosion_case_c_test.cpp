// Regression test of the dam head's internal explosion case C (examples/seed001/
// explosion-case-c.toml, issue 12 item 3) at the file's coarse particles (0.25 m concrete,
// 0.1 m charge) to 2.2 ms (about 30 s): the peak vertical velocity at the seed's target point
// (on the axis, 5 m above the bottom face, 3.5 m below the charge) and when it comes, against
// what this run gave when the file went in (docs/validation.md), and the energy error. A
// regression reference, not the seed's 2.84 m/s (its 150 mm / 50 mm model; ours at 0.25 m is
// in the docs beside it). The second test runs the same with individual time steps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sph/sph_system.hpp"
#include "support/gauge_peak.hpp"
#include "support/harness.hpp"

using namespace bastion;

TEST(ExplosionCaseC, CoarseRunKeepsItsTargetPointPeak) {
  Params root = test::load_example("seed001/explosion-case-c.toml");
  root.set_path("run.end_time", 2.2e-3, SourceLoc{"test override"});
  Model<3> model = build_model<3>(root);
  auto& sim = *model.sim;
  sim.initialize();
  ASSERT_EQ(model.gauges[0].name(), "target_point");
  const auto [peak, t_peak] = test::run_tracking_vy(model);
  std::printf("case C, 0.25 m / 0.1 m, to %.2f ms (%ld cycles): target point peak vy %.4f m/s at %.3f ms, "
              "energy error %.2e\n", 1e3 * sim.time, sim.cycle, peak, 1e3 * t_peak, sim.energy_error());
  EXPECT_NEAR(peak / -2.855, 1.0, 0.05);  // m/s, downward: the charge is above the point
  EXPECT_NEAR(t_peak, 1.869e-3, 1e-4);   // s
  EXPECT_LT(std::abs(sim.energy_error()), 5e-3);
}

// Individual time steps (sph/individual_steps.cpp, issue 12 item 7: the charge's small particles
// no longer hold the whole dam to their step): the peak within 2 % of the single step's above.
TEST(ExplosionCaseC, IndividualStepsKeepThePeakWithinTwoPercent) {
  Params root = test::load_example("seed001/explosion-case-c.toml");
  root.set_path("run.end_time", 2.2e-3, SourceLoc{"test override"});
  root.set_path("sph.individual_steps", 4.0, SourceLoc{"test override"});
  Model<3> model = build_model<3>(root);
  auto& sim = *model.sim;
  sim.initialize();
  const auto [peak, t_peak] = test::run_tracking_vy(model);
  const double share = static_cast<double>(sim.sph->evaluations()) / static_cast<double>(sim.sph->particle_steps());
  std::printf("case C, 0.25 m / 0.1 m, individual steps, to %.2f ms (%ld cycles): peak vy %.4f m/s at %.3f ms, "
              "energy error %.2e, %.3f of the particle-steps evaluated\n",
              1e3 * sim.time, sim.cycle, peak, 1e3 * t_peak, sim.energy_error(), share);
  // The single step's peak: explosion_case_c_test (-2.855 m/s at 1.869 ms).
  EXPECT_NEAR(peak / -2.855, 1.0, 0.02);
  EXPECT_NEAR(t_peak, 1.869e-3, 1e-4);
  EXPECT_LT(share, 0.9);
  EXPECT_LT(std::abs(sim.energy_error()), 5e-3);
}
