// delta-SPH density diffusion ([sph] density_diffusion = delta; Molteni & Colagrossi 2009):
// d rho/dt += delta h c lap(rho) on strength materials. At rest (no velocity, so the continuity
// term is zero) a density mode cos(k x) in a block closed by mirror planes must decay as
// exp(-delta h c k^2 t), the diffusion equation's rate, while the mass stays what it was; off
// (delta = 0) it must not change at all. And a pair of materials keeps its density jump.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "io/toml_params.hpp"
#include "model/build.hpp"
#include "sph/sph_system.hpp"
#include "support/scenario_text.hpp"

using namespace bastion;

namespace {

constexpr double kLx = 0.4, kDp = 0.01;  // m

Model<2> block(double delta) {
  const std::string text = fmt::format(R"(
[run]
dimension = 2
end_time = 1.0
[sph]
density_diffusion = {d}
[materials.solid]
density = 2000.0
eos = {{ type = "linear", bulk_modulus = 1.0e9 }}
strength = {{ type = "elastic", shear_modulus = 6.0e8 }}
[materials.other]
density = 1000.0
eos = {{ type = "linear", bulk_modulus = 1.0e9 }}
strength = {{ type = "elastic", shear_modulus = 6.0e8 }}
[[bodies]]
name = "a"
material = "solid"
spacing = {dp}
shape = {{ type = "box", min = [0.0, 0.0], max = [{lx}, 0.1] }}
[[bodies]]
name = "b"
material = "other"
spacing = {dp}
shape = {{ type = "box", min = [0.0, 0.1], max = [{lx}, 0.2] }}
{planes})",
                                       fmt::arg("d", delta), fmt::arg("dp", kDp), fmt::arg("lx", kLx),
                                       fmt::arg("planes", test::mirror_box_2d(kLx, 0.2)));
  return build_model<2>(parse_toml_params(text, "diffusion.toml"));
}

struct Decay {
  double ratio = 0.0;       // amplitude after / before, body a
  double predicted = 0.0;   // exp(-delta h c k^2 t)
  double jump = 0.0;        // mean density of b / mean of a after
};

Decay run(double delta, int steps) {
  Model<2> model = block(delta);
  auto& sim = *model.sim;
  sim.initialize();
  auto& sph = *sim.sph;
  auto& p = sph.p;
  const double k = std::numbers::pi / kLx, amp = 1e-3;  // cos(k x): zero slope at both mirrors
  auto mode = [&](bool body_a) {  // projection of rho/rho0 - 1 on cos(k x)
    double num = 0.0, den = 0.0;
    for (size_t i = 0; i < p.n_real; ++i) {
      if ((p.body[i] == 0) != body_a) continue;
      const double c = std::cos(k * p.x[i][0]);
      num += (p.pt.rho[i] / (body_a ? 2000.0 : 1000.0) - 1.0) * c;
      den += c * c;
    }
    return num / den;
  };
  for (size_t i = 0; i < p.n_real; ++i) p.pt.rho[i] *= 1.0 + amp * std::cos(k * p.x[i][0]);
  sph.update_materials(0.0, 0.0);  // sound speeds of the perturbed state
  const double a0 = mode(true), h = p.h[0], c = p.pt.c[0];
  const double dt = 0.2 * h / c;
  for (int s = 0; s < steps; ++s) {  // rates only: v stays 0, so only the diffusion moves rho
    sph.prepare(0.0);
    sph.rates(dt);
    sph.update_materials(0.0, 0.0);  // dt = 0: the EOS at the new density, and the mirror ghosts
  }
  Decay d;
  d.ratio = mode(true) / a0;
  d.predicted = std::exp(-delta * h * c * k * k * steps * dt);
  double sa = 0.0, sb = 0.0, na = 0.0, nb = 0.0;
  for (size_t i = 0; i < p.n_real; ++i) (p.body[i] == 0 ? sa : sb) += p.pt.rho[i], (p.body[i] == 0 ? na : nb) += 1.0;
  d.jump = (sb / nb) / (sa / na);
  return d;
}

}  // namespace

TEST(SphDensityDiffusion, DensityModeDecaysAtTheDiffusionRate) {
  const Decay on = run(0.1, 4000);
  std::printf("delta 0.1: mode ratio %.6f, predicted exp(-delta h c k^2 t) %.6f; density ratio b/a %.6f\n", on.ratio,
              on.predicted, on.jump);
  ASSERT_LT(on.predicted, 0.9);  // the run is long enough to see the decay
  EXPECT_NEAR(std::log(on.ratio) / std::log(on.predicted), 1.0, 0.03);
  EXPECT_NEAR(on.jump, 0.5, 1e-6);  // no diffusion across materials
  const Decay off = run(0.0, 200);
  EXPECT_NEAR(off.ratio, 1.0, 1e-12);
}
