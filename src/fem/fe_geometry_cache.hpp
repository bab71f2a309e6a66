#pragma once
// The element geometry that the staged rates() computes and internal_forces() reuses
// (FeBlock::geom): the nodes do not move between the two stages, so the forces need not gather
// the coordinates again nor redo the geometry. advance_points (a run's steps) keeps each
// element's own QuadGeom / HexGeom instead; the force kernels read either through the views
// at the end.
//
// Layout per element (doubles), quad: [0] area A, [1..4] B_x, [5..8] B_y, [9..12] gamma,
// [13] r_c (1 planar), [14..15] hourglass mode rates sum_I v_iI gamma_I (x, y).
// Hex: [0] V, [1..24] B_iI (i-major), [25..36] a_4..a_7 (ahg, mode-major), [37..48] the
// hourglass base-vector rates sum_I v_iI Gamma_aI (i-major, 4 modes each).
#include <cstddef>

#include "fem/fe_kernels.hpp"

namespace bastion::fe {

inline constexpr size_t kQuadGeomStride = 16;
inline constexpr size_t kHexGeomStride = 49;

/// q: the hourglass mode rates (quad_hourglass_rates), or null without hourglass control.
inline void store_quad_geometry(double* gc, const QuadGeom& g, double rc, const double* q) {
  gc[0] = g.area;
  for (int c = 0; c < 4; ++c) {
    gc[1 + c] = g.bx[c];
    gc[5 + c] = g.by[c];
    gc[9 + c] = g.gamma[c];
  }
  gc[13] = rc;
  if (q) { gc[14] = q[0]; gc[15] = q[1]; }
}

/// The quad's hourglass mode rates q = sum_I v_iI gamma_I (x, y).
inline void quad_hourglass_rates(const QuadGeom& g, const double vx[4], const double vy[4], double q[2]) {
  double qx = 0.0, qy = 0.0;
  for (int c = 0; c < 4; ++c) { qx += vx[c] * g.gamma[c]; qy += vy[c] * g.gamma[c]; }
  q[0] = qx;
  q[1] = qy;
}

/// hv: the hourglass base-vector rates (fe_hex_kernels.hpp, hex_step_hourglass_rates), or null
/// without hourglass control.
inline void store_hex_geometry(double* gc, const HexGeom& g, const double* hv) {
  gc[0] = g.vol;
  for (int j = 0; j < 3; ++j)
    for (int c = 0; c < 8; ++c) gc[1 + 8 * j + c] = g.b[j][c];
  for (int m = 0; m < 4; ++m)
    for (int j = 0; j < 3; ++j) gc[25 + 3 * m + j] = g.ahg[m][j];
  if (hv)
    for (int k = 0; k < 12; ++k) gc[37 + k] = hv[k];
}

/// What the corner forces read of the rates' geometry, as pointers into either the staged layout
/// above or an element's own QuadGeom / HexGeom (advance_points: no copy).
struct QuadForceGeom {
  double area, rc;
  const double *bx, *by, *gamma;
  const double* q;  // hourglass mode rates (x, y)
};
struct HexForceGeom {
  double vol;
  const double* b;    // B_jI at b[8 j + I]
  const double* ahg;  // a_(4+m), j at ahg[3 m + j]
  const double* hv;   // sum_I v_iI Gamma_aI at hv[4 i + a]
};
inline QuadForceGeom quad_force_geom(const double* gc) { return {gc[0], gc[13], gc + 1, gc + 5, gc + 9, gc + 14}; }
inline QuadForceGeom quad_force_geom(const QuadGeom& g, double rc, const double q[2]) {
  return {g.area, rc, g.bx, g.by, g.gamma, q};
}
inline HexForceGeom hex_force_geom(const double* gc) { return {gc[0], gc + 1, gc + 25, gc + 37}; }
inline HexForceGeom hex_force_geom(const HexGeom& g, const double hv[12]) { return {g.vol, &g.b[0][0], &g.ahg[0][0], hv}; }

}  // namespace bastion::fe
