// Regression test of the dam head's three internal explosion cases together (issue 12 item 3),
// on the graded target coarsened to 0.25 m round the axis and 0.5 m outside (about 8 000
// particles; the examples use 0.15 / 0.3 m):
//   A: examples/seed001/dam-head-graded.toml's penetration, stopped when the tip reaches the
//      charge's lower end (6.5 m, at 16.4 ms here: our coarse round is still at 257 m/s there),
//      its state carried into examples/seed001/explosion-graded.toml (start_from: the
//      projectile removed, the charge in the channel, the target keeping its damage);
//   B: the same charge at the bottom of an open 0.37 m borehole (the study file's shape);
//   C: the charge buried in intact concrete (the file as it is).
// The peak vertical velocity at the seed's target point (axis, 5 m above the bottom face) must
// keep the seed's order A < B < C, and each its value at this resolution when the test went in
// (a regression reference; the seed's 2.04 / 2.62 / 2.84 m/s came from its 150 mm / 50 mm model,
// and docs/validation.md has ours beside it). About 90 s on one core.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "fem/rigid_body.hpp"
#include "io/checkpoint.hpp"
#include "io/overrides.hpp"
#include "model/start_from.hpp"
#include "solver/state_visitor.hpp"
#include "sph/sph_system.hpp"
#include "support/gauge_peak.hpp"
#include "support/harness.hpp"

using namespace bastion;

namespace {
const std::vector<std::string> kCoarse = {"bodies[core].spacing=0.25", "bodies[outer].spacing=0.5"};

Params scenario(const std::string& example, std::vector<std::string> sets) {
  Params root = test::load_example(example);
  sets.insert(sets.begin(), kCoarse.begin(), kCoarse.end());
  apply_overrides(root, sets);
  return root;
}

struct TargetPeak {
  double vy = 0.0, time = 0.0, energy_error = 0.0;
};

/// Runs an explosion model to 2.5 ms (the first peak comes at about 1.9 ms) and returns the
/// target point's largest vertical speed (downward: the charge is above the point).
TargetPeak run_explosion(Model<3>& model) {
  auto& sim = *model.sim;
  sim.initialize();
  EXPECT_EQ(model.gauges[0].name(), "target_point");
  const test::VerticalPeak v = test::run_tracking_vy(model);
  return {v.vy, v.time, sim.energy_error()};
}
}  // namespace

TEST(ExplosionCases, CoarseGradedCasesKeepTheSeedsOrder) {
  // The penetration, to where the tip reaches the charge's lower end.
  Params pen_root = scenario("seed001/dam-head-graded.toml", {"run.end_time=1.64e-2"});
  Model<3> pen = build_model<3>(pen_root);
  pen.sim->initialize();
  const RigidBody<3>* round = nullptr;
  for (const auto& b : pen.sim->other_bodies)
    if (auto* r = dynamic_cast<const RigidBody<3>*>(b.get())) round = r;
  ASSERT_NE(round, nullptr);
  const double y0 = round->center()[1];
  pen.sim->advance_to();
  const double travel = y0 - round->center()[1];
  std::printf("penetration, 0.25 / 0.5 m, to %.1f ms: the tip %.3f m deep at %.1f m/s\n", 1e3 * pen.sim->time, travel,
              -round->velocity()[1]);
  EXPECT_NEAR(travel, 6.507, 0.1);  // m (the tip starts at the face, so its travel is its depth)
  CheckpointWriter w;
  pen.sim->visit_state(w);
  CheckpointFile state;
  state.path = "the penetration (in memory)";
  state.dimension = 3;
  state.payload = w.payload();

  const std::vector<std::string> to = {"run.end_time=2.5e-3"};
  Model<3> a = build_model<3>(scenario("seed001/explosion-graded.toml", to));
  apply_start_from<3>(a, state, SourceLoc{"test"});
  const TargetPeak pa = run_explosion(a);
  std::vector<std::string> b_sets = to;
  b_sets.push_back(
      "bodies[core].shape={ type = \"subtract\", base = { type = \"box\", min = [0.0, -12.0, 0.0], max = [1.5, 0.0, "
      "1.5] }, minus = [ { type = \"cylinder\", base = [0.0, -4.754, 0.0], axis = [0.0, 1.0, 0.0], length = 4.754, "
      "radius = 0.185 } ] }");
  Model<3> b = build_model<3>(scenario("seed001/explosion-graded.toml", b_sets));
  const TargetPeak pb = run_explosion(b);
  Model<3> c = build_model<3>(scenario("seed001/explosion-graded.toml", to));
  // [fragments] supports = ["y"]: the base (y = -15 m) holds the dam up, so the whole dam head is
  // the model mirrored across x = 0 and z = 0 only (4 copies; across the base too it was 8).
  ASSERT_TRUE(c.fragments);
  EXPECT_EQ(c.fragments->settings().find.planes.size(), 2u);
  for (const auto& pl : c.fragments->settings().find.planes) EXPECT_NE(pl.axis, 1);
  const TargetPeak pc = run_explosion(c);
  for (const auto& [name, p] : {std::pair{"A", pa}, {"B", pb}, {"C", pc}})
    std::printf("case %s: target point peak vy %.4f m/s at %.3f ms, energy error %.2e\n", name, p.vy, 1e3 * p.time,
                p.energy_error);
  // The seed's order: the channel and the open hole let the products out, the buried charge
  // drives the concrete hardest.
  EXPECT_LT(std::abs(pa.vy), std::abs(pb.vy));
  EXPECT_LT(std::abs(pb.vy), std::abs(pc.vy));
  // This resolution's values when the test went in (m/s, s).
  EXPECT_NEAR(pa.vy / -2.627, 1.0, 0.03);
  EXPECT_NEAR(pb.vy / -2.730, 1.0, 0.03);
  EXPECT_NEAR(pc.vy / -2.776, 1.0, 0.03);
  EXPECT_NEAR(pa.time, 1.970e-3, 1e-4);
  EXPECT_NEAR(pb.time, 1.847e-3, 1e-4);
  EXPECT_NEAR(pc.time, 1.890e-3, 1e-4);
  for (const TargetPeak& p : {pa, pb, pc}) EXPECT_LT(std::abs(p.energy_error), 1e-3);
}
