#pragma once
// Fixed degrees of freedom and symmetry planes of FE nodes (Interaction). In constrain() the
// chosen components of a and v are set to 0 on every node of the set, each step; the node's
// `fixed` bits are set too (fem/fe_nodes.hpp). A symmetry plane fixes the normal component:
// plane x = c holds v_x = 0 (the nodes must lie on one plane normal to the axis).
//
// Scenario ([[boundaries]] tables that name a part; see boundary/fe_boundaries.hpp):
//   { type = "fixed", part = "soil", nodes = "ymin", dofs = "xy" }   dofs: any of "x", "y", "z"
//                                                                    (default: all)
//   { type = "symmetry", part = "soil", nodes = "xmin", axis = "x" }  normal = axis; nodes may be
//                                                                    a node set or faces = "..."
// Without `part`, type = "symmetry" | "wall" with axis and position are SPH mirror planes
// (model/build.cpp).
#include <cstdint>
#include <string>
#include <vector>

#include "fem/fe_nodes.hpp"
#include "solver/interaction.hpp"

namespace bastion {

template <int D>
class FixedBoundary final : public Interaction<D> {
 public:
  /// dofs: bit k holds component k.
  FixedBoundary(std::string name, FeNodes<D>& nodes, std::vector<int> ids, uint8_t dofs)
      : name_(std::move(name)), n_(&nodes), ids_(std::move(ids)), dofs_(dofs) {}
  std::string name() const override { return name_; }
  void setup(Simulation<D>& sim) override;
  void constrain(Simulation<D>& sim, double time) override;
  void visit_state(StateVisitor&) override {}  // no state beyond the scenario
  const std::vector<int>& node_ids() const { return ids_; }
  uint8_t dofs() const { return dofs_; }

 private:
  void apply();
  std::string name_;
  FeNodes<D>* n_;
  std::vector<int> ids_;
  uint8_t dofs_;
};

}  // namespace bastion
