#pragma once
// Pressure on FE faces following a time curve (Interaction). Compression positive: the load
// pushes against the outward normal. Consistent nodal forces on the current geometry,
// F_i = -p(t) S_i with S_i = int N_i n dA (boundary/face_loads.hpp): planar 2D edges (per
// metre), axisymmetric 2D edges with the r weighting (per radian, fem/fe_body.hpp convention:
// an edge carries p L r per radian, i.e. 2 pi r p L for the whole ring), 3D quads (2 x 2 Gauss)
// and triangles. The work of the load, accumulated as in boundary/nodal_work.hpp, goes to
// EnergyReport::external_work (whole-body units: times 2 pi axisymmetric), so the energy balance
// of a pressure-loaded body closes.
//
// Scenario:
//   { type = "pressure", part = "slab", faces = "ymax",
//     curve = [[0.0, 0.0], [1e-4, 2e6], [5e-4, 0.0]], scale = 1.0 }   Pa; or value = p
#include <string>
#include <vector>

#include "boundary/face_loads.hpp"
#include "boundary/nodal_work.hpp"
#include "boundary/time_curve.hpp"
#include "fem/fe_nodes.hpp"
#include "solver/interaction.hpp"

namespace bastion {

template <int D>
class PressureBoundary final : public Interaction<D> {
 public:
  PressureBoundary(std::string name, FeNodes<D>& nodes, std::vector<std::vector<int>> faces, TimeCurve curve,
                   bool axisymmetric = false, double ring = 1.0);
  std::string name() const override { return name_; }
  void forces(Simulation<D>& sim, double time) override;
  void end_step(Simulation<D>& sim, double dt) override;
  void visit_state(StateVisitor& v) override;  // boundary_state.cpp
  EnergyReport energy() const override;
  /// Nodes and the forces applied at the last forces() call (same order).
  const std::vector<int>& node_ids() const { return idx_.nodes; }
  const std::vector<Vec<D>>& last_forces() const { return f_; }

 private:
  std::string name_;
  FeNodes<D>* n_;
  std::vector<std::vector<int>> faces_;
  FaceIndex idx_;
  TimeCurve curve_;
  bool axi_;
  double ring_;
  NodalWork<D> work_;
  std::vector<Vec<D>> s_, f_;
};

}  // namespace bastion
