// FeBody::advance_points (each quad or hex through rates, material update and corner forces in
// one pass) gives the three stages' results to the bit: a plastic bar that erodes at the wall
// (planar and axisymmetric quads, viscous hourglass) and a hex block with stiffness hourglass
// control, run with the pass and with the stages, the node and element state compared bit for
// bit, for 1 and 2 threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>

#include "io/toml_params.hpp"
#include "model/build.hpp"

using namespace bastion;

namespace {
std::string bar_2d(bool axi) {
  return std::string(R"(
[run]
dimension = 2
end_time = 2.0e-5
)") + (axi ? "axisymmetric = true\n" : "") + R"(
[materials.steel]
density = 7850.0
eos = { type = "linear", bulk_modulus = 1.6e11 }
strength = { type = "von_mises", shear_modulus = 8.0e10, yield_stress = 5.0e8 }
[[parts]]
name = "bar"
material = "steel"
mesh = { type = "block", min = [0.0, 0.0], max = [0.01, 0.03], cells = [5, 15] }
velocity = [0.0, -300.0]
erosion = { plastic_strain = 0.3 }
[[boundaries]]
type = "symmetry"
part = "bar"
nodes = "ymin"
axis = "y"
)";
}

/// A steel block striking a symmetry plane. Default: 128 hexes, stiffness hourglass. Eroding:
/// 63 hexes (batches of four and a tail of three), viscous hourglass, erosion at 2 % plastic strain.
std::string block_3d(bool eroding = false) {
  const char* mesh = eroding ? "max = [0.015, 0.015, 0.035], cells = [3, 3, 7]" : "max = [0.02, 0.02, 0.04], cells = [4, 4, 8]";
  const char* hourglass = eroding ? "viscous" : "stiffness";
  const char* erosion = eroding ? "erosion = { plastic_strain = 0.02 }\n" : "";
  return std::string(R"(
[run]
dimension = 3
end_time = 6.0e-5
[materials.steel]
density = 7850.0
eos = { type = "linear", bulk_modulus = 1.6e11 }
strength = { type = "von_mises", shear_modulus = 8.0e10, yield_stress = 3.0e8 }
[[parts]]
name = "block"
material = "steel"
mesh = { type = "block", min = [0.0, 0.0, 0.0], )") + mesh + R"( }
velocity = [40.0, 0.0, -250.0]
hourglass = { type = ")" + hourglass + R"(", coefficient = 0.1 }
)" + erosion + R"([[boundaries]]
type = "symmetry"
part = "block"
nodes = "zmin"
axis = "z"
)";
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

/// Runs the scenario in one pass and in stages; returns the elements eroded.
template <int D>
size_t compare(const std::string& text, int threads) {
  omp_set_num_threads(threads);
  Model<D> pass = build_model<D>(parse_toml_params(text, "pass.toml"));
  Model<D> staged = build_model<D>(parse_toml_params(text, "staged.toml"));
  staged.fe->set_one_pass(false);
  for (Model<D>* m : {&pass, &staged}) {
    m->sim->initialize();
    m->sim->advance_to();
  }
  EXPECT_EQ(pass.sim->cycle, staged.sim->cycle);
  if (pass.sim->cycle != staged.sim->cycle) return 0;
  EXPECT_GT(pass.sim->cycle, 50);
  const auto& a = *pass.fe;
  const auto& b = *staged.fe;
  EXPECT_TRUE(same_bits(a.nodes.x, b.nodes.x));
  EXPECT_TRUE(same_bits(a.nodes.v, b.nodes.v));
  EXPECT_TRUE(same_bits(a.nodes.a, b.nodes.a));
  size_t eroded = 0;
  for (size_t k = 0; k < a.blocks.size(); ++k) {
    const FeBlock& p = a.blocks[k];
    const FeBlock& s = b.blocks[k];
    EXPECT_TRUE(same_bits(p.pt.s, s.pt.s)) << "block " << k;
    EXPECT_TRUE(same_bits(p.pt.p, s.pt.p)) << "block " << k;
    EXPECT_TRUE(same_bits(p.pt.e, s.pt.e)) << "block " << k;
    EXPECT_TRUE(same_bits(p.pt.eps_p, s.pt.eps_p)) << "block " << k;
    EXPECT_TRUE(same_bits(p.pt.status, s.pt.status)) << "block " << k;
    EXPECT_TRUE(same_bits(p.q, s.q)) << "block " << k;
    EXPECT_TRUE(same_bits(p.hg, s.hg)) << "block " << k;
    EXPECT_TRUE(same_bits(p.vol, s.vol)) << "block " << k;
    for (uint8_t st : p.pt.status) eroded += (st & kEroded) ? 1 : 0;
  }
  const EnergyReport ea = pass.sim->energy(), eb = staged.sim->energy();
  EXPECT_EQ(std::memcmp(&ea, &eb, sizeof ea), 0);
  std::printf("dimension %d, %d thread(s): %ld cycles, %zu elements eroded, hourglass energy %.6g J\n", D, threads,
              pass.sim->cycle, eroded, ea.hourglass);
  return eroded;
}
}  // namespace

TEST(FemOnePass, PlanarQuadsWithErosionGiveTheStagesBits) {
  compare<2>(bar_2d(false), 1);
  compare<2>(bar_2d(false), 2);
}

TEST(FemOnePass, AxisymmetricQuadsGiveTheStagesBits) { compare<2>(bar_2d(true), 2); }

TEST(FemOnePass, HexesWithStiffnessHourglassGiveTheStagesBits) {
  compare<3>(block_3d(), 1);
  compare<3>(block_3d(), 2);
}

// The pass takes hexes four at a time (fe::detail::hex_pass_batch) and falls back to one at a
// time for a batch holding an eroded hex and for the tail: both against the stages' one-by-one.
TEST(FemOnePass, ErodingHexesInBatchesAndTailGiveTheStagesBits) {
  EXPECT_GT(compare<3>(block_3d(true), 1), 0u);
  EXPECT_GT(compare<3>(block_3d(true), 2), 0u);
}
