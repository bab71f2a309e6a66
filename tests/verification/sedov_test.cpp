// Sedov-Taylor point blast (docs/reference-data.md, gamma = 1.4): shock radius against the
// similarity solution R = xi0 (E t^2 / rho0)^(1/(nu+2)) and total energy conservation, in planar
// 2D (cylindrical, xi0 = 1.004), 2D axisymmetric (spherical, xi0 = 1.0328) and 3D (spherical).
// The shock radius is where the radially binned mean density peaks.
#include <gtest/gtest.h>

#include <cmath>

#include "support/harness.hpp"

using namespace bastion;

namespace {
template <int D>
double shock_radius(const SphSystem<D>& sph, bool axisymmetric, double bin) {
  const auto& p = sph.p;
  std::vector<double> sum(static_cast<size_t>(2.0 / bin) + 1, 0.0), cnt(sum.size(), 0.0);
  for (size_t i = 0; i < p.n_real; ++i) {
    const double r = norm(p.x[i]);
    const size_t k = static_cast<size_t>(r / bin);
    if (k < sum.size()) { sum[k] += p.pt.rho[i]; cnt[k] += 1.0; }
  }
  size_t best = 0;
  for (size_t k = 0; k < sum.size(); ++k)
    if (cnt[k] > 0 && sum[k] / cnt[k] > sum[best] / std::max(cnt[best], 1.0)) best = k;
  return (best + 0.5) * bin;
}

template <int D>
void check_sedov(const std::string& example, double e_total, int nu, double xi0, double tol,
                 const std::string& kernel = "", double individual_steps = 1.0) {
  Params root = test::load_example(example);
  root.set_path("sph.individual_steps", individual_steps, SourceLoc{"test"});
  if (!kernel.empty()) {  // the same blast with another kernel, at a coarser spacing
    if (!root.has("sph")) root.set("sph", std::make_shared<Params>("sph", SourceLoc{"test"}), SourceLoc{"test"});
    test::sub(root, "sph").set("kernel", kernel, SourceLoc{"test"});
    test::set_number(test::sub(root, "sph"), "h_factor", 1.6);
    test::set_all_bodies(root, "spacing", 0.015);
  }
  Model<D> model = build_model<D>(root);
  auto& sim = *model.sim;
  sim.initialize();
  sim.advance_to();
  const double t = sim.time;
  const double exact = xi0 * std::pow(e_total * t * t / 1.0, 1.0 / (nu + 2));
  const double dx = sim.sph->p.h0[0] / sim.sph->options().h_factor;
  const double r = shock_radius<D>(*sim.sph, sim.axisymmetric, 0.5 * dx);  // bins finer than the tolerance
  const double err = sim.energy_error();
  const double share = sim.sph->individual_steps()
                           ? static_cast<double>(sim.sph->evaluations()) / static_cast<double>(sim.sph->particle_steps())
                           : 1.0;
  std::printf("%s: shock radius %.4f m, similarity %.4f m (%+.2f%%), energy error %.2e, %.3f of the particle-steps "
              "evaluated\n", example.c_str(), r, exact, 100.0 * (r / exact - 1.0), err, share);
  EXPECT_NEAR(r / exact, 1.0, tol);
  EXPECT_LT(std::abs(err), 0.005);
}
}  // namespace

TEST(Sedov, Planar2DCylindrical) { check_sedov<2>("sedov-2d.toml", 1.0, 2, 1.004, 0.03); }
TEST(Sedov, Planar2DWendlandKernel) { check_sedov<2>("sedov-2d.toml", 1.0, 2, 1.004, 0.03, "wendland"); }
// Individual time steps (sph/individual_steps.cpp): the gas ahead of the shock is held.
TEST(Sedov, Planar2DIndividualSteps) { check_sedov<2>("sedov-2d.toml", 1.0, 2, 1.004, 0.03, "", 4.0); }
TEST(Sedov, Axisymmetric2DSpherical) { check_sedov<2>("sedov-axisymmetric.toml", 0.851072, 3, 1.0328, 0.03); }
TEST(Sedov, Coarse3DSpherical) { check_sedov<3>("sedov-3d.toml", 0.851072, 3, 1.0328, 0.05); }
