// examples/rigid-spin.toml as a test (at its own, already coarse, resolution): the brick
// flips about its intermediate axis while linear and angular momentum, kinetic energy and
// its shape stay constant; scenario errors for [[rigid_bodies]] name file, line and key.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "fem/rigid_body.hpp"
#include "io/rigid_history.hpp"
#include "io/toml_params.hpp"
#include "support/harness.hpp"

namespace bastion {
namespace {

TEST(RigidExample, RigidSpinTumblesAndConserves) {
  Params root = test::load_example("rigid-spin.toml");
  Model<3> model = build_model<3>(root);
  auto& sim = *model.sim;
  ASSERT_EQ(sim.other_bodies.size(), 1u);
  auto* rb = dynamic_cast<RigidBody<3>*>(sim.other_bodies[0].get());
  ASSERT_NE(rb, nullptr);
  EXPECT_NEAR(rb->mass(), 7850.0 * 0.3 * 0.2 * 0.1, 1e-9);
  sim.initialize();
  const Vec<3> p0 = sim.momentum(), L0 = rb->angular_momentum();
  const double e0 = sim.energy().kinetic;
  const double d0 = norm(rb->nodes.x.front() - rb->nodes.x.back());
  // The intermediate principal axis (body axis 1) starts along world y and flips over:
  // the y component of its world direction, R(1, 1) = 1 - 2 (qx^2 + qz^2), changes sign.
  auto axis_y = [&] {
    const auto& q = rb->orientation();
    return 1.0 - 2.0 * (q[1] * q[1] + q[3] * q[3]);
  };
  const double s0 = axis_y();
  EXPECT_GT(std::abs(s0), 0.99);
  double min_axis_y = 1.0;
  while (sim.time < sim.run.end_time * (1 - 1e-12)) {
    sim.step();
    min_axis_y = std::min(min_axis_y, axis_y() * (s0 > 0 ? 1.0 : -1.0));
  }
  EXPECT_LT(min_axis_y, -0.9) << "the spin about the intermediate axis flipped over";
  EXPECT_LT(norm(sim.momentum() - p0), 1e-12 * norm(p0));
  EXPECT_LT(norm(rb->angular_momentum() - L0), 1e-11 * norm(L0));
  EXPECT_NEAR(sim.energy().kinetic, e0, 1e-4 * e0);
  EXPECT_NEAR(norm(rb->nodes.x.front() - rb->nodes.x.back()), d0, 1e-13);
  EXPECT_NEAR(rb->center()[2], 2.0 * sim.time, 1e-12);
}

// A rigid body falls under [gravity] (a = g exactly: the leapfrog is exact for a constant
// force), its gravity work closes the energy balance, and rigid_<name>.csv (rbdout) and the
// summary record its motion.
TEST(RigidExample, FallsUnderGravityAndIsReported) {
  const Params root = parse_toml_params(R"([run]
dimension = 2
end_time = 0.1
max_time_step = 1.0e-3
history_interval = 1.0e-2
[gravity]
acceleration = [0.0, -9.81]
[[rigid_bodies]]
name = "ball"
points = [[0.0, 1.0, 2.0], [0.5, 1.0, 3.0]]
velocity = [4.0, 3.0]
translation_only = true
)",
                                        "fall.toml");
  Model<2> model = build_model<2>(root);
  auto& sim = *model.sim;
  sim.initialize();
  const auto lines = describe_rigid_bodies(sim);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NE(lines[0].find("mass 5.000000e+00 kg/m"), std::string::npos) << lines[0];
  const auto dir = std::filesystem::temp_directory_path() / "bastion_rigid_history_test";
  std::filesystem::create_directories(dir);
  RigidHistory<2> hist(dir.string(), sim);
  hist.write_row();
  const Vec<2> c0 = rigid_bodies_of(sim)[0]->center();
  while (sim.time < sim.run.end_time * (1 - 1e-12)) {
    sim.step();
    hist.write_row();
  }
  const auto* rb = rigid_bodies_of(sim)[0];
  const double t = sim.time;
  EXPECT_NEAR(rb->center()[0], c0[0] + 4.0 * t, 1e-12);
  EXPECT_NEAR(rb->center()[1], c0[1] + 3.0 * t - 0.5 * 9.81 * t * t, 1e-12);
  EXPECT_NEAR(rb->velocity()[1], 3.0 - 9.81 * t, 1e-12);
  EXPECT_NEAR(rb->acceleration()[1], -9.81, 1e-12);
  EXPECT_LT(std::abs(sim.energy_error()), 1e-12);
  const nlohmann::json s = hist.summary();
  ASSERT_EQ(s.size(), 1u);
  EXPECT_NEAR(s[0]["displacement_m"][1].get<double>(), 3.0 * t - 0.5 * 9.81 * t * t, 1e-12);
  // Deceleration along the initial motion (4, 3)/5: g . (4, 3)/5 = 9.81 * 3/5.
  EXPECT_NEAR(s[0]["peak_deceleration_m_s2"].get<double>(), 9.81 * 0.6, 1e-9);
  std::ifstream csv(dir / "rigid_ball.csv");
  std::string line, last;
  std::getline(csv, line);
  std::getline(csv, line);
  EXPECT_EQ(line, "time,x_x,x_y,v_x,v_y,a_x,a_y,f_x,f_y,w_z");
  size_t rows = 0;
  while (std::getline(csv, line)) { last = line; ++rows; }
  EXPECT_EQ(rows, static_cast<size_t>(sim.cycle) + 1);
  std::stringstream ss(last);
  std::vector<double> v;
  for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
  ASSERT_EQ(v.size(), 10u);
  EXPECT_NEAR(v[8], -9.81 * 5.0, 1e-9);  // summed gravity force on the nodes, N/m
  std::filesystem::remove_all(dir);
}

// mass = M scales the outline's density: same shape and centre, mass M, inertia scaled by M / M0.
TEST(RigidExample, MassKeyScalesTheDensity) {
  const std::string base = R"([run]
dimension = 3
end_time = 1.0
[[rigid_bodies]]
name = "p"
density = 7830.0
mesh = { type = "ogive", diameter = 0.37, crh = 3.0, length = 3.2, tip = [0.0, 0.0, 0.0], axis = "-y", size = 0.06, quarter = true }
)";
  Model<3> solid = build_model<3>(parse_toml_params(base, "solid.toml"));
  Model<3> cased = build_model<3>(parse_toml_params(base + "mass = 532.5\n", "cased.toml"));
  const auto* a = rigid_bodies_of(*solid.sim)[0];
  const auto* b = rigid_bodies_of(*cased.sim)[0];
  EXPECT_NEAR(b->mass(), 532.5, 1e-9);
  const double s = 532.5 / a->mass();
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(b->center()[k], a->center()[k], 1e-12);
    EXPECT_NEAR(b->principal_moments()[k], s * a->principal_moments()[k], 1e-9 * a->principal_moments()[k]);
  }
}

TEST(RigidExample, ScenarioErrorsNameTheKey) {
  const char* base = R"([run]
dimension = 2
end_time = 1.0
[[rigid_bodies]]
name = "r"
)";
  struct Case { const char* body; const char* want; };
  const Case cases[] = {
      {"mesh = { type = \"block\", min = [0.0, 0.0], max = [1.0, 1.0], cells = [1, 1] }\n", "density"},
      {"points = [[0.0, 0.0, 1.0], [1.0, 0.0]]\n", "row 2 holds 2 numbers"},
      {"points = [[0.0, 0.0, -1.0]]\n", "mass -1"},
      {"points = [[0.0, 0.0, 1.0]]\nfixed_axes = \"q\"\n", "fixed_axes"},
      {"points = [[0.0, 0.0, 1.0]]\nspin = 3.0\n", "unknown key"},
      {"points = [[0.0, 0.0, 1.0]]\nmass = 3.0\n", "only for a meshed rigid body"},
      {"density = 7850.0\nmass = -3.0\nmesh = { type = \"block\", min = [0.0, 0.0], max = [1.0, 1.0], cells = [1, 1] }\n", "mass"},
  };
  for (const auto& c : cases) {
    const Params p = parse_toml_params(std::string(base) + c.body, "rigid.toml");
    try {
      build_model<2>(p);
      FAIL() << c.body;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("rigid.toml:"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.want), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace bastion
