#pragma once
// Gravity (an Interaction) and the geostatic initial stress of buried cases.
//
// Gravity adds g to the acceleration of every SPH particle and m g to the force of every FE
// node (before the FE a = f / m) and every rigid body's node, after the internal forces. Its work, W = sum_i m_i g . (x_i -
// x_i(0)), is reported as external work, so the energy balance E - E0 - W stays closed.
//
// Geostatic stress (a body at rest under gravity, lateral strain prevented): at depth
// d = surface - x . u below the ground level (u = -g/|g|, "up"),
//     sigma_v = -int_0^d rho g dz,     sigma_h = K0 sigma_v    (tension positive)
// in the vertical and in both horizontal directions (also the out-of-plane / hoop one in 2D),
// i.e. pressure p = -(1 + 2 K0) sigma_v / 3 and deviator s = sigma + p I. K0 is the earth
// pressure coefficient at rest (Jaky 1944: K0 = 1 - sin(phi), about 0.5 for phi = 30 deg).
// The density follows from the EOS: rho(d) solves p_EOS(rho, e) = p(d) (bisection), so the
// material starts on its own pressure-density curve, and the particle masses are rho times
// the lattice volume; sigma_v integrates that rho (midpoint rule, 400 steps over the depth
// of the body), so the column's weight and its stress match. A hydrodynamic material (no
// strength) carries no deviator and needs K0 = 1.
//
// FE parts take the same state at their element centres; their element masses become rho(d)
// times the mesh volume (the mesh is drawn in the compressed state) and the node masses are
// re-lumped, so the weight the nodes carry is the weight the stress holds up. A transmitting
// boundary on such a part holds the initial stress and the weight of its face nodes
// (boundary/transmitting.hpp), so the whole model starts in equilibrium.
//
// Scenario:
//   [gravity]
//   acceleration = [0, -9.81]                 m/s2 (dimension components)
//   [[bodies]] or [[parts]]
//   geostatic = { surface = 10.0, k0 = 0.5 }  surface: ground level (m, along u); k0 [0.5]
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/params.hpp"
#include "core/tensor.hpp"
#include "core/vec.hpp"
#include "solver/interaction.hpp"
#include "solver/simulation.hpp"

namespace bastion {

template <int D>
class Gravity final : public Interaction<D> {
 public:
  explicit Gravity(Vec<D> g) : g_(g) {}
  std::string name() const override { return "gravity"; }
  void setup(Simulation<D>& sim) override;
  void forces(Simulation<D>& sim, double time) override;
  void end_step(Simulation<D>& sim, double dt) override;
  void visit_state(StateVisitor& v) override;  // boundary_state.cpp
  EnergyReport energy() const override {
    EnergyReport e;
    e.external_work = work_;
    return e;
  }
  const Vec<D>& acceleration() const { return g_; }
  /// Work done by gravity since the start, J (per unit length / area below 3D).
  double work() const { return work_; }

 private:
  double current_work(const Simulation<D>& sim) const;
  Vec<D> g_;
  std::vector<Vec<D>> x0_;  // SPH positions at the start, by particle id
  double work_ = 0.0;
};

/// Vertical stress magnitude |sigma_v| (Pa) and density (kg/m3) against depth, for one
/// material, K0 and specific internal energy e; built by integrating d|sigma_v|/dz = rho g.
class GeostaticProfile {
 public:
  /// pressure_density(p) must return the density at which the EOS gives pressure p (Pa).
  GeostaticProfile(double g, double k0, double max_depth, const std::function<double(double)>& pressure_density);
  /// |sigma_v| at depth d (m, clamped to [0, max_depth]).
  double vertical(double d) const;

 private:
  double dz_ = 0.0;
  std::vector<double> s_;  // |sigma_v| at k dz
};

/// Geostatic state of one material point.
struct GeostaticPoint {
  double rho = 0.0;  // kg/m3
  double p = 0.0;    // Pa, compression positive
  Sym3 s;            // deviator, Pa
};

template <int D>
class FeBody;

/// [gravity] acceleration, if the table is there.
template <int D>
std::optional<Vec<D>> read_gravity(const Params& root);

/// Geostatic stress and density of the particles of SPH body `body` (already in sim.sph->p)
/// from its `geostatic` table; g from [gravity]. Errors name the body and the key.
template <int D>
void apply_geostatic(const Params& geo, Simulation<D>& sim, uint16_t body, const std::string& owner, const Vec<D>& g);

/// The same for the solid elements of FE part `part`: density, stress and masses.
template <int D>
void apply_geostatic_fe(const Params& geo, FeBody<D>& fe, int part, const Vec<D>& g);

/// From the scenario: [gravity] (adds the interaction), every [[bodies]] and [[parts]] `geostatic` table
/// (body_tables in body order). A geostatic table without [gravity] is an InputError.
template <int D>
void add_gravity(const Params& root, Simulation<D>& sim, const std::vector<std::shared_ptr<Params>>& body_tables,
                 const std::vector<std::string>& body_names);

}  // namespace bastion
