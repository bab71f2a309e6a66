// Constant-speed penetration (issue 10, tests/support/penetration_rig.hpp): the Forrestal nose
// pushed at 300 m/s into a coarse SPH concrete block (25.4 mm, a / dp = 1.5, 896 particles).
// The artificial viscosity's share of the nose's work is measured with the constant Monaghan
// coefficients of the Forrestal example (alpha 0.5, beta 1.0) and with the viscosity switch
// (the default for materials with strength): it must fall from most of the work (measured 0.67
// at 19 mm) to a few per cent, and the viscous part of the force by more than ten times. The
// force with the switch is a stored reference (7.79e5 N here since the contact's offset of half
// a spacing, 6.54e5 N before it; the full sweep is tests/validation/penetration_sweep_test.cpp).
// With the offset the constant coefficients' force fell (1.41e6 -> 9.59e5 N) and the switch's
// rose, so the two totals are no longer far apart (0.81): with the constant coefficients the
// target's own part of the force is 2.9e5 N, with the switch 7.6e5 N.
#include <gtest/gtest.h>

#include "support/penetration_rig.hpp"

using namespace bastion;

TEST(PenetrationForce, ViscositySwitchLeavesTheForceToTheTarget) {
  test::RigCase c;
  c.spacing = 0.0254;
  c.speed = 300.0;
  c.sph_extra = "viscosity_linear = 0.5\nviscosity_quadratic = 1.0\nviscosity_switch = \"none\"";
  const test::RigResult constant = test::run_rig(c);
  test::print_rig(c, constant);
  c.sph_extra = "viscosity_linear = 0.5\nviscosity_quadratic = 1.0";
  const test::RigResult sw = test::run_rig(c);
  test::print_rig(c, sw);
  EXPECT_LT(constant.v_loss, 1e-3);  // the speed is held
  EXPECT_GT(constant.viscous_share, 0.4);
  EXPECT_LT(sw.viscous_share, 0.08);
  EXPECT_LT(sw.force * sw.viscous_share, 0.1 * constant.force * constant.viscous_share);
  EXPECT_NEAR(sw.force / 7.7862e5, 1.0, 0.10);
}
