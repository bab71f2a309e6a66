// SphSystem, rates stage: the velocity gradient of every particle from its pair sums
// (corrected gradients), the continuity density and the next smoothing length; the pair cache
// that the forces of the step reuse. Pair terms: sph/pair_physics.hpp.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "core/parallel.hpp"
#include "sph/gradient_correction.hpp"
#include "sph/pair_physics.hpp"
#include "sph/sph_system.hpp"
#include "sph/viscosity_switch.hpp"

namespace bastion {

template <int D>
void SphSystem<D>::rates(double dt) {
  const size_t n = p.n_real;
  const bool axi = opt_.axisymmetric;
  // Predicted end-of-step velocity v_{n+1} ~ v_{n+1/2} + dt/2 a_n: the rates and the forces of
  // this step both see it, so the work of the new forces and the heat they make pair up to
  // second order in dt (as in leapfrog SPH codes, e.g. Price et al. 2018, Phantom, Sec. 2.3).
#pragma omp parallel for schedule(static) if (p.n_real >= kParallelLight)
  for (size_t i = 0; i < n; ++i) p.vp[i] = p.v[i] + 0.5 * dt * p.a[i];
  const size_t np = p.size();
#pragma omp parallel for schedule(static) if (p.n_real >= kParallelLight)
  for (size_t g = n; g < np; ++g) {
    p.vp[g] = p.vp[p.ghost_source[g]];
    for (size_t pi = 0; pi < planes_.size(); ++pi)
      if ((p.ghost_flip[g] >> pi) & 1) p.vp[g][planes_[pi].axis] = -p.vp[g][planes_[pi].axis];
  }
  // What the pair loop reads of a neighbour, packed in one cache line (random access is the
  // cost of this loop, not the arithmetic): sph/pair_records.hpp.
  rpk_.resize(p.size());
  sph::RatesRecord<D>* const pk = rpk_.data();
  pair_j_.resize(nlist_.pair_count());
  pair_f_.resize(nlist_.pair_count());
  pair_n_.resize(n);  // read for owned particles only (the halo's sums are their owners')
  const uint32_t* const offs = nlist_.offsets().data();
  // Who takes part in this step's pair sums (rates and forces alike): the points not eroded
  // when the step's rates begin. A point that erodes in this step's material update still
  // closes the step's forces (with zero stress), so its pairs' work matches the stress power of
  // the rates, and leaves every sum from the next step on.
  active_.resize(p.size());
#pragma omp parallel for schedule(static) if (p.n_real >= kParallelLight)
  for (size_t k = 0; k < p.size(); ++k) {
    pk[k] = sph::RatesRecord<D>(p.x[k], p.vp[k], p.h[k], planar_volume(k));
    const size_t src = k < n ? k : p.ghost_source[k];
    active_[k] = (p.pt.status[src] & kEroded) ? 0 : 1;
  }
  choose_evaluated(dt);  // individual steps: who is evaluated this step (everyone without them)
  // delta-SPH density diffusion (Molteni & Colagrossi 2009), summed in the pair loop below over
  // the same pairs in the same order: D_i = delta h_ij c_ij 2 sum_j (rho_j - rho_i) |f_ij| V_j,
  // f = (dW/dr)/r, the Brookshaw Laplacian of the density; pairs of one material only (a density
  // jump between materials is physical); on strength materials.
  const bool diffuse = opt_.density_diffusion > 0.0;
  if (diffuse) rho_diff_.assign(n, 0.0);
  const double* const rho = p.pt.rho.data();
  const double* const snd = p.pt.c.data();
  // Owned particles only (distributed: the halo's rates come from their owners).
#pragma omp parallel for schedule(dynamic, 256) if (p.n_real >= kParallelHeavy)
  for (size_t i = own0_; i < own1_; ++i) {
    if (!eval_[i]) {  // held (individual steps): L and B^-1 of its last evaluation
      pair_n_[i] = 0;
      continue;
    }
    if (!active_[i]) {  // eroded: out of the continuum, no rates (density, energy, h frozen)
      p.L[i] = Mat3{};
      p.Binv[i] = Sym3::identity();
      pair_n_[i] = 0;
      continue;
    }
    // Transposed sums (LsT[b][a] = L_ab), so that the inner loop runs over contiguous a:
    // sum V_j (v_j - v_i) (x) grad W, sum V_j (x_j - x_i) (x) grad W.
    Lanes<D> LsT[D] = {}, BsT[D] = {};
    const Lanes<D> xi = pk[i].x(), vi = pk[i].v();
    const double hi = p.h[i];
    uint32_t* const cj = pair_j_.data() + offs[i];
    double* const cf = pair_f_.data() + offs[i];
    // Three passes, each pair's arithmetic as in one: the partners inside the support (r^2 held
    // in cf), their kernel factors at once (vectorised: sqrt and divisions dominate), then the
    // sums in partner order over those with f != 0.
    thread_local std::vector<double> sup_of;
    if (sup_of.size() < nlist_.neighbors(i).size()) sup_of.resize(2 * nlist_.neighbors(i).size());
    double* const sup_i = sup_of.data();
    // Each candidate is written whatever the test says and kept by advancing the count: about a
    // third of a list lies in the skin, in an order no branch predictor learns once the
    // particles are disordered (docs/validation.md, Speed: a disordered target gains much, a
    // regular lattice, which the branch predicted, loses a little).
    uint32_t cand = 0;
    for (uint32_t j : nlist_.neighbors(i)) {
      const sph::RatesRecord<D>& q = pk[j];
      const Lanes<D> dx = xi - q.x();
      const double r2 = dot_lanes<D>(dx, dx);
      // Outside the support 2 h_ij = h_i + h_j with a margin far above round-off: the exact
      // test of the kernel would give f = 0 too, so skipping sqrt and division changes nothing.
      const double sup = hi + q.h();
      cj[cand] = j;
      cf[cand] = r2;
      sup_i[cand] = sup;
      cand += static_cast<uint32_t>(active_[j]) & static_cast<uint32_t>(!(r2 > sup * sup * (1.0 + 1e-9)));
    }
    kernel_.grad_over_r_support(cf, sup_i, cand);
    const int mat_i = p.material[i];
    const bool diffuse_i = diffuse && strength_[mat_i];
    const double rhoi = rho[i], ci = snd[i];
    double diff = 0.0;
    uint32_t cnt = 0;
    for (uint32_t c = 0; c < cand; ++c) {
      const double f = cf[c];
      if (f == 0.0) continue;
      const uint32_t j = cj[c];
      cj[cnt] = j;  // kept for the forces of this step (same x and h there)
      cf[cnt] = f;
      ++cnt;
      const sph::RatesRecord<D>& q = pk[j];
      sph::add_gradient_pair<D>(q.v() - vi, xi - q.x(), q.vol() * f, LsT, BsT);
      if (diffuse_i && partner_material(j) == mat_i)
        diff += 0.25 * (hi + q.h()) * (ci + snd[j]) * (rho[j] - rhoi) * (-f) * q.vol();
    }
    pair_n_[i] = cnt;
    if (diffuse_i) rho_diff_[i] = 2.0 * opt_.density_diffusion * diff;
    Mat3 L;
    Eigen::Matrix<double, D, D> B;
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) { L(a, b) = LsT[b][a]; B(a, b) = BsT[b][a]; }
    // Corrected gradients (sph/gradient_correction.hpp) for the velocity gradient and, through
    // Binv, for the momentum equation.
    const Sym3 Binv = opt_.gradient_correction ? sph::correct_gradient<D>(L, B, opt_.correction_floor) : Sym3::identity();
    p.Binv[i] = Binv;
    if (axi) L(2, 2) = vi[0] / xi[0];  // hoop rate v_r / r
    p.L[i] = L;
  }
  pair_cache_ok_ = true;
  // Second pass (the first one reads the densities of neighbours): the volumes the sums just
  // used are kept as the forces' weights (eta_w), so continuity, momentum and energy use one set
  // of volumes and energy stays exact; then density and the next smoothing length advance.
#pragma omp parallel for schedule(static) if (p.n_real >= kParallelLight)
  for (size_t i = own0_; i < own1_; ++i) {
    if (!eval_[i]) continue;  // held: its density, weights and h stay (h_next = h)
    const double st = span(i, dt);  // the time this evaluation covers (dt without individual steps)
    p.eta_w[i] = eta(i);
    const double rho = p.pt.rho[i];
    const double div = p.L[i].trace();
    p.drho[i] = -rho * div;
    if (dt > 0.0) p.pt.rho[i] = rho * std::exp(-st * div);  // exponential: rho stays > 0
    if (!rho_diff_.empty()) {
      p.drho[i] += rho_diff_[i];
      if (dt > 0.0) p.pt.rho[i] = std::max(p.pt.rho[i] + st * rho_diff_[i], 0.5 * p.pt.rho[i]);
    }
    if (!active_[i]) { p.h_next[i] = p.h[i]; continue; }  // L = 0: rho stays, h stays
    // (eta0 / eta)^(1/D): exact forms instead of pow (sqrt is correctly rounded, cbrt within an ulp).
    const double er = p.eta0[i] / eta(i);
    double ratio = er;
    if constexpr (D == 2) ratio = std::sqrt(er);
    else if constexpr (D == 3) ratio = std::cbrt(er);
    const double cap = body_h_max_.empty() ? opt_.h_max_ratio : body_h_max_[p.body[i]];
    p.h_next[i] = std::clamp(p.h0[i] * ratio, opt_.h_min_ratio * p.h0[i], cap * p.h0[i]);
  }
  update_viscosity_switch(opt_, n, dt, p.L, p.material, switch_on_, p.h, p.pt.c, active_, p.visc_q, p.divv_prev,
                          individual_steps() && dt > 0.0 ? &eval_ : nullptr, &span_);
}

template <int D>
void SphSystem<D>::tension_pressure_average() {
  // p_i = sum_j V_j p_j W_ij / sum_j V_j W_ij over i itself and its same-material partners in
  // the pair cache (h_ij as the rates), with the pressures the step began with. The mean of a
  // smooth field is kept to second order; a particle-scale (checkerboard) mode is averaged out.
  p_tension_.assign(p.n_real, 0.0);
  const sph::RatesRecord<D>* const pk = rpk_.data();
#pragma omp parallel for schedule(dynamic, 256) if (p.n_real >= kParallelHeavy)
  for (size_t i = own0_; i < own1_; ++i) {
    if (!eval_[i]) continue;  // held: no material update reads it
    const double w0 = pk[i].vol() * kernel_.value(0.0, p.h[i]);
    double num = w0 * p.pt.p[i], den = w0;
    for_same_material_pairs(i, [&](uint32_t j, double) {
      const double w = pk[j].vol() * kernel_.value(norm(p.x[i] - p.x[j]), 0.5 * (p.h[i] + p.h[j]));
      num += w * p.pt.p[j];
      den += w;
    });
    p_tension_[i] = num / den;
  }
}

template <int D>
double SphSystem<D>::stress_power(size_t i) const {
  if (p.pt.status[i] & kEroded) return 0.0;
  Sym3 sg = p.pt.s[i];
  sg[0] -= p.pt.p[i]; sg[1] -= p.pt.p[i]; sg[2] -= p.pt.p[i];
  const double rho_w = opt_.axisymmetric ? p.eta_w[i] / std::abs(p.x[i][0]) : p.eta_w[i];
  return ddot(sg, sym_part(p.L[i])) / rho_w;  // axisymmetric: L(2,2) = v_r / r gives the hoop work
}

template <int D>
void SphSystem<D>::fill_pair_cache() {
  // The pair selection and kernel factor of rates(), for a caller that did not run them.
  const size_t n = p.n_real;
  pair_j_.resize(nlist_.pair_count());
  pair_f_.resize(nlist_.pair_count());
  pair_n_.resize(n);
  const uint32_t* const offs = nlist_.offsets().data();
#pragma omp parallel for schedule(dynamic, 256) if (p.n_real >= kParallelHeavy)
  for (size_t i = own0_; i < own1_; ++i) {
    uint32_t cnt = 0;
    if (active_[i]) {
      const Vec<D> xi = p.x[i];
      const double hi = p.h[i];
      for (uint32_t j : nlist_.neighbors(i)) {
        if (!active_[j]) continue;
        const double f = kernel_.grad_over_r_hinv(norm(xi - p.x[j]), 2.0 / (hi + p.h[j]));
        if (f == 0.0) continue;
        pair_j_[offs[i] + cnt] = j;
        pair_f_[offs[i] + cnt] = f;
        ++cnt;
      }
    }
    pair_n_[i] = cnt;
  }
  pair_cache_ok_ = true;
}

#define BASTION_SPH_RATES(D)                                        \
  template void SphSystem<D>::rates(double);                         \
  template double SphSystem<D>::stress_power(size_t) const;          \
  template void SphSystem<D>::fill_pair_cache();                     \
  template void SphSystem<D>::tension_pressure_average();
BASTION_SPH_RATES(1)
BASTION_SPH_RATES(2)
BASTION_SPH_RATES(3)
#undef BASTION_SPH_RATES

}  // namespace bastion
