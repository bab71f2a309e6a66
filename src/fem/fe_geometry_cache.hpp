#pragma once
// The element geometry that rates() computes and internal_forces() reuses (FeBlock::geom): the
// nodes do not move between the two stages, so the forces need not gather the coordinates
// again nor redo the geometry (the hex's was a quarter of a 3D FE step). The values are the
// same doubles the forces used to recompute, so results are unchanged to the bit.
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

inline void store_quad_geometry(double* gc, const QuadGeom& g, double rc) {
  gc[0] = g.area;
  for (int c = 0; c < 4; ++c) {
    gc[1 + c] = g.bx[c];
    gc[5 + c] = g.by[c];
    gc[9 + c] = g.gamma[c];
  }
  gc[13] = rc;
}

/// The quad's hourglass mode rates qx, qy (the sums the forces stage used to form itself).
inline void store_quad_hourglass_rates(double* gc, const QuadGeom& g, const double vx[4], const double vy[4]) {
  double qx = 0.0, qy = 0.0;
  for (int c = 0; c < 4; ++c) { qx += vx[c] * g.gamma[c]; qy += vy[c] * g.gamma[c]; }
  gc[14] = qx;
  gc[15] = qy;
}

inline void store_hex_geometry(double* gc, const HexGeom& g) {
  gc[0] = g.vol;
  for (int j = 0; j < 3; ++j)
    for (int c = 0; c < 8; ++c) gc[1 + 8 * j + c] = g.b[j][c];
  for (int m = 0; m < 4; ++m)
    for (int j = 0; j < 3; ++j) gc[25 + 3 * m + j] = g.ahg[m][j];
}

/// sum_I v_iI Gamma_aI per direction i and mode a (v: [3][8] node velocities).
inline void store_hex_hourglass_rates(double* gc, const double v[3][8]) {
  for (int m = 0; m < 4; ++m) {
    const auto& G = kHexHg[m];
    for (int i = 0; i < 3; ++i) {
      double h = 0.0;
      for (int c = 0; c < 8; ++c) h += G[c] * v[i][c];
      gc[37 + 4 * i + m] = h;
    }
  }
}

}  // namespace bastion::fe
