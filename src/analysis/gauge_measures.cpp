#include "analysis/gauge_measures.hpp"

#include <algorithm>
#include <cmath>

namespace bastion {

void GaugeMeasures::add(const GaugeSample& s) {
  if (samples == 0) pressure0 = s.pressure;
  const double op = s.pressure - pressure0;
  if (samples > 0 && s.time > last_time)  // trapezoid of the positive overpressure
    impulse += 0.5 * (std::max(last_op_, 0.0) + std::max(op, 0.0)) * (s.time - last_time);
  speed.consider(norm(s.velocity), s.time);
  displacement.consider(norm(s.displacement), s.time);
  for (int k = 0; k < 3; ++k) {
    velocity_c[k].consider(s.velocity[k], s.time);
    displacement_c[k].consider(s.displacement[k], s.time);
  }
  if (s.has_stress) {
    has_stress = true;
    for (int k = 0; k < 6; ++k) stress[k].consider(s.stress[k], s.time);
    pressure.consider(s.pressure, s.time);
    if (!overpressure.seen || op > overpressure.value) overpressure.value = op, overpressure.time = s.time, overpressure.seen = true;
  }
  residual_displacement = s.displacement;
  last_op_ = op;
  last_time = s.time;
  ++samples;
}

}  // namespace bastion
