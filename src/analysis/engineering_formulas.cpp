#include "analysis/engineering_formulas.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace bastion {

ForrestalResult forrestal_penetration(const ForrestalInput& in) {
  if (!(in.mass > 0.0) || !(in.diameter > 0.0) || !(in.crh >= 0.5) || !(in.velocity >= 0.0) || !(in.fc > 0.0) ||
      !(in.density > 0.0))
    throw std::invalid_argument("Forrestal: expected positive mass, diameter, fc, density and CRH >= 0.5");
  constexpr double pi = std::numbers::pi;
  ForrestalResult r;
  const double a = 0.5 * in.diameter, psi = in.crh;
  r.n_star = (8.0 * psi - 1.0) / (24.0 * psi * psi);
  r.s = in.s > 0.0 ? in.s : 82.6 * std::pow(in.fc * 1e-6, -0.544);
  const double sfc = r.s * in.fc;
  const double a3 = 4.0 * pi * a * a * a;
  const double v1sq = (in.mass * in.velocity * in.velocity - a3 * sfc) / (in.mass + a3 * r.n_star * in.density);
  if (v1sq <= 0.0) {
    r.in_crater = true;
    const double c = pi * a * sfc / 4.0;
    r.depth = in.velocity * std::sqrt(in.mass / c);
    return r;
  }
  r.v1 = std::sqrt(v1sq);
  r.depth = in.mass / (2.0 * pi * a * a * in.density * r.n_star) * std::log1p(r.n_star * in.density * v1sq / sfc) + 4.0 * a;
  return r;
}

double tm5855_peak_velocity(double range_m, double tnt_kg, double f, double n) {
  if (!(range_m > 0.0) || !(tnt_kg > 0.0)) throw std::invalid_argument("TM 5-855-1: expected positive range and mass");
  constexpr double ft = 0.3048, lb = 0.45359237;
  const double scaled = (range_m / ft) / std::cbrt(tnt_kg / lb);  // ft/lb^(1/3)
  return f * 160.0 * std::pow(scaled, -n) * ft;
}

}  // namespace bastion
