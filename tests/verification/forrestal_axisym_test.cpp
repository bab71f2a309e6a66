// Regression test of the axisymmetric Forrestal scenario (examples/forrestal-axisymmetric.toml,
// issue 10 item 5) at the 3D example's coarse 29.8 mm particles, to 4 ms (seconds): the ogive
// tip's depth below the original face and its speed at 4 ms against the values this run gave
// when the ring contact went in (docs/validation.md, the axisymmetric Forrestal table), with the
// energy error. The stored values are a regression reference, not the experiment (0.96 m); the
// convergence study with the commands is in docs/validation.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fem/rigid_body.hpp"
#include "support/harness.hpp"

using namespace bastion;

namespace {
/// One run of an axisymmetric Forrestal file to its end time: the ogive tip's depth below the
/// original face (m) and speed (m/s) at the end, with what the tests check beside them.
struct TipRun {
  bool axisymmetric = false, found = false;  // the run is axisymmetric; it has a rigid body
  double mass = 0.0;                         // of the rigid body (whole body of revolution), kg
  double depth = 0.0, speed = 0.0, time = 0.0, energy_error = 0.0;
  long cycles = 0;
  size_t particles = 0;
};

TipRun run_to_end(const Params& root) {
  Model<2> model = build_model<2>(root);
  auto& sim = *model.sim;
  TipRun out;
  out.axisymmetric = sim.axisymmetric;
  sim.initialize();
  const RigidBody<2>* proj = nullptr;
  for (const auto& b : sim.other_bodies)
    if ((proj = dynamic_cast<const RigidBody<2>*>(b.get()))) break;
  if (!proj) return out;
  out.found = true;
  out.mass = proj->mass();
  const double tip0 = 0.02, y0 = proj->center()[1];
  while (sim.time < sim.run.end_time * (1.0 - 1e-12)) sim.step();
  out.depth = -(tip0 + proj->center()[1] - y0);
  out.speed = -proj->velocity()[1];
  out.time = sim.time;
  out.energy_error = sim.energy_error();
  out.cycles = sim.cycle;
  out.particles = sim.sph->p.n_real;
  return out;
}
}  // namespace

TEST(ForrestalAxisymmetric, CoarseRunKeepsItsDepthAndSpeedAtFourMilliseconds) {
  Params root = test::load_example("forrestal-axisymmetric.toml");
  const SourceLoc here{"test override"};
  root.tables("bodies")[0]->set("spacing", 0.029783, here);
  root.set_path("run.end_time", 4.0e-3, here);
  const TipRun r = run_to_end(root);
  ASSERT_TRUE(r.axisymmetric);
  ASSERT_TRUE(r.found);
  EXPECT_NEAR(r.mass, 13.11, 0.01);  // whole body of revolution, kg
  std::printf("29.8 mm axisymmetric, t = %.3f ms: depth %.4f m, speed %.2f m/s, energy error %.2e, %ld cycles\n",
              1e3 * r.time, r.depth, r.speed, r.energy_error, r.cycles);
  // Reference (this run, 2026-12-23, the contact's offset of half a spacing): 0.824 m and
  // 115.4 m/s at 4 ms. Before the offset it was 0.697 m and 94.1 m/s (the particles held off a
  // spacing, so the nose acted thicker); without the density diffusion 0.806 m and 145.2 m/s
  // (docs/validation.md).
  EXPECT_NEAR(r.depth, 0.824, 0.016);  // 2 %
  EXPECT_NEAR(r.speed, 115.4, 6.0);    // 5.2 %
  EXPECT_LT(std::abs(r.energy_error), 2e-3);
}

// Particles that erode while in contact take their pair potential with them: the contact books
// it as eroded energy. At 10 mm the nose erodes particles at its tip from the first step; without
// the booking the energy error was -3.5e-4 at 0.27 ms (-9.4e-3 at 8.4 ms), with it 7.6e-5 at 0.8 ms.
TEST(ForrestalAxisymmetric, EnergyClosesWhileTheNoseErodesParticles) {
  Params root = test::load_example("forrestal-axisymmetric.toml");
  const SourceLoc here{"test override"};
  root.tables("bodies")[0]->set("spacing", 0.01, here);
  root.set_path("run.end_time", 3.0e-4, here);
  Model<2> model = build_model<2>(root);
  auto& sim = *model.sim;
  sim.initialize();
  double worst = 0.0;
  while (sim.time < sim.run.end_time * (1.0 - 1e-12)) {
    sim.step();
    worst = std::max(worst, std::abs(sim.energy_error()));
  }
  const EnergyReport e = sim.energy();
  std::printf("10 mm to %.2f ms: eroded %.4e J, contact %.4e J, worst energy error %.2e\n", 1e3 * sim.time, e.eroded,
              e.contact, worst);
  EXPECT_GT(e.eroded, 1e3);  // the case erodes
  EXPECT_LT(worst, 1e-4);
}

// A graded target (examples/forrestal-axisymmetric-graded.toml, issue 10 item 4): 15 mm
// particles out to r = 0.21 m and 30 mm outside, against the uniform 15 mm target, to 2 ms.
// The nose meets only the core by then; the coarse outer body must not change the depth by more
// than 2 % (measured 2026-12-23 with the file's 10 / 20 mm pair against the uniform 10 mm: 0.4 %
// at 2 ms, 0.7 % at 4 ms), with about half the particles.
TEST(ForrestalAxisymmetric, GradedTargetKeepsTheDepthWithHalfTheParticles) {
  const SourceLoc here{"test override"};
  Params graded = test::load_example("forrestal-axisymmetric-graded.toml");
  graded.set_path("run.end_time", 2.0e-3, here);
  auto& core = *graded.tables("bodies").at(0);
  auto& outer = *graded.tables("bodies").at(1);
  core.set("spacing", 0.015, here);
  outer.set("spacing", 0.03, here);
  // Both lattices end on r = 0.21 m (14 core columns): no gap between the bodies.
  test::sub(core, "shape").set("max", std::vector<double>{0.21, 0.0}, here);
  test::sub(outer, "shape").set("min", std::vector<double>{0.21, -1.52}, here);
  Params uniform = test::load_example("forrestal-axisymmetric.toml");
  uniform.set_path("run.end_time", 2.0e-3, here);
  const TipRun g = run_to_end(graded), u = run_to_end(uniform);
  std::printf("2 ms: graded %.4f m (%zu particles), uniform 15 mm %.4f m (%zu particles)\n", g.depth, g.particles,
              u.depth, u.particles);
  EXPECT_NEAR(g.depth / u.depth, 1.0, 0.02);
  EXPECT_LT(static_cast<double>(g.particles), 0.6 * static_cast<double>(u.particles));
}
