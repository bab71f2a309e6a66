#pragma once
// SPH smoothing kernels W(r, h) with compact support kappa h (kappa = 2 for both kernels here),
// normalised in 1, 2 and 3 dimensions. grad returns dW/dr / r so that grad_i W = x_ij * f.
// Cubic B-spline: Monaghan & Lattanzio 1985. Wendland C2: Wendland 1995, in the support-2h
// scaling of Dehnen & Aly 2012 (1D uses the C2 Wendland function of 1D, (1 - q)^3 (1 + 3q)).
#include <cmath>
#include <numbers>

namespace bastion {

enum class KernelType { CubicSpline, WendlandC2 };

template <int D>
struct Kernel {
  KernelType type = KernelType::CubicSpline;
  static constexpr double kSupport = 2.0;  // kappa: W = 0 for r >= kappa h

  /// Normalisation sigma_D / h^D.
  static constexpr double cubic_sigma() {
    if constexpr (D == 1) return 2.0 / 3.0;
    else if constexpr (D == 2) return 10.0 / (7.0 * std::numbers::pi);
    else return 1.0 / std::numbers::pi;
  }
  /// Wendland C2 with support radius H = 2h, q = r / H: D=1: (1-q)^3 (1+3q), D=2,3: (1-q)^4 (1+4q).
  static constexpr double wendland_sigma() {  // per H^D
    if constexpr (D == 1) return 5.0 / 4.0;
    else if constexpr (D == 2) return 7.0 / std::numbers::pi;
    else return 21.0 / (2.0 * std::numbers::pi);
  }
  static constexpr double inv_pow(double h) {
    if constexpr (D == 1) return 1.0 / h;
    else if constexpr (D == 2) return 1.0 / (h * h);
    else return 1.0 / (h * h * h);
  }

  /// Unnormalised shape w(r/h) (W = sigma_D / h^D w): ratios W(r)/W(r0) at one h need only this.
  double shape(double q) const {
    if (type == KernelType::CubicSpline) return cubic_shape(q);
    const double u = 0.5 * q;
    if (u >= 1.0) return 0.0;
    const double t = 1.0 - u;
    if constexpr (D == 1) return t * t * t * (1.0 + 3.0 * u);
    else return t * t * t * t * (1.0 + 4.0 * u);
  }

  /// shape(q) of the cubic spline, its branches as selects so that loops over several pairs
  /// vectorise it.
  static double cubic_shape(double q) {
    const double inner = 1.0 - 1.5 * q * q + 0.75 * q * q * q;
    const double t = 2.0 - q;
    const double outer = 0.25 * t * t * t;
    return q < 1.0 ? inner : (q < 2.0 ? outer : 0.0);
  }

  /// W(r, h), 1/m^D.
  double value(double r, double h) const {
    if (type == KernelType::CubicSpline) {
      const double q = r / h;
      const double s = cubic_sigma() * inv_pow(h);
      if (q < 1.0) return s * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
      if (q < 2.0) { const double t = 2.0 - q; return s * 0.25 * t * t * t; }
      return 0.0;
    }
    const double H = 2.0 * h, q = r / H;
    if (q >= 1.0) return 0.0;
    const double s = wendland_sigma() * inv_pow(H), t = 1.0 - q;
    if constexpr (D == 1) return s * t * t * t * (1.0 + 3.0 * q);
    else return s * t * t * t * t * (1.0 + 4.0 * q);
  }

  /// grad_over_r with the inverse smoothing length given (the SPH loops' hot path: no division
  /// in the cubic branch's inner part).
  double grad_over_r_hinv(double r, double hinv) const {
    if (type == KernelType::CubicSpline) return cubic_grad_over_r_hinv(r, hinv);
    return grad_over_r(r, 1.0 / hinv);
  }

  /// The cubic spline's grad_over_r_hinv, its branches as selects so that loops over several
  /// pairs vectorise it (the division is made for every q, by 1 where its value is not taken).
  /// 0 for q >= 2 and for a NaN r, as the branches gave.
  static double cubic_grad_over_r_hinv(double r, double hinv) {
    const double q = r * hinv;
    const double h2 = hinv * hinv;
    double s = cubic_sigma() * h2;
    if constexpr (D == 1) s *= hinv;
    else if constexpr (D == 2) s *= h2;
    else s *= h2 * hinv;
    const double inner = s * (-3.0 + 2.25 * q);
    const double t = 2.0 - q;
    const double outer = -s * 0.75 * t * t / (q > 0.0 ? q : 1.0);
    return q >= 2.0 ? 0.0 : (q < 1.0 ? inner : (q > 0.0 ? outer : 0.0));
  }

  /// f[k] = grad_over_r_hinv(sqrt(r2[k]), 2 / sup[k]) for k < n, written over f in place of r2
  /// (sup = h_i + h_j, m), vectorised for the cubic spline (the square root and the two
  /// divisions are the cost of a pair in the rates loop).
  void grad_over_r_support(double* r2_f, const double* sup, unsigned n) const {
    if (type != KernelType::CubicSpline) {
      for (unsigned k = 0; k < n; ++k) r2_f[k] = grad_over_r_hinv(std::sqrt(r2_f[k]), 2.0 / sup[k]);
      return;
    }
#pragma omp simd
    for (unsigned k = 0; k < n; ++k) r2_f[k] = cubic_grad_over_r_hinv(std::sqrt(r2_f[k]), 2.0 / sup[k]);
  }

  /// (dW/dr) / r, 1/m^(D+2); multiply by x_i - x_j for grad_i W_ij. Finite at r = 0.
  double grad_over_r(double r, double h) const {
    if (type == KernelType::CubicSpline) {
      const double q = r / h;
      const double s = cubic_sigma() * inv_pow(h) / (h * h);
      if (q < 1.0) return s * (-3.0 + 2.25 * q);
      if (q < 2.0) { const double t = 2.0 - q; return q > 0.0 ? -s * 0.75 * t * t / q : 0.0; }
      return 0.0;
    }
    const double H = 2.0 * h, q = r / H;
    if (q >= 1.0) return 0.0;
    const double s = wendland_sigma() * inv_pow(H) / (H * H), t = 1.0 - q;
    if constexpr (D == 1) return s * (-12.0) * t * t;  // d/dq[(1-q)^3(1+3q)] = -12 q (1-q)^2
    else return s * (-20.0) * t * t * t;                // d/dq[(1-q)^4(1+4q)] = -20 q (1-q)^3
  }
};

}  // namespace bastion
