#include "sph/viscosity_switch.hpp"

#include <algorithm>
#include <cmath>

#include "core/parallel.hpp"

namespace bastion {

void update_viscosity_switch(const SphOptions& opt, size_t n, double dt, const std::vector<Mat3>& L,
                             const std::vector<uint16_t>& material, const std::vector<uint8_t>& on_material,
                             const std::vector<double>& h, const std::vector<double>& c,
                             const std::vector<uint8_t>& active, std::vector<double>& q,
                             std::vector<double>& divv_prev, const std::vector<uint8_t>* evaluated,
                             const std::vector<double>* span) {
  if (opt.viscosity_switch == ViscositySwitch::None) return;
  const double qmin = opt.alpha > 0.0 ? std::clamp(opt.alpha_min / opt.alpha, 0.0, 1.0) : 1.0;
  const double l = opt.switch_decay;
#pragma omp parallel for schedule(static) if (n >= kParallelLight)
  for (size_t i = 0; i < n; ++i) {
    if (!on_material[material[i]]) { q[i] = 1.0; continue; }
    const Mat3& Li = L[i];
    const double divv = Li.trace();
    if (dt <= 0.0) {  // initial rates (SphSystem::initialize): start at the floor
      divv_prev[i] = divv;
      q[i] = qmin;
      continue;
    }
    if (!active[i]) continue;  // eroded: out of the sums, q left as it is
    if (evaluated && !(*evaluated)[i]) continue;  // held (individual steps)
    const double dt_i = evaluated ? (*span)[i] : dt;
    // Shear rate: the traceless symmetric part of grad v, tr(S S^T).
    double shear2 = 0.0;
    const double m = divv / 3.0;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        const double s = 0.5 * (Li(a, b) + Li(b, a)) - (a == b ? m : 0.0);
        shear2 += s * s;
      }
    const double d2 = 4.0 * divv * divv;
    const double xi = d2 + shear2 > 0.0 ? d2 / (d2 + shear2) : 0.0;
    // Held (individual steps): the change over the span is taken as this step's, as a single
    // step would see the shock that woke the particle (the span's mean rate would weaken the
    // switch where it must act: the crater's mound rose 4 % higher, docs/validation.md).
    const double ddiv_dt = (divv - divv_prev[i]) / dt;
    divv_prev[i] = divv;
    const double A = xi * std::max(-ddiv_dt, 0.0);
    const double hi = h[i], ci = std::max(c[i], 1e-30);
    const double qloc = hi * hi * A / (ci * ci + hi * hi * A);
    double qi = q[i];
    if (qloc >= qi) qi = qloc;
    else qi = qloc + (qi - qloc) * std::exp(-dt_i * l * ci / hi);
    q[i] = std::clamp(qi, qmin, 1.0);
  }
}

}  // namespace bastion
