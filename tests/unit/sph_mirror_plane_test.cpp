// A mirror plane (here a symmetry plane) keeps the real particles on its side: one that a step
// carries through it comes back reflected with its normal velocity reversed. Behind the plane a
// particle had no mirror image, so the half model lost its symmetry and the pair sums their
// energy balance (penetration debris crossed the dam head's planes: case A's energy error).
#include <gtest/gtest.h>

#include <cmath>

#include "io/toml_params.hpp"
#include "model/build.hpp"
#include "sph/sph_system.hpp"
#include "support/scenario_text.hpp"

using namespace bastion;

namespace {
const std::string kBlock = test::steel_2d(3.5e8) + R"(
[[bodies]]
name = "block"
material = "steel"
spacing = 0.01
shape = { type = "box", min = [0.0, 0.0], max = [0.1, 0.1] }
[[boundaries]]
type = "symmetry"
axis = "x"
position = 0.0
)";
}  // namespace

TEST(SphMirrorPlane, AParticleCarriedThroughComesBackReflected) {
  Model<2> model = build_model<2>(parse_toml_params(kBlock, "mirror.toml"));
  auto& sim = *model.sim;
  sim.initialize();
  auto& p = sim.sph->p;
  // The particle nearest the plane at mid-height, thrown at it fast enough to cross in one step.
  size_t k = 0;
  for (size_t i = 0; i < p.n_real; ++i)
    if (std::abs(p.x[i][1] - 0.055) < 1e-9 && p.x[i][0] < p.x[k][0] + 1e-12 &&
        (std::abs(p.x[k][1] - 0.055) > 1e-9 || p.x[i][0] < p.x[k][0]))
      k = i;
  const double x0 = p.x[k][0];
  ASSERT_LT(x0, 0.01);
  const double dt = sim.dt, v = -2.0 * x0 / dt;  // twice as far as the plane in one step
  const double vy = p.v[k][1];
  p.v[k][0] = v;
  sim.sph->drift(dt);  // the drift alone: x0 + v dt = -x0, reflected to x0, v reversed
  EXPECT_NEAR(p.x[k][0], x0, 1e-12);
  EXPECT_EQ(p.v[k][0], -v);
  EXPECT_EQ(p.v[k][1], vy);  // the tangential velocity kept
  // A whole step from rest with the particle thrown again: nobody ends behind the plane.
  p.x[k][0] = x0;
  p.v[k][0] = v;
  sim.step();
  double xmin = 1.0;
  for (size_t i = 0; i < p.n_real; ++i) xmin = std::min(xmin, p.x[i][0]);
  EXPECT_GE(xmin, 0.0) << "a real particle is behind the symmetry plane";
  EXPECT_GT(p.v[k][0], 0.0);  // moving away from the plane again
}
