// Checkpoint state of the boundary interactions (solver/state_visitor.hpp): the accumulated
// work and the forces and velocities its leapfrog-exact bookkeeping carries from step to step.
#include "boundary/gravity.hpp"
#include "boundary/prescribed_velocity.hpp"
#include "boundary/pressure.hpp"
#include "boundary/transmitting.hpp"

namespace bastion {

template <int D>
void Gravity<D>::visit_state(StateVisitor& v) {
  v.section("gravity");
  v.array("x0", x0_);
  v.value("work", work_);
}

template <int D>
void TransmittingBoundary<D>::visit_state(StateVisitor& v) {
  v.section("transmitting " + name_);
  work_.visit_state(v);
  v.array("s", s_); v.array("f", f_); v.array("f_ref", f_ref_);
}

template <int D>
void PrescribedVelocity<D>::visit_state(StateVisitor& v) {
  v.section("velocity " + name_);
  v.array("r_prev", r_prev_); v.array("r_cur", r_cur_); v.array("v_prev", v_prev_); v.array("v_half", v_half_);
  v.array("v_set", v_set_); v.value("jump", jump_); v.value("work", work_); v.value("first", first_);
  v.value("stepped", stepped_);
}

template <int D>
void PressureBoundary<D>::visit_state(StateVisitor& v) {
  v.section("pressure " + name_);
  work_.visit_state(v);
  v.array("s", s_); v.array("f", f_);
}

template void Gravity<1>::visit_state(StateVisitor&);
template void Gravity<2>::visit_state(StateVisitor&);
template void Gravity<3>::visit_state(StateVisitor&);
template void PrescribedVelocity<1>::visit_state(StateVisitor&);
template void PrescribedVelocity<2>::visit_state(StateVisitor&);
template void PrescribedVelocity<3>::visit_state(StateVisitor&);
template void TransmittingBoundary<2>::visit_state(StateVisitor&);
template void TransmittingBoundary<3>::visit_state(StateVisitor&);
template void PressureBoundary<2>::visit_state(StateVisitor&);
template void PressureBoundary<3>::visit_state(StateVisitor&);

}  // namespace bastion
