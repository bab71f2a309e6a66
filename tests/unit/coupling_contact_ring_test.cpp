// The axisymmetric ring pair of the contact potential (coupling/contact_ring.hpp): it is the 3D
// pair potential summed over the node's copies round its circle, its gradient is the derivative
// of its energy, and a node on the axis is one 3D node.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "coupling/contact_ring.hpp"

using namespace bastion;

namespace {
/// The 3D sum over N copies of the node at angles 2 pi k / N about the axis, seen from the
/// particle at angle 0: the discrete ring the integral stands for.
double discrete_ring(const Kernel<3>& k3, const Vec<2>& xi, const Vec<2>& xj, int N, double h, double W0, double n) {
  double e = 0.0;
  for (int k = 0; k < N; ++k) {
    const double phi = 2.0 * std::numbers::pi * k / N;
    const double dx = xi[0] - xj[0] * std::cos(phi), dy = -xj[0] * std::sin(phi), dz = xi[1] - xj[1];
    const double g = k3.value(std::sqrt(dx * dx + dy * dy + dz * dz), h) / W0;
    e += std::pow(g, n);
  }
  return e;
}
}  // namespace

TEST(ContactRingPair, EqualsTheThreeDimensionalSumRoundTheCircle) {
  for (KernelType type : {KernelType::CubicSpline, KernelType::WendlandC2}) {
    Kernel<2> k2;
    Kernel<3> k3;
    k2.type = k3.type = type;
    const double h = 0.013, dp = h / 1.3, n = 4.0;
    const double W02 = k2.value(dp, h), W03 = k3.value(dp, h);
    // Rings far from the axis (the integral sees a nearly straight line of nodes), near it, and a
    // particle ring inside the node ring's reach of the axis.
    for (double rj : {0.5, 0.05, 0.012}) {
      const double d = 0.4 * dp;  // node spacing round the circle
      const int N = static_cast<int>(std::lround(2.0 * std::numbers::pi * rj / d));
      for (const Vec<2> off : {Vec<2>{{0.9 * dp, 0.0}}, Vec<2>{{0.5 * dp, -0.7 * dp}}, Vec<2>{{-0.3 * dp, 1.2 * dp}}}) {
        const Vec<2> xj{{rj, 0.1}}, xi = xj + off;
        const contact::RingPair rp = contact::ring_pair(k2, xi, xj, N, h, W02, n);
        const double ref = discrete_ring(k3, xi, xj, N, h, W03, n);
        ASSERT_GT(ref, 0.0);
        EXPECT_NEAR(rp.e / ref, 1.0, 1e-3) << "rj " << rj << " off " << off[0] << "," << off[1];
      }
    }
  }
}

TEST(ContactRingPair, NodeOnTheAxisIsOnePoint) {
  Kernel<2> k2;
  Kernel<3> k3;
  const double h = 0.02, n = 4.0, W02 = k2.value(h / 1.3, h), W03 = k3.value(h / 1.3, h);
  const Vec<2> xj{{0.0, 0.0}}, xi{{0.01, -0.012}};
  const contact::RingPair rp = contact::ring_pair(k2, xi, xj, 1.0, h, W02, n);
  const double g = k3.value(norm(xi - xj), h) / W03;
  EXPECT_NEAR(rp.e, std::pow(g, n), 1e-12 * std::pow(g, n));
  // Its force is the 3D pair force, along the line from the node (radial and axial parts).
  const double f = n * std::pow(g, n - 1.0) / W03 * k3.grad_over_r(norm(xi - xj), h);
  EXPECT_NEAR(rp.grad[0], f * xi[0], 1e-10 * std::abs(f * xi[0]));
  EXPECT_NEAR(rp.grad[1], f * xi[1], 1e-10 * std::abs(f * xi[1]));
}

TEST(ContactRingPair, GradientIsTheDerivativeOfTheEnergy) {
  for (KernelType type : {KernelType::CubicSpline, KernelType::WendlandC2}) {
    Kernel<2> k2;
    k2.type = type;
    const double h = 0.0195, n = 4.0, W0 = k2.value(h / 1.3, h);
    for (double rj : {0.0, 0.004, 0.02, 0.3}) {
      const double weight = std::max(1.0, 2.0 * std::numbers::pi * rj / 0.006);
      // With and without the surface offset (half a spacing, contact_potential.hpp).
      for (const double so : {0.0, 0.5 * h / 1.3})
      for (const Vec<2> off : {Vec<2>{{0.011, 0.004}}, Vec<2>{{0.003, -0.02}}, Vec<2>{{0.025, 0.01}}}) {
        const Vec<2> xj{{rj, 0.0}}, xi = xj + off;
        if (xi[0] <= 0.0) continue;
        const contact::RingPair rp = contact::ring_pair(k2, xi, xj, weight, h, W0, n, so);
        ASSERT_GT(rp.e, 0.0);
        ASSERT_GT(rp.k, 0.0);
        const double eps = 1e-6 * h;
        for (int a = 0; a < 2; ++a) {
          Vec<2> xp = xi, xm = xi;
          xp[a] += eps, xm[a] -= eps;
          const double fd = (contact::ring_pair(k2, xp, xj, weight, h, W0, n, so).e - contact::ring_pair(k2, xm, xj, weight, h, W0, n, so).e) / (2.0 * eps);
          // Quadrature over a range that moves with the particle: the derivative of the rule and
          // the rule of the derivative differ by its (small) error.
          EXPECT_NEAR(rp.grad[a], fd, 1e-4 * norm(rp.grad) + 1e-9) << "rj " << rj << " axis " << a << " offset " << so;
        }
      }
    }
    // Out of reach: nothing.
    const contact::RingPair none = contact::ring_pair(k2, Vec<2>{{0.5, 0.0}}, Vec<2>{{0.5, 2.1 * h}}, 100.0, h, W0, n);
    EXPECT_EQ(none.e, 0.0);
  }
}
