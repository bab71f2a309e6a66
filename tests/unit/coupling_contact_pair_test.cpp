// The contact potential's pair stiffness in closed form (coupling/contact_pair.hpp) against the
// central difference of the pair energy that it replaced (step 1e-4 h): the same spring constant,
// hence the same stable time step, to the accuracy of the difference (about 1e-7).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "coupling/contact_pair.hpp"

using namespace bastion;

namespace {
/// The former numerical form: |E''| by a central difference of E plus |E'| / r, for
/// E(r) = (W(r + off, h) / W0)^n (off: the surface offset; |E'| / r with r floored at off / 2).
template <int D>
double numerical_stiffness(const Kernel<D>& kern, double rr, double h, double W0, double n, double off = 0.0) {
  const double d = 1e-4 * h;
  auto E = [&](double x) { return std::pow(kern.value(std::max(x, 0.0) + off, h) / W0, n); };
  const double e2 = std::abs(E(rr + d) - 2.0 * E(rr) + E(std::abs(rr - d))) / (d * d);
  const double q = rr + off, g1 = kern.value(q, h) / W0;
  const double e1 = n * std::pow(g1, n - 1.0) / W0 * std::abs(q * kern.grad_over_r(q, h)) /
                    (off == 0.0 ? q : std::max(rr, 0.5 * off));
  return e2 + e1;
}

template <int D>
void compare(KernelType type) {
  Kernel<D> kern;
  kern.type = type;
  for (double h : {1.0, 0.0387}) {
    const double W0 = kern.value(h / 1.3, h);
    for (double n : {2.0, 4.0, 6.5}) {
      double kmax = 0.0;
      for (int k = 0; k < 400; ++k) kmax = std::max(kmax, contact::pair_stiffness<D>(kern, k * h / 200.0, h, W0, n));
      ASSERT_GT(kmax, 0.0);
      for (int k = 0; k < 400; ++k) {
        const double r = k * h / 200.0 + 3e-3 * h;  // (0, 2h), off the knot q = 1
        const double closed = contact::pair_stiffness<D>(kern, r, h, W0, n);
        EXPECT_NEAR(closed, numerical_stiffness<D>(kern, r, h, W0, n), 2e-7 * kmax) << "D " << D << " r/h " << r / h << " n " << n;
        EXPECT_GE(closed, 0.0);
      }
      EXPECT_EQ(contact::pair_stiffness<D>(kern, 2.0 * h, h, W0, n), 0.0);
      // With the surface offset of half a spacing: the same check, and nothing past 2h - off.
      const double off = 0.5 * h / 1.3;
      for (int k = 0; k < 400; ++k) {
        const double r = k * (2.0 * h - off) / 400.0 + 3e-3 * h;
        if (std::abs(r + off - h) < 2e-3 * h) continue;  // the knot q = 1
        const double closed = contact::pair_stiffness<D>(kern, r, h, W0, n, off);
        EXPECT_NEAR(closed, numerical_stiffness<D>(kern, r, h, W0, n, off), 2e-7 * kmax) << "D " << D << " r/h " << r / h << " n " << n << " offset";
      }
      EXPECT_EQ(contact::pair_stiffness<D>(kern, 2.0 * h - off, h, W0, n, off), 0.0);
    }
  }
}
}  // namespace

TEST(ContactPairStiffness, ClosedFormMatchesCentralDifference2D) {
  compare<2>(KernelType::CubicSpline);
  compare<2>(KernelType::WendlandC2);
}

TEST(ContactPairStiffness, ClosedFormMatchesCentralDifference3D) {
  compare<3>(KernelType::CubicSpline);
  compare<3>(KernelType::WendlandC2);
}

namespace {
template <int D>
void second_derivative_check(KernelType type) {
  // d2W/dr2 against the central difference of dW/dr = r grad_over_r over (0, 2h) (both kernels
  // are C2: across the knot too), and zero beyond the support.
  Kernel<D> W;
  W.type = type;
  for (double h : {1.0, 0.013}) {
    double max_curv = 0.0;
    for (int k = 0; k < 400; ++k) max_curv = std::max(max_curv, std::abs(contact::kernel_second_derivative<D>(W, k * h / 200.0, h)));
    ASSERT_GT(max_curv, 0.0);
    auto slope = [&](double r) { return r * W.grad_over_r(r, h); };
    for (int k = 1; k < 400; ++k) {
      const double r = k * h / 200.0 + 1e-3 * h;
      const double eps = 1e-5 * h;
      const double fd = (slope(r + eps) - slope(r - eps)) / (2.0 * eps);
      EXPECT_NEAR(contact::kernel_second_derivative<D>(W, r, h), fd, 1e-7 * max_curv) << "D " << D << " r/h = " << r / h;
    }
    EXPECT_EQ(contact::kernel_second_derivative<D>(W, 2.0 * h, h), 0.0);
    EXPECT_EQ(contact::kernel_second_derivative<D>(W, 2.5 * h, h), 0.0);
  }
}
}  // namespace

TEST(ContactPairStiffness, KernelSecondDerivativeMatchesCentralDifference) {
  for (KernelType t : {KernelType::CubicSpline, KernelType::WendlandC2}) {
    second_derivative_check<1>(t);
    second_derivative_check<2>(t);
    second_derivative_check<3>(t);
  }
}
