// Smoothing kernels (cubic B-spline, Wendland C2) in 1, 2 and 3 dimensions: normalisation,
// gradient consistency on a lattice, gradient = d/dr of the value, positivity, compact support
// and continuity at the spline's knots.
#include "sph/kernels.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

#include "core/vec.hpp"

namespace bastion {
namespace {

template <int D_, KernelType T_>
struct Case {
  static constexpr int D = D_;
  static constexpr KernelType type = T_;
};
using Cases = ::testing::Types<Case<1, KernelType::CubicSpline>, Case<2, KernelType::CubicSpline>,
                               Case<3, KernelType::CubicSpline>, Case<1, KernelType::WendlandC2>,
                               Case<2, KernelType::WendlandC2>, Case<3, KernelType::WendlandC2>>;

template <class C>
class KernelTest : public ::testing::Test {
 protected:
  static Kernel<C::D> kernel() {
    Kernel<C::D> k;
    k.type = C::type;
    return k;
  }
};
TYPED_TEST_SUITE(KernelTest, Cases);

/// 10-point Gauss-Legendre on [a, b] (exact for polynomials of degree <= 19).
template <class F>
double gauss_legendre(F&& f, double a, double b) {
  static constexpr std::array<double, 5> xs{0.1488743389816312, 0.4333953941292472, 0.6794095682990244,
                                            0.8650633666889845, 0.9739065285171717};
  static constexpr std::array<double, 5> ws{0.2955242247147529, 0.2692667193099963, 0.2190863625159820,
                                            0.1494513491505806, 0.0666713443086881};
  const double m = 0.5 * (a + b), s = 0.5 * (b - a);
  double sum = 0.0;
  for (int i = 0; i < 5; ++i) sum += ws[i] * (f(m - s * xs[i]) + f(m + s * xs[i]));
  return s * sum;
}

/// Surface of the unit sphere in D dimensions: 2, 2 pi, 4 pi.
constexpr double sphere_surface(int D) { return D == 1 ? 2.0 : (D == 2 ? 2.0 * std::numbers::pi : 4.0 * std::numbers::pi); }

TYPED_TEST(KernelTest, IntegratesToOneRadially) {
  constexpr int D = TypeParam::D;
  const auto W = TestFixture::kernel();
  for (double h : {0.37, 1.0, 2.5e-3}) {
    // Radial integral S_D int_0^2h W(r) r^(D-1) dr, split at the knot r = h (piecewise
    // polynomial, so Gauss-Legendre is exact up to rounding).
    auto f = [&](double r) { return W.value(r, h) * std::pow(r, D - 1); };
    const double I = sphere_surface(D) * (gauss_legendre(f, 0.0, h) + gauss_legendre(f, h, 2.0 * h));
    EXPECT_NEAR(I, 1.0, 1e-12) << "h = " << h;
  }
}

TYPED_TEST(KernelTest, IntegratesToOneOnACartesianGrid) {
  // Independent of the radial formula: midpoint sum of W(|x|) over a fine grid covering the
  // support, in D dimensions (the compact, smooth W makes the midpoint rule very accurate).
  constexpr int D = TypeParam::D;
  const auto W = TestFixture::kernel();
  const double h = 0.7;
  const int m = D == 3 ? 120 : 600;  // cells per axis over [-2h, 2h]
  const double dx = 4.0 * h / m;
  double sum = 0.0;
  std::array<int, 3> i{0, 0, 0};
  const long total = static_cast<long>(std::pow(m, D));
  for (long k = 0; k < total; ++k) {
    long r = k;
    double r2 = 0.0;
    for (int d = 0; d < D; ++d) {
      i[d] = static_cast<int>(r % m);
      r /= m;
      const double c = -2.0 * h + (i[d] + 0.5) * dx;
      r2 += c * c;
    }
    sum += W.value(std::sqrt(r2), h);
  }
  EXPECT_NEAR(sum * std::pow(dx, D), 1.0, 1e-6);
}

/// Interior point of a regular lattice with spacing dx, h = ratio dx; returns sum_j V_j grad_i W_ij
/// (component-wise), the sum of |terms| for scale, and the first-moment matrix
/// M_ab = sum_j V_j (x_j - x_i)_a (grad_i W_ij)_b, which tends to delta_ab.
template <int D>
struct LatticeSums {
  Vec<D> grad_sum;
  double scale = 0.0;
  std::array<std::array<double, D>, D> moment{};
  double density = 0.0;  // sum_j V_j W_ij, tends to 1
};

template <int D>
LatticeSums<D> lattice_sums(const Kernel<D>& W, double dx, double ratio, Vec<D> origin) {
  const double h = ratio * dx, V = std::pow(dx, D);
  const int reach = static_cast<int>(std::ceil(2.0 * ratio)) + 1;
  LatticeSums<D> s;
  const Vec<D> xi = origin;  // lattice point (0, ..., 0) shifted by origin
  std::array<int, 3> n{0, 0, 0};
  const int width = 2 * reach + 1;
  const long total = static_cast<long>(std::pow(width, D));
  for (long k = 0; k < total; ++k) {
    long r = k;
    Vec<D> xj;
    for (int d = 0; d < D; ++d) {
      n[d] = static_cast<int>(r % width) - reach;
      r /= width;
      xj[d] = origin[d] + n[d] * dx;
    }
    const Vec<D> xij = xi - xj;
    const double rij = norm(xij);
    const double f = W.grad_over_r(rij, h);
    s.density += V * W.value(rij, h);
    for (int a = 0; a < D; ++a) {
      s.grad_sum[a] += V * f * xij[a];
      s.scale += std::abs(V * f * xij[a]);
      for (int b = 0; b < D; ++b) s.moment[a][b] += V * (xj[a] - xi[a]) * f * xij[b];
    }
  }
  return s;
}

TYPED_TEST(KernelTest, GradientSumVanishesInsideARegularLattice) {
  constexpr int D = TypeParam::D;
  const auto W = TestFixture::kernel();
  for (double ratio : {1.0, 1.2, 1.5, 2.0}) {
    Vec<D> origin;
    for (int d = 0; d < D; ++d) origin[d] = 0.3 * (d + 1);
    const auto s = lattice_sums<D>(W, 0.01, ratio, origin);
    ASSERT_GT(s.scale, 0.0);
    for (int a = 0; a < D; ++a) EXPECT_LE(std::abs(s.grad_sum[a]), 1e-12 * s.scale) << "h/dx " << ratio << " axis " << a;
    // Sanity of the gradient's scale and sign: the first moment reproduces the identity, and
    // the density sum is one, to lattice-quadrature accuracy (a few % at h = dx, better wider).
    const double tol = ratio < 1.5 ? 0.07 : 0.02;
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) EXPECT_NEAR(s.moment[a][b], a == b ? 1.0 : 0.0, tol) << "h/dx " << ratio;
    EXPECT_NEAR(s.density, 1.0, tol) << "h/dx " << ratio;
  }
}

TYPED_TEST(KernelTest, GradientMatchesCentralDifferenceOfValue) {
  const auto W = TestFixture::kernel();
  for (double h : {1.0, 0.013}) {
    double max_slope = 0.0;
    for (int k = 1; k < 400; ++k) max_slope = std::max(max_slope, std::abs(k * h / 200.0 * W.grad_over_r(k * h / 200.0, h)));
    for (int k = 1; k < 400; ++k) {
      const double r = k * h / 200.0 + 1e-3 * h;  // (0, 2h), off the knots
      const double eps = 1e-5 * h;
      const double fd = (W.value(r + eps, h) - W.value(r - eps, h)) / (2.0 * eps);
      EXPECT_NEAR(r * W.grad_over_r(r, h), fd, 1e-8 * max_slope) << "r/h = " << r / h;
    }
    // Across the knot q = 1 the derivative is continuous too, so the difference still agrees.
    const double eps = 1e-5 * h;
    const double fd = (W.value(h + eps, h) - W.value(h - eps, h)) / (2.0 * eps);
    EXPECT_NEAR(h * W.grad_over_r(h, h), fd, 1e-8 * max_slope);
    EXPECT_TRUE(std::isfinite(W.grad_over_r(0.0, h)));
    EXPECT_LT(W.grad_over_r(0.0, h), 0.0);
  }
}

// The rates loop's batch (grad_over_r_support, vectorised for the cubic spline) must give the
// one-pair call's bits, knots and the support's edge included, 0 beyond it and for a NaN
// distance; and the inverse-h form must agree with grad_over_r to round-off.
TYPED_TEST(KernelTest, BatchGradientGivesTheOnePairBits) {
  const auto W = TestFixture::kernel();
  std::vector<double> r2, sup;
  for (double hs : {2.0, 0.026, 0.031}) {  // h_i + h_j, m
    const double h = 0.5 * hs;
    for (int k = 0; k <= 450; ++k) { r2.push_back(std::pow(k * h / 200.0, 2)); sup.push_back(hs); }
    for (double q : {0.0, 1.0, 2.0}) { r2.push_back(q * h * q * h); sup.push_back(hs); }
  }
  r2.push_back(std::nan("")); sup.push_back(1.0);
  std::vector<double> f = r2;
  W.grad_over_r_support(f.data(), sup.data(), unsigned(f.size()));
  for (size_t k = 0; k < f.size(); ++k) {
    const double one = W.grad_over_r_hinv(std::sqrt(r2[k]), 2.0 / sup[k]);
    EXPECT_EQ(std::memcmp(&f[k], &one, sizeof one), 0) << "r = " << std::sqrt(r2[k]) << ", h_i + h_j = " << sup[k];
    if (std::isfinite(r2[k])) {
      const double h = 0.5 * sup[k], ref = W.grad_over_r(std::sqrt(r2[k]), h);
      EXPECT_NEAR(one, ref, 1e-13 * std::abs(W.grad_over_r(0.0, h))) << "r/h = " << std::sqrt(r2[k]) / h;
    }
  }
  // A NaN distance: no pair for the cubic spline, as its branches gave (Wendland's form gives NaN,
  // as it always did).
  if (TypeParam::type == KernelType::CubicSpline) {
    EXPECT_EQ(f.back(), 0.0);
  }
}

TYPED_TEST(KernelTest, NonNegativeDecreasingAndCompactlySupported) {
  constexpr int D = TypeParam::D;
  const auto W = TestFixture::kernel();
  EXPECT_EQ(Kernel<D>::kSupport, 2.0);
  const double h = 0.5;
  double prev = W.value(0.0, h);
  EXPECT_GT(prev, 0.0);
  for (int k = 1; k <= 3000; ++k) {
    const double r = k * 3.0 * h / 3000.0;
    const double w = W.value(r, h);
    EXPECT_GE(w, 0.0) << "r/h " << r / h;
    EXPECT_LE(w, prev) << "r/h " << r / h;
    EXPECT_LE(W.grad_over_r(r, h), 0.0) << "r/h " << r / h;
    if (r >= 2.0 * h) {
      EXPECT_EQ(w, 0.0) << "r/h " << r / h;
      EXPECT_EQ(W.grad_over_r(r, h), 0.0) << "r/h " << r / h;
    } else {
      EXPECT_GT(w, 0.0) << "r/h " << r / h;
    }
    prev = w;
  }
  EXPECT_EQ(W.value(2.0 * h, h), 0.0);
  EXPECT_EQ(W.value(1e300, h), 0.0);
  // Vanishes smoothly at the edge: W and dW/dr go to zero as r -> 2h.
  const double r = 2.0 * h * (1.0 - 1e-6);
  EXPECT_LT(W.value(r, h), 1e-15 * W.value(0.0, h));
  EXPECT_LT(std::abs(r * W.grad_over_r(r, h)), 1e-10 * std::abs(h * W.grad_over_r(h, h)));
}

TYPED_TEST(KernelTest, ScalesAsHToTheMinusD) {
  constexpr int D = TypeParam::D;
  const auto W = TestFixture::kernel();
  for (double q : {0.0, 0.3, 0.99, 1.0, 1.4, 1.9}) {
    const double a = W.value(q * 1.0, 1.0), b = W.value(q * 0.25, 0.25);
    EXPECT_NEAR(b, a * std::pow(4.0, D), 1e-12 * b) << "q " << q;
  }
}

TYPED_TEST(KernelTest, ContinuousAtTheKnots) {
  const auto W = TestFixture::kernel();
  const double h = 0.8;
  for (double q : {1.0, 2.0}) {  // q = 1 is the cubic spline's inner knot; q = 2 the edge
    const double lo = W.value(h * (q - 1e-12), h), hi = W.value(h * (q + 1e-12), h);
    EXPECT_NEAR(lo, hi, 1e-10 * W.value(0.0, h)) << "value at q = " << q;
    const double glo = h * (q - 1e-12) * W.grad_over_r(h * (q - 1e-12), h);
    const double ghi = h * (q + 1e-12) * W.grad_over_r(h * (q + 1e-12), h);
    EXPECT_NEAR(glo, ghi, 1e-10 * std::abs(h * W.grad_over_r(h, h))) << "dW/dr at q = " << q;
  }
  if (TypeParam::type == KernelType::CubicSpline) {
    // Exact values at the knot from both pieces: sigma/h^D * (1 - 3/2 + 3/4) = sigma/h^D / 4.
    const double s = Kernel<TypeParam::D>::cubic_sigma() * Kernel<TypeParam::D>::inv_pow(h);
    EXPECT_NEAR(W.value(h, h), 0.25 * s, 1e-15 * s);
    EXPECT_NEAR(W.value(0.0, h), s, 1e-15 * s);
  }
}

}  // namespace
}  // namespace bastion
