// The hex step kernels (fem/fe_hex_kernels.hpp) on four hexes at once give each hex the bits of
// the one-hex call, and the one-hex geometry the bits of the component-lane hex_geometry
// (fe_kernels.hpp): random distorted hexes, velocities and stresses, no hourglass control and
// both of its forms.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "fem/fe_hex_kernels.hpp"
#include "fem/fe_kernels.hpp"

namespace bastion::fe {
namespace {

bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

struct Hex {
  double x[8], y[8], z[8], v[3][8], sg[6], h[12];
  double rho, c;
};

Hex random_hex(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> jitter(-0.2, 0.2), vel(-300.0, 300.0), stress(-5e8, 5e8),
      scale(1e-3, 1.0);
  const double s = scale(rng);
  Hex h;
  for (int I = 0; I < 8; ++I) {
    h.x[I] = s * (0.5 * (1 + kHexXi[I]) + jitter(rng));
    h.y[I] = s * (0.5 * (1 + kHexEta[I]) + jitter(rng));
    h.z[I] = s * (0.5 * (1 + kHexZeta[I]) + jitter(rng));
    for (int i = 0; i < 3; ++i) h.v[i][I] = vel(rng);
  }
  for (double& x : h.sg) x = stress(rng);
  for (double& x : h.h) x = 1e-3 * stress(rng);
  h.rho = 7850.0 * (1.0 + jitter(rng));
  h.c = 5000.0 * (1.0 + jitter(rng));
  return h;
}

TEST(FemHexBatch, OneHexStepGeometryGivesTheLanesBits) {
  std::mt19937_64 rng(7);
  for (int n = 0; n < 2000; ++n) {
    const Hex h = random_hex(rng);
    HexGeom lanes, step;
    hex_geometry_into(lanes, h.x, h.y, h.z, false);
    hex_step_geometry<double>(step, h.x, h.y, h.z);
    ASSERT_TRUE(same(lanes.vol, step.vol)) << n;
    for (int j = 0; j < 3; ++j)
      for (int I = 0; I < 8; ++I) ASSERT_TRUE(same(lanes.b[j][I], step.b[j][I])) << n;
    for (int m = 0; m < 4; ++m)
      for (int j = 0; j < 3; ++j) ASSERT_TRUE(same(lanes.ahg[m][j], step.ahg[m][j])) << n;
    ASSERT_TRUE(same(hex_length(h.x, h.y, h.z, lanes.vol), hex_step_length<double>(h.x, h.y, h.z, step.vol))) << n;
  }
}

TEST(FemHexBatch, FourLanesGiveFourOneHexCalls) {
  std::mt19937_64 rng(11);
  for (const HexHourglass hg : {HexHourglass{0.0, false, 0.0}, HexHourglass{0.1, false, 0.0},
                                HexHourglass{0.1, true, 1e-7}}) {
    for (int n = 0; n < 500; ++n) {
      Hex h[kBatch];
      for (Hex& e : h) e = random_hex(rng);
      // Four at once.
      Batch x[8], y[8], z[8], v[3][8], sg[6], hb[12], rho, cs;
      for (int l = 0; l < kBatch; ++l) {
        for (int I = 0; I < 8; ++I) {
          x[I][l] = h[l].x[I]; y[I][l] = h[l].y[I]; z[I][l] = h[l].z[I];
          for (int i = 0; i < 3; ++i) v[i][I][l] = h[l].v[i][I];
        }
        for (int k = 0; k < 6; ++k) sg[k][l] = h[l].sg[k];
        for (int k = 0; k < 12; ++k) hb[k][l] = h[l].h[k];
        rho[l] = h[l].rho;
        cs[l] = h[l].c;
      }
      HexStepGeom<Batch> g;
      hex_step_geometry<Batch>(g, x, y, z);
      Batch L[3][3], hv[12], f[8][3];
      hex_step_velocity_gradient<Batch>(g, v, L);
      hex_step_hourglass_rates<Batch>(v, hv);
      const Batch len = hex_step_length<Batch>(x, y, z, g.vol);
      const Batch P = hex_step_forces<Batch>(g.vol, &g.b[0][0], &g.ahg[0][0], hv, L, sg, rho, cs, hg, hb, f);
      // One at a time.
      for (int l = 0; l < kBatch; ++l) {
        const Hex& e = h[l];
        HexGeom g1;
        hex_step_geometry<double>(g1, e.x, e.y, e.z);
        double L1[3][3], hv1[12], f1[8][3], h1[12];
        std::memcpy(h1, e.h, sizeof h1);
        hex_step_velocity_gradient<double>(g1, e.v, L1);
        hex_step_hourglass_rates<double>(e.v, hv1);
        const double len1 = hex_step_length<double>(e.x, e.y, e.z, g1.vol);
        const double P1 = hex_step_forces<double>(g1.vol, &g1.b[0][0], &g1.ahg[0][0], hv1, L1, e.sg, e.rho, e.c, hg, h1, f1);
        ASSERT_TRUE(same(g.vol[l], g1.vol));
        ASSERT_TRUE(same(len[l], len1));
        ASSERT_TRUE(same(P[l], P1));
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) ASSERT_TRUE(same(L[i][j][l], L1[i][j]));
        for (int k = 0; k < 12; ++k) {
          ASSERT_TRUE(same(hv[k][l], hv1[k]));
          ASSERT_TRUE(same(hb[k][l], h1[k]));
        }
        for (int c = 0; c < 8; ++c)
          for (int i = 0; i < 3; ++i) ASSERT_TRUE(same(f[c][i][l], f1[c][i])) << "corner " << c;
      }
    }
  }
}

}  // namespace
}  // namespace bastion::fe
