// Non-local tensile failure ([sph] tension_average): the RHT hydro rule reads the kernel average
// of the pressure around a particle instead of its own. A CONC-23MPA block at rest (closed by
// mirror planes) is given a particle-scale checkerboard of density on top of a mean: particle
// pressures alternate between mean + A and mean - A. With a mean of +1 MPa and A = 4 MPa half the
// particles sit at -3 MPa, past the tensile strength ft = 2.3 MPa: the local rule fails them all,
// the averaged one (which sees about +1 MPa everywhere) none. With a mean of -5 MPa (a real
// tension, smooth) both rules fail every particle: the average does not hide a tension field.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "io/toml_params.hpp"
#include "model/build.hpp"
#include "sph/sph_system.hpp"
#include "support/scenario_text.hpp"

using namespace bastion;

namespace {

constexpr double kL = 0.2, kDp = 0.01;  // m

struct Outcome {
  double failed = 0.0;        // fraction of particles failed in tension after one step
  double p_plus = 0.0;        // mean start pressure of the "+" and "-" particles, Pa
  double p_minus = 0.0;
};

Outcome run(bool average, double mean_pa, double amp_pa) {
  const std::string text = fmt::format(R"(
[run]
dimension = 2
end_time = 1.0
[sph]
tension_average = {avg}
[materials.concrete]
preset = "CONC-23MPA"
[[bodies]]
name = "block"
material = "concrete"
spacing = {dp}
shape = {{ type = "box", min = [0.0, 0.0], max = [{l}, {l}] }}
{planes})",
                                       fmt::arg("avg", average), fmt::arg("dp", kDp), fmt::arg("l", kL),
                                       fmt::arg("planes", test::mirror_box_2d(kL, kL)));
  Model<2> model = build_model<2>(parse_toml_params(text, "tension_average.toml"));
  auto& sim = *model.sim;
  sim.initialize();
  auto& sph = *sim.sph;
  auto& p = sph.p;
  auto sign = [&](size_t i) {
    const long ix = std::lround(std::floor(p.x[i][0] / kDp)), iy = std::lround(std::floor(p.x[i][1] / kDp));
    return ((ix + iy) % 2 == 0) ? 1.0 : -1.0;
  };
  // The EOS's bulk modulus at rest, measured: a small uniform compression and its pressure.
  const std::vector<double> rho0(p.pt.rho.begin(), p.pt.rho.begin() + p.n_real);
  const double p0 = p.pt.p[0];
  for (size_t i = 0; i < p.n_real; ++i) p.pt.rho[i] = rho0[i] * (1.0 + 1e-5);
  sph.update_materials(0.0, 0.0);
  const double k = (p.pt.p[0] - p0) / 1e-5;
  for (size_t i = 0; i < p.n_real; ++i) p.pt.rho[i] = rho0[i] * (1.0 + (mean_pa + sign(i) * amp_pa) / k);
  sph.update_materials(0.0, 0.0);  // the EOS at the perturbed densities (and the ghosts)
  Outcome o;
  double np = 0.0, nm = 0.0;
  for (size_t i = 0; i < p.n_real; ++i) (sign(i) > 0 ? o.p_plus : o.p_minus) += p.pt.p[i], (sign(i) > 0 ? np : nm) += 1.0;
  o.p_plus /= np;
  o.p_minus /= nm;
  const double dt = 0.2 * p.h[0] / p.pt.c[0];
  sph.prepare(0.0);
  sph.rates(dt);
  sph.update_materials(dt, dt);  // the material update with its tensile failure check
  size_t failed = 0;
  for (size_t i = 0; i < p.n_real; ++i) failed += (p.pt.status[i] & kFailedTension) ? 1 : 0;
  o.failed = static_cast<double>(failed) / static_cast<double>(p.n_real);
  return o;
}

}  // namespace

TEST(SphTensionAverage, ParticleScaleNoiseFailsOnlyTheLocalRule) {
  const Outcome local = run(false, 1e6, 4e6), avg = run(true, 1e6, 4e6);
  std::printf("noise +1 +- 4 MPa (start p: %+.3g / %+.3g MPa): failed in tension, local %.3f, averaged %.3f\n",
              1e-6 * local.p_plus, 1e-6 * local.p_minus, local.failed, avg.failed);
  ASSERT_NEAR(local.p_minus, -3e6, 0.3e6);  // the set-up gives the pressures it means to
  ASSERT_NEAR(local.p_plus, 5e6, 0.5e6);
  EXPECT_NEAR(local.failed, 0.5, 0.02);  // every "-" particle, at -3 MPa < -ft
  EXPECT_EQ(avg.failed, 0.0);
}

TEST(SphTensionAverage, ASmoothTensionFailsBothRules) {
  const Outcome local = run(false, -5e6, 0.0), avg = run(true, -5e6, 0.0);
  std::printf("uniform -5 MPa: failed in tension, local %.3f, averaged %.3f\n", local.failed, avg.failed);
  EXPECT_EQ(local.failed, 1.0);
  EXPECT_EQ(avg.failed, 1.0);
}
