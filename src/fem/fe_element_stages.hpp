#pragma once
// One continuum element (4-node quad, 8-node hex) through each stage of a step: its rates
// (geometry and velocity gradient), its material-point update, its corner forces. FeBody calls
// them in two ways with the same results to the bit (each element's arithmetic is the same):
//   - staged (rates(), update_materials(), internal_forces() over all elements in turn), the
//     geometry kept per element in FeBlock::geom between the rates and the forces;
//   - in one pass, element by element (FeBody::advance_points, fe_element_pass.cpp), the
//     geometry local: a run holds no geometry cache (392 B a hex, 128 a quad; the speed was
//     measured the same, docs/validation.md, "FE elements in one pass").
// Not a public API; formulas with their references are here, beside the code.
#include <cmath>
#include <cstddef>

#include "fem/fe_body.hpp"
#include "fem/fe_body_detail.hpp"
#include "fem/fe_geometry_cache.hpp"
#include "fem/fe_hex_kernels.hpp"
#include "fem/fe_kernels.hpp"
#include "solver/bad_points.hpp"

namespace bastion::fe::detail {

/// Quad rates of element e: its geometry g, r_c (1 planar) and hourglass mode rates q (with
/// `hourglass`), and L, vol and length into the block. False for a non-positive area, which is
/// offered to `bad` (global number g0 + e).
inline bool quad_rates(FeBlock& b, size_t e, const FeNodes<2>& nodes, bool axi, bool hourglass, QuadGeom& g,
                       double& rc, double q[2], size_t g0, BadPoints& bad) {
  const int* conn = b.conn.data() + 4 * e;
  double x[4], y[4], vx[4], vy[4];
  for (int c = 0; c < 4; ++c) {
    const int n = conn[c];
    x[c] = nodes.x[n][0]; y[c] = nodes.x[n][1];
    vx[c] = nodes.v[n][0]; vy[c] = nodes.v[n][1];
  }
  quad_geometry_into(g, x, y);
  if (!(g.area > 0.0)) {  // vol keeps the signed area for the message and the last output
    b.vol[e] = g.area;
    bad.offer(g0 + e, BadPoints::below_zero(g.area), "negative or zero area (inverted element)");
    return false;
  }
  // L_ij = (1/A) sum_I v_iI B_jI [FB81 Eq. 18]; axisymmetric hoop rate v_r/r at the centre.
  const double ia = 1.0 / g.area;
  Mat3 L;
  for (int c = 0; c < 4; ++c) {
    L(0, 0) += vx[c] * g.bx[c]; L(0, 1) += vx[c] * g.by[c];
    L(1, 0) += vy[c] * g.bx[c]; L(1, 1) += vy[c] * g.by[c];
  }
  L(0, 0) *= ia; L(0, 1) *= ia; L(1, 0) *= ia; L(1, 1) *= ia;
  double vol = g.area;
  rc = 1.0;
  if (axi) {
    rc = 0.25 * (x[0] + x[1] + x[2] + x[3]);
    const double vrc = 0.25 * (vx[0] + vx[1] + vx[2] + vx[3]);
    L(2, 2) = vrc / rc;
    vol = rc * g.area;  // m^3 per radian
  }
  if (hourglass) quad_hourglass_rates(g, vx, vy, q);
  b.L[e] = L;
  b.vol[e] = vol;
  b.length[e] = quad_length(x, y, g.area);
  return true;
}

/// Hex rates: as quad_rates, the volume instead of the area; hv the hourglass base-vector
/// rates sum_I v_iI Gamma_aI at hv[4 i + a]. The arithmetic is fe_hex_kernels.hpp's, which
/// hex_pass_batch runs on four hexes at once.
inline bool hex_rates(FeBlock& b, size_t e, const FeNodes<3>& nodes, bool hourglass, HexGeom& g, double hv[12],
                      size_t g0, BadPoints& bad) {
  const int* conn = b.conn.data() + 8 * e;
  double x[8], y[8], z[8], v[3][8];
  for (int c = 0; c < 8; ++c) {
    const int n = conn[c];
    x[c] = nodes.x[n][0]; y[c] = nodes.x[n][1]; z[c] = nodes.x[n][2];
    v[0][c] = nodes.v[n][0]; v[1][c] = nodes.v[n][1]; v[2][c] = nodes.v[n][2];
  }
  hex_step_geometry<double>(g, x, y, z);
  if (!(g.vol > 0.0)) {
    b.vol[e] = g.vol;
    bad.offer(g0 + e, BadPoints::below_zero(g.vol), "negative or zero volume (inverted element)");
    return false;
  }
  double L[3][3];
  hex_step_velocity_gradient<double>(g, v, L);
  if (hourglass) hex_step_hourglass_rates<double>(v, hv);
  Mat3& Le = b.L[e];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Le(i, j) = L[i][j];
  b.vol[e] = g.vol;
  b.length[e] = hex_step_length<double>(x, y, z, g.vol);
  return true;
}

/// The one material-point update of continuum element e (not eroded, rates done) over dt;
/// dt <= 0 (the start) evaluates the EOS only. Returns the point's new state (what b.pt now
/// holds for e: returned, not copied into a caller's struct, whose wide loads of the narrow
/// stores stalled the pass); kEroded set in it: the element erodes in this update (its stress
/// and bulk viscosity are then zero).
inline PointState update_point(FeBlock& b, const FePart& part, const Material& mat, size_t e, double dt) {
  PointState st = b.pt.gather(e);
  const double rho_new = b.mass[e] / b.vol[e];
  const Mat3& L = b.L[e];
  if (dt <= 0.0) {
    st.rho = rho_new;
    mat.evaluate_eos(st);
    b.pt.scatter(e, st);
    b.q[e] = 0.0;
    return st;
  }
  // Energy (per unit mass) over the step, trapezoidal in the stress [LSD "Energy"]:
  //   e1 = e0 + dt v_mid (sigma0 + sigma1)/2 : D  -  dt v_mid q tr D,
  // v_mid the mean specific volume. The EOS sees the predictor e0 + dt v_mid sigma0 : D.
  const Sym3 d = sym_part(L);
  const double dkk = d.trace();
  const double q = bulk_q(part.bulk_viscosity, rho_new, b.length[e], st.c, dkk);
  const double vmid = 0.5 * (1.0 / st.rho + 1.0 / rho_new);
  const double w0 = ddot(cauchy(st.s, st.p), d);
  const double e0 = st.e;
  st.rho = rho_new;
  st.e = e0 + dt * vmid * (w0 - q * dkk);
  mat.update(st, StepInput{L, dt, b.length[e]});
  const double w1 = ddot(cauchy(st.s, st.p), d);
  st.e = e0 + dt * vmid * (0.5 * (w0 + w1) - q * dkk);
  b.q[e] = q;
  // Part erosion criteria on top of the material's own.
  if (part.erode_plastic_strain > 0.0 && st.eps_p >= part.erode_plastic_strain) st.status |= kEroded;
  if (part.erode_volumetric_strain > 0.0 && std::abs(std::log(b.vol[e] / b.vol0[e])) >= part.erode_volumetric_strain)
    st.status |= kEroded;
  if (st.status & kEroded) {
    st.s = Sym3{};
    st.p = 0.0;
    b.q[e] = 0.0;
  }
  b.pt.scatter(e, st);
  return st;
}

/// What the corner forces read of the point: the Cauchy stress with the bulk viscosity, Pa, the
/// density and the sound speed (from the arrays, or from the update just made: the pass reads
/// the local copy, not the arrays it has just written).
struct ForceState {
  Sym3 sigma;
  double rho, c;
};
inline ForceState force_state(const FeBlock& b, size_t e) {
  return {cauchy(b.pt.s[e], b.pt.p[e] + b.q[e]), b.pt.rho[e], b.pt.c[e]};
}
inline ForceState force_state(const PointState& st, double q) { return {cauchy(st.s, st.p + q), st.rho, st.c}; }

/// What the corner forces of a block need besides the element: its hourglass control and dt.
struct ForceOptions {
  bool axisymmetric = false;
  bool stiffness = false;  // stiffness hourglass (else viscous)
  double Qh = 0.0;         // hourglass coefficient, 0 = off
  double dt = 0.0;         // s, the step just taken (stiffness hourglass)
};

inline ForceOptions force_options(const FePart& part, bool axisymmetric, double dt) {
  return {axisymmetric, part.hourglass.type == HourglassOptions::Type::Stiffness, part.hourglass.coefficient, dt};
}

/// An eroded element: no corner forces, no hourglass power.
template <int D>
inline void no_forces(Vec<D>* f, int corners, double& hg_power) {
  for (int c = 0; c < corners; ++c) f[c] = Vec<D>{};
  hg_power = 0.0;
}

/// Quad corner forces f[0..3] from the stress and the hourglass control; gm: quad_rates'
/// geometry, ps: the point's stress. hg_power: the hourglass forces' power, W (per metre or per radian).
inline void quad_forces(FeBlock& b, size_t e, const QuadForceGeom& gm, const ForceState& ps, const ForceOptions& o,
                        Vec<2>* f, double& hg_power) {
  const double area = gm.area, rc = gm.rc;
  const double* const bx = gm.bx;
  const double* const by = gm.by;
  const double* const gamma = gm.gamma;
  const Sym3& sg = ps.sigma;
  // f_iI = -V sigma_ij B_jI / A [FB81 Eq. 19]; planar V = A (r_c = 1); axisymmetric V = r_c A
  // per radian plus the hoop term -A sigma_tt / 4 on f_r (d/dv_rI of the power r_c A sigma_tt v_rc / r_c).
  const double sxx = sg[0], syy = sg[1], sxy = sg[Sym3::XY], stt = sg[2];
  for (int c = 0; c < 4; ++c) {
    f[c][0] = -rc * (sxx * bx[c] + sxy * by[c]);
    f[c][1] = -rc * (sxy * bx[c] + syy * by[c]);
    if (o.axisymmetric) f[c][0] -= 0.25 * area * stt;
  }
  // Hourglass [FB81 Eq. 42-45]: qdot_i = sum_I v_iI gamma_I, f_iI -= Q_i gamma_I with
  // viscous Q_i = Qh rho c sqrt(A) qdot_i (the 2D analogue of LS-DYNA's
  // Qh rho c V^(2/3)/4 at the same fraction of critical damping) or stiffness
  // Q_i += k qdot_i dt with k = Qh (rho c^2) / 2 (hourglass frequency^2 = 8 Qh c^2 / A);
  // both per radian (times r_c) axisymmetric.
  if (!(o.Qh > 0.0)) {
    hg_power = 0.0;
    return;
  }
  const double qx = gm.q[0], qy = gm.q[1];  // sum_I v_iI gamma_I
  const double rho = ps.rho, cs = ps.c;
  double Fx, Fy, P;
  if (!o.stiffness) {
    const double ah = o.Qh * rho * cs * std::sqrt(area) * rc;
    Fx = ah * qx; Fy = ah * qy;
    P = Fx * qx + Fy * qy;
  } else {
    const double k = 0.5 * o.Qh * rho * cs * cs * rc;
    double* h = b.hg.data() + 2 * e;
    const double hx0 = h[0], hy0 = h[1];
    h[0] += k * qx * o.dt; h[1] += k * qy * o.dt;
    Fx = h[0]; Fy = h[1];
    P = 0.5 * ((hx0 + h[0]) * qx + (hy0 + h[1]) * qy);
  }
  for (int c = 0; c < 4; ++c) { f[c][0] -= Fx * gamma[c]; f[c][1] -= Fy * gamma[c]; }
  hg_power = P;
}

/// Hex corner forces f[0..7], as quad_forces; gm: hex_rates' geometry (the arithmetic:
/// fe_hex_kernels.hpp, hex_step_forces).
inline void hex_forces(FeBlock& b, size_t e, const HexForceGeom& gm, const ForceState& ps, const ForceOptions& o,
                       Vec<3>* f, double& hg_power) {
  const Mat3& Lm = b.L[e];
  const double L[3][3] = {{Lm(0, 0), Lm(0, 1), Lm(0, 2)}, {Lm(1, 0), Lm(1, 1), Lm(1, 2)}, {Lm(2, 0), Lm(2, 1), Lm(2, 2)}};
  const double sg[6] = {ps.sigma[0], ps.sigma[1], ps.sigma[2], ps.sigma[Sym3::XY], ps.sigma[Sym3::YZ], ps.sigma[Sym3::ZX]};
  double* h = o.stiffness && o.Qh > 0.0 ? b.hg.data() + 12 * e : nullptr;
  double fc[8][3];
  hg_power = hex_step_forces<double>(gm.vol, gm.b, gm.ahg, gm.hv, L, sg, ps.rho, ps.c, HexHourglass{o.Qh, o.stiffness, o.dt}, h, fc);
  for (int c = 0; c < 8; ++c)
    for (int i = 0; i < 3; ++i) f[c][i] = fc[c][i];
}

/// Four hexes e0 .. e0 + 3 through their rates, material update and corner forces together:
/// the geometry and the forces in the lanes of core/batch.hpp (one hex a lane, the bits of
/// hex_rates and hex_forces), the material update one hex at a time. False, with nothing
/// changed, when one of them is eroded or has a non-positive volume: the caller then takes them
/// one by one (and reports the inverted one). eroded[l]: set where hex e0 + l erodes in its update.
inline bool hex_pass_batch(FeBlock& b, const FePart& part, const Material& mat, size_t e0, double dt,
                           const FeNodes<3>& nodes, bool hourglass, const ForceOptions& o, Vec<3>* fs, double* hgp,
                           uint8_t* eroded) {
  for (int l = 0; l < kBatch; ++l)
    if (b.pt.status[e0 + l] & kEroded) return false;
  const int* conn = b.conn.data() + 8 * e0;
  // Each Batch built from four scalars in registers: lanes written one by one in memory and
  // read back as a vector would stall on store forwarding.
  Batch x[8], y[8], z[8], v[3][8];
  for (int c = 0; c < 8; ++c) {
    const Vec<3>& x0 = nodes.x[conn[c]];
    const Vec<3>& x1 = nodes.x[conn[8 + c]];
    const Vec<3>& x2 = nodes.x[conn[16 + c]];
    const Vec<3>& x3 = nodes.x[conn[24 + c]];
    x[c] = Batch{x0[0], x1[0], x2[0], x3[0]};
    y[c] = Batch{x0[1], x1[1], x2[1], x3[1]};
    z[c] = Batch{x0[2], x1[2], x2[2], x3[2]};
    const Vec<3>& v0 = nodes.v[conn[c]];
    const Vec<3>& v1 = nodes.v[conn[8 + c]];
    const Vec<3>& v2 = nodes.v[conn[16 + c]];
    const Vec<3>& v3 = nodes.v[conn[24 + c]];
    for (int i = 0; i < 3; ++i) v[i][c] = Batch{v0[i], v1[i], v2[i], v3[i]};
  }
  HexStepGeom<Batch> g;
  hex_step_geometry<Batch>(g, x, y, z);
  for (int l = 0; l < kBatch; ++l)
    if (!(g.vol[l] > 0.0)) return false;
  Batch L[3][3], hv[12] = {};
  hex_step_velocity_gradient<Batch>(g, v, L);
  if (hourglass) hex_step_hourglass_rates<Batch>(v, hv);
  const Batch len = hex_step_length<Batch>(x, y, z, g.vol);
  double sgl[6][kBatch], rhol[kBatch], csl[kBatch];
  bool gone[kBatch];
  for (int l = 0; l < kBatch; ++l) {
    const size_t e = e0 + l;
    Mat3& Le = b.L[e];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) Le(i, j) = L[i][j][l];
    b.vol[e] = g.vol[l];
    b.length[e] = len[l];
    const PointState st = update_point(b, part, mat, e, dt);
    gone[l] = st.status & kEroded;
    const ForceState ps = force_state(st, b.q[e]);
    sgl[0][l] = ps.sigma[0]; sgl[1][l] = ps.sigma[1]; sgl[2][l] = ps.sigma[2];
    sgl[3][l] = ps.sigma[Sym3::XY]; sgl[4][l] = ps.sigma[Sym3::YZ]; sgl[5][l] = ps.sigma[Sym3::ZX];
    rhol[l] = ps.rho;
    csl[l] = ps.c;
  }
  Batch sg[6];
  for (int k = 0; k < 6; ++k) sg[k] = Batch{sgl[k][0], sgl[k][1], sgl[k][2], sgl[k][3]};
  const Batch rho{rhol[0], rhol[1], rhol[2], rhol[3]}, cs{csl[0], csl[1], csl[2], csl[3]};
  const bool stiff = o.stiffness && o.Qh > 0.0;
  Batch h[12] = {};
  if (stiff) {
    const double* h0 = b.hg.data() + 12 * e0;
    for (int k = 0; k < 12; ++k) h[k] = Batch{h0[k], h0[12 + k], h0[24 + k], h0[36 + k]};
  }
  Batch f[8][3];
  const Batch P = hex_step_forces<Batch>(g.vol, &g.b[0][0], &g.ahg[0][0], hv, L, sg, rho, cs,
                                         HexHourglass{o.Qh, o.stiffness, o.dt}, h, f);
  for (int l = 0; l < kBatch; ++l) {
    const size_t e = e0 + l;
    if (gone[l]) {
      eroded[e] = 1;
      no_forces(fs + 8 * e, 8, hgp[e]);
      continue;
    }
    Vec<3>* fe = fs + 8 * e;
    for (int c = 0; c < 8; ++c)
      for (int i = 0; i < 3; ++i) fe[c][i] = f[c][i][l];
    hgp[e] = P[l];
    if (stiff)
      for (int k = 0; k < 12; ++k) b.hg[12 * e + k] = h[k][l];
  }
  return true;
}

}  // namespace bastion::fe::detail
