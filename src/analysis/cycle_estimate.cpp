#include "analysis/cycle_estimate.hpp"

#include <algorithm>
#include <cmath>

namespace bastion {

namespace {
constexpr double kInteractionShare = 0.5;  // an interaction's mean dt at least this share of the solids' step
}  // namespace

CycleEstimate extrapolate_cycles(const std::vector<double>& times, const std::vector<double>& dts, double end_time,
                                 bool interaction_limited, double dt_ceiling) {
  CycleEstimate e;
  const size_t n = std::min(times.size(), dts.size());
  if (n == 0) return e;
  const double t1 = times[n - 1];
  double dt1 = dts[n - 1];
  e.cycles = static_cast<double>(n);
  if (t1 >= end_time || dt1 <= 0.0) return e;
  // Least squares of ln dt on ln t over the samples of the probe's second half, from its
  // smallest dt on: a step that fell and then grows (a detonation's, then its products'
  // expansion) is extrapolated with the growth (seed001/explosion-case-b).
  // The samples are in time order, so every one from k_min on is in the second half.
  size_t k_min = n - 1;
  for (size_t k = 0; k < n; ++k)
    if (times[k] >= 0.5 * t1 && dts[k] < dts[k_min]) k_min = k;
  double sx = 0, sy = 0, sxx = 0, sxy = 0, t_first = 0.0;
  int m = 0;
  for (size_t k = k_min; k < n; ++k) {
    if (times[k] <= 0.0) continue;
    if (t_first == 0.0) t_first = times[k];
    if (dts[k] <= 0.0) continue;
    const double x = std::log(times[k]), y = std::log(dts[k]);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
    ++m;
  }
  if (t_first == 0.0) t_first = t1;
  const double var = m * sxx - sx * sx;
  if (m >= 4 && t1 / t_first > 1.3 && var > 0.0) {
    e.exponent = std::clamp((m * sxy - sx * sy) / var, 0.0, 0.75);
    e.fitted = true;
  }
  if (interaction_limited) {  // the second half's mean step: its time over its cycles
    size_t first = n - 1;
    while (first > 0 && times[first - 1] >= 0.5 * t1) --first;
    const double t0 = first > 0 ? times[first - 1] : 0.0;
    dt1 = (t1 - t0) / static_cast<double>(n - first);
    // ... but not below half the solids' step: a penetrator's contact sets dt only while it
    // presses on a particle (seed001/dam-head, the run's mean dt over the solids' step at the
    // probe's end: 0.53, 0.56, 0.63 at 0.15, 0.3, 0.6 m), and a coarse probe can end in the
    // deepest dip (0.6 m: the probe's late mean was a third of the run's).
    if (std::isfinite(dt_ceiling)) dt1 = std::max(dt1, kInteractionShare * dt_ceiling);
    e.exponent = 0.0;
    e.fitted = false;
    e.held_min = true;
  }
  // cycles from t1 to end_time with dt = dt1 (t/t1)^p: (t1/dt1) int_1^X x^-p dx, X = end_time/t1.
  // With a ceiling, dt grows only to it (at X_c = (ceiling / dt1)^(1/p)) and is held there.
  const double p = e.exponent;
  double X = end_time / t1, held = 0.0;
  const double cap = std::max(dt_ceiling, dt1);  // a ceiling at or below dt1: no growth
  if (p > 0.0 && std::isfinite(cap)) {
    const double Xc = std::pow(cap / dt1, 1.0 / p);
    if (Xc < X) {
      held = (X - Xc) * dt1 / cap;  // in units of t1 / dt1
      X = Xc;
      e.capped = true;
    }
  }
  const double rest = std::abs(p - 1.0) < 1e-9 ? std::log(X) : (std::pow(X, 1.0 - p) - 1.0) / (1.0 - p);
  e.cycles += t1 / dt1 * (rest + held);
  return e;
}

}  // namespace bastion
