// The objective stress rotation (materials/strength/elastic_trial.hpp): the spin-about-z path
// that every 2D run takes gives the bits of the general Cayley rotation, and the rotation keeps
// the deviator's invariants.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "materials/strength/elastic_trial.hpp"

namespace bastion {
namespace {

Sym3 random_deviator(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1e8, 1e8);
  Sym3 s;
  for (auto& c : s.v) c = u(rng);
  const double m = (s[Sym3::XX] + s[Sym3::YY] + s[Sym3::ZZ]) / 3.0;
  s[Sym3::XX] -= m; s[Sym3::YY] -= m; s[Sym3::ZZ] -= m;
  return s;
}

TEST(SpinRotation, AboutZGivesTheGeneralRotationsBits) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> w(-1.0, 1.0);
  std::uniform_int_distribution<int> ex(-30, 0);
  for (int k = 0; k < 20000; ++k) {
    Sym3 s = random_deviator(rng);
    if (k % 3 == 0) s[Sym3::YZ] = s[Sym3::ZX] = 0.0;  // plane strain: no out-of-plane shear
    const double a01 = std::ldexp(w(rng), ex(rng));
    const Sym3 g = detail::rotate_by_skew(s, a01, 0.0, 0.0);
    const Sym3 z = detail::rotate_by_skew_z(s, a01);
    for (int c = 0; c < 6; ++c) ASSERT_EQ(g.v[c], z.v[c]) << "component " << c << ", a01 " << a01;  // +0 == -0
  }
}

TEST(SpinRotation, KeepsTheInvariants) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> w(-0.5, 0.5);
  for (int k = 0; k < 1000; ++k) {
    const Sym3 s = random_deviator(rng);
    Mat3 L;  // a pure spin over dt = 1: L = W
    const double wz = w(rng), wx = k % 2 ? w(rng) : 0.0, wy = k % 2 ? w(rng) : 0.0;
    L(0, 1) = wz; L(1, 0) = -wz;
    L(1, 2) = wx; L(2, 1) = -wx;
    L(2, 0) = wy; L(0, 2) = -wy;
    const Sym3 r = rotate_by_spin(s, L, 1.0);
    EXPECT_NEAR(ddot(r, r) / ddot(s, s), 1.0, 1e-14);
    EXPECT_NEAR(r[Sym3::XX] + r[Sym3::YY] + r[Sym3::ZZ], 0.0, 1e-6);
  }
}

}  // namespace
}  // namespace bastion
