// Seed 001 validation 2, the 1 m cube's internal explosion (examples/seed001/cube-blast.toml at
// its own resolution: 20 mm concrete, 10 mm stemming sand, 5 mm charge; the seed's hydro
// tensile failure), run to 5 ms. The test observed the cube broken into several pieces, the face
// nearer the charge more damaged (docs/reference-data.md). Pass marks, from the solver's own
// [fragments] measures (analysis/fragment_monitor.hpp): the cube broken through (a section of
// it all broken) or in at least two pieces of 5 % of its mass each; the bottom face (0.485 m
// from the charge) more broken than the top one (0.515 m). Why 5 ms: the stress waves have
// crossed the cube some fifteen times and the broken core has formed; the damage then grows on
// (1.5 % of the mass a millisecond to 7 ms, 3-4 % to 11 ms, 0.4 % at 20 ms), but at 10 and 20 ms
// the verdict of both marks is the one of 5 ms (docs/validation.md, the cube to 20 ms), at a
// quarter of the cost. make validate; about 10 minutes on 2 cores.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solver/gauges.hpp"
#include "sph/sph_system.hpp"
#include "support/harness.hpp"

using namespace bastion;

TEST(CubeBlastValidation, BrokenThroughAndTheNearFaceMoreDamaged) {
  Params root = test::load_example("seed001/cube-blast.toml");
  root.set_path("run.end_time", 5.0e-3, SourceLoc{"test override"});
  Model<3> model = build_model<3>(root);
  auto& sim = *model.sim;
  sim.initialize();
  const std::vector<Vec<3>> x0 = initial_positions(sim.sph->p);
  sim.advance_to();
  ASSERT_TRUE(model.fragments);
  model.fragments->sample(sim.sph->p, sim.time);
  const FragmentsReport r = model.fragments->report(sim.sph->p, x0);
  const FragmentResult& f = r.fragments;
  const double whole = std::ldexp(f.body_mass, static_cast<int>(model.fragments->settings().find.planes.size()));
  int large = 0;
  for (const Fragment& g : f.fragments) large += g.whole_mass >= 0.05 * whole ? static_cast<int>(g.copies) : 0;
  const FaceDamage *bottom = nullptr, *top = nullptr;
  for (const FaceDamage& fd : r.faces)
    if (fd.axis == 1) (fd.side < 0 ? bottom : top) = &fd;
  ASSERT_TRUE(bottom && top);
  std::printf("cube to %.2f ms (%ld cycles, energy error %.2e): broken %.3f of the mass; %g piece(s), %d of 5 %% of "
              "the mass or more, the largest %.0f of %.0f kg\n",
              1e3 * sim.time, sim.cycle, sim.energy_error(), r.broken_fraction, f.whole_count, large,
              f.fragments.empty() ? 0.0 : f.fragments[0].whole_mass, whole);
  for (const SectionDamage& s : r.sections)
    std::printf("  most broken section normal to %c at %.3f m: %.3f of its mass\n", "xyz"[s.axis], s.position,
                s.broken_fraction);
  std::printf("  faces, broken / mean damage: bottom (nearer the charge) %.3f / %.3f, top %.3f / %.3f\n",
              bottom->broken_fraction, bottom->mean_damage, top->broken_fraction, top->mean_damage);
  EXPECT_TRUE(r.broken_through || large >= 2) << "the test saw the cube broken into several pieces";
  EXPECT_GT(bottom->broken_fraction, top->broken_fraction) << "the test saw the face nearer the charge more damaged";
}
