#pragma once
// Transmitting (non-reflecting, impedance) boundary on FE faces, seed 000 section 2.6:
// "p = p_ref + I (u_n - u_ref), I = rho c" on the boundary, u_n the outward normal velocity;
// with the shear term of Lysmer & Kuhlemeyer (1969), the tractions are
//   t = -[p_ref + rho c_p (u_n - u_ref)] n - rho c_s u_t,   u_t = u - u_n n,
// which at normal incidence absorb a plane P wave (and at normal incidence an S wave) exactly
// in the continuum. They are applied as lumped nodal forces from each node's velocity and its
// share S_i = int N_i n dA of the faces (boundary/face_loads.hpp), with n_i = S_i / |S_i|:
//   F_i = F_ref,i - rho c_p (u_i.n_i - u_ref) |S_i| n_i - rho c_s |S_i| (u_i - (u_i.n_i) n_i).
// The dashpot part is implicit in the velocity at the end of the step, u_i = v_{n+1}: in
// constrain(), once every other force is in a_i, the closing half kick
// v_{n+1} = v_{n+1/2} + dt/2 (a_i + F_i / m_i) is solved for v_{n+1} along n_i and in the
// tangent plane (a scalar division each), and a_i gets F_i / m_i. An explicit dashpot (force
// from v_{n+1/2}) is unstable on a boundary node at the usual FE step (lagged damping needs
// omega dt < 2 (sqrt(1 + xi^2) - xi), about 1.0 here, while omega dt reaches 1.3 at
// CFL 0.9); the implicit one is stable for any dt and absorbs better.
// Reference state: by default p_ref is the initial stress on the face, taken as the nodal
// force that holds the initial state (F_ref,i = -f_i - m_i g at set-up, f_i the body's initial
// internal force on the face nodes, m_i g their weight under [gravity], else g = 0; zero for a
// stress-free start); `reference_pressure = p` replaces it by a uniform pressure (F_ref,i = -p S_i). u_ref = 0 unless given. The work of the boundary
// (energy carried out of the model, negative) accumulates into EnergyReport::external_work.
//
// Scenario:
//   { type = "transmitting", part = "soil", faces = "xmax" }
//   optional: density = rho, p_wave_speed = c_p, s_wave_speed = c_s (default: the part's
//   material at its reference state: c_p = the longitudinal sound speed, c_s = sqrt(G / rho)),
//   reference_pressure = p (Pa), reference_velocity = u_ref (m/s, outward)
#include <string>
#include <vector>

#include "boundary/face_loads.hpp"
#include "boundary/nodal_work.hpp"
#include "fem/fe_nodes.hpp"
#include "solver/interaction.hpp"

namespace bastion {

struct TransmittingOptions {
  double density = 0.0;       // kg/m3
  double p_wave_speed = 0.0;  // m/s
  double s_wave_speed = 0.0;  // m/s
  bool initial_reference = true;    // F_ref from the initial internal forces
  double reference_pressure = 0.0;  // Pa, when !initial_reference
  double reference_velocity = 0.0;  // m/s, outward
  bool axisymmetric = false;
  double ring = 1.0;          // 2 pi axisymmetric
};

template <int D>
class TransmittingBoundary final : public Interaction<D> {
 public:
  TransmittingBoundary(std::string name, FeNodes<D>& nodes, std::vector<std::vector<int>> faces,
                       TransmittingOptions opt);
  std::string name() const override { return name_; }
  void setup(Simulation<D>& sim) override;
  void forces(Simulation<D>& sim, double time) override;
  void constrain(Simulation<D>& sim, double time) override;
  void end_step(Simulation<D>& sim, double dt) override;
  void visit_state(StateVisitor& v) override;  // boundary_state.cpp
  EnergyReport energy() const override;
  const TransmittingOptions& options() const { return opt_; }
  const std::vector<int>& node_ids() const { return idx_.nodes; }

 private:
  std::string name_;
  FeNodes<D>* n_;
  std::vector<std::vector<int>> faces_;
  FaceIndex idx_;
  TransmittingOptions opt_;
  NodalWork<D> work_;
  std::vector<Vec<D>> s_, f_, f_ref_;
};

}  // namespace bastion
