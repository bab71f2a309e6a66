#pragma once
// Rigid bodies in a run's reports (LS-DYNA's rbdout, in CSV): one rigid_<name>.csv per rigid
// body with the centre's position, velocity and acceleration, the summed contact force, and in
// 3D the angular velocity, at every history time; one line per body for `bastion check` and the
// listing; and the `rigid_bodies` entries of summary.json (mass, inertia, start and end motion,
// largest deceleration).
// Units: m, m/s, m/s2, N (N/m planar 2D, N per radian axisymmetric: the nodes' units), kg
// (kg/m planar 2D, whole ring axisymmetric), kg m2, rad/s.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "fem/rigid_body.hpp"
#include "io/csv_writer.hpp"
#include "solver/simulation.hpp"

namespace bastion {

/// The rigid bodies among sim.other_bodies, in order.
template <int D>
std::vector<const RigidBody<D>*> rigid_bodies_of(const Simulation<D>& sim);

/// One line per rigid body: name, mass, principal moments, centre, velocity (for check/listing).
template <int D>
std::vector<std::string> describe_rigid_bodies(const Simulation<D>& sim);

template <int D>
class RigidHistory {
 public:
  /// Opens DIR/rigid_<name>.csv for every rigid body of `sim` (none: writes nothing).
  /// resume (restart): opens nothing; visit_state() continues the files of a checkpoint.
  RigidHistory(const std::string& dir, const Simulation<D>& sim, bool resume = false);
  /// Checkpoint state (solver/state_visitor.hpp): the tracks and each file's length and rows;
  /// loading cuts the files back to those lengths and appends (rigid_history_state.cpp).
  void visit_state(StateVisitor& v);
  /// One row per rigid body at sim.time; tracks the largest deceleration along the motion.
  void write_row();
  /// summary.json's "rigid_bodies" array.
  nlohmann::json summary() const;

 private:
  struct Track {
    const RigidBody<D>* body;
    Vec<D> x0, v0;          // centre and velocity at the first row
    double peak_decel = 0;  // largest -a . v0/|v0| (m/s2), 0 without initial motion
    double peak_time = 0;   // s
  };
  const Simulation<D>& sim_;
  std::vector<Track> tracks_;
  std::vector<io::CsvWriter> csv_;
  std::vector<std::string> paths_;
  std::vector<size_t> columns_;
  bool started_ = false;
};

}  // namespace bastion
