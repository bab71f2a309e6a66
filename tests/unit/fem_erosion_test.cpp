// Element erosion and numerical failure: a steel bar hitting a rigid wall with a part erosion
// criterion erodes elements at the impact face: they keep their status (for output), carry no
// stress, their internal energy moves to EnergyReport::eroded and the energy balance still
// closes; nodes left without live elements fly freely with their mass. Without erosion, a far
// too fast impact inverts an element: NumericalError names the element, its part and the time.
// Also: results are bit-identical for 1 and 2 threads (gather, not scatter).
#include <gtest/gtest.h>
#include <omp.h>

#include "core/error.hpp"
#include "io/toml_params.hpp"
#include "model/build.hpp"

using namespace bastion;

namespace {
std::string bar(double v, const std::string& extra, double t_end = 2e-5) {
  return R"(
[run]
dimension = 2
end_time = )" + std::to_string(t_end) + R"(
[materials.steel]
density = 7850.0
eos = { type = "linear", bulk_modulus = 1.6e11 }
strength = { type = "von_mises", shear_modulus = 8.0e10, yield_stress = 5.0e8 }
[[parts]]
name = "bar"
material = "steel"
mesh = { type = "block", min = [0.0, 0.0], max = [0.01, 0.03], cells = [5, 15] }
velocity = [0.0, )" + std::to_string(-v) + R"(]
)" + extra + R"(
[[boundaries]]
type = "symmetry"
part = "bar"
nodes = "ymin"
axis = "y"
)";
}
}  // namespace

TEST(FemErosion, ErodedElementsKeepStatusAndEnergy) {
  Model<2> model = build_model<2>(parse_toml_params(bar(300.0, "erosion = { plastic_strain = 0.3 }"), "erosion.toml"));
  auto& sim = *model.sim;
  sim.initialize();
  sim.advance_to();
  const auto& fe = *model.fe;
  size_t eroded = 0;
  for (const auto& b : fe.blocks)
    for (size_t e = 0; e < b.size(); ++e)
      if (b.pt.status[e] & kEroded) {
        ++eroded;
        EXPECT_EQ(b.pt.p[e], 0.0);
        const Sym3 s = fe.element_stress(0, e);
        for (int k = 0; k < 6; ++k) EXPECT_EQ(s[k], 0.0);
      }
  const auto e = sim.energy();
  const auto parts = fe.part_summary();
  std::printf("eroded %zu elements, eroded energy %.4g J/m of %.4g, energy error %.2e\n", eroded, e.eroded,
              sim.initial_energy(), sim.energy_error());
  EXPECT_GT(eroded, 0u);
  EXPECT_EQ(parts[0].eroded, eroded);
  EXPECT_GT(e.eroded, 0.0);
  EXPECT_LT(std::abs(sim.energy_error()), 0.03);
  // Free nodes (all their elements eroded) keep their velocity: no force acts on them.
  const auto& live = fe.node_live_elements();
  for (size_t i = 0; i < fe.nodes.size(); ++i)
    if (live[i] == 0) {
      EXPECT_GT(fe.nodes.m[i], 0.0);
      for (int k = 0; k < 2; ++k)
        if (!(fe.nodes.fixed[i] >> k & 1)) {
          EXPECT_EQ(fe.nodes.a[i][k], 0.0);
        }
    }
}

TEST(FemErosion, InvertedElementIsANumericalErrorNamingIt) {
  // A run in progress whose mesh tangles (here: one node thrown across its element, as a
  // blow-up would) stops with a NumericalError naming the element, its part and the time.
  Model<2> model = build_model<2>(parse_toml_params(bar(10.0, "", 1e-5), "inverted.toml"));
  auto& sim = *model.sim;
  sim.initialize();
  for (int k = 0; k < 5; ++k) sim.step();
  auto& fe = *model.fe;
  const int n = fe.blocks[0].conn[4 * 7 + 2];  // third corner of element 8
  fe.nodes.v[n][0] = -0.004 / sim.dt;         // crosses the element (2 mm wide) in one step
  fe.nodes.v[n][1] = -0.004 / sim.dt;
  fe.nodes.a[n] = Vec<2>{};
  try {
    sim.step();
    FAIL() << "expected a NumericalError";
  } catch (const NumericalError& err) {
    const std::string w = err.what();
    std::printf("%s\n", w.c_str());
    EXPECT_NE(w.find("(part bar)"), std::string::npos) << w;
    EXPECT_NE(w.find("inverted"), std::string::npos) << w;
    EXPECT_GT(err.time(), 0.0);
  }
}

TEST(FemThreads, BitIdenticalForOneAndTwoThreads) {
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    Model<2> model = build_model<2>(parse_toml_params(bar(300.0, "erosion = { plastic_strain = 0.3 }"), "t.toml"));
    model.sim->initialize();
    model.sim->advance_to();
    return std::make_pair(model.fe->nodes.x, model.sim->energy().hourglass);
  };
  const int saved = omp_get_max_threads();
  const auto a = run(1), b = run(2);
  omp_set_num_threads(saved);
  ASSERT_EQ(a.first.size(), b.first.size());
  for (size_t i = 0; i < a.first.size(); ++i)
    for (int k = 0; k < 2; ++k) ASSERT_EQ(a.first[i][k], b.first[i][k]) << "node " << i;
  EXPECT_EQ(a.second, b.second);
}
