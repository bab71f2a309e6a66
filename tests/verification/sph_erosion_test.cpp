// SPH erosion conserves momentum and energy: an eroded particle leaves the continuum (it takes
// no part in any pair sum, for either member of a pair) and flies on with its mass and
// momentum, under body forces only. Planar 2D: a small aluminium block (von Mises, erosion at
// effective strain 0.5) strikes a larger one obliquely at about 1 km/s, so particles erode
// near the contact during the run.
//  - Free blocks: total momentum (both components, eroded particles included) within 1e-12 of
//    the initial, relative; energy kinetic + internal + eroded within 0.2 % of the initial (about 4e-4 seen).
//  - An eroded particle keeps its velocity (no force acts on it) and its smoothing length.
//  - Same with a symmetry plane (x = 0, mirror ghosts) and gravity: the y momentum follows
//    P0 + M g t within 1e-12, the energy balance E - E0 - W_gravity closes within 0.2 %.
// Before the fix (an eroded neighbour still acted on its partners, got no force back and was
// never kicked) the momentum error was of order 1 and the energy error near 0.9.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "support/harness.hpp"

using namespace bastion;

namespace {

std::string scenario(bool plane_and_gravity, double strain) {
  std::string s = R"(
[run]
dimension = 2
end_time = 4.0e-5
cfl = 0.3
[sph]
viscosity_linear = 0.5
viscosity_quadratic = 1.0
[materials.aluminium]
density = 2700.0
eos = { type = "linear", bulk_modulus = 7.0e10 }
strength = { type = "von_mises", shear_modulus = 2.6e10, yield_stress = 3.0e8 }
erosion = { effective_strain = STRAIN }
[[bodies]]
name = "target"
material = "aluminium"
spacing = 0.0025
shape = { type = "box", min = [0.0, -0.03], max = [0.05, 0.0] }
[[bodies]]
name = "striker"
material = "aluminium"
spacing = 0.0025
shape = { type = "box", min = [0.005, 0.0025], max = [0.02, 0.0175] }
velocity = [300.0, -1000.0]
)";
  s.replace(s.find("STRAIN"), 6, std::to_string(strain));
  if (plane_and_gravity)
    s += R"(
[[boundaries]]
type = "symmetry"
axis = "x"
position = 0.0
[gravity]
acceleration = [0.0, -2.0e6]
)";
  return s;
}

struct Result {
  size_t eroded = 0, steps = 0;
  double worst_dp = 0.0, worst_de = 0.0, worst_dv = 0.0, worst_dh = 0.0, eroded_energy = 0.0;
};

Result run(bool plane_and_gravity, double strain = 0.5) {
  Params root = parse_toml_params(scenario(plane_and_gravity, strain), "sph-erosion.toml");
  Model<2> model = build_model<2>(root);
  auto& sim = *model.sim;
  sim.initialize();
  const auto& p = sim.sph->p;
  double M = 0.0;
  for (size_t i = 0; i < p.n_real; ++i) M += p.m[i];
  const Vec<2> P0 = sim.momentum();
  const double E0 = sim.energy().total();
  const double g = plane_and_gravity ? -2.0e6 : 0.0;
  // Per eroded particle (by id): velocity and h once it is out of every sum (the second step
  // it is seen eroded: the step it erodes, it still closes that step's forces).
  std::map<uint32_t, int> seen;
  std::map<uint32_t, std::pair<Vec<2>, double>> frozen;
  Result r;
  while (sim.time < sim.run.end_time * (1.0 - 1e-12)) {
    sim.step();
    ++r.steps;
    const Vec<2> P = sim.momentum();
    double dp;
    if (plane_and_gravity) dp = std::abs(P[1] - P0[1] - M * g * sim.time) / std::abs(P0[1]);
    else dp = norm(P - P0) / norm(P0);
    r.worst_dp = std::max(r.worst_dp, dp);
    const EnergyReport e = sim.energy();
    r.worst_de = std::max(r.worst_de, std::abs(e.total() - e.external_work - E0) / E0);
    for (size_t i = 0; i < p.n_real; ++i) {
      if (!(p.pt.status[i] & kEroded)) continue;
      const uint32_t id = p.id[i];
      const int k = ++seen[id];
      if (k == 2) frozen[id] = {p.v[i], p.h[i]};
      if (k > 2) {
        const auto& [v, h] = frozen[id];
        if (plane_and_gravity) continue;  // gravity changes v; the momentum check covers it
        r.worst_dv = std::max(r.worst_dv, norm(p.v[i] - v) / std::max(norm(v), 1.0));
        r.worst_dh = std::max(r.worst_dh, std::abs(p.h[i] - h) / h);
      }
    }
  }
  for (size_t i = 0; i < p.n_real; ++i) r.eroded += (p.pt.status[i] & kEroded) ? 1 : 0;
  const EnergyReport e = sim.energy();
  r.eroded_energy = e.eroded;
  std::printf("%s: %zu steps, %zu particles, %zu eroded (eroded energy %.4e J/m of E0 %.4e J/m)\n",
              plane_and_gravity ? "symmetry plane + gravity" : "free blocks", r.steps, p.n_real, r.eroded, e.eroded, E0);
  std::printf("  momentum error %.3e (relative), energy error %.3e (kinetic %.4e internal %.4e eroded %.4e "
              "external %.4e), eroded particle velocity change %.3e, h change %.3e\n",
              r.worst_dp, r.worst_de, e.kinetic, e.internal, e.eroded, e.external_work, r.worst_dv, r.worst_dh);
  return r;
}

}  // namespace

TEST(SphErosion, ObliqueImpactErodesAndConservesMomentumAndEnergy) {
  const Result r = run(false);
  EXPECT_GE(r.eroded, 5u);
  EXPECT_GT(r.eroded_energy, 0.0);
  EXPECT_LT(r.worst_dp, 1e-12);
  EXPECT_LT(r.worst_de, 2e-3);
  EXPECT_EQ(r.worst_dv, 0.0);  // no force on an eroded particle
  EXPECT_EQ(r.worst_dh, 0.0);  // its h does not grow
}

TEST(SphErosion, SymmetryPlaneAndGravityWithErosion) {
  const Result r = run(true);
  EXPECT_GE(r.eroded, 5u);
  EXPECT_LT(r.worst_dp, 1e-12);
  EXPECT_LT(r.worst_de, 2e-3);
}

TEST(SphErosion, ThinnedNeighbourhoodsStayBounded) {
  // Erosion at 0.3 leaves particles with a few, nearly collinear neighbours: without the floor
  // on the correction matrix (sph/sph_options.hpp, correction_floor) one of them reached
  // |B^-1| of 280 and 4e9 m/s2, and the energy error jumped 0.7 % in two steps.
  const Result r = run(true, 0.3);
  EXPECT_GE(r.eroded, 5u);
  EXPECT_LT(r.worst_dp, 1e-12);
  EXPECT_LT(r.worst_de, 2e-3);
}
