// NeighborList checkpoint state (solver/state_visitor.hpp). The scratch buffers are rebuilt by
// the next build(); the lists and what they were built from are what needs_rebuild() and the
// pair loops read.
#include "neighbors/neighbor_list.hpp"

namespace bastion {

template <int D>
void NeighborList<D>::visit_state(StateVisitor& v) {
  v.value("nlist.builds", builds_);
  v.array("nlist.offsets", offsets_);
  v.array("nlist.indices", indices_);
  v.array("nlist.x_build", x_build_);
  v.array("nlist.h_build", h_build_);
  if (v.loading() && offsets_.empty()) offsets_.assign(1, 0);
}

template void NeighborList<1>::visit_state(StateVisitor&);
template void NeighborList<2>::visit_state(StateVisitor&);
template void NeighborList<3>::visit_state(StateVisitor&);

}  // namespace bastion
