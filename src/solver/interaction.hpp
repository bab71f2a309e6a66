#pragma once
// Interaction: adds forces (or constraints) between or onto bodies and reports the largest
// stable time step it allows. SPH-FE ties, contact, boundaries and gravity are interactions,
// so a new one never edits the time loop.
#include <string>

#include "solver/body.hpp"

namespace bastion {

template <int D>
class Simulation;

template <int D>
class Interaction {
 public:
  virtual ~Interaction() = default;
  virtual std::string name() const = 0;
  /// Once, after all bodies exist (bind particles to faces, find surfaces).
  virtual void setup(Simulation<D>& sim) {}
  /// After the bodies' prepare() (positions are at the new time).
  virtual void prepare(Simulation<D>& sim, double time) {}
  /// Add forces/accelerations, after the bodies' internal forces.
  virtual void forces(Simulation<D>& sim, double time) {}
  /// Enforce kinematic constraints on accelerations (fixed nodes, tied particles).
  virtual void constrain(Simulation<D>& sim, double time) {}
  virtual void stable_dt(const Simulation<D>& sim, StepLimit& limit) const {}
  /// Energy this interaction stores or has put in (contact springs, boundary work).
  virtual EnergyReport energy() const { return {}; }
  /// Called after each full step with the step size (to accumulate boundary work).
  virtual void end_step(Simulation<D>& sim, double dt) {}
  /// Name the state that changes after setup() (accumulated work, recorded forces, bindings
  /// that follow particle re-sorts); solver/state_visitor.hpp. Called after setup().
  virtual void visit_state(StateVisitor& v) = 0;
};

}  // namespace bastion
