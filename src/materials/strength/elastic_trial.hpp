#pragma once
// Objective elastic predictor shared by every strength model. The rate form is seed 001 Eq. 9
// (Jaumann): ds/dt = 2 G (D - tr(D)/3 I) + W s - s W, W = skew(L).
//
// Integration over a step (Hughes & Winget 1980, Int. J. Numer. Meth. Eng. 15, 1862-1867):
//   s_trial = Q s Q^T + 2 G dt D',   Q = (I - dt W/2)^-1 (I + dt W/2)
// Q is the Cayley transform of dt W: exactly orthogonal, second-order accurate in dt, so a rigid
// spin (L = W) rotates s without changing its invariants, however many steps are taken. (The
// forward-Euler form s + dt (W s - s W) grows |s| by (1 + (|w| dt)^2) per step.) The closed form
// for a skew A with axial vector a is Q = I + 2/(1 + |a|^2) (A + A^2).
#include <cmath>

#include "materials/material_point.hpp"

namespace bastion {

namespace detail {
/// Q s Q^T for the Cayley rotation of a general skew A (A(0,1) = a01, A(1,2) = a12, A(2,0) = a20).
inline Sym3 rotate_by_skew(const Sym3& s, double a01, double a12, double a20) {
  // Skew A: A(0,1) = a01, A(1,2) = a12, A(2,0) = a20; axial vector (a12, a20, a01) up to sign.
  const double A[3][3] = {{0.0, a01, -a20}, {-a01, 0.0, a12}, {a20, -a12, 0.0}};
  const double n2 = a01 * a01 + a12 * a12 + a20 * a20;
  const double f = 2.0 / (1.0 + n2);
  double Q[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double a2 = A[i][0] * A[0][j] + A[i][1] * A[1][j] + A[i][2] * A[2][j];
      Q[i][j] = (i == j ? 1.0 : 0.0) + f * (A[i][j] + a2);
    }
  const double S[3][3] = {{s[Sym3::XX], s[Sym3::XY], s[Sym3::ZX]},
                          {s[Sym3::XY], s[Sym3::YY], s[Sym3::YZ]},
                          {s[Sym3::ZX], s[Sym3::YZ], s[Sym3::ZZ]}};
  double QS[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) QS[i][j] = Q[i][0] * S[0][j] + Q[i][1] * S[1][j] + Q[i][2] * S[2][j];
  auto rq = [&](int i, int j) { return QS[i][0] * Q[j][0] + QS[i][1] * Q[j][1] + QS[i][2] * Q[j][2]; };
  Sym3 r;
  r[Sym3::XX] = rq(0, 0);
  r[Sym3::YY] = rq(1, 1);
  r[Sym3::ZZ] = rq(2, 2);
  r[Sym3::XY] = rq(0, 1);
  r[Sym3::YZ] = rq(1, 2);
  r[Sym3::ZX] = rq(2, 0);
  return r;
}

/// The same for a spin about z alone (a12 = a20 = 0, every 2D run): rotate_by_skew's products
/// with their zero terms dropped and the rest in the same order, so the same bits (a zero's
/// sign aside) for a fifth of the work (tests/unit/materials_spin_test.cpp checks it).
inline Sym3 rotate_by_skew_z(const Sym3& s, double a01) {
  const double f = 2.0 / (1.0 + a01 * a01);
  const double c = 1.0 + f * -(a01 * a01), sn = f * a01;  // Q = [[c, sn, 0], [-sn, c, 0], [0, 0, 1]]
  const double s00 = s[Sym3::XX], s01 = s[Sym3::XY], s02 = s[Sym3::ZX];
  const double s11 = s[Sym3::YY], s12 = s[Sym3::YZ];
  const double qs00 = c * s00 + sn * s01, qs01 = c * s01 + sn * s11;
  const double qs10 = -sn * s00 + c * s01, qs11 = -sn * s01 + c * s11, qs12 = -sn * s02 + c * s12;
  Sym3 r;
  r[Sym3::XX] = qs00 * c + qs01 * sn;
  r[Sym3::YY] = qs10 * -sn + qs11 * c;
  r[Sym3::ZZ] = s[Sym3::ZZ];
  r[Sym3::XY] = qs00 * -sn + qs01 * c;
  r[Sym3::YZ] = qs12;
  r[Sym3::ZX] = s02 * c + s12 * sn;
  return r;
}
}  // namespace detail

/// Q s Q^T with Q the Cayley rotation of the spin over dt (identity when there is no spin).
inline Sym3 rotate_by_spin(const Sym3& s, const Mat3& L, double dt) {
  // A = dt W / 2
  const double a01 = 0.25 * dt * (L(0, 1) - L(1, 0));
  const double a12 = 0.25 * dt * (L(1, 2) - L(2, 1));
  const double a20 = 0.25 * dt * (L(2, 0) - L(0, 2));
  if (a01 == 0.0 && a12 == 0.0 && a20 == 0.0) return s;
  if (a12 == 0.0 && a20 == 0.0) return detail::rotate_by_skew_z(s, a01);
  return detail::rotate_by_skew(s, a01, a12, a20);
}

inline Sym3 jaumann_elastic_trial(const Sym3& s, const StepInput& in, double shear_modulus) {
  const Sym3 d = deviator(sym_part(in.L));
  return rotate_by_spin(s, in.L, in.dt) + (2.0 * shear_modulus * in.dt) * d;
}

/// Effective deviatoric strain rate sqrt(2/3 D':D'), 1/s.
inline double effective_strain_rate(const StepInput& in) {
  const Sym3 d = deviator(sym_part(in.L));
  return std::sqrt(2.0 / 3.0 * ddot(d, d));
}

/// Radial return of a trial deviator onto the von Mises surface of radius `yield` (Pa).
/// Returns the equivalent plastic strain increment (sigma_eq - Y) / (3 G).
inline double radial_return(Sym3& s, double yield, double shear_modulus) {
  const double eq = von_mises(s);
  if (eq <= yield || eq <= 0.0) return 0.0;
  s *= yield / eq;
  return (eq - yield) / (3.0 * shear_modulus);
}

}  // namespace bastion
