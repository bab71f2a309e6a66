// Regression test of the 1 m cube internal-explosion scenario (examples/seed001/cube-blast.toml,
// issue 12 item 4) at coarse particles (40 mm concrete, 15 mm sand, the file's 5 mm charge) to
// 0.3 ms (seconds): the share of the horizontal section through the charge with damage above
// 0.9, the concrete's kinetic energy, and the energy error, against what this run gave when the
// example went in (docs/validation.md, the cube). A regression reference, not the experiment
// (which observed the cube broken into pieces); the full run and its figures are in the docs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solver/gauges.hpp"
#include "sph/sph_system.hpp"
#include "support/harness.hpp"

using namespace bastion;

namespace {
// The example at 40 mm concrete and 15 mm sand, run to 0.3 ms; `tensile_failure` as given.
// x0: the particles' initial positions by id (for the faces of [fragments]).
Model<3> coarse_cube(std::vector<Vec<3>>& x0, const std::string& tensile_failure = "") {
  Params root = test::load_example("seed001/cube-blast.toml");
  const SourceLoc here{"test override"};
  root.tables("bodies")[0]->set("spacing", 0.04, here);
  root.tables("bodies")[1]->set("spacing", 0.015, here);
  root.set_path("run.end_time", 3.0e-4, here);
  if (!tensile_failure.empty()) root.set_path("materials.concrete.strength.tensile_failure", tensile_failure, here);
  Model<3> model = build_model<3>(root);
  auto& sim = *model.sim;
  sim.initialize();
  x0 = initial_positions(sim.sph->p);
  while (sim.time < sim.run.end_time * (1.0 - 1e-12)) sim.step();
  return model;
}
}  // namespace

TEST(CubeBlast, CoarseRunKeepsItsDamagedSectionAndKineticEnergy) {
  std::vector<Vec<3>> x0;
  Model<3> model = coarse_cube(x0);
  auto& sim = *model.sim;
  const auto& p = sim.sph->p;
  const int cube = 0;  // the first [[bodies]]
  double in_section = 0.0, broken = 0.0, kinetic = 0.0;
  for (size_t i = 0; i < p.n_real; ++i) {
    if (p.body[i] != cube) continue;
    kinetic += 0.5 * p.m[i] * norm2(p.v[i]);
    const double y = p.x[i][1];  // near enough the initial depth at 0.3 ms (displacements ~1 mm)
    if (std::abs(y + 0.515) < 0.04) {
      in_section += 1.0;
      if (p.pt.damage[i] > 0.9) broken += 1.0;
    }
  }
  const double share = broken / in_section;
  std::printf("cube 40 mm to %.3f ms: %ld cycles, section through the charge %.3f at D > 0.9 (%g particles), "
              "concrete kinetic energy %.4e J (quarter), energy error %.2e\n",
              1e3 * sim.time, sim.cycle, share, in_section, kinetic, sim.energy_error());
  EXPECT_NEAR(share, 0.536, 0.05);  // 336 particles in the section: 0.05 is 17 of them
  EXPECT_NEAR(kinetic / 203.6, 1.0, 0.05);  // J, quarter model
  EXPECT_LT(std::abs(sim.energy_error()), 2e-3);

  // [fragments] (analysis/fragment_monitor.hpp): at 0.3 ms a quarter of the concrete is broken
  // and the rest is still one piece (the cube is not broken through this early); the intact and
  // broken mass add up to the body's.
  ASSERT_TRUE(model.fragments);
  model.fragments->sample(p, sim.time);
  const FragmentsReport fr = model.fragments->report(p, x0);
  std::printf("fragments: broken %.4f of the mass, %g piece(s) in the whole cube, body %.2f kg (quarter)\n",
              fr.broken_fraction, fr.fragments.whole_count, fr.fragments.body_mass);
  EXPECT_NEAR(fr.fragments.body_mass, model.bodies[0].mass, 1e-9 * model.bodies[0].mass);
  EXPECT_NEAR(fr.fragments.intact_mass + fr.fragments.debris_mass, fr.fragments.body_mass, 1e-9 * fr.fragments.body_mass);
  EXPECT_NEAR(fr.broken_fraction, 0.2513, 0.02);  // this run when [fragments] went in
  EXPECT_DOUBLE_EQ(fr.fragments.whole_count, 1.0);
  EXPECT_EQ(fr.fragments.fragments.size(), 1u);
  // The outer faces (xmax, ymin, ymax, zmax: x = 0 and z = 0 are the quarter's planes). The
  // bottom face (ymin) is the one nearer the charge (0.485 m against the top's 0.515 m, which
  // holds the borehole's mouth): the test saw the side nearer the charge more damaged.
  ASSERT_EQ(fr.faces.size(), 4u);
  const FaceDamage &bottom = fr.faces[1], &top = fr.faces[2], &side = fr.faces[0];
  ASSERT_EQ(bottom.axis, 1);
  ASSERT_EQ(bottom.side, -1);
  std::printf("faces (broken / mean damage): bottom %.4f / %.4f, top %.4f / %.4f, side x %.4f / %.4f\n",
              bottom.broken_fraction, bottom.mean_damage, top.broken_fraction, top.mean_damage, side.broken_fraction,
              side.mean_damage);
  EXPECT_GT(bottom.mean_damage, top.mean_damage);
  EXPECT_GT(bottom.broken_fraction, top.broken_fraction);
}

// The same coarse run with principal-stress cracking (strength.tensile_failure = "principal"):
// hoop tension round the borehole cracks particles whose mean stress is compressive, which
// hydro failure does not see. A crack sets only the particle's crack bit, not its damage, and
// [fragments] counts it as broken: more of the cube is broken than with hydro at the same time.
TEST(CubeBlast, PrincipalCracksCountAsBrokenAndBreakMoreThanHydro) {
  std::vector<Vec<3>> x0;
  Model<3> model = coarse_cube(x0, "principal");
  auto& sim = *model.sim;
  const auto& p = sim.sph->p;
  double mass = 0.0, cracked_only = 0.0;
  for (size_t i = 0; i < p.n_real; ++i) {
    if (p.body[i] != 0) continue;
    mass += p.m[i];
    if ((p.pt.status[i] & kFailedTension) && p.pt.damage[i] < 0.9 && !(p.pt.status[i] & kEroded)) cracked_only += p.m[i];
  }
  ASSERT_TRUE(model.fragments);
  model.fragments->sample(p, sim.time);
  const FragmentsReport fr = model.fragments->report(p, x0);
  std::printf("cube 40 mm, principal, to %.3f ms: broken %.4f of the mass (cracked below D 0.9: %.4f), %g piece(s), "
              "energy error %.2e\n",
              1e3 * sim.time, fr.broken_fraction, cracked_only / mass, fr.fragments.whole_count, sim.energy_error());
  EXPECT_GT(cracked_only / mass, 0.05);        // cracks the damage variable does not show
  EXPECT_GT(fr.broken_fraction, 0.2513 + 0.05);  // hydro's 0.2513 (the test above)
  EXPECT_NEAR(fr.broken_fraction, 0.3321, 0.02);  // this run when the test went in
  EXPECT_LT(std::abs(sim.energy_error()), 2e-3);
}
