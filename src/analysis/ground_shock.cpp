#include "analysis/ground_shock.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "analysis/engineering_formulas.hpp"

namespace bastion {

GroundShockFit fit_ground_shock(const std::vector<GroundShockPoint>& points, double charge_mass, double manual_n,
                                bool planar) {
  if (points.size() < 2)
    throw std::invalid_argument(fmt::format("{} gauge(s): a slope needs at least two", points.size()));
  if (!(charge_mass > 0.0)) throw std::invalid_argument(fmt::format("charge mass {} kg: expected > 0", charge_mass));
  // Least squares of y = ln v against x = ln R: y = ln A - n x.
  double sx = 0.0, sy = 0.0;
  for (const auto& p : points) {
    if (!(p.range > 0.0)) throw std::invalid_argument(fmt::format("gauge {} is at the charge centre (range 0)", p.gauge));
    if (!(p.peak_velocity > 0.0))
      throw std::invalid_argument(fmt::format("gauge {} saw no motion (peak velocity {} m/s)", p.gauge, p.peak_velocity));
    sx += std::log(p.range);
    sy += std::log(p.peak_velocity);
  }
  const double k = static_cast<double>(points.size());
  const double mx = sx / k, my = sy / k;
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (const auto& p : points) {
    const double dx = std::log(p.range) - mx, dy = std::log(p.peak_velocity) - my;
    sxx += dx * dx;
    sxy += dx * dy;
    syy += dy * dy;
  }
  if (!(sxx > 1e-12)) throw std::invalid_argument("every gauge is at the same range from the charge: no slope");
  GroundShockFit f;
  f.points = points.size();
  const double slope = sxy / sxx;
  f.n = -slope;
  f.amplitude = std::exp(my - slope * mx);
  f.scaled_amplitude = f.amplitude * std::pow(charge_mass, -f.n / 3.0);  // v at R = W^(1/3)
  f.r2 = syy > 0.0 ? (sxy * sxy) / (sxx * syy) : 1.0;
  if (manual_n > 0.0 && !planar) {
    f.manual_n = manual_n;
    double log_ratio = 0.0;
    for (const auto& p : points) {
      const double v0 = tm5855_peak_velocity(p.range, charge_mass, 1.0, manual_n);
      f.manual_velocity.push_back(v0);
      log_ratio += std::log(p.peak_velocity / v0);
    }
    f.apparent_coupling = std::exp(log_ratio / k);
  }
  return f;
}

}  // namespace bastion
