#pragma once
// One particle-ring / node-ring pair of the contact potential in 2D axisymmetric runs
// (coupling/contact_potential.hpp; x = r, y = z, the axis at r = 0). Both points stand for rings
// about the axis: the particle for its ring of volume V_i = m_i / rho0 (m_i the ring mass), the
// node j of a rigid body of revolution for N_j = max(1, 2 pi r_j / d_j) copies of itself spread
// evenly round its circle (d_j: the node's nearest-node distance, i.e. the node taken as a
// background particle of that spacing round the circumference as along the outline; a node on
// the axis is one point). The pair energy is the 3D pair potential summed over those copies, as
// an integral over the angle phi between the two points, seen from one point of ring i
// (by symmetry every point of it sees the same):
//   E_ij = V_i V0 K (N_j / 2 pi) int_{-pi}^{pi} (W(rho, h) / W0)^n dphi,                (J, whole ring)
//   rho^2 = r_i^2 + r_j^2 - 2 r_i r_j cos phi + (z_i - z_j)^2
// with V0 the body's mean planar particle area (m^2, dp^2) and K in Pa/m^2, so that
// V0 K = k rho0 c0^2 / n exactly as V0 K is in 3D: a ring sees the same pressure from a surface of
// revolution as the 3D particles of that ring would (for node spacings d_j round the circle).
// The force on the ring in the r-z plane is -dE/d(r_i, z_i); the integrand vanishes at the
// support edge, so the derivative of the integral is the integral of the derivative. E depends
// on z_i - z_j, so the axial forces on ring and node are equal and opposite (axial momentum to
// round-off); the node's radial reaction is not used (a rigid body of revolution takes none).
// W is the 2D kernel, but W / W0 and W' / W0 are the same functions of r / h in 2D and 3D for
// both kernels (the normalisations cancel), so the pair is the 3D one.
// Quadrature: 16-point Gauss-Legendre over [0, phi_max] (the integrand is even in phi), phi_max
// the angle at which rho reaches the support 2 h (pi when the whole circle is within it); the
// stiffness (for the time step only) by 8 points over the reach of 0.8 rho.
#include <array>
#include <cmath>
#include <numbers>

#include "coupling/contact_pair.hpp"
#include "core/vec.hpp"
#include "sph/kernels.hpp"

namespace bastion::contact {

template <int n>
struct GaussRule {
  std::array<double, n> t{}, w{};  // nodes on [0, 1] and weights summing to 1
  GaussRule() {
    for (int k = 0; k < n; ++k) {
      double x = std::cos(std::numbers::pi * (k + 0.75) / (n + 0.5)), dp = 0.0;
      for (int it = 0; it < 100; ++it) {  // Newton on P_n(x)
        double p0 = 1.0, p1 = x;
        for (int m = 2; m <= n; ++m) {
          const double p2 = ((2.0 * m - 1.0) * x * p1 - (m - 1.0) * p0) / m;
          p0 = p1, p1 = p2;
        }
        dp = n * (x * p1 - p0) / (x * x - 1.0);
        const double dx = p1 / dp;
        x -= dx;
        if (std::abs(dx) < 1e-16) break;
      }
      t[k] = 0.5 * (1.0 - x);
      w[k] = 1.0 / ((1.0 - x * x) * dp * dp);  // 2 / ((1 - x^2) P'^2), halved for [0, 1]
    }
  }
};

template <int n>
inline const GaussRule<n>& gauss_rule() {
  static const GaussRule<n> rule;
  return rule;
}

/// g^m for the exponents of the contact (integer m by multiplication: the ring loop's hot path).
inline double power(double g, double m) {
  const int k = static_cast<int>(m);
  if (k == m && k >= 0 && k <= 16) {
    double r = 1.0;
    for (int i = 0; i < k; ++i) r *= g;
    return r;
  }
  return std::pow(g, m);
}

struct RingPair {
  double e = 0.0;  // (N_j / 2 pi) int (W/W0)^n dphi: dimensionless (a count of node copies)
  Vec<2> grad{};   // d e / d(r_i, z_i), 1/m
  double k = 0.0;  // the same weighted integral of the pair stiffness (contact_pair.hpp), 1/m^2
};

/// Angle (rad) at which the distance between the two rings' points reaches s (pi if never).
inline double ring_angle_limit(double ri, double rj, double dz2, double s) {
  const double rr = ri * rj;
  if (!(rr > 0.0)) return std::numbers::pi;
  const double c = (ri * ri + rj * rj + dz2 - s * s) / (2.0 * rr);
  if (c <= -1.0) return std::numbers::pi;
  if (c >= 1.0) return 0.0;
  return std::acos(c);
}

/// xi = (r_i, z_i) of the particle, xj = (r_j, z_j) of the node, weight = N_j, h the pair's
/// smoothing length, W0 = W(dp, h), n the exponent, off the surface offset (m; the kernel is read
/// at rho + off, contact_pair.hpp). The stiffness integrand is the larger of the 3D pair
/// stiffness at rho and 0.8 rho (as in the 3D pair: a particle closing in in a step).
inline RingPair ring_pair(const Kernel<2>& kern, const Vec<2>& xi, const Vec<2>& xj, double weight, double h, double W0,
                          double n, double off = 0.0) {
  RingPair out;
  const double ri = std::abs(xi[0]), rj = std::abs(xj[0]), dz = xi[1] - xj[1], dz2 = dz * dz;
  const double S = Kernel<2>::kSupport * h - off;  // reach of the centres' distance rho
  if (!(S > 0.0)) return out;
  const auto& G = gauss_rule<16>();
  const auto& Gk = gauss_rule<8>();
  const double scale = weight / std::numbers::pi;  // (N_j / 2 pi) times 2 (even integrand)
  const double pe = ring_angle_limit(ri, rj, dz2, S);
  if (pe > 0.0) {
    double e = 0.0, gr = 0.0, gz = 0.0;
    for (int k = 0; k < 16; ++k) {
      const double phi = pe * G.t[k], cs = std::cos(phi);
      const double dr = ri - rj * cs;
      const double rho = std::sqrt(std::max(0.0, dr * dr + rj * rj * (1.0 - cs * cs) + dz2));
      const double g = kern.value(rho + off, h) / W0;
      if (!(g > 0.0)) continue;
      const double gn1 = power(g, n - 1.0);
      e += G.w[k] * gn1 * g;
      const double f = G.w[k] * n * gn1 / W0 * offset_grad_over_r(kern, rho, h, off);  // d(g^n)/drho / rho
      gr += f * dr;
      gz += f * dz;
    }
    out.e = scale * pe * e;
    out.grad = Vec<2>{{scale * pe * gr, scale * pe * gz}};
  }
  const double pk = ring_angle_limit(ri, rj, dz2, S / 0.8);
  if (pk > 0.0) {
    double ks = 0.0;
    for (int k = 0; k < 8; ++k) {
      const double phi = pk * Gk.t[k], cs = std::cos(phi);
      const double dr = ri - rj * cs;
      const double rho = std::sqrt(std::max(0.0, dr * dr + rj * rj * (1.0 - cs * cs) + dz2));
      ks += Gk.w[k] * std::max(pair_stiffness<2>(kern, rho, h, W0, n, off), pair_stiffness<2>(kern, 0.8 * rho, h, W0, n, off));
    }
    out.k = scale * pk * ks;
  }
  return out;
}

}  // namespace bastion::contact
