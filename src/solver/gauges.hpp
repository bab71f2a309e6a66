#pragma once
// Gauges: fixed points where SPH fields are interpolated (Shepard-normalised kernel sums) and
// recorded as time histories. Candidate particles are refreshed when the neighbour list is
// rebuilt, so a sample costs O(neighbours), not O(N).
#include <array>
#include <string>
#include <vector>

#include "sph/sph_system.hpp"

namespace bastion {

/// Quantities recorded by a gauge, in this order (units in gauge_quantity_units()).
const std::vector<std::string>& gauge_quantities();
const std::vector<std::string>& gauge_quantity_units();

template <int D>
class Gauge {
 public:
  Gauge(std::string name, Vec<D> position) : name_(std::move(name)), x_(position) {}
  const std::string& name() const { return name_; }
  const Vec<D>& position() const { return x_; }
  /// Values of gauge_quantities() at the gauge: density, pressure, vx, vy, vz, speed,
  /// internal energy, sxx..szx (total stress), effective plastic strain, damage.
  /// All zero (and covered = false) when no particle's kernel reaches the gauge.
  std::vector<double> sample(const SphSystem<D>& sph);
  bool covered() const { return covered_; }
  /// Checkpoint state: the candidate particles and the neighbour build they were found at.
  void visit_state(StateVisitor& v) {
    v.section("gauge " + name_);
    v.array("candidates", candidates_);
    v.value("seen_builds", seen_builds_);
    v.value("covered", covered_);
  }

 private:
  void refresh(const SphSystem<D>& sph);
  std::string name_;
  Vec<D> x_;
  std::vector<uint32_t> candidates_;  // particle indices near the gauge
  size_t seen_builds_ = static_cast<size_t>(-1);
  bool covered_ = false;
};

}  // namespace bastion
