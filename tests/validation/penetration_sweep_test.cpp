// Constant-speed penetration sweep (issue 10 acceptance; tests/support/penetration_rig.hpp):
// the Forrestal nose at 100 and 300 m/s into the CONC-23MPA block at three spacings (25.4, 19.0
// and 15.2 mm: a / dp = 1.5, 2.0, 2.5), with the default viscosity switch. Asserts what a target
// that resists by its strength must show: the artificial viscosity's share under 5 % of the
// work, the force converged (finest two within 10 %) and the material term dominating at low
// speed (F(100) / F(300) at least 0.5; Forrestal's form gives 0.95). Measured 2026-12-17
// (docs/validation.md): shares 0.5-3.5 %, but the force falls with resolution (300 m/s: 6.54e5,
// 6.04e5, 4.32e5 N) and F(100) / F(300) = 0.10 at 19 mm: the target resists by inertia, not
// strength, so this test fails today.
#include <gtest/gtest.h>

#include "support/penetration_rig.hpp"

using namespace bastion;

TEST(PenetrationSweep, ForceConvergesAndTheTargetResistsByItsStrength) {
  const double spacings[3] = {0.0254, 0.019, 0.0152};
  double f100[3], f300[3];
  for (int k = 0; k < 3; ++k) {
    for (double v : {100.0, 300.0}) {
      test::RigCase c;
      c.spacing = spacings[k];
      c.speed = v;
      c.sph_extra = "viscosity_linear = 0.5\nviscosity_quadratic = 1.0";
      if (v < 200.0) { c.z0 = 0.13; c.z1 = 0.17; }  // cheaper window at low speed
      const test::RigResult r = test::run_rig(c);
      test::print_rig(c, r);
      EXPECT_LT(r.viscous_share, 0.05);
      (v < 200.0 ? f100 : f300)[k] = r.force;
    }
  }
  EXPECT_NEAR(f300[2] / f300[1], 1.0, 0.10) << "force at 300 m/s not converged";
  EXPECT_NEAR(f100[2] / f100[1], 1.0, 0.10) << "force at 100 m/s not converged";
  EXPECT_GT(f100[2] / f300[2], 0.5) << "the target resists by inertia, not by its strength";
}
