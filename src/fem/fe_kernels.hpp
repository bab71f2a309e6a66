#pragma once
// Element kernels as small pure functions (the FeBody loops and the unit tests call the same
// code): one-point geometry (volume and the uniform-strain gradient operator), hourglass shape
// vectors and characteristic lengths of the 4-node quad and the 8-node hex.
//
// References
//   [FB81] D.P. Flanagan, T. Belytschko, "A uniform strain hexahedron and quadrilateral with
//          orthogonal hourglass control", IJNME 17 (1981) 679-706.
//   [LSD]  LS-DYNA Theory Manual (LSTC/Ansys), sections "Solid elements" (hourglass control,
//          IHQ 1-5), "Time step control" (characteristic lengths, TSSFAC) and
//          "Bulk viscosity".
//
// Geometry through the polynomial coefficients of the isoparametric map. Write the trilinear
// map of a hex (VTK node order, reference coordinates xi_I, eta_I, zeta_I = +-1) as
//   x(xi, eta, zeta) = a0 + a1 xi + a2 eta + a3 zeta + a4 xi eta + a5 eta zeta + a6 zeta xi
//                      + a7 xi eta zeta,       a_k = (1/8) sum_I phi_k(I) x_I,
// phi_k the 8 monomials at the nodes. Then the exact volume V = int det J over the cube is
//   V = 8 [a1,a2,a3] + (8/3) ([a1,a4,a6] - [a2,a4,a5] - [a3,a5,a6])      ([a,b,c] = a.(b x c))
// (a7 drops out; derived by integrating the multilinear triple product term by term).
// [FB81] use as gradient operator the volume derivative B_iI = dV/dx_iI = int N_I,i dV (the
// "uniform strain" or mean-gradient operator, Eq. 16-18), which makes
//   sum_I x_jI B_iI = V delta_ij     and     sum_I B_iI = 0
// exactly for any shape, so linear velocity fields give exactly constant L = (1/V) v_iI B_jI
// (the patch test). By the chain rule B_I = (1/8) sum_k (dV/da_k) phi_k(I) with
//   dV/da1 = 8 a2xa3 + 8/3 a4xa6,     dV/da4 = 8/3 (a6xa1 - a5xa2),
//   dV/da2 = 8 a3xa1 - 8/3 a4xa5,     dV/da5 = -8/3 (a2xa4 + a6xa3),
//   dV/da3 = 8 a1xa2 - 8/3 a5xa6,     dV/da6 = 8/3 (a1xa4 - a3xa5).
// The bilinear quad in the same way: x = a0 + a1 xi + a2 eta + a3 xi eta, A = 4 (a1 x a2)
// (exact), B_I = dA/dx_I = (a2y xi_I - a1y eta_I, a1x eta_I - a2x xi_I).
//
// Hourglass vectors [FB81 Eq. 40-41]: gamma_aI = Gamma_aI - (1/V) (sum_J Gamma_aJ x_iJ) B_iI,
// with the base vectors Gamma_a = phi_k at the nodes for the bilinear/trilinear monomials
// (quad: xi eta; hex: xi eta, eta zeta, zeta xi, xi eta zeta), so sum_J Gamma_aJ x_J = 4 a3
// (quad) or 8 a_k (hex). gamma is orthogonal to every linear field (gamma_a . x_i = 0,
// gamma_a . 1 = 0): hourglass forces never resist a uniform strain, in any shape. We keep
// Gamma = +-1 unscaled (not the 1/8 of [FB81]), so on parallelograms/parallelepipeds gamma =
// Gamma and the viscous form equals LS-DYNA's IHQ=1 form with the same coefficient.
#include <algorithm>
#include <array>
#include <cmath>

#include "core/lanes.hpp"

namespace bastion::fe {

// Reference coordinates of the nodes, VTK order.
inline constexpr std::array<double, 4> kQuadXi{-1, 1, 1, -1};
inline constexpr std::array<double, 4> kQuadEta{-1, -1, 1, 1};
inline constexpr std::array<double, 4> kQuadHg{1, -1, 1, -1};  // xi eta
inline constexpr std::array<double, 8> kHexXi{-1, 1, 1, -1, -1, 1, 1, -1};
inline constexpr std::array<double, 8> kHexEta{-1, -1, 1, 1, -1, -1, 1, 1};
inline constexpr std::array<double, 8> kHexZeta{-1, -1, -1, -1, 1, 1, 1, 1};
/// The 4 hex hourglass base vectors: xi eta, eta zeta, zeta xi, xi eta zeta at the nodes.
inline constexpr std::array<std::array<double, 8>, 4> kHexHg{{
    {1, -1, 1, -1, 1, -1, 1, -1},
    {1, 1, -1, -1, -1, -1, 1, 1},
    {1, -1, -1, 1, -1, 1, 1, -1},
    {-1, 1, -1, 1, 1, -1, 1, -1},
}};

/// One-point quad geometry: area A (m^2), B_I = dA/dx_I (m), gamma (hourglass shape vector).
struct QuadGeom {
  double area = 0.0;
  double bx[4], by[4];  // B_I components (gradient of N_I at the centre is B_I / A)
  double gamma[4];
};

/// Into the caller's g: a returned copy is read back in wide loads from narrow stores (a
/// store-forwarding stall, a fifth of a 2D FE step).
inline void quad_geometry_into(QuadGeom& g, const double x[4], const double y[4]) {
  const double a1x = 0.25 * (-x[0] + x[1] + x[2] - x[3]), a1y = 0.25 * (-y[0] + y[1] + y[2] - y[3]);
  const double a2x = 0.25 * (-x[0] - x[1] + x[2] + x[3]), a2y = 0.25 * (-y[0] - y[1] + y[2] + y[3]);
  const double a3x = 0.25 * (x[0] - x[1] + x[2] - x[3]), a3y = 0.25 * (y[0] - y[1] + y[2] - y[3]);
  g.area = 4.0 * (a1x * a2y - a1y * a2x);
  for (int I = 0; I < 4; ++I) {
    g.bx[I] = a2y * kQuadXi[I] - a1y * kQuadEta[I];
    g.by[I] = a1x * kQuadEta[I] - a2x * kQuadXi[I];
  }
  // gamma_I = Gamma_I - (4 a3 . B_I) / A
  const double s = g.area != 0.0 ? 4.0 / g.area : 0.0;
  for (int I = 0; I < 4; ++I) g.gamma[I] = kQuadHg[I] - s * (a3x * g.bx[I] + a3y * g.by[I]);
}

inline QuadGeom quad_geometry(const double x[4], const double y[4]) {
  QuadGeom g;
  quad_geometry_into(g, x, y);
  return g;
}

/// LS-DYNA characteristic length of a 2D solid: area / longest diagonal (m).
inline double quad_length(const double x[4], const double y[4], double area) {
  // sqrt of the larger squared diagonal, not hypot: hypot (a library call that guards against
  // overflow no element coordinate comes near) was 7 % of a 2D FE step. The two differ by at
  // most an ulp.
  const double ax = x[2] - x[0], ay = y[2] - y[0], bx = x[3] - x[1], by = y[3] - y[1];
  return area / std::sqrt(std::max(ax * ax + ay * ay, bx * bx + by * by));
}

/// One-point hex geometry: volume V (m^3), B_I = dV/dx_I (m^2), 4 hourglass shape vectors.
struct HexGeom {
  double vol = 0.0;
  double b[3][8];       // B_iI
  double gamma[4][8];   // gamma_aI (only with hourglass = true)
  double ahg[4][3];     // a_4 .. a_7: sum_J Gamma_aJ x_J = 8 ahg[a] (always set)
};

namespace detail {
struct V3 {
  double x, y, z;
};
inline V3 cross(const V3& a, const V3& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline double dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
/// cross(a, b) of the x, y, z lanes (lane 3: 0 for inputs with 0 there), the products and
/// difference of each component in cross's order.
inline Lanes<3> cross_lanes(const Lanes<3>& a, const Lanes<3>& b) {
#if defined(__clang__)
  const Lanes<3> a1 = __builtin_shufflevector(a, a, 1, 2, 0, 3), b1 = __builtin_shufflevector(b, b, 2, 0, 1, 3);
  const Lanes<3> a2 = __builtin_shufflevector(a, a, 2, 0, 1, 3), b2 = __builtin_shufflevector(b, b, 1, 2, 0, 3);
#else
  typedef long long Idx __attribute__((vector_size(32)));
  const Lanes<3> a1 = __builtin_shuffle(a, Idx{1, 2, 0, 3}), b1 = __builtin_shuffle(b, Idx{2, 0, 1, 3});
  const Lanes<3> a2 = __builtin_shuffle(a, Idx{2, 0, 1, 3}), b2 = __builtin_shuffle(b, Idx{1, 2, 0, 3});
#endif
  return a1 * b1 - a2 * b2;
}
/// dot(a, b) of the x, y, z lanes, in dot's order ((x + y) + z, no leading zero).
inline double dot_xyz(const Lanes<3>& a, const Lanes<3>& b) {
  const Lanes<3> ab = a * b;
  return ab[0] + ab[1] + ab[2];
}
}  // namespace detail

/// x, y, z: node coordinates in VTK order, into g (the caller's: a 552-byte return copy was 6 %
/// of a 3D FE step, as quad_geometry_into). With hourglass = false only vol, b and ahg are set.
inline void hex_geometry_into(HexGeom& g, const double x[8], const double y[8], const double z[8], bool hourglass) {
  // In lanes (core/lanes.hpp: x, y, z and an unused fourth lane), each lane doing its
  // component's operations in the order of the component-wise form (detail::V3), so the bits
  // are those of that form.
  using L = Lanes<3>;
  // a_k = (1/8) sum_I phi_k(I) x_I for k = 1..6 (a0 and a7 are not needed for V and B; a7 for gamma).
  L a[8] = {};
  for (int I = 0; I < 8; ++I) {
    const double xi = kHexXi[I], et = kHexEta[I], ze = kHexZeta[I];
    const double ph[8] = {1.0, xi, et, ze, xi * et, et * ze, ze * xi, xi * et * ze};
    const L X = {x[I], y[I], z[I], 0.0};
    for (int k = 1; k < 8; ++k) a[k] += ph[k] * X;
  }
  for (int k = 1; k < 8; ++k) a[k] = 0.125 * a[k];
  using detail::cross_lanes;
  using detail::dot_xyz;
  const double t = 8.0 / 3.0;
  const L c23 = cross_lanes(a[2], a[3]), c31 = cross_lanes(a[3], a[1]), c12 = cross_lanes(a[1], a[2]);
  const L c46 = cross_lanes(a[4], a[6]), c45 = cross_lanes(a[4], a[5]), c56 = cross_lanes(a[5], a[6]);
  g.vol = 8.0 * dot_xyz(a[1], c23) + t * (dot_xyz(a[1], c46) - dot_xyz(a[2], c45) - dot_xyz(a[3], c56));
  // dV/da_k, already times 1/8 (the chain-rule factor): s a + t b.
  L d[7];
  d[1] = 1.0 * c23 + (1.0 / 3.0) * c46;
  d[2] = 1.0 * c31 + (-1.0 / 3.0) * c45;
  d[3] = 1.0 * c12 + (-1.0 / 3.0) * c56;
  d[4] = (1.0 / 3.0) * cross_lanes(a[6], a[1]) + (-1.0 / 3.0) * cross_lanes(a[5], a[2]);
  d[5] = (-1.0 / 3.0) * cross_lanes(a[2], a[4]) + (-1.0 / 3.0) * cross_lanes(a[6], a[3]);
  d[6] = (1.0 / 3.0) * cross_lanes(a[1], a[4]) + (-1.0 / 3.0) * cross_lanes(a[3], a[5]);
  for (int I = 0; I < 8; ++I) {
    const double xi = kHexXi[I], et = kHexEta[I], ze = kHexZeta[I];
    const double ph[7] = {0.0, xi, et, ze, xi * et, et * ze, ze * xi};
    L bI = {};
    for (int k = 1; k < 7; ++k) bI += d[k] * ph[k];
    g.b[0][I] = bI[0];
    g.b[1][I] = bI[1];
    g.b[2][I] = bI[2];
  }
  for (int m = 0; m < 4; ++m) {
    g.ahg[m][0] = a[4 + m][0];
    g.ahg[m][1] = a[4 + m][1];
    g.ahg[m][2] = a[4 + m][2];
  }
  if (hourglass) {
    // gamma_aI = Gamma_aI - (8 a_k . B_I) / V, k = 4, 5, 6, 7 for the modes xi eta, eta zeta, zeta xi, xi eta zeta.
    const double s = g.vol != 0.0 ? 8.0 / g.vol : 0.0;
    for (int m = 0; m < 4; ++m) {
      const L& ak = a[4 + m];
      for (int I = 0; I < 8; ++I)
        g.gamma[m][I] = kHexHg[m][I] - s * (ak[0] * g.b[0][I] + ak[1] * g.b[1][I] + ak[2] * g.b[2][I]);
    }
  }
}

inline HexGeom hex_geometry(const double x[8], const double y[8], const double z[8], bool hourglass = true) {
  HexGeom g;
  hex_geometry_into(g, x, y, z, hourglass);
  return g;
}

/// Faces of a hex in VTK order (outward normals for a positive-volume element).
inline constexpr std::array<std::array<int, 4>, 6> kHexFaces{{
    {0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7},
}};

/// LS-DYNA characteristic length of a solid: volume / largest face area (m). A face's area is
/// |d1 x d2| / 2 with its diagonals d1, d2 (exact for planar faces).
inline double hex_length(const double x[8], const double y[8], const double z[8], double vol) {
  // The largest |c|^2 and one square root: sqrt is correctly rounded, so monotone, and the
  // halving is exact, so the largest 0.5 sqrt(|c|^2) to the bit (NaNs skipped as before).
  double c2max = 0.0;
  for (const auto& f : kHexFaces) {
    const detail::V3 d1{x[f[2]] - x[f[0]], y[f[2]] - y[f[0]], z[f[2]] - z[f[0]]};
    const detail::V3 d2{x[f[3]] - x[f[1]], y[f[3]] - y[f[1]], z[f[3]] - z[f[1]]};
    const detail::V3 c = detail::cross(d1, d2);
    c2max = std::max(c2max, detail::dot(c, c));
  }
  const double amax = 0.5 * std::sqrt(c2max);
  return amax > 0.0 ? vol / amax : 0.0;
}

}  // namespace bastion::fe
