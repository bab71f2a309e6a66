#pragma once
// One particle-node pair of the contact potential (coupling/contact_potential.hpp), in closed
// form: E(r) = (W(r, h) / W0)^n per unit V_i V_j K, and the spring constant of the pair for the
// stable step, |E''| + |E'| / r (radial and transverse).
//   E'  = n g^(n-1) W' / W0,                                   g = W / W0
//   E'' = n (n-1) g^(n-2) (W' / W0)^2 + n g^(n-1) W'' / W0
// (W' = dW/dr from sph/kernels.hpp, W'' = d2W/dr2 below). This replaced a central difference of E
// with step 1e-4 h, which agreed to about 1e-7 (tests/unit/coupling_contact_pair_test.cpp).
#include <algorithm>
#include <cmath>

#include "sph/kernels.hpp"

namespace bastion::contact {

/// d^2W/dr^2 of the SPH kernel, 1/m^(D+2) (both kernels are C2, so it is continuous).
template <int D>
inline double kernel_second_derivative(const Kernel<D>& kern, double r, double h) {
  using K = Kernel<D>;
  if (kern.type == KernelType::CubicSpline) {
    const double q = r / h;
    const double s = K::cubic_sigma() * K::inv_pow(h) / (h * h);
    if (q < 1.0) return s * (-3.0 + 4.5 * q);  // w = 1 - 3/2 q^2 + 3/4 q^3
    if (q < 2.0) return s * 1.5 * (2.0 - q);    // w = (2 - q)^3 / 4
    return 0.0;
  }
  const double H = 2.0 * h, q = r / H;
  if (q >= 1.0) return 0.0;
  const double s = K::wendland_sigma() * K::inv_pow(H) / (H * H), t = 1.0 - q;
  if constexpr (D == 1) return s * (-12.0) * t * (1.0 - 3.0 * q);  // d/dq[-12 q (1-q)^2]
  else return s * (-20.0) * t * t * (1.0 - 4.0 * q);                // d/dq[-20 q (1-q)^3]
}

/// W'(r + off) / r (1/m^(D+2)): the radial factor of a pair's force with the surface offset
/// `off` (m); W'(r) / r itself without one. With an offset a particle on the node (r = 0) has no
/// direction to be pushed in: 0 there.
template <int D>
inline double offset_grad_over_r(const Kernel<D>& kern, double r, double h, double off) {
  if (off == 0.0) return kern.grad_over_r(r, h);
  return r > 0.0 ? kern.grad_over_r(r + off, h) * (r + off) / r : 0.0;
}

/// |E''(r)| + |E'(r)| / r per unit V_i V_j K, 1/m^2 (with W0 = W(dp, h), n >= 2), for the pair
/// energy E(r) = (W(r + off, h) / W0)^n: `off` (m, >= 0) is the contact's surface offset
/// (contact_potential.hpp), the kernel read that much farther than the centres are apart.
template <int D>
inline double pair_stiffness(const Kernel<D>& kern, double r, double h, double W0, double n, double off = 0.0) {
  const double q = r + off;
  const double g = kern.value(q, h) / W0;
  if (!(g > 0.0)) return 0.0;
  const double gor = kern.grad_over_r(q, h);  // W'(q) / q
  const double gn2 = std::pow(g, n - 2.0);
  const double w1 = q * gor / W0;              // W' / W0
  const double e2 = n * gn2 * ((n - 1.0) * w1 * w1 + g * kernel_second_derivative<D>(kern, q, h) / W0);
  // |E'| / r. With an offset the direction term grows without bound as r -> 0 (a particle on
  // the node); r is floored at off / 2 there, where a particle never gets in practice.
  const double e1 = off == 0.0 ? n * gn2 * g / W0 * std::abs(gor)
                               : n * gn2 * g * std::abs(w1) / std::max(r, 0.5 * off);
  return std::abs(e2) + e1;
}

}  // namespace bastion::contact
