// Sod shock tube (docs/reference-data.md): SPH against the exact Riemann solution at t = 0.2.
// L1 errors of density, velocity and pressure must fall as particles go 200 -> 400 -> 800;
// the star-region plateaus must be within 2% at 800 particles.
#include <gtest/gtest.h>

#include <cmath>

#include "support/harness.hpp"
#include "support/riemann.hpp"
#include "support/sod_errors.hpp"

using namespace bastion;

namespace {
using SodResult = test::SodErrors;

SodResult run_sod(int n_particles) {
  Params root = test::load_example("sod.toml");
  // Equal-mass particles: left spacing dx, right 8 dx, n = 0.5/dx + 0.5/(8 dx) = 0.5625/dx.
  const double dx = 0.5625 / n_particles;
  auto bodies = root.tables("bodies");
  bodies[0]->set("spacing", dx, SourceLoc{"test"});
  bodies[1]->set("spacing", 8.0 * dx, SourceLoc{"test"});
  Model<1> model = build_model<1>(root);
  auto& sim = *model.sim;
  sim.initialize();
  sim.advance_to(0.2);
  return test::sod_errors(sim.sph->p, 0.2);
}
}  // namespace

TEST(Sod, ExactRiemannSolverMatchesToroDigits) {
  const test::ExactRiemann exact({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 1.4);
  EXPECT_NEAR(exact.p_star(), 0.30313, 1e-5);
  EXPECT_NEAR(exact.u_star(), 0.92745, 1e-5);
  EXPECT_NEAR(exact.sample(0.1).rho, 0.42632, 1e-5);
  EXPECT_NEAR(exact.sample(1.5).rho, 0.26557, 1e-5);
}

TEST(Sod, ConvergesAndMatchesPlateaus) {
  const SodResult r200 = run_sod(200), r400 = run_sod(400), r800 = run_sod(800);
  std::printf("L1 rho: %.4e %.4e %.4e\nL1 u:   %.4e %.4e %.4e\nL1 p:   %.4e %.4e %.4e\n", r200.l1_rho, r400.l1_rho,
              r800.l1_rho, r200.l1_u, r400.l1_u, r800.l1_u, r200.l1_p, r400.l1_p, r800.l1_p);
  std::printf("plateaus (800): p* %.5f u* %.5f rho*L %.5f rho*R %.5f\n", r800.plateau_p, r800.plateau_u,
              r800.plateau_rho_l, r800.plateau_rho_r);
  EXPECT_LT(r400.l1_rho, r200.l1_rho);
  EXPECT_LT(r800.l1_rho, r400.l1_rho);
  EXPECT_LT(r400.l1_u, r200.l1_u);
  EXPECT_LT(r800.l1_u, r400.l1_u);
  EXPECT_LT(r400.l1_p, r200.l1_p);
  EXPECT_LT(r800.l1_p, r400.l1_p);
  EXPECT_NEAR(r800.plateau_p / 0.30313, 1.0, 0.02);
  EXPECT_NEAR(r800.plateau_u / 0.92745, 1.0, 0.02);
  EXPECT_NEAR(r800.plateau_rho_l / 0.42632, 1.0, 0.02);
  EXPECT_NEAR(r800.plateau_rho_r / 0.26557, 1.0, 0.02);
}
