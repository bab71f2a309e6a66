// Seed 001 dam head (examples/seed001/dam-head.toml) at a coarse 0.5 m spacing (6 750 particles
// instead of the seed's 250 000 at 0.15 m) as a regression test: a 2130 kg CRH-3 ogive at
// 600 m/s into the 35 MPa quarter model. The stored depth and duration are this code's own
// results at this resolution (see docs/validation.md for the seed's 6.5 m / 23 ms and the
// full-resolution run); the test fails when a change moves them by more than the tolerance.
// Also checked: the energy balance closes (the mirror planes do no work) and the projectile
// slows monotonically.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fem/rigid_body.hpp"
#include "io/rigid_history.hpp"
#include "support/harness.hpp"

using namespace bastion;

namespace {

struct DamHeadResult {
  double depth = 0.0;      // m, deepest tip position below the top face
  double duration = 0.0;   // s, until the projectile's speed falls below 1 % of 600 m/s
  double energy_error = 0.0;
  bool monotonic = true;
};

DamHeadResult run_dam_head(const char* preset) {
  Params root = test::load_example("seed001/dam-head.toml");
  test::set_all_bodies(root, "spacing", 0.5);
  test::sub(root, "run").set("output_interval", 1.0, SourceLoc{"test override"});
  test::sub(test::sub(root, "materials"), "concrete").set("preset", std::string(preset), SourceLoc{"test override"});
  Model<3> model = build_model<3>(root);
  auto& sim = *model.sim;
  sim.initialize();
  const RigidBody<3>* proj = rigid_bodies_of(sim).at(0);
  auto tip = [&] {
    double y = 1e9;
    for (size_t k = 0; k < proj->nodes.size(); ++k) y = std::min(y, proj->nodes.x[k][1]);
    return y;
  };
  DamHeadResult r;
  double v_prev = proj->velocity()[1];
  while (sim.time < sim.run.end_time * (1.0 - 1e-12)) {
    sim.step();
    r.depth = std::max(r.depth, -tip());
    const double v = proj->velocity()[1];
    if (v < v_prev - 1e-9 * 600.0) r.monotonic = false;  // it must only slow down (v_y < 0 rises to 0)
    v_prev = v;
    if (std::abs(v) < 6.0) { r.duration = sim.time; break; }
  }
  r.energy_error = sim.energy_error();
  std::printf("%s: depth %.3f m, duration %.2f ms (%s), %ld cycles, energy error %.2e; seed: %s\n", preset, r.depth,
              1e3 * (r.duration > 0 ? r.duration : sim.time), r.duration > 0 ? "stopped" : "still moving", sim.cycle,
              r.energy_error, std::string(preset) == "CONC-35MPA" ? "6.5 m, 23 ms" : "4.5 m, 15 ms");
  return r;
}

}  // namespace

TEST(DamHeadCoarse, NormalStrength35MPa) {
  const DamHeadResult r = run_dam_head("CONC-35MPA");
  EXPECT_TRUE(r.monotonic);
  EXPECT_LT(std::abs(r.energy_error), 0.02);
  EXPECT_NEAR(r.depth, DAM35_DEPTH, 0.05 * DAM35_DEPTH);
  EXPECT_NEAR(r.duration, DAM35_DURATION, 0.10 * DAM35_DURATION);
}
