#pragma once
// SPH-Lagrange contact potential (Interaction), seed 001 section 2.2, Eqs. 14-18: the nodes of
// an FE part or a rigid body act as "background particles" of the particles of one SPH body.
//
// Pair potential (particle i, node j within the kernel support 2 h_i):
//   E_ij = V_i V_j K (W(r_ij, h_i) / W(dp_i, h_i))^n                         (J; J/m planar 2D)
//   F_i  = -dE_ij/dx_i = -V_i V_j K n (W/W0)^(n-1) / W0 grad_i W(r_ij, h_i)   (N; N/m planar)
// with W0 = W(dp_i, h_i), dp_i = h_i / h_factor (the particle spacing). W decreases with r,
// so F_i points from the node to the particle (repulsive). The node gets -F_i (Eq. 18, a nodal
// external force into nodes.f) and the particle a_i += F_i / m_i (Eq. 17), so the total
// momentum is conserved to round-off.
// Units of K (left undefined by Eqs. 14-16): Pa / m^D (D = 2 planar, 3 solid), so that
// V_i V_j K / m is a force. Default: K = k rho0 c0^2 / (n V0), rho0 c0^2 the mean initial
// rho c^2 of the SPH body, V0 its mean particle volume, k = `stiffness_factor` [1].
// Constants chosen so the potential is conservative (energy closes): h_i = h0_i (the initial
// smoothing length), V_i = m_i / rho0 (rho0 the body's mean initial density), V_j = V0 (the
// node's tributary volume is not used: the nodes are taken as particles of the SPH spacing).
// Eroded particles (kEroded) take no part: they are out of the calculation.
// Pair search: a uniform cell grid (cell = largest 2 h0 of the body) over the Lagrange nodes,
// rebuilt each step, O(N). The potential is reported as EnergyReport::contact; the potential a
// particle had when it eroded is booked once as EnergyReport::eroded.
// Stable step: each particle (and FE node) in contact is a mass m on the springs of its pairs,
// k_ij = |d^2 E_ij/dr^2| + |dE_ij/dr| / r (radial and transverse), the larger of the values at
// r_ij and 0.8 r_ij; dt <= 2 cfl sqrt(m / sum_j k_ij), cfl = 0.3. Rigid-body nodes do not limit.
//
// Scenario:
//   [[contacts]]
//   sph_body = "block"        an SPH [[bodies]] name
//   body     = "cylinder"     a [[rigid_bodies]] name or an FE [[parts]] name
//   stiffness = 1.0e15        optional, K in Pa/m^D (default: k rho0 c0^2 / (n V0))
//   stiffness_factor = 1.0    optional, k of the default
//   exponent = 4              optional, n >= 2
//   smoothing = "average"      optional: W(r, h) with h = (h0_i + h_j) / 2, h_j = h_factor times
//                              node j's nearest-node distance: the node as a "background
//                              particle" with its own smoothing length (seed Eq. 14: "the
//                              average value of the smoothing length") [default]; or
//                              "particle": h = h0_i. With nodes at half the particle spacing the
//                              particles stand 0.86 spacings off the surface instead of 1.38
//                              (2D ogive at 600 m/s, offset 0), and the Forrestal depth grows
//                              accordingly.
//   offset = 0.5              optional, in particle spacings dp_i (0 to 2): the kernel is read at
//                              r + offset dp_i, as if each node stood that much behind the surface.
//                              The nodes lie on the body's surface, but in the potential they act
//                              as wall particles, and a wall particle stands half a spacing behind
//                              the wall. With 0 (Eqs. 14-18 as printed) the particles held off
//                              1.1 spacings under load, so their volumes ended 0.6 spacings short
//                              of the surface: a penetrator acted thicker by a gap that shrinks
//                              only with dp (the Forrestal depth followed it). With 0.5 they hold
//                              off 0.58 (docs/validation.md, "The contact's stand-off").
// 2D axisymmetric (x = r, y = z): the body must be a rigid body of revolution (it translates along
// the axis only); particle and node are rings, the pair energy is the 3D one summed round the
// node's circle (coupling/contact_ring.hpp), V0 is the mean planar particle area (dp^2) and K is
// in Pa/m^2; the whole-ring axial reaction goes to the node per radian (the rigid body's units).
// Not 1D.
#include <string>
#include <vector>

#include "core/error.hpp"
#include "fem/fe_nodes.hpp"
#include "solver/interaction.hpp"

namespace bastion {

template <int D>
class ContactPotential final : public Interaction<D> {
 public:
  struct Options {
    std::string sph_body;
    std::string body;               // rigid body or FE part
    double stiffness = -1.0;        // K, Pa/m^D; < 0: default
    double stiffness_factor = 1.0;  // k
    double exponent = 4.0;          // n
    bool average_smoothing = true;  // smoothing = "average" (false: "particle")
    double offset = 0.5;            // surface offset, in particle spacings (see above)
    SourceLoc where;
  };
  /// nodes: the node store of the Lagrange body; node_ids: the nodes of it that take part;
  /// node_mass_scale: false for rigid bodies (their node masses do not limit the step).
  ContactPotential(Options opt, FeNodes<D>& nodes, std::vector<int> node_ids, bool node_dt);
  std::string name() const override { return "contact " + opt_.sph_body + "-" + opt_.body; }
  void setup(Simulation<D>& sim) override;
  void forces(Simulation<D>& sim, double time) override;
  void stable_dt(const Simulation<D>& sim, StepLimit& limit) const override;
  EnergyReport energy() const override;
  void visit_state(StateVisitor& v) override;  // coupling_state.cpp

  double stiffness() const { return K_; }
  size_t pairs() const { return pairs_; }

 private:
  Options opt_;
  FeNodes<D>* nodes_;
  std::vector<int> ids_;
  bool node_dt_;
  uint16_t body_ = 0;
  double K_ = 0.0, rho0_ = 0.0, V0_ = 0.0, h_factor_ = 1.3, cell_ = 0.0, h0max_ = 0.0;
  double potential_ = 0.0;
  size_t pairs_ = 0;
  std::vector<double> kp_, kn_;       // summed pair stiffness per particle / per node (N/m per m planar)
  std::vector<double> hn_;            // per node of ids_: its smoothing length (average smoothing), m
  bool axisym_ = false;               // 2D axisymmetric: ring pairs (contact_ring.hpp)
  std::vector<double> wn_;            // axisymmetric, per node of ids_: its copies round the circle N_j
  double eroded_potential_ = 0.0;     // J: pair potential of particles when they eroded
  std::vector<uint8_t> booked_;       // by particle id: eroded and booked
  std::vector<int> head_, next_;      // cell grid
  struct PairRecord {                 // one particle-node pair of forces(), for the serial sums
    Vec<D> F;                         // force on the particle (the node gets -F)
    double pot, kij;
    int s;                            // index into ids_
  };
  std::vector<std::vector<PairRecord>> thread_pairs_;  // per thread, in its particle order
};

}  // namespace bastion
