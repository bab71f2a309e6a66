#include "sph/sph_system.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "solver/bad_points.hpp"
#include "sph/viscosity_switch.hpp"

namespace bastion {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Two doubles in one SSE register (GCC/Clang vector extension): the 2D pair loops work on
// whole vectors. Lane-wise IEEE operations in the same order as the scalar code, so the
// results are the same bit for bit.
typedef double V2 __attribute__((vector_size(16)));
inline V2 load2(const Vec<2>& a) { return V2{a[0], a[1]}; }

/// Mirror a symmetric tensor across the planes in `flip` (bit k: axis k): components with
/// exactly one index on a flipped axis change sign.
inline Sym3 mirror_tensor(Sym3 t, uint8_t flip) {
  auto f = [flip](int i) { return (flip >> i) & 1 ? -1.0 : 1.0; };
  t[Sym3::XY] *= f(0) * f(1);
  t[Sym3::YZ] *= f(1) * f(2);
  t[Sym3::ZX] *= f(2) * f(0);
  return t;
}
}  // namespace

template <int D>
SphSystem<D>::SphSystem(SphOptions opt, std::vector<std::shared_ptr<const Material>> materials,
                        std::vector<std::string> body_names, std::vector<MirrorPlane> planes)
    : opt_(opt), materials_(std::move(materials)), body_names_(std::move(body_names)),
      planes_(std::move(planes)), nlist_(Kernel<D>::kSupport, opt.skin) {
  kernel_.type = opt_.kernel;
  for (const auto& m : materials_) strength_.push_back(m->has_strength() ? 1 : 0);
  for (auto s : strength_) any_art_stress_ |= (s && opt_.art_stress > 0.0);
  for (auto s : strength_)
    switch_on_.push_back(opt_.viscosity_switch == ViscositySwitch::All ||
                         (opt_.viscosity_switch == ViscositySwitch::Solids && s));
}

template <int D>
double SphSystem<D>::planar_mass(size_t i) const {
  return opt_.axisymmetric ? p.m[i] / kTwoPi : p.m[i];
}

template <int D>
std::string SphSystem<D>::describe(size_t i) const {
  const size_t r = i < p.n_real ? i : p.ghost_source[i];
  return fmt::format("particle {} (body {}, material {}) at x = [{}]", p.id[r], body_names_[p.body[r]],
                     materials_[p.material[r]]->name(), [&] {
                       std::string s;
                       for (int k = 0; k < D; ++k) s += fmt::format("{}{:.6g}", k ? ", " : "", p.x[r][k]);
                       return s;
                     }());
}

template <int D>
void SphSystem<D>::initialize(double time) {
  p.n_real = p.x.size();
  p.resize(p.n_real);
  for (size_t i = 0; i < p.n_real; ++i) {
    if (i < carried_.size() && carried_[i]) continue;  // [run] start_from: state from a checkpoint
    PointState st = p.pt.gather(i);
    materials_[p.material[i]]->init(st);
    p.pt.scatter(i, st);
    p.h[i] = p.h0[i];
    p.h_next[i] = p.h0[i];
    p.eta0[i] = eta(i);
  }
  art_stress_.assign(p.n_real, Sym3{});
  as_on_.assign(p.n_real, 0);
  prepare(time);
  rates(0.0);
  update_materials(0.0, time);
  internal_forces(time);
}

template <int D>
void SphSystem<D>::kick(double dt) {
  const size_t n = p.n_real;
  // Every particle, eroded ones too: an eroded particle has no internal force and no heating
  // (internal_forces leaves a = 0, de = 0), so it flies on with its velocity and body forces
  // (gravity), and the momentum it carries stays in the total.
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < n; ++i) {
    p.v[i] += dt * p.a[i];
    p.pt.e[i] += dt * p.de[i];
  }
}

template <int D>
void SphSystem<D>::drift(double dt) {
  const size_t n = p.n_real;
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < n; ++i) p.x[i] += dt * p.v[i];
}

// ---- ghosts ------------------------------------------------------------------------------

template <int D>
void SphSystem<D>::rebuild_ghosts() {
  p.resize(p.n_real);
  if (planes_.empty()) return;
  double hmax = 0.0;
  for (size_t i = 0; i < p.n_real; ++i) hmax = std::max(hmax, p.h[i]);
  // Planes one after another over all points so far: corner ghosts come out of the second plane.
  if (planes_.size() > 8) throw NumericalError("boundaries", 0.0, "at most 8 mirror planes are supported");
  for (size_t pi = 0; pi < planes_.size(); ++pi) {
    const auto& pl = planes_[pi];
    const size_t n_now = p.size();
    for (size_t k = 0; k < n_now; ++k) {
      const size_t src = k < p.n_real ? k : p.ghost_source[k];
      if (p.pt.status[src] & kEroded) continue;  // out of the continuum: no mirror image
      const uint8_t chain = k < p.n_real ? 0 : p.ghost_flip[k];
      if (axis_mask(chain) & (1u << pl.axis)) continue;  // never mirror twice across one axis
      const double dist = (p.x[k][pl.axis] - pl.position) * pl.side;
      const double reach = Kernel<D>::kSupport * 0.5 * (p.h[src] + hmax) * (1.0 + opt_.skin) * 1.05;
      if (dist < 0.0 || dist > reach) continue;
      const size_t g = p.size();
      p.resize(g + 1);
      p.ghost_source[g] = static_cast<uint32_t>(src);
      p.ghost_flip[g] = static_cast<uint8_t>(chain | (1u << pi));
      p.ghost_noslip[g] = static_cast<uint8_t>(pl.noslip || (k >= p.n_real && p.ghost_noslip[k]));
      // Position: reflect the point k (which may itself be a ghost).
      p.x[g] = p.x[k];
      p.x[g][pl.axis] = 2.0 * pl.position - p.x[k][pl.axis];
    }
  }
  refresh_ghost_kinematics();
  refresh_ghost_state();
}

template <int D>
void SphSystem<D>::refresh_ghost_kinematics() {
  const size_t n = p.size();
#pragma omp parallel for schedule(static)
  for (size_t g = p.n_real; g < n; ++g) {
    const size_t s = p.ghost_source[g];
    const uint8_t chain = p.ghost_flip[g];
    Vec<D> x = p.x[s], v = p.v[s];
    for (size_t pi = 0; pi < planes_.size(); ++pi) {
      if (!((chain >> pi) & 1)) continue;
      const int k = planes_[pi].axis;
      x[k] = 2.0 * planes_[pi].position - x[k];
      v[k] = -v[k];
    }
    if (p.ghost_noslip[g]) {
      v = -p.v[s];
    }
    p.x[g] = x;
    p.v[g] = v;
  }
}

template <int D>
void SphSystem<D>::refresh_ghost_state() {
  const size_t n = p.size();
  if (any_art_stress_) { art_stress_.resize(n); as_on_.resize(n); }
#pragma omp parallel for schedule(static)
  for (size_t g = p.n_real; g < n; ++g) {
    const size_t s = p.ghost_source[g];
    p.m[g] = p.m[s];
    p.h[g] = p.h[s];
    p.eta_w[g] = p.eta_w[s];
    p.material[g] = p.material[s];
    p.body[g] = p.body[s];
    p.id[g] = p.id[s];
    p.pt.copy(g, s);
    p.pt.s[g] = mirror_tensor(p.pt.s[s], axis_mask(p.ghost_flip[g]));
    p.Binv[g] = mirror_tensor(p.Binv[s], axis_mask(p.ghost_flip[g]));
    if (any_art_stress_) {
      art_stress_[g] = mirror_tensor(art_stress_[s], axis_mask(p.ghost_flip[g]));
      as_on_[g] = as_on_[s];
    }
  }
}

template <int D>
void SphSystem<D>::prepare(double time) {
  pair_cache_ok_ = false;  // positions moved (drift)
  refresh_ghost_kinematics();
  if (nlist_.builds() > 0 && !nlist_.needs_rebuild(p.x, p.h)) return;
  // Re-sort along a Morton curve from time to time (memory locality), then ghosts and lists.
  if (rebuilds_since_sort_ == 0 || rebuilds_since_sort_ >= static_cast<size_t>(opt_.sort_interval)) {
    p.resize(p.n_real);
    double hmean = 0.0;
    for (size_t i = 0; i < p.n_real; ++i) hmean += p.h[i];
    hmean = p.n_real ? hmean / p.n_real : 1.0;
    std::vector<Vec<D>> xr(p.x.begin(), p.x.begin() + p.n_real);
    const auto perm = morton_order<D>(xr, Kernel<D>::kSupport * hmean);
    p.permute(perm);
    // art_stress_ needs no reordering: update_materials recomputes it before the forces use it.
    rebuilds_since_sort_ = 0;
  }
  ++rebuilds_since_sort_;
  rebuild_ghosts();
  art_stress_.resize(p.size());
  nlist_.build(p.x, p.h, p.n_real);
}

// ---- rates: velocity gradient, density, smoothing length -----------------------------------

template <int D>
void SphSystem<D>::rates(double dt) {
  const size_t n = p.n_real;
  const bool axi = opt_.axisymmetric;
  // Predicted end-of-step velocity v_{n+1} ~ v_{n+1/2} + dt/2 a_n: the rates and the forces of
  // this step both see it, so the work of the new forces and the heat they make pair up to
  // second order in dt (as in leapfrog SPH codes, e.g. Price et al. 2018, Phantom, Sec. 2.3).
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < n; ++i) p.vp[i] = p.v[i] + 0.5 * dt * p.a[i];
  for (size_t g = n; g < p.size(); ++g) {
    p.vp[g] = p.vp[p.ghost_source[g]];
    if (p.ghost_noslip[g]) { p.vp[g] = -p.vp[g]; continue; }
    for (size_t pi = 0; pi < planes_.size(); ++pi)
      if ((p.ghost_flip[g] >> pi) & 1) p.vp[g][planes_[pi].axis] = -p.vp[g][planes_[pi].axis];
  }
  // What the pair loop reads of a neighbour, packed in one cache line (random access is the
  // cost of this loop, not the arithmetic).
  rpk_.resize(p.size());
  RatesPacked* const pk = rpk_.data();
  pair_j_.resize(nlist_.pair_count());
  pair_f_.resize(nlist_.pair_count());
  pair_n_.resize(n);
  const uint32_t* const offs = nlist_.offsets().data();
  // Who takes part in this step's pair sums (rates and forces alike): the points not eroded
  // when the step's rates begin. A point that erodes in this step's material update still
  // closes the step's forces (with zero stress), so its pairs' work matches the stress power of
  // the rates, and leaves every sum from the next step on.
  active_.resize(p.size());
#pragma omp parallel for schedule(static)
  for (size_t k = 0; k < p.size(); ++k) {
    pk[k] = RatesPacked{p.x[k], p.vp[k], p.h[k], planar_volume(k)};
    const size_t src = k < n ? k : p.ghost_source[k];
    active_[k] = (p.pt.status[src] & kEroded) ? 0 : 1;
  }
#pragma omp parallel for schedule(dynamic, 256)
  for (size_t i = 0; i < n; ++i) {
    if (!active_[i]) {  // eroded: out of the continuum, no rates (density, energy, h frozen)
      p.L[i] = Mat3{};
      p.Binv[i] = Sym3::identity();
      pair_n_[i] = 0;
      continue;
    }
    // Transposed sums (LsT[b][a] = L_ab), so that the inner loop runs over contiguous a:
    // sum V_j (v_j - v_i) (x) grad W, sum V_j (x_j - x_i) (x) grad W.
    double LsT[D][D] = {}, BsT[D][D] = {};
    const Vec<D> xi = p.x[i], vi = p.vp[i];
    const double hi = p.h[i];
    uint32_t* const cj = pair_j_.data() + offs[i];
    double* const cf = pair_f_.data() + offs[i];
    uint32_t cnt = 0;
    if constexpr (D == 2) {
      const V2 xi2 = load2(xi), vi2 = load2(vi);
      V2 L0{}, L1{}, B0{}, B1{};  // columns b = 0, 1 of the sums
      for (uint32_t j : nlist_.neighbors(i)) {
        if (!active_[j]) continue;
        const RatesPacked& q = pk[j];
        const V2 dx = xi2 - load2(q.x);
        const double r = std::sqrt(0.0 + dx[0] * dx[0] + dx[1] * dx[1]);
        const double f = kernel_.grad_over_r_hinv(r, 2.0 / (hi + q.h));
        if (f == 0.0) continue;
        cj[cnt] = j;
        cf[cnt] = f;
        ++cnt;
        const double w = q.vol * f;
        const V2 dv = load2(q.v) - vi2;
        const double wdx0 = w * dx[0], wdx1 = w * dx[1];
        L0 += dv * wdx0;
        B0 -= dx * wdx0;
        L1 += dv * wdx1;
        B1 -= dx * wdx1;
      }
      for (int a = 0; a < 2; ++a) {
        LsT[0][a] = L0[a]; LsT[1][a] = L1[a];
        BsT[0][a] = B0[a]; BsT[1][a] = B1[a];
      }
    } else if constexpr (D == 3) {
      // Components 0, 1 in one register, 2 alone; the third components of L and B share one
      // register as {L_2b, B_2b} (B -= d w is B += (-d) w exactly).
      const V2 xi01{xi[0], xi[1]}, vi01{vi[0], vi[1]};
      V2 L01[3] = {}, B01[3] = {}, LB2[3] = {};
      for (uint32_t j : nlist_.neighbors(i)) {
        if (!active_[j]) continue;
        const RatesPacked& q = pk[j];
        const V2 d01 = xi01 - V2{q.x[0], q.x[1]};
        const double d2 = xi[2] - q.x[2];
        const double r = std::sqrt(0.0 + d01[0] * d01[0] + d01[1] * d01[1] + d2 * d2);
        const double f = kernel_.grad_over_r_hinv(r, 2.0 / (hi + q.h));
        if (f == 0.0) continue;
        cj[cnt] = j;
        cf[cnt] = f;
        ++cnt;
        const double w = q.vol * f;
        const V2 v01 = V2{q.v[0], q.v[1]} - vi01;
        const V2 vd2{q.v[2] - vi[2], -d2};
        const double wdx[3] = {w * d01[0], w * d01[1], w * d2};
        for (int b = 0; b < 3; ++b) {
          L01[b] += v01 * wdx[b];
          B01[b] -= d01 * wdx[b];
          LB2[b] += vd2 * wdx[b];
        }
      }
      for (int b = 0; b < 3; ++b) {
        LsT[b][0] = L01[b][0]; LsT[b][1] = L01[b][1]; LsT[b][2] = LB2[b][0];
        BsT[b][0] = B01[b][0]; BsT[b][1] = B01[b][1]; BsT[b][2] = LB2[b][1];
      }
    } else for (uint32_t j : nlist_.neighbors(i)) {
      if (!active_[j]) continue;
      const RatesPacked& q = pk[j];
      const Vec<D> dx = xi - q.x;
      const double r = norm(dx);
      const double f = kernel_.grad_over_r_hinv(r, 2.0 / (hi + q.h));
      if (f == 0.0) continue;
      cj[cnt] = j;  // kept for the forces of this step (same x and h there)
      cf[cnt] = f;
      ++cnt;
      const double w = q.vol * f;
      const Vec<D> dv = q.v - vi;
      for (int b = 0; b < D; ++b) {
        const double wdx = w * dx[b];
        for (int a = 0; a < D; ++a) {
          LsT[b][a] += dv[a] * wdx;
          BsT[b][a] -= dx[a] * wdx;
        }
      }
    }
    pair_n_[i] = cnt;
    Mat3 L;
    Eigen::Matrix<double, D, D> B;
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) { L(a, b) = LsT[b][a]; B(a, b) = BsT[b][a]; }
    // Randles & Libersky (1996) / Bonet & Lok (1999) correction: grad W -> B^-1 grad W makes the
    // velocity gradient exact for linear fields, so the continuity density stays equal to mass
    // over particle volume through shocks, rarefactions and at free surfaces. The momentum
    // equation uses the same corrected gradients, which keeps momentum and energy exact.
    Sym3 Binv = Sym3::identity();
    if (opt_.gradient_correction) {
      // Conditioning floor: B ~ I with full support, its smallest symmetric eigenvalue is 0.5 at
      // a flat free surface and 0.27 at a square corner (2D lattice), but a particle left with a
      // few, nearly collinear neighbours (erosion, spall) gives B^-1 of several hundred and
      // accelerations of 1e9 m/s2. Below the floor, B is shifted by (floor - lambda_min) I, which
      // bounds |B^-1| by 1 / floor and leaves well-supported particles untouched.
      const double floor = opt_.correction_floor;
      double lmin;
      const Eigen::Matrix<double, D, D> Bsym = 0.5 * (B + B.transpose());
      if constexpr (D == 1) {
        lmin = Bsym(0, 0);
      } else {
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, D, D>> es;
        es.computeDirect(Bsym, Eigen::EigenvaluesOnly);
        lmin = es.eigenvalues()(0);
      }
      if (lmin < floor) B += (floor - lmin) * Eigen::Matrix<double, D, D>::Identity();
      const Eigen::Matrix<double, D, D> Bi = B.inverse();
      Mat3 Lc;
      for (int a = 0; a < D; ++a)
        for (int b = 0; b < D; ++b) {
          double acc = 0.0;
          for (int c = 0; c < D; ++c) acc += L(a, c) * Bi(c, b);
          Lc(a, b) = acc;
        }
      L = Lc;
      for (int a = 0; a < D; ++a)
        for (int b = a; b < D; ++b) Binv(a, b) = 0.5 * (Bi(a, b) + Bi(b, a));
    }
    p.Binv[i] = Binv;
    if (axi) L(2, 2) = vi[0] / xi[0];  // hoop rate v_r / r
    p.L[i] = L;
  }
  pair_cache_ok_ = true;
  // Second pass (the first one reads the densities of neighbours): the volumes the sums just
  // used are kept as the forces' weights (eta_w), so continuity, momentum and energy use one set
  // of volumes and energy stays exact; then density and the next smoothing length advance.
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < n; ++i) {
    p.eta_w[i] = eta(i);
    const double rho = p.pt.rho[i];
    const double div = p.L[i].trace();
    p.drho[i] = -rho * div;
    if (dt > 0.0) p.pt.rho[i] = rho * std::exp(-dt * div);  // exponential: rho stays > 0
    if (!active_[i]) { p.h_next[i] = p.h[i]; continue; }  // L = 0: rho stays, h stays
    // (eta0 / eta)^(1/D): exact forms instead of pow (sqrt is correctly rounded, cbrt within an ulp).
    const double er = p.eta0[i] / eta(i);
    double ratio = er;
    if constexpr (D == 2) ratio = std::sqrt(er);
    else if constexpr (D == 3) ratio = std::cbrt(er);
    p.h_next[i] = std::clamp(p.h0[i] * ratio, opt_.h_min_ratio * p.h0[i], opt_.h_max_ratio * p.h0[i]);
  }
  update_viscosity_switch(opt_, n, dt, p.L, p.material, switch_on_, p.h, p.pt.c, active_, p.visc_q, p.divv_prev);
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
#pragma omp parallel for schedule(dynamic, 256)
  for (size_t i = 0; i < n; ++i) {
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

template <int D>
void SphSystem<D>::finish_forces(double dt) {
  pair_cache_ok_ = false;  // h advances
  const size_t n = p.n_real;
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < n; ++i) p.h[i] = p.h_next[i];
  for (size_t g = n; g < p.size(); ++g) p.h[g] = p.h[p.ghost_source[g]];
}

// ---- material update -------------------------------------------------------------------

template <int D>
void SphSystem<D>::update_materials(double dt, double time) {
  const size_t n = p.n_real;
#pragma omp parallel for schedule(dynamic, 256)
  for (size_t i = 0; i < n; ++i) {
    PointState st = p.pt.gather(i);
    const StepInput in{p.L[i], dt, p.h[i]};
    if (dt > 0.0) materials_[p.material[i]]->update(st, in);
    else materials_[p.material[i]]->evaluate_eos(st);
    p.pt.scatter(i, st);
  }
  check_state(time);
  if (any_art_stress_) compute_artificial_stress();
  refresh_ghost_state();
}

template <int D>
void SphSystem<D>::compute_artificial_stress() {
  // Gray, Monaghan & Swift 2001, Eq. 4.8-4.10: R' = -eps sigma' for tensile principal
  // stresses sigma' > 0, rotated back (Pa; r-scaled axisymmetric). The pair term divides by
  // eta_i eta_j like the stress it joins.
  const size_t n = p.n_real;
  const double eps = opt_.art_stress;
  const bool axi = opt_.axisymmetric;
  art_stress_.resize(p.size());
  as_on_.resize(p.size());
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < n; ++i) {
    Sym3 R{};
    if (strength_[p.material[i]] && !(p.pt.status[i] & kEroded)) {
      const Sym3& s = p.pt.s[i];
      const double pr = p.pt.p[i];
      Eigen::Matrix<double, D, D> sig;
      for (int a = 0; a < D; ++a)
        for (int b = 0; b < D; ++b) sig(a, b) = s(a, b) - (a == b ? pr : 0.0);
      // Closed-form eigen-decomposition (1x1, 2x2 analytic; 3x3 Eigen's computeDirect).
      Eigen::Matrix<double, D, 1> ev;
      Eigen::Matrix<double, D, D> Q;
      if constexpr (D == 1) {
        ev(0) = sig(0, 0);
        Q(0, 0) = 1.0;
      } else if constexpr (D == 2) {
        const double m = 0.5 * (sig(0, 0) + sig(1, 1)), d = 0.5 * (sig(0, 0) - sig(1, 1));
        const double rad = std::hypot(d, sig(0, 1));
        ev(0) = m + rad;
        ev(1) = m - rad;
        const double th = 0.5 * std::atan2(sig(0, 1), d);  // principal direction of ev(0)
        Q << std::cos(th), -std::sin(th), std::sin(th), std::cos(th);
      } else {
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, D, D>> es;
        es.computeDirect(sig);
        ev = es.eigenvalues();
        Q = es.eigenvectors();
      }
      if (ev.maxCoeff() <= 0.0) { art_stress_[i] = Sym3{}; as_on_[i] = 0; continue; }
      const double scale = axi ? std::abs(p.x[i][0]) : 1.0;  // S = r sigma in the axisymmetric sums
      Eigen::Matrix<double, D, D> Rp = Eigen::Matrix<double, D, D>::Zero();
      for (int k = 0; k < D; ++k) Rp(k, k) = ev(k) > 0.0 ? -eps * ev(k) * scale : 0.0;
      const Eigen::Matrix<double, D, D> Rm = Q * Rp * Q.transpose();
      for (int a = 0; a < D; ++a)
        for (int b = a; b < D; ++b) R(a, b) = Rm(a, b);
    }
    art_stress_[i] = R;
    as_on_[i] = R[0] != 0.0 || R[1] != 0.0 || R[2] != 0.0 || R[3] != 0.0 || R[4] != 0.0 || R[5] != 0.0;
  }
}

// ---- forces: momentum and energy ------------------------------------------------------------

template <int D>
void SphSystem<D>::internal_forces(double time) {
  const size_t n = p.n_real;
  const bool axi = opt_.axisymmetric;
  const double alpha = opt_.alpha, beta = opt_.beta;
  const bool use_as = any_art_stress_;
  const double as_n = opt_.art_stress_n;
  const double inv_shape_dp = 1.0 / kernel_.shape(1.0 / opt_.h_factor);
  if (active_.size() != p.size()) {  // rates() sets it; guard for a caller that did not run them
    active_.resize(p.size());
    for (size_t k = 0; k < p.size(); ++k)
      active_[k] = (p.pt.status[k < n ? k : p.ghost_source[k]] & kEroded) ? 0 : 1;
    pair_cache_ok_ = false;
  }
  if (!pair_cache_ok_) fill_pair_cache();
  // Per point (ghosts included): A_k = S_k B_k^-1 with S = sigma (r sigma axisymmetric), so a
  // pair's stress force is m_j (A_i + A_j) grad W / (eta_i eta_j) (seed Eq. 6 form: A_k / eta_k^2).
  const bool sq = opt_.rho_squared_form;
  using MatD = std::array<double, D * D>;
  // What the pair loop reads of a neighbour, A included, packed together (random access dominates).
  fpk_.resize(p.size());
  ForcesPacked* const pk = fpk_.data();
#pragma omp parallel for schedule(static)
  for (size_t k = 0; k < p.size(); ++k) {
    ForcesPacked& pkk = pk[k];
    pkk.x = p.x[k];
    pkk.v = p.vp[k];
    pkk.h = p.h[k];
    pkk.c = p.pt.c[k];
    pkk.eta = p.eta_w[k];
    pkk.ieta = 1.0 / p.eta_w[k];
    pkk.m = planar_mass(k);
    pkk.q = p.visc_q[k < n ? k : p.ghost_source[k]];
    Sym3 sg = p.pt.s[k];
    const bool er = p.pt.status[k] & kEroded;
    if (er) sg = Sym3{};
    const double pr = er ? 0.0 : p.pt.p[k];
    sg[0] -= pr; sg[1] -= pr; sg[2] -= pr;
    if (axi) sg *= std::abs(p.x[k][0]);
    const double scale = sq ? pkk.ieta * pkk.ieta : 1.0;
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) {
        double acc = 0.0;
        for (int c = 0; c < D; ++c) acc += sg(a, c) * p.Binv[k](c, b);
        pkk.A[b * D + a] = acc * scale;  // column-major: the pair loop runs over contiguous a
      }
  }
  const uint32_t* const offs = nlist_.offsets().data();
#pragma omp parallel for schedule(dynamic, 256)
  for (size_t i = 0; i < n; ++i) {
    Vec<D> acc{};
    double de = 0.0, de_visc = 0.0, mu_max = 0.0;
    const Vec<D> xi = p.x[i], vi = p.vp[i];
    const double hi = p.h[i], ci = p.pt.c[i], eti = p.eta_w[i], ieti = 1.0 / eti;
    const MatD Ai = pk[i].A;
    const bool eroded_i = p.pt.status[i] & kEroded;
    if (!active_[i]) {  // eroded before this step: no pair forces, no heating (body forces only)
      p.a[i] = Vec<D>{};
      p.de[i] = 0.0;
      p.mu_max[i] = 0.0;
      p.de_visc[i] = 0.0;
      continue;
    }
    // Pairs with an eroded neighbour are skipped on both sides, so pair forces stay equal and
    // opposite (momentum exact) and match the velocity gradient of the rates (energy exact).
    // The pair cache holds the active partners inside the support with f from rates().
    const uint32_t* const cj = pair_j_.data() + offs[i];
    const double* const cf = pair_f_.data() + offs[i];
    const uint32_t cnt = pair_n_[i];
    const bool as_i = use_as && as_on_[i];
    [[maybe_unused]] V2 xi2{}, vi2{}, acc2{};
    [[maybe_unused]] double acc_z = 0.0;  // D = 3: acc2 holds components 0, 1
    if constexpr (D >= 2) { xi2 = V2{xi[0], xi[1]}; vi2 = V2{vi[0], vi[1]}; }
    for (uint32_t c = 0; c < cnt; ++c) {
      const uint32_t j = cj[c];
      const double f = cf[c];
      const ForcesPacked& q = pk[j];
      Vec<D> dx, dv;
      double r2, vr;
      [[maybe_unused]] V2 dx2, dv2;
      if constexpr (D == 2) {
        dx2 = xi2 - load2(q.x);
        dv2 = vi2 - load2(q.v);
        r2 = 0.0 + dx2[0] * dx2[0] + dx2[1] * dx2[1];
        vr = 0.0 + dv2[0] * dx2[0] + dv2[1] * dx2[1];
        dx[0] = dx2[0]; dx[1] = dx2[1];
        dv[0] = dv2[0]; dv[1] = dv2[1];
      } else if constexpr (D == 3) {
        dx2 = xi2 - V2{q.x[0], q.x[1]};
        dv2 = vi2 - V2{q.v[0], q.v[1]};
        dx[0] = dx2[0]; dx[1] = dx2[1]; dx[2] = xi[2] - q.x[2];
        dv[0] = dv2[0]; dv[1] = dv2[1]; dv[2] = vi[2] - q.v[2];
        r2 = 0.0 + dx2[0] * dx2[0] + dx2[1] * dx2[1] + dx[2] * dx[2];
        vr = 0.0 + dv2[0] * dx2[0] + dv2[1] * dx2[1] + dv[2] * dx[2];
      } else {
        dx = xi - q.x;
        r2 = norm2(dx);
        dv = vi - q.v;
        vr = dot(dv, dx);
      }
      // Monaghan (1992) viscosity, on approach only.
      double visc = 0.0;
      if (vr < 0.0) {
        const double hij = 0.5 * (hi + q.h);
        const double mu = hij * vr / (r2 + 0.01 * hij * hij);
        const double cij = 0.5 * (ci + q.c);
        const double etaij = 0.5 * (eti + q.eta);
        const double qij = 0.5 * (pk[i].q + q.q);  // viscosity switch (1 without one)
        visc = (-alpha * qij * cij * mu + beta * qij * mu * mu) / etaij;
        mu_max = std::max(mu_max, -mu);
      }
      // Momentum in the (sigma_i + sigma_j) / (rho_i rho_j) form (Monaghan 1992 Eq. 3.4 family)
      // with corrected gradients: exactly conservative with the sigma:D energy, and free of the
      // spurious force a uniform pressure feels across a density jump in the seed Eq. 6 form.
      const double w_ij = sq ? 1.0 : ieti * q.ieta;
      const MatD& Aj = q.A;
      const double mj = q.m;
      Vec<D> g;
      if constexpr (D == 2) {
        V2 g2 = -visc * dx2;
        g2 += (w_ij * (V2{Ai[0], Ai[1]} + V2{Aj[0], Aj[1]})) * dx2[0];
        g2 += (w_ij * (V2{Ai[2], Ai[3]} + V2{Aj[2], Aj[3]})) * dx2[1];
        g[0] = g2[0]; g[1] = g2[1];
      } else if constexpr (D == 3) {
        V2 g01 = -visc * dx2;
        double gz = -visc * dx[2];
        for (int b = 0; b < 3; ++b) {
          g01 += (w_ij * (V2{Ai[3 * b], Ai[3 * b + 1]} + V2{Aj[3 * b], Aj[3 * b + 1]})) * dx[b];
          gz += w_ij * (Ai[3 * b + 2] + Aj[3 * b + 2]) * dx[b];
        }
        g[0] = g01[0]; g[1] = g01[1]; g[2] = gz;
      } else {
        for (int a = 0; a < D; ++a) g[a] = -visc * dx[a];
        for (int b = 0; b < D; ++b)
          for (int a = 0; a < D; ++a) g[a] += w_ij * (Ai[b * D + a] + Aj[b * D + a]) * dx[b];
      }
      if (as_i || (use_as && as_on_[j])) {
        // Artificial stress: f_ij = W(r) / W(dp), dp = h / h_factor the particle spacing.
        const double r = std::sqrt(r2);
        const double hinv = 2.0 / (hi + q.h);
        const double fij = kernel_.shape(r * hinv) * inv_shape_dp;
        const double fn = as_n == 4.0 ? (fij * fij) * (fij * fij) : std::pow(fij, as_n);
        const Sym3 Ras = (fn * ieti * q.ieta) * (art_stress_[i] + art_stress_[j]);
        double as_work = 0.0;
        for (int a = 0; a < D; ++a) {
          double sa = 0.0;
          for (int b = 0; b < D; ++b) sa += Ras(a, b) * dx[b];
          g[a] += sa;
          as_work += dv[a] * sa;
        }
        de -= 0.5 * mj * f * as_work;  // its pair work, shared half and half: energy stays exact
      }
      const double mf = mj * f;
      if constexpr (D == 2) acc2 += V2{g[0], g[1]} * mf;
      else if constexpr (D == 3) { acc2 += V2{g[0], g[1]} * mf; acc_z += g[2] * mf; }
      else for (int a = 0; a < D; ++a) acc[a] += g[a] * mf;
      // Viscous heating (the dissipative part of the pair work).
      if (visc != 0.0) {
        de += 0.5 * mf * visc * vr;
        de_visc += 0.5 * mf * visc * vr;
      }
    }
    if constexpr (D == 2) { acc[0] = acc2[0]; acc[1] = acc2[1]; }
    if constexpr (D == 3) { acc[0] = acc2[0]; acc[1] = acc2[1]; acc[2] = acc_z; }
    // rho_w: the density of the weights (eta_w / r axisymmetric), used by the hoop term.
    const double rho_w = axi ? eti / std::abs(xi[0]) : eti;
    if (axi && !eroded_i) {
      const double r = xi[0];
      const double sig_tt = p.pt.s[i][2] - p.pt.p[i];
      acc[0] -= sig_tt / (rho_w * r);
    }
    // Stress power sigma : D / rho with the velocity gradient of the rates pass: the same D the
    // density and the deviator advanced with (de = p/rho^2 drho holds particle by particle) and
    // the same weights as the momentum sums above, so total energy is conserved.
    // A point eroding in this step has zero stress and still takes its share of the pair forces
    // and of the viscous heating (its partners feel the reactions).
    if (!eroded_i) de += stress_power(i);
    p.a[i] = acc;
    p.de[i] = de;
    p.mu_max[i] = mu_max;
    p.de_visc[i] = de_visc;
  }
}

// ---- time step, energy, checks -----------------------------------------------------------

template <int D>
void SphSystem<D>::stable_dt(StepLimit& limit) const {
  const size_t n = p.n_real;
  double best = limit.dt;
  size_t who = n;
  for (size_t i = 0; i < n; ++i) {
    if (p.pt.status[i] & kEroded) continue;
    const double c = p.pt.c[i];
    const double denom = c + 1.2 * (opt_.alpha * c + opt_.beta * p.mu_max[i]);
    double dt = denom > 0.0 ? opt_.cfl * p.h[i] / denom : std::numeric_limits<double>::infinity();
    const double amag = norm(p.a[i]);
    if (amag > 0.0) dt = std::min(dt, opt_.cfl * std::sqrt(p.h[i] / amag));
    if (dt < best) { best = dt; who = i; }
  }
  if (who < n) limit.consider_lazy(best, [&] { return describe(who); }, who);
}

template <int D>
EnergyReport SphSystem<D>::energy() const {
  EnergyReport e;
  for (size_t i = 0; i < p.n_real; ++i) {
    const double k = 0.5 * p.m[i] * norm2(p.v[i]);
    const double u = p.m[i] * p.pt.e[i];
    if (p.pt.status[i] & kEroded) e.eroded += k + u;
    else { e.kinetic += k; e.internal += u; }
  }
  return e;
}

template <int D>
Vec<D> SphSystem<D>::momentum() const {
  Vec<D> mom{};
  for (size_t i = 0; i < p.n_real; ++i) mom += p.m[i] * p.v[i];
  return mom;
}

template <int D>
void SphSystem<D>::check_state(double time) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // Every bad particle is counted; the message names the five worst (non-finite values first,
  // then the most negative density or h), the error itself the worst one.
  const size_t n = p.n_real;
  BadPoints bad;
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < n; ++i) {
    const double rho = p.pt.rho[i], h = p.h[i];
    if (!(std::isfinite(rho) && rho > 0.0)) bad.offer(i, BadPoints::below_zero(rho), "density is not finite and positive");
    else if (!std::isfinite(p.pt.e[i])) bad.offer(i, kInf, "specific internal energy is not finite");
    else if (!std::isfinite(p.pt.p[i])) bad.offer(i, kInf, "pressure is not finite");
    else if (!(std::isfinite(h) && h > 0.0)) bad.offer(i, BadPoints::below_zero(h), "smoothing length collapsed");
    else {
      bool finite = true;
      for (int k = 0; k < D; ++k) finite = finite && std::isfinite(p.x[i][k]) && std::isfinite(p.v[i][k]);
      if (!finite) bad.offer(i, kInf, "position or velocity is not finite");
    }
  }
  if (bad.empty()) return;
  auto state = [&](size_t i) {
    return fmt::format("rho = {:.6g}, e = {:.6g}, p = {:.6g}, h = {:.6g}", p.pt.rho[i], p.pt.e[i], p.pt.p[i], p.h[i]);
  };
  const auto& w = bad.worst().front();
  throw NumericalError(describe(w.index), time,
                       fmt::format("{} ({}); {}", w.what, state(w.index),
                                   bad.summary("particle", [&](const BadPoints::Entry& e) {
                                     return fmt::format("{}: {} ({})", describe(e.index), e.what, state(e.index));
                                   })));
}

template <int D>
bool SphSystem<D>::erode_point(size_t i, double time) {
  // The time-step floor's erosion: out of the continuum from the next step's rates on (see
  // active_); no stress; its kinetic and internal energy now count as eroded (energy()).
  if (i >= p.n_real || (p.pt.status[i] & kEroded)) return false;
  p.pt.status[i] |= kEroded;
  p.pt.s[i] = Sym3{};
  p.pt.p[i] = 0.0;
  return true;
}

template class SphSystem<1>;
template class SphSystem<2>;
template class SphSystem<3>;

}  // namespace bastion
