#pragma once
// Body: something with integrable state (SPH particle system, FE mesh, rigid body). The time
// loop (solver/simulation.hpp) calls these stages in a fixed order; each body owns its own
// internal physics. Forces between bodies live in Interaction objects (solver/interaction.hpp).
#include <cstddef>
#include <limits>
#include <string>

#include "core/vec.hpp"
#include "solver/step_report.hpp"
#include "solver/state_visitor.hpp"

namespace bastion {

/// Where the stable time step comes from (for glstat.csv and error messages). `index` is the
/// body's own number of the controlling point (particle or element), so that the time-step floor
/// can erode it (Body::erode_point); npos when the limit is not one erodible point.
struct StepLimit {
  static constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();
  double dt = std::numeric_limits<double>::infinity();  // s
  std::string what;                                      // e.g. "particle 1234 (body charge)"
  std::size_t index = npos;
  int body = -1;  // set by Simulation: position in Simulation::bodies(), -1 = an interaction
  void consider(double candidate, const std::string& who, std::size_t point = npos) {
    if (candidate < dt) { dt = candidate; what = who; index = point; }
  }
  template <class F>  // lazy label: only formatted when it wins
  void consider_lazy(double candidate, F&& who, std::size_t point = npos) {
    if (candidate < dt) { dt = candidate; what = who(); index = point; }
  }
};

struct EnergyReport {
  double kinetic = 0.0;    // J (J/m in planar 2D, J/m^2 in 1D)
  double internal = 0.0;   // J
  double hourglass = 0.0;  // J
  double eroded = 0.0;     // J (kinetic + internal of eroded points)
  double external_work = 0.0;  // J done on the system by boundaries, contact penalties count here
  double contact = 0.0;    // J stored in contact/penalty springs
  double total() const { return kinetic + internal + hourglass + eroded + contact; }
  EnergyReport& operator+=(const EnergyReport& o) {
    kinetic += o.kinetic; internal += o.internal; hourglass += o.hourglass; eroded += o.eroded;
    external_work += o.external_work; contact += o.contact;
    return *this;
  }
};

template <int D>
class Body {
 public:
  virtual ~Body() = default;
  virtual std::string name() const = 0;
  /// v += dt a (half kicks of the leapfrog call this with dt/2).
  virtual void kick(double dt) = 0;
  /// x += dt v.
  virtual void drift(double dt) = 0;
  /// After the drift: neighbour lists, ghosts, h.
  virtual void prepare(double time) {}
  /// Strain rates from the current velocities (SPH: density rate and velocity gradient).
  virtual void rates(double dt) {}
  /// Material update of every point (the one material-point update).
  virtual void update_materials(double dt, double time) {}
  /// Zero and accumulate internal forces (accelerations).
  virtual void internal_forces(double time) = 0;
  /// rates, update_materials and internal_forces at once, for a body that does better in one
  /// pass over its points than in three (FeBody: element by element, in cache); the same
  /// results. False, doing nothing, for a body that works in the three stages (the default).
  virtual bool advance_points(double /*dt*/, double /*time*/) { return false; }
  /// Convert accumulated forces to accelerations when the body stores forces; integrate rates.
  virtual void finish_forces(double dt) {}
  virtual void stable_dt(StepLimit& limit) const = 0;
  /// Its parts' smallest steps (SPH bodies, FE parts) as the stable_dt just called found them,
  /// for the run's time-step report (solver/step_report.hpp); `own` is what that call gave.
  /// A body of one part reports itself. Every rank calls it and gets the whole model's values.
  virtual void part_steps(const StepLimit& own, std::vector<PartStep>& out) const {
    out.push_back(PartStep{name(), own.dt});
  }
  virtual EnergyReport energy() const = 0;
  virtual Vec<D> momentum() const = 0;
  /// The fastest point (particle, node) with its speed in m/s, for the message of a run that
  /// goes unstable (the energy check); "" and 0 for a body without points. Every rank calls it.
  virtual std::string fastest(double& speed) const {
    speed = 0.0;
    return "";
  }
  /// Throws NumericalError naming the point when the state is not finite or physical.
  virtual void check_state(double time) const {}
  /// Name every state array a restart needs (solver/state_visitor.hpp); loads when v.loading().
  /// Called at a step boundary (after Simulation::step() or initialize()).
  virtual void visit_state(StateVisitor& v) = 0;
  /// Takes point `index` (as set in StepLimit::index by stable_dt) out of the calculation, its
  /// kinetic and internal energy then booked as eroded; false when this body cannot do that.
  /// Used by the time-step floor's "erode" action (solver/simulation.hpp).
  virtual bool erode_point(std::size_t index, double time) { return false; }
  /// The time-step floor's erosion of the point that set `limit` (Simulation::compute_dt): true
  /// when it is eroded. Collective for a body split among ranks: every rank gets the answer,
  /// though only the rank holding the point may know its index (the others see npos).
  virtual bool erode_limit(const StepLimit& limit, double time) {
    return limit.index != StepLimit::npos && erode_point(limit.index, time);
  }
};

}  // namespace bastion
