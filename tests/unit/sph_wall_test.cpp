// A wall ([[boundaries]] type = "wall") is a no-slip mirror plane. Its ghosts once moved with
// the velocity reversed while their stress was mirrored: the shear that velocity made in the
// rates met no traction in the forces, and a block striking a wall gained 9 % (2D) and 15 %
// (3D) of its energy in 0.1 ms. Now the ghosts are mirror images, as at a symmetry plane, and
// the first layer of particles is held to no tangential motion (SphSystem::hold_at_walls), its
// kinetic energy along the wall turned to heat: the energy balance closes as at a symmetry
// plane, and a block sliding along the wall is stopped by the traction of the shear wave.
#include <gtest/gtest.h>

#include <cmath>

#include "io/toml_params.hpp"
#include "model/build.hpp"
#include "sph/sph_system.hpp"
#include "support/scenario_text.hpp"

using namespace bastion;

namespace {
/// Steel block [0, size]^D (spacing dp, m) moving at v (m/s, given as a TOML array) against a
/// plane x = 0 of the given type, to end_time (s).
std::string block(int dim, double size, double dp, const std::string& v, const std::string& type,
                  double end_time) {
  const std::string lo = dim == 2 ? "[0.0, 0.0]" : "[0.0, 0.0, 0.0]";
  const std::string hi = dim == 2 ? fmt::format("[{0}, {0}]", size) : fmt::format("[{0}, {0}, {0}]", size);
  std::string s = test::steel_2d(3.5e8);
  s.replace(s.find("dimension = 2"), 13, fmt::format("dimension = {}", dim));
  s.replace(s.find("end_time = 1.0"), 14, fmt::format("end_time = {:.17e}", end_time));
  return s + fmt::format(
                 "[[bodies]]\nname = \"block\"\nmaterial = \"steel\"\nspacing = {}\nvelocity = {}\n"
                 "shape = {{ type = \"box\", min = {}, max = {} }}\n"
                 "[[boundaries]]\ntype = \"{}\"\naxis = \"x\"\nposition = 0.0\n",
                 dp, v, lo, hi, type);
}

template <int D>
double energy_error_after_run(const std::string& text) {
  Model<D> model = build_model<D>(parse_toml_params(text, "wall.toml"));
  auto& sim = *model.sim;
  sim.initialize();
  sim.advance_to();
  return sim.energy_error();
}
}  // namespace

TEST(SphWall, ABlockStrikingAWallKeepsItsEnergy2D) {
  // 0.5 m block at 5 m/s into the wall; 100 us is half a P-wave transit (0.5 m / 5 930 m/s).
  const double err_wall = energy_error_after_run<2>(block(2, 0.5, 0.01, "[-5.0, 0.0]", "wall", 1e-4));
  const double err_sym = energy_error_after_run<2>(block(2, 0.5, 0.01, "[-5.0, 0.0]", "symmetry", 1e-4));
  EXPECT_LT(std::abs(err_wall), 1e-3);
  // The same normal impact: the wall differs from the symmetry plane only in the shear the
  // lateral (Poisson) motion makes, so the errors (the leapfrog's) are alike.
  EXPECT_LT(std::abs(err_wall - err_sym), 2e-4) << "wall " << err_wall << ", symmetry " << err_sym;
}

TEST(SphWall, ABlockStrikingAWallKeepsItsEnergy3D) {
  const double err = energy_error_after_run<3>(block(3, 0.5, 0.05, "[-5.0, 0.0, 0.0]", "wall", 1e-4));
  EXPECT_LT(std::abs(err), 1e-3);
}

namespace {
struct Sliding {
  double lost_over_expected, energy_error, mean_vy_behind, front_over_cs_t;
};
/// Steel 0.3 m x 2 m at spacing dp sliding at v0 = 5 m/s along the wall x = 0 for 60 us.
Sliding slide_along_wall(double dp) {
  const double rho = 7850.0, cs = std::sqrt(8.0e10 / rho), v0 = 5.0, t = 6e-5;
  std::string text = block(2, 1.0, dp, "[0.0, 5.0]", "wall", t);
  text.replace(text.find("max = [1, 1]"), 12, "max = [0.3, 2.0]");
  Model<2> model = build_model<2>(parse_toml_params(text, "wall.toml"));
  auto& sim = *model.sim;
  sim.initialize();
  const auto& p = sim.sph->p;
  auto strip_momentum = [&p]() {
    double py = 0.0;
    for (size_t i = 0; i < p.n_real; ++i)
      if (std::abs(p.x[i][1] - 1.0) < 0.2) py += p.m[i] * p.v[i][1];
    return py;
  };
  const double p0 = strip_momentum();
  sim.advance_to();
  Sliding r{};
  r.lost_over_expected = (p0 - strip_momentum()) / (rho * cs * v0 * 0.4 * t);
  r.energy_error = sim.energy_error();
  double vb = 0.0, x_half = 0.0;  // x_half: the largest x in the strip with v_y below v0 / 2
  int nb = 0;
  for (size_t i = 0; i < p.n_real; ++i) {
    if (std::abs(p.x[i][1] - 1.0) >= 0.2) continue;
    if (p.x[i][0] < 0.12) { vb += p.v[i][1]; ++nb; }
    if (p.v[i][1] < 0.5 * v0) x_half = std::max(x_half, p.x[i][0]);
  }
  r.mean_vy_behind = nb > 0 ? vb / nb / v0 : 1.0;
  r.front_over_cs_t = x_half / (cs * t);
  return r;
}
}  // namespace

TEST(SphWall, ABlockSlidingAlongAWallIsHeldByTheShearWave) {
  // The wall holds the material at rest, so a shear wave runs in and the wall's traction is
  // rho c_s v0 (125 MPa, elastic: under the shear yield 202 MPa). In the strip |y - 1| < 0.2 m
  // the momentum lost by t is rho c_s v0 (0.4 m) t until the corners' P wave arrives
  // (0.8 m / 5 930 m/s = 135 us). Measured (60 us): 0.891, 0.928, 0.948 of it at 20, 10, 5 mm:
  // the held first layer stands about a spacing's travel time late, which shrinks with dp.
  const Sliding coarse = slide_along_wall(0.02), fine = slide_along_wall(0.01);
  EXPECT_NEAR(fine.lost_over_expected, 1.0, 0.08);
  EXPECT_GT(fine.lost_over_expected, coarse.lost_over_expected + 0.02) << "no convergence with the spacing";
  EXPECT_LT(fine.lost_over_expected, 1.0);
  // The hold's kinetic energy goes to heat: the balance closes.
  EXPECT_LT(std::abs(fine.energy_error), 1e-4);
  // Behind the front (x < c_s t = 0.19 m) the material is held: the mean v_y over
  // 0 <= x < 0.12 m is a few per cent of v0 (the profile rings about it), and the front, where
  // v_y passes v0 / 2, is near c_s t (SPH spreads it over about two spacings).
  EXPECT_LT(std::abs(fine.mean_vy_behind), 0.05) << "mean v_y / v0 behind the front";
  EXPECT_NEAR(fine.front_over_cs_t, 1.0, 0.15);
}
