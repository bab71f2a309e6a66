#pragma once
// Steps a built 3D model to its end time, tracking one SPH gauge's vertical velocity: the
// internal-explosion tests' target point (its peak and when it comes).
#include <cmath>

#include "model/build.hpp"
#include "sph/sph_system.hpp"

namespace bastion::test {

struct VerticalPeak {
  double vy = 0.0;    // m/s, signed (the largest magnitude)
  double time = 0.0;  // s
};

/// Runs `model` (already initialised) to run.end_time; gauge `g`'s largest |v_y|.
inline VerticalPeak run_tracking_vy(Model<3>& model, size_t g = 0) {
  auto& sim = *model.sim;
  VerticalPeak pk;
  while (sim.time < sim.run.end_time * (1.0 - 1e-12)) {
    sim.step();
    const double vy = model.gauges[g].sample(*sim.sph)[3];  // density, pressure, vx, vy, ...
    if (std::abs(vy) > std::abs(pk.vy)) { pk.vy = vy; pk.time = sim.time; }
  }
  return pk;
}

}  // namespace bastion::test
