#pragma once
// Kernel-gradient correction of one particle (Randles & Libersky 1996 / Bonet & Lok 1999):
// grad W -> B^-1 grad W with B = sum_j V_j (x_j - x_i) (x) grad W makes the velocity gradient
// exact for linear fields, so the continuity density stays equal to mass over particle volume
// through shocks, rarefactions and at free surfaces. The momentum equation uses the same
// corrected gradients (A = sigma B^-1), which keeps momentum and energy exact.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "core/tensor.hpp"

namespace bastion::sph {

/// Given the raw sums L (velocity gradient) and B of particle i, returns sym(B^-1) and replaces
/// L by L B^-1. Conditioning floor: B ~ I with full support; its smallest symmetric eigenvalue
/// is 0.5 at a flat free surface and 0.27 at a square corner (2D lattice), but a particle left
/// with a few, nearly collinear neighbours (erosion, spall) gives B^-1 of several hundred and
/// accelerations of 1e9 m/s2. Below the floor, B is shifted by (floor - lambda_min) I, which
/// bounds |B^-1| by 1 / floor and leaves well-supported particles untouched.
template <int D>
inline Sym3 correct_gradient(Mat3& L, Eigen::Matrix<double, D, D> B, double floor) {
  using MatD = Eigen::Matrix<double, D, D>;
  const MatD Bsym = 0.5 * (B + B.transpose());
  // Gershgorin: every eigenvalue of Bsym is >= min_a (Bsym_aa - sum_b!=a |Bsym_ab|). Most
  // particles have B close to I, so this bound settles "no shift" without the eigenvalue solve
  // (the margin keeps the answer the solver would give; the bits are the same either way).
  double gersh = INFINITY;
  for (int a = 0; a < D; ++a) {
    double r = Bsym(a, a);
    for (int b = 0; b < D; ++b)
      if (b != a) r -= std::abs(Bsym(a, b));
    gersh = std::min(gersh, r);
  }
  if (!(gersh >= floor + 1e-9)) {
    double lmin;
    if constexpr (D == 1) {
      lmin = Bsym(0, 0);
    } else {
      Eigen::SelfAdjointEigenSolver<MatD> es;
      es.computeDirect(Bsym, Eigen::EigenvaluesOnly);
      lmin = es.eigenvalues()(0);
    }
    if (lmin < floor) B += (floor - lmin) * MatD::Identity();
  }
  const MatD Bi = B.inverse();
  Mat3 Lc;
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b) {
      double acc = 0.0;
      for (int c = 0; c < D; ++c) acc += L(a, c) * Bi(c, b);
      Lc(a, b) = acc;
    }
  L = Lc;
  Sym3 Binv = Sym3::identity();
  for (int a = 0; a < D; ++a)
    for (int b = a; b < D; ++b) Binv(a, b) = 0.5 * (Bi(a, b) + Bi(b, a));
  return Binv;
}

}  // namespace bastion::sph
