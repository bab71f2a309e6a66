#pragma once
// Artificial-viscosity switch: per-particle coefficients alpha_i = q_i alpha (q_i in
// [alpha_min / alpha, 1]) so that the Monaghan viscosity acts at shocks and fades elsewhere:
// in smooth compression (elastic waves), in shear (the flow around a penetrating nose) and at
// rest. The pair term uses alpha_ij = alpha (q_i + q_j) / 2 and beta_ij = beta (q_i + q_j) / 2.
//
// Cullen & Dehnen (2010, MNRAS 408, 669, Eqs. 13-18), as in Price et al. (2018, PASA 35, e031,
// Sec. 2.2.9, the Phantom code):
//   A_i      = xi_i max(-d(div v)_i / dt, 0)                   (shock indicator: the flow's
//                                                               convergence growing along the path)
//   xi_i     = (2 div v)^2 / ((2 div v)^2 + tr(S S^T))          (limiter: S the traceless
//                                                               symmetric part of grad v, shear)
//   alpha_loc = alpha h_i^2 A_i / (c_i^2 + h_i^2 A_i)
//   alpha_i  = alpha_loc if alpha_loc > alpha_i, else it decays to alpha_loc with
//              tau = h_i / (l c_i)   (l = switch_decay, 0.1 as Phantom's sigma_decay)
//   alpha_i  >= alpha_min.
// Departures, and why: d(div v)/dt is the backward difference of the particle's own div v over
// the step (Lagrangian, as Cullen & Dehnen's Sec. 3.2 alternative) instead of their
// acceleration-gradient estimate; the (1 - R_i)^4 front factor is left out (it needs a second
// neighbour pass); the limiter uses the shear-rate part of grad v (not the vorticity) because a
// solid's strain can be pure shear. Behaviour measured in docs/validation.md: an elastic wave
// raises alpha_loc by about its strain (|dv| / c ~ 1e-3), a gas shock by about its Mach
// jump, a penetrating nose by |dv| / c at first contact, decaying in ~10 h / c after.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/tensor.hpp"
#include "sph/sph_options.hpp"

namespace bastion {

/// Advance the switch of real particles [0, n) over a step dt (s; dt <= 0: only remember div v).
/// L: velocity gradients of this step's rates pass; h: smoothing lengths (m); c: sound speeds
/// (m/s); active: 0 for eroded particles (their q is left); on_material[material[i]]: 1 where the
/// switch acts (others keep q = 1); q, divv_prev: the switch's state. Individual steps:
/// evaluated[i] = 0 leaves particle i as it is, and (*span)[i] is the time its step covers (the
/// decay runs over it; the source reads the change of div v as this step's, dt).
void update_viscosity_switch(const SphOptions& opt, size_t n, double dt, const std::vector<Mat3>& L,
                             const std::vector<uint16_t>& material, const std::vector<uint8_t>& on_material,
                             const std::vector<double>& h, const std::vector<double>& c,
                             const std::vector<uint8_t>& active, std::vector<double>& q,
                             std::vector<double>& divv_prev, const std::vector<uint8_t>* evaluated = nullptr,
                             const std::vector<double>* span = nullptr);

}  // namespace bastion
