#pragma once
// The 8-node hex's step kernels as templates on the scalar type T: T = double for one element,
// T = Batch (core/batch.hpp) for four elements at once, one per lane. The element pass
// (fe_element_pass.cpp) runs its hexes four at a time and the rest one at a time through these
// same functions, so there is one source of the arithmetic and the four lanes give the bits of
// four scalar calls. The geometry's formulas and references are fe_kernels.hpp's, the forces'
// are below; each function does its sums in the order of the component-wise form
// (fe_kernels.hpp: hex_geometry_into's lanes give the same bits as that form).
#include <cmath>

#include "core/batch.hpp"
#include "fem/fe_kernels.hpp"

namespace bastion::fe {

/// What the step keeps of a hex's geometry: V (m^3), B_iI = dV/dx_iI (m^2), a_4 .. a_7 (m).
/// For T = double, HexGeom has these members too and serves as G.
template <class T>
struct HexStepGeom {
  T vol;
  T b[3][8];
  T ahg[4][3];
};

namespace detail {
template <class T>
struct V3T {
  T x, y, z;
};
template <class T>
inline V3T<T> cross_t(const V3T<T>& a, const V3T<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T>
inline T dot_t(const V3T<T>& a, const V3T<T>& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class T>
inline V3T<T> axpby_t(double s, const V3T<T>& a, double t, const V3T<T>& b) {
  return {s * a.x + t * b.x, s * a.y + t * b.y, s * a.z + t * b.z};
}
}  // namespace detail

/// V, B and a_4 .. a_7 of the hex with nodes (x, y, z), VTK order (fe_kernels.hpp, the
/// polynomial coefficients of the trilinear map).
template <class T, class G>
inline void hex_step_geometry(G& g, const T x[8], const T y[8], const T z[8]) {
  using detail::V3T;
  V3T<T> a[8];
  for (int k = 1; k < 8; ++k) a[k] = {T{}, T{}, T{}};
  for (int I = 0; I < 8; ++I) {
    const double xi = kHexXi[I], et = kHexEta[I], ze = kHexZeta[I];
    const double ph[8] = {1.0, xi, et, ze, xi * et, et * ze, ze * xi, xi * et * ze};
    for (int k = 1; k < 8; ++k) {
      a[k].x += ph[k] * x[I];
      a[k].y += ph[k] * y[I];
      a[k].z += ph[k] * z[I];
    }
  }
  for (int k = 1; k < 8; ++k) a[k] = {0.125 * a[k].x, 0.125 * a[k].y, 0.125 * a[k].z};
  using detail::cross_t;
  using detail::dot_t;
  const double t = 8.0 / 3.0;
  const V3T<T> c23 = cross_t(a[2], a[3]), c31 = cross_t(a[3], a[1]), c12 = cross_t(a[1], a[2]);
  const V3T<T> c46 = cross_t(a[4], a[6]), c45 = cross_t(a[4], a[5]), c56 = cross_t(a[5], a[6]);
  g.vol = 8.0 * dot_t(a[1], c23) + t * (dot_t(a[1], c46) - dot_t(a[2], c45) - dot_t(a[3], c56));
  // dV/da_k times 1/8 (the chain-rule factor).
  V3T<T> d[7];
  d[1] = detail::axpby_t(1.0, c23, 1.0 / 3.0, c46);
  d[2] = detail::axpby_t(1.0, c31, -1.0 / 3.0, c45);
  d[3] = detail::axpby_t(1.0, c12, -1.0 / 3.0, c56);
  d[4] = detail::axpby_t(1.0 / 3.0, cross_t(a[6], a[1]), -1.0 / 3.0, cross_t(a[5], a[2]));
  d[5] = detail::axpby_t(-1.0 / 3.0, cross_t(a[2], a[4]), -1.0 / 3.0, cross_t(a[6], a[3]));
  d[6] = detail::axpby_t(1.0 / 3.0, cross_t(a[1], a[4]), -1.0 / 3.0, cross_t(a[3], a[5]));
  for (int I = 0; I < 8; ++I) {
    const double xi = kHexXi[I], et = kHexEta[I], ze = kHexZeta[I];
    const double ph[7] = {0.0, xi, et, ze, xi * et, et * ze, ze * xi};
    T bx{}, by{}, bz{};
    for (int k = 1; k < 7; ++k) {
      bx += d[k].x * ph[k];
      by += d[k].y * ph[k];
      bz += d[k].z * ph[k];
    }
    g.b[0][I] = bx;
    g.b[1][I] = by;
    g.b[2][I] = bz;
  }
  for (int m = 0; m < 4; ++m) {
    g.ahg[m][0] = a[4 + m].x;
    g.ahg[m][1] = a[4 + m].y;
    g.ahg[m][2] = a[4 + m].z;
  }
}

/// L_ij = (1/V) sum_c v_ic B_jc, 1/s [FB81 Eq. 18] (v: [3][8] node velocities).
template <class T, class G>
inline void hex_step_velocity_gradient(const G& g, const T v[3][8], T L[3][3]) {
  const T iv = 1.0 / g.vol;
  for (int j = 0; j < 3; ++j) {
    T l0{}, l1{}, l2{};
    for (int c = 0; c < 8; ++c) {
      l0 += v[0][c] * g.b[j][c];
      l1 += v[1][c] * g.b[j][c];
      l2 += v[2][c] * g.b[j][c];
    }
    L[0][j] = l0 * iv;
    L[1][j] = l1 * iv;
    L[2][j] = l2 * iv;
  }
}

/// hv[4 i + a] = sum_I v_iI Gamma_aI per direction i and mode a (v: [3][8] node velocities).
template <class T>
inline void hex_step_hourglass_rates(const T v[3][8], T hv[12]) {
  for (int m = 0; m < 4; ++m) {
    const auto& Gm = kHexHg[m];
    for (int i = 0; i < 3; ++i) {
      T h{};
      for (int c = 0; c < 8; ++c) h += Gm[c] * v[i][c];
      hv[4 * i + m] = h;
    }
  }
}

/// LS-DYNA characteristic length V / largest face area, m (fe_kernels.hpp, hex_length).
template <class T>
inline T hex_step_length(const T x[8], const T y[8], const T z[8], T vol) {
  using detail::V3T;
  T c2max{};
  for (const auto& f : kHexFaces) {
    const V3T<T> d1{x[f[2]] - x[f[0]], y[f[2]] - y[f[0]], z[f[2]] - z[f[0]]};
    const V3T<T> d2{x[f[3]] - x[f[1]], y[f[3]] - y[f[1]], z[f[3]] - z[f[1]]};
    const V3T<T> c = detail::cross_t(d1, d2);
    c2max = batch_max(c2max, detail::dot_t(c, c));
  }
  const T amax = 0.5 * batch_sqrt(c2max);
  return batch_select(amax > T{}, vol / amax, T{});
}

/// The hex's hourglass control: what hex_step_forces needs besides the element.
struct HexHourglass {
  double Qh = 0.0;         // coefficient, 0 = off
  bool stiffness = false;  // stiffness (else viscous)
  double dt = 0.0;         // s, the step just taken (stiffness)
};

/// Corner forces f[c][i] (N) of a hex from its Cauchy stress with the bulk viscosity
/// sg = (xx, yy, zz, xy, yz, zx) (Pa), its density rho and sound speed cs, and the hourglass
/// control. gb: B_jI at gb[8 j + I]; ahg: a_(4+m), j at ahg[3 m + j]; hv: the hourglass
/// base-vector rates; L: the velocity gradient; h: the stiffness hourglass's stored forces (12,
/// updated). Returns the hourglass power, W.
///   f_iI = -sigma_ij B_jI [FB81 Eq. 19], sigma with the hourglass correction below.
///   Hourglass [FB81 Eq. 42-45] without forming gamma: with gamma_a = Gamma_a - (8/V) (a_a . B)
///   and sum_I v_iI B_jI = V L_ij (L from the rates, same x and v),
///     qdot_ia = sum_I v_iI gamma_aI = sum_I v_iI Gamma_aI - 8 sum_j L_ij a_aj,
///     -sum_a F_ia gamma_aI = -sum_a F_ia Gamma_aI + (8/V) sum_j M_ij B_jI,   M_ij = sum_a F_ia a_aj,
///   so the hourglass forces are a correction -(8/V) M to the stress plus the +-F_ia terms.
///   Viscous: F = Qh rho c V^(2/3) / 4 qdot (LS-DYNA IHQ=1 scaling); stiffness: F += k qdot dt,
///   k = Qh (rho c^2) V^(1/3) / 8 (hourglass frequency^2 = 8 Qh c^2 / V^(2/3)).
template <class T>
inline T hex_step_forces(T vol, const T* gb, const T* ahg, const T* hv, const T L[3][3], const T sg[6], T rho, T cs,
                         const HexHourglass& o, T* h, T f[8][3]) {
  T s[3][3] = {{sg[0], sg[3], sg[5]}, {sg[3], sg[1], sg[4]}, {sg[5], sg[4], sg[2]}};
  T F[3][4] = {};
  T P{};
  if (o.Qh > 0.0) {
    T qd[3][4];
    for (int m = 0; m < 4; ++m) {
      const T* const am = ahg + 3 * m;
      for (int i = 0; i < 3; ++i) qd[i][m] = hv[4 * i + m] - 8.0 * (L[i][0] * am[0] + L[i][1] * am[1] + L[i][2] * am[2]);
    }
    const T l = batch_cbrt(vol);
    if (!o.stiffness) {
      const T ah = 0.25 * o.Qh * rho * cs * l * l;
      for (int i = 0; i < 3; ++i)
        for (int m = 0; m < 4; ++m) { F[i][m] = ah * qd[i][m]; P += F[i][m] * qd[i][m]; }
    } else {
      const T k = 0.125 * o.Qh * rho * cs * cs * l;
      for (int i = 0; i < 3; ++i)
        for (int m = 0; m < 4; ++m) {
          const T h0 = h[4 * i + m];
          h[4 * i + m] += k * qd[i][m] * o.dt;
          F[i][m] = h[4 * i + m];
          P += 0.5 * (h0 + h[4 * i + m]) * qd[i][m];
        }
    }
    const T w = 8.0 / vol;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        s[i][j] -= w * (F[i][0] * ahg[j] + F[i][1] * ahg[3 + j] + F[i][2] * ahg[6 + j] + F[i][3] * ahg[9 + j]);
  }
  for (int c = 0; c < 8; ++c)
    for (int i = 0; i < 3; ++i)
      f[c][i] = -(s[i][0] * gb[c] + s[i][1] * gb[8 + c] + s[i][2] * gb[16 + c]) -
                (F[i][0] * kHexHg[0][c] + F[i][1] * kHexHg[1][c] + F[i][2] * kHexHg[2][c] + F[i][3] * kHexHg[3][c]);
  return P;
}

}  // namespace bastion::fe
