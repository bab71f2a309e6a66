// The neighbour list's Verlet skin is a matter of speed only: the pair sums take the partners
// inside the support, in ascending order, whatever the list holds beyond it. So a run that
// rebuilds its lists every step (skin 0) and one that keeps its first lists (skin 0.5) give the
// same bits, as long as both keep the particle order (the Morton re-sort comes every 8th
// rebuild). The particles are disordered (positions and velocities perturbed), so the rates'
// branch-free candidate selection (sph_rates.cpp) meets skin candidates in no regular pattern;
// a symmetry plane adds ghosts; strength, artificial stress and density diffusion are on.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

#include "io/toml_params.hpp"
#include "model/build.hpp"
#include "sph/sph_system.hpp"
#include "support/scenario_text.hpp"

using namespace bastion;

namespace {

template <int D>
std::string block_text(double skin) {
  const char* lo = D == 2 ? "[0.0, 0.0]" : "[0.0, 0.0, 0.0]";
  const char* hi = D == 2 ? "[0.1, 0.1]" : "[0.05, 0.05, 0.05]";
  return test::steel(D, 3.5e8) + fmt::format(R"(
[sph]
neighbor_skin = {}
density_diffusion = 0.1
[[bodies]]
name = "block"
material = "steel"
spacing = 0.005
shape = {{ type = "box", min = {}, max = {} }}
[[boundaries]]
type = "symmetry"
axis = "x"
position = 0.0
)",
                                            skin, lo, hi);
}

// A state after 6 steps from a perturbed lattice, as raw bits in particle order.
template <int D>
std::vector<uint64_t> run_bits(double skin, size_t* builds) {
  Model<D> model = build_model<D>(parse_toml_params(block_text<D>(skin), "skin.toml"));
  auto& sim = *model.sim;
  sim.initialize();
  auto& p = sim.sph->p;
  const double dx = 0.005;
  uint64_t r = 88172645463325252ull;  // xorshift64: the same perturbation in both runs
  auto uniform = [&r]() {
    r ^= r << 13; r ^= r >> 7; r ^= r << 17;
    return static_cast<double>(r >> 11) * (1.0 / 9007199254740992.0) - 0.5;  // [-0.5, 0.5)
  };
  for (size_t i = 0; i < p.n_real; ++i)
    for (int a = 0; a < D; ++a) {
      p.x[i][a] += 0.3 * dx * uniform();
      if (a == 0 && p.x[i][a] < 0.0) p.x[i][a] = -p.x[i][a];  // stay on the plane's side
      p.v[i][a] += 20.0 * uniform();                            // m/s: tension and compression
    }
  const size_t b0 = sim.sph->neighbors().builds();
  for (int k = 0; k < 6; ++k) sim.step();
  *builds = sim.sph->neighbors().builds() - b0;
  std::vector<uint64_t> bits;
  auto put = [&bits](double v) {
    uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    bits.push_back(b);
  };
  for (size_t i = 0; i < p.n_real; ++i) {
    for (int a = 0; a < D; ++a) { put(p.x[i][a]); put(p.v[i][a]); }
    put(p.pt.rho[i]); put(p.pt.e[i]); put(p.pt.p[i]); put(p.h[i]);
    for (int c = 0; c < 6; ++c) put(p.pt.s[i][c]);
  }
  return bits;
}

template <int D>
void expect_skin_changes_no_bit() {
  size_t rebuilt = 0, kept = 0;
  const std::vector<uint64_t> a = run_bits<D>(0.0, &rebuilt), b = run_bits<D>(0.5, &kept);
  EXPECT_EQ(rebuilt, 6u) << "skin 0: a new list every step";
  EXPECT_EQ(kept, 0u) << "skin 0.5: the first lists kept";
  ASSERT_EQ(a.size(), b.size());
  size_t differ = 0;
  for (size_t k = 0; k < a.size(); ++k) differ += a[k] != b[k];
  EXPECT_EQ(differ, 0u) << "values whose bits differ between skin 0 and skin 0.5";
}

}  // namespace

TEST(SphSkin, TheSkinChangesNoBit2D) { expect_skin_changes_no_bit<2>(); }
TEST(SphSkin, TheSkinChangesNoBit3D) { expect_skin_changes_no_bit<3>(); }
