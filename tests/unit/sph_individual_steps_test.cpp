// Individual time steps ([sph] individual_steps, sph/individual_steps.cpp): a particle's sums and
// material update are evaluated only when its own stable step is used up.
//  - Sod's tube with equal-mass particles (the right state's 8 times coarser): the same accuracy
//    against the exact Riemann solution as every particle every step, energy kept, less work.
//  - A checkpoint taken while particles are held restores bit for bit (the held state is in it).
// Case C with individual steps: tests/verification/explosion_case_c_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "io/checkpoint.hpp"
#include "sph/sph_system.hpp"
#include "support/harness.hpp"
#include "support/sod_errors.hpp"

using namespace bastion;

namespace {
const SourceLoc kHere{"test override"};

struct SodRun {
  double l1_rho = 0, l1_u = 0, plateau_p = 0, energy_error = 0;
  uint64_t evaluations = 0, particle_steps = 0;
  long cycles = 0;
};

Model<1> sod_model(int individual_steps) {
  Params root = test::load_example("sod.toml");
  root.set_path("sph.individual_steps", static_cast<double>(individual_steps), kHere);
  return build_model<1>(root);
}

SodRun run_sod(int individual_steps) {
  Model<1> model = sod_model(individual_steps);
  auto& sim = *model.sim;
  sim.initialize();
  sim.advance_to(0.2);
  const test::SodErrors e = test::sod_errors(sim.sph->p, 0.2);
  SodRun r;
  r.l1_rho = e.l1_rho;
  r.l1_u = e.l1_u;
  r.plateau_p = e.plateau_p;
  r.energy_error = sim.energy_error();
  r.evaluations = sim.sph->evaluations();
  r.particle_steps = sim.sph->particle_steps();
  r.cycles = sim.cycle;
  return r;
}
}  // namespace

TEST(IndividualSteps, SodKeepsItsAccuracyAndEnergyWithLessWork) {
  const SodRun one = run_sod(1), held = run_sod(8);
  const double share = static_cast<double>(held.evaluations) / static_cast<double>(held.particle_steps);
  std::printf("Sod, 400 particles: every step L1 rho %.4e u %.4e p* %.5f energy %.2e (%ld cycles); individual "
              "L1 rho %.4e u %.4e p* %.5f energy %.2e (%ld cycles), %.3f of the particle-steps evaluated\n",
              one.l1_rho, one.l1_u, one.plateau_p, one.energy_error, one.cycles, held.l1_rho, held.l1_u,
              held.plateau_p, held.energy_error, held.cycles, share);
  EXPECT_EQ(one.evaluations, 0u);  // not counted without individual steps
  EXPECT_LT(share, 0.95);          // the coarse right state (44 of 399 particles) is held
  EXPECT_LT(held.l1_rho, 1.05 * one.l1_rho);
  EXPECT_LT(held.l1_u, 1.05 * one.l1_u);
  EXPECT_NEAR(held.plateau_p / 0.30313, 1.0, 0.02);  // exact p*
  EXPECT_LT(std::abs(held.energy_error), 1e-3);
}

TEST(IndividualSteps, HeldStateRestoresBitForBit) {
  Model<1> a = sod_model(8);
  a.sim->initialize();
  // Step until some particles are held, then a few more.
  int held_now = 0;
  for (int k = 0; k < 400 && held_now < 20; ++k) {
    a.sim->step();
    const auto& p = a.sim->sph->p;
    held_now = 0;
    for (size_t i = 0; i < p.n_real; ++i) held_now += p.tau[i] > 0.0 ? 1 : 0;
  }
  ASSERT_GE(held_now, 20) << "no particle was held";
  CheckpointWriter w;
  a.sim->visit_state(w);
  Model<1> b = sod_model(8);
  b.sim->initialize();
  CheckpointFile f;
  f.path = "memory";
  f.dimension = 1;
  f.payload = w.payload();
  CheckpointReader r(f);
  b.sim->visit_state(r);
  ASSERT_TRUE(r.at_end());
  for (int k = 0; k < 200; ++k) {
    a.sim->step();
    b.sim->step();
  }
  const auto &pa = a.sim->sph->p, &pb = b.sim->sph->p;
  ASSERT_EQ(pa.n_real, pb.n_real);
  for (size_t i = 0; i < pa.n_real; ++i) {
    ASSERT_EQ(pa.x[i][0], pb.x[i][0]) << i;
    ASSERT_EQ(pa.v[i][0], pb.v[i][0]) << i;
    ASSERT_EQ(pa.pt.e[i], pb.pt.e[i]) << i;
  }
  EXPECT_EQ(a.sim->time, b.sim->time);
  EXPECT_EQ(a.sim->sph->evaluations(), b.sim->sph->evaluations());
}

