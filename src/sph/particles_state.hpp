#pragma once
// Checkpoint state of a particle store: every array of Particles (ghosts included), by name
// (solver/state_visitor.hpp). SphSystem::visit_state and [run] start_from read it.
#include "materials/point_arrays_state.hpp"
#include "sph/particles.hpp"

namespace bastion {

/// step_state false: without the individual time steps' arrays (a checkpoint of format 5 or
/// earlier, read by [run] start_from, which starts every particle afresh anyway).
template <int D>
void visit_particles(StateVisitor& v, Particles<D>& p, bool step_state = true) {
  v.value("n_real", p.n_real);
  v.array("x", p.x); v.array("v", p.v); v.array("a", p.a); v.array("vp", p.vp); v.array("m", p.m);
  v.array("h", p.h); v.array("h0", p.h0); v.array("eta0", p.eta0); v.array("eta_w", p.eta_w);
  v.array("h_next", p.h_next); v.array("drho", p.drho); v.array("de", p.de); v.array("L", p.L);
  v.array("Binv", p.Binv); v.array("mu_max", p.mu_max); v.array("id", p.id); v.array("material", p.material);
  v.array("body", p.body); v.array("ghost_source", p.ghost_source); v.array("ghost_flip", p.ghost_flip);
  v.array("ghost_noslip", p.ghost_noslip);
  v.array("de_visc", p.de_visc); v.array("visc_q", p.visc_q); v.array("divv_prev", p.divv_prev);  // viscosity switch
  if (step_state) {  // individual time steps (sph/individual_steps.cpp)
    v.array("a_int", p.a_int); v.array("de_int", p.de_int); v.array("tau", p.tau);
    v.array("dt_self", p.dt_self); v.array("dt_hold", p.dt_hold); v.array("wake", p.wake);
  }
  visit_point_arrays(v, "pt", p.pt);
}

}  // namespace bastion
