#pragma once
// Sod's tube (examples/sod.toml) against the exact Riemann solution: L1 errors over x in
// [0.1, 0.9] (away from the walls) and the star-region plateaus (tail 0.4859, contact 0.6855,
// shock 0.8504 at t = 0.2 s), leaving out +-0.03 round the contact, whose SPH "blip" the L1
// norms report. Shared by sod_test and sph_individual_steps_test.
#include <cmath>

#include "sph/particles.hpp"
#include "support/riemann.hpp"

namespace bastion::test {

struct SodErrors {
  double l1_rho = 0, l1_u = 0, l1_p = 0;
  double plateau_p = 0, plateau_u = 0, plateau_rho_l = 0, plateau_rho_r = 0;
};

inline SodErrors sod_errors(const Particles<1>& p, double t) {
  const ExactRiemann exact({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 1.4);
  SodErrors r;
  size_t n = 0, np = 0, nl = 0, nr = 0;
  for (size_t i = 0; i < p.n_real; ++i) {
    const double x = p.x[i][0];
    if (x < 0.1 || x > 0.9) continue;
    const auto ex = exact.sample((x - 0.5) / t);
    r.l1_rho += std::abs(p.pt.rho[i] - ex.rho);
    r.l1_u += std::abs(p.v[i][0] - ex.u);
    r.l1_p += std::abs(p.pt.p[i] - ex.p);
    ++n;
    if ((x > 0.53 && x < 0.655) || (x > 0.715 && x < 0.82)) { r.plateau_p += p.pt.p[i]; r.plateau_u += p.v[i][0]; ++np; }
    if (x > 0.53 && x < 0.65) { r.plateau_rho_l += p.pt.rho[i]; ++nl; }
    if (x > 0.72 && x < 0.82) { r.plateau_rho_r += p.pt.rho[i]; ++nr; }
  }
  r.l1_rho /= n; r.l1_u /= n; r.l1_p /= n;
  r.plateau_p /= np; r.plateau_u /= np; r.plateau_rho_l /= nl; r.plateau_rho_r /= nr;
  return r;
}

}  // namespace bastion::test
