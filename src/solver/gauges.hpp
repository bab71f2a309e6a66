#pragma once
// SPH gauges, recorded as time histories:
//   fixed (follow = false, the default): a point in space where the SPH fields are interpolated
//     (Shepard-normalised kernel sums); candidate particles are refreshed when the neighbour
//     list is rebuilt, so a sample costs O(neighbours), not O(N);
//   material (follow = true): the particle nearest the point at the start, followed by its id.
// Displacement is x - x0 of the particles (interpolated at a fixed gauge), so the gauge needs
// the initial positions by particle id (InitialPositions, taken before the first step).
// attach() rejects a gauge no particle's kernel reaches: a gauge outside the model would
// otherwise record zeros.
#include <array>
#include <string>
#include <vector>

#include "sph/sph_system.hpp"

namespace bastion {

/// Quantities recorded by a gauge, in this order (units in gauge_quantity_units()).
const std::vector<std::string>& gauge_quantities();
const std::vector<std::string>& gauge_quantity_units();

/// Initial particle positions by particle id (ids are dense from the model builder).
template <int D>
std::vector<Vec<D>> initial_positions(const Particles<D>& p);

template <int D>
class Gauge {
 public:
  Gauge(std::string name, Vec<D> position, bool follow = false)
      : name_(std::move(name)), x_(position), follow_(follow) {}
  const std::string& name() const { return name_; }
  /// The fixed point, or for a material gauge the followed particle's position at the start.
  const Vec<D>& position() const { return x_; }
  bool follows() const { return follow_; }
  /// Particle id a material gauge follows.
  uint32_t particle_id() const { return id_; }
  /// Check the gauge lies inside the particles (some kernel reaches it) and, for a material
  /// gauge, pick its particle. Throws std::invalid_argument with the reason otherwise.
  void attach(const Particles<D>& p, double kernel_support);
  /// Values of gauge_quantities() at the gauge: density, pressure, vx, vy, vz, speed,
  /// internal energy, sxx..szx (total stress), effective plastic strain, damage, ux, uy, uz.
  /// All zero (and covered = false) when no particle's kernel reaches the gauge (or the
  /// followed particle eroded).
  std::vector<double> sample(const SphSystem<D>& sph, const std::vector<Vec<D>>& x0_by_id);
  /// The same without initial positions: the displacement columns read zero.
  std::vector<double> sample(const SphSystem<D>& sph) { return sample(sph, {}); }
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
  bool follow_ = false;
  uint32_t id_ = 0;
  size_t index_ = 0;  // cached index of particle id_ (particles are reordered)
  std::vector<uint32_t> candidates_;  // particle indices near the gauge
  size_t seen_builds_ = static_cast<size_t>(-1);
  bool covered_ = false;
};

}  // namespace bastion
