#pragma once
// Prescribed velocity of FE nodes along one axis, following a time curve (Interaction).
//
// In constrain() at time t (end of the step of size dt) the component k of every node of the
// set gets a_k = f'(t) (the curve's slope on the segment that starts at t) and
// v_k = f(t) - dt/2 f'(t), so that the closing half kick leaves v_k = f(t) exactly and the next
// opening half kick gives v_k = f(t + dt'/2): positions then follow the integral of f exactly
// on each linear piece of the curve. The constraint does work: its force R = m a_k - f_k in
// the two half kicks (dt/4 R (v + v') as in boundary/nodal_work.hpp) plus the kinetic energy of
// the velocity reset 1/2 m (v_set^2 - v_{n+1/2}^2) (non-zero where dt changes or the curve
// has a kink), accumulated into EnergyReport::external_work.
//
// Scenario:
//   { type = "velocity", part = "plate", nodes = "ymax", axis = "y",
//     curve = [[0.0, 0.0], [1e-4, -50.0], [1e-3, -50.0]], scale = 1.0 }   m/s; or value = v
#include <string>
#include <vector>

#include "boundary/time_curve.hpp"
#include "fem/fe_nodes.hpp"
#include "solver/interaction.hpp"

namespace bastion {

template <int D>
class PrescribedVelocity final : public Interaction<D> {
 public:
  /// ring: factor from the nodes' units to whole-body energy (2 pi axisymmetric, else 1).
  PrescribedVelocity(std::string name, FeNodes<D>& nodes, std::vector<int> ids, int axis, TimeCurve curve,
                     double ring = 1.0);
  std::string name() const override { return name_; }
  void setup(Simulation<D>& sim) override;
  void constrain(Simulation<D>& sim, double time) override;
  void end_step(Simulation<D>& sim, double dt) override;
  void visit_state(StateVisitor& v) override;  // boundary_state.cpp
  EnergyReport energy() const override;
  const TimeCurve& curve() const { return curve_; }

 private:
  std::string name_;
  FeNodes<D>* n_;
  int axis_;
  TimeCurve curve_;
  double ring_;
  std::vector<int> ids_;
  // per node, the constrained component only
  std::vector<double> r_prev_, r_cur_, v_prev_, v_half_, v_set_;
  double jump_ = 0.0;  // kinetic energy of this step's velocity reset
  double work_ = 0.0;
  bool first_ = true, stepped_ = false;
};

}  // namespace bastion
