#pragma once
// Checkpoint state of an FeNodes store (FE bodies and rigid bodies alike).
#include <string>

#include "fem/fe_nodes.hpp"
#include "solver/state_visitor.hpp"

namespace bastion {

template <int D>
void visit_nodes(StateVisitor& v, FeNodes<D>& n) {
  v.array("nodes.x0", n.x0); v.array("nodes.x", n.x); v.array("nodes.v", n.v); v.array("nodes.a", n.a);
  v.array("nodes.f", n.f); v.array("nodes.m", n.m); v.array("nodes.fixed", n.fixed);
}

}  // namespace bastion
