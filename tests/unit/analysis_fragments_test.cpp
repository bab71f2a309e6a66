// Fragments of a broken body and its damage history (analysis/fragments.hpp) on lattices whose
// pieces are known: a block cut by a broken layer, the mirror counts of a quarter model, debris.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analysis/fragments.hpp"

using namespace bastion;

namespace {
// An nx x ny x nz lattice of spacing dp from the origin (centres at (i + 1/2) dp), 1 kg each;
// broken(i, j, k) marks the broken particles.
template <class F>
std::vector<FragmentPoint<3>> lattice(int nx, int ny, int nz, double dp, F broken) {
  std::vector<FragmentPoint<3>> p;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k)
        p.push_back({Vec<3>{{(i + 0.5) * dp, (j + 0.5) * dp, (k + 0.5) * dp}}, 1.0, !broken(i, j, k)});
  return p;
}
FragmentOptions options(double dp) {
  FragmentOptions o;
  o.link = 1.5 * dp;
  o.plane_band = 0.75 * dp;
  return o;
}

}  // namespace

TEST(Fragments, AnIntactBlockIsOnePiece) {
  const auto p = lattice(6, 5, 4, 0.01, [](int, int, int) { return false; });
  const FragmentResult r = find_fragments<3>(p, options(0.01));
  ASSERT_EQ(r.fragments.size(), 1u);
  EXPECT_EQ(r.fragments[0].particles, 120u);
  EXPECT_DOUBLE_EQ(r.whole_count, 1.0);
  EXPECT_DOUBLE_EQ(r.debris_mass, 0.0);
  EXPECT_DOUBLE_EQ(r.intact_mass, 120.0);
}

TEST(Fragments, ABrokenLayerOneParticleThickCutsTheBlock) {
  // Layer i = 4 broken: pieces of 4 and 5 columns (4 x 5 x 4 = 80 and 5 x 5 x 4 = 100 particles);
  // the intact particles across it are 2 spacings apart, beyond the 1.5-spacing link.
  const auto p = lattice(10, 5, 4, 0.02, [](int i, int, int) { return i == 4; });
  const FragmentResult r = find_fragments<3>(p, options(0.02));
  ASSERT_EQ(r.fragments.size(), 2u);
  EXPECT_EQ(r.fragments[0].particles, 100u);  // largest first
  EXPECT_EQ(r.fragments[1].particles, 80u);
  EXPECT_DOUBLE_EQ(r.debris_mass, 20.0);  // the broken layer
  EXPECT_DOUBLE_EQ(r.intact_mass + r.debris_mass, r.body_mass);
}

TEST(Fragments, ALinkOfTwoSpacingsBridgesTheLayer) {
  auto o = options(0.02);
  o.link = 2.05 * 0.02;
  const auto p = lattice(10, 5, 4, 0.02, [](int i, int, int) { return i == 4; });
  EXPECT_EQ(find_fragments<3>(p, o).fragments.size(), 1u);
}

TEST(Fragments, SmallSetsAreDebris) {
  // Everything broken but two isolated particles and one pair.
  const auto p = lattice(8, 8, 1, 0.01, [](int i, int j, int) {
    return !((i == 1 && j == 1) || (i == 5 && j == 5) || (i == 3 && (j == 6 || j == 7)));
  });
  auto o = options(0.01);
  o.min_particles = 2;
  const FragmentResult r = find_fragments<3>(p, o);
  ASSERT_EQ(r.fragments.size(), 1u);
  EXPECT_EQ(r.fragments[0].particles, 2u);
  EXPECT_EQ(r.debris_sets, 2u);
  EXPECT_DOUBLE_EQ(r.debris_mass, 62.0);
}

TEST(Fragments, AQuarterModelCountsTheWholeBody) {
  // A quarter model with symmetry planes x = 0 and z = 0, cut by a broken layer at i = 4 (x) and
  // one at k = 4 (z): four pieces in the model. The corner piece touches both planes (one piece
  // in the whole body, 4x its mass); the two edge pieces each touch one plane (2 copies of 2x);
  // the far piece touches none (4 copies).
  const auto p = lattice(9, 3, 9, 0.01, [](int i, int, int k) { return i == 4 || k == 4; });
  auto o = options(0.01);
  o.planes = {{0, 0.0}, {2, 0.0}};
  const FragmentResult r = find_fragments<3>(p, o);
  ASSERT_EQ(r.fragments.size(), 4u);
  EXPECT_DOUBLE_EQ(r.whole_count, 1.0 + 2.0 + 2.0 + 4.0);
  double corner = 0.0, far = 0.0;
  for (const auto& f : r.fragments) {
    EXPECT_EQ(f.particles, 4u * 3u * 4u);
    EXPECT_DOUBLE_EQ(f.whole_mass, std::ldexp(f.mass, f.planes_touched));
    EXPECT_DOUBLE_EQ(f.copies, std::ldexp(1.0, 2 - f.planes_touched));
    if (f.planes_touched == 2) corner = f.whole_mass;
    if (f.planes_touched == 0) far = f.whole_mass;
  }
  EXPECT_DOUBLE_EQ(corner, 4.0 * 48.0);
  EXPECT_DOUBLE_EQ(far, 48.0);
  // The whole body's mass: each piece's whole mass times its copies = 4 x the model's intact mass.
  double whole = 0.0;
  for (const auto& f : r.fragments) whole += f.whole_mass * f.copies;
  EXPECT_DOUBLE_EQ(whole, 4.0 * r.intact_mass);
}

TEST(Fragments, TwoDimensionsToo) {
  std::vector<FragmentPoint<2>> p;
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 3; ++j) p.push_back({Vec<2>{{(i + 0.5) * 0.1, (j + 0.5) * 0.1}}, 2.0, i != 3});
  FragmentOptions o;
  o.link = 0.15;
  const FragmentResult r = find_fragments<2>(p, o);
  ASSERT_EQ(r.fragments.size(), 2u);
  EXPECT_DOUBLE_EQ(r.fragments[0].mass, 18.0);
  EXPECT_DOUBLE_EQ(r.debris_mass, 6.0);
}

TEST(DamageHistory, SettledTimeAndGrowth) {
  DamageHistory h;
  // Grows linearly to 0.5 at t = 4, then stays (within 0.1 % noise).
  for (int k = 0; k <= 10; ++k) {
    const double t = k;
    h.add(t, k <= 4 ? 0.125 * t : 0.5 + 1e-4 * (k % 2), 0.1 * t);
  }
  EXPECT_DOUBLE_EQ(h.settled_time(0.01), 4.0);
  EXPECT_FALSE(h.still_growing(0.01));
  // Still rising at the end.
  DamageHistory g;
  for (int k = 0; k <= 10; ++k) g.add(k, 0.05 * k, 0.0);
  EXPECT_TRUE(g.still_growing(0.01));
  EXPECT_DOUBLE_EQ(g.settled_time(0.01), 10.0);
  // Checkpoint round trip.
  DamageHistory c;
  c.unpack(h.pack());
  EXPECT_EQ(c.pack(), h.pack());
}

TEST(FaceDamage, EachOuterFaceGetsItsTwoOuterLayersAndSymmetryPlanesAreLeftOut) {
  // 10 x 10 x 10 lattice, dp 0.1 m, on the symmetry planes x = 0 and z = 0 (a quarter model).
  // Damage: 1 in the bottom layer (j = 0), 0.5 in the layer above it, 0.2 in the top two layers,
  // 0 elsewhere; the bottom layer is also broken.
  const double dp = 0.1;
  std::vector<FacePoint<3>> p;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 10; ++k) {
        const double d = j == 0 ? 1.0 : j == 1 ? 0.5 : j >= 8 ? 0.2 : 0.0;
        p.push_back({Vec<3>{{(i + 0.5) * dp, (j + 0.5) * dp, (k + 0.5) * dp}}, 2.0, d, j == 0});
      }
  const std::vector<FragmentPlane> planes{{0, 0.0}, {2, 0.0}};
  const auto faces = face_damage<3>(p, 1.01 * dp, planes, 0.75 * dp);
  ASSERT_EQ(faces.size(), 4u);  // xmax, ymin, ymax, zmax: xmin and zmin lie on the planes
  EXPECT_EQ(faces[0].axis, 0);
  EXPECT_EQ(faces[0].side, 1);
  const FaceDamage& bottom = faces[1];
  EXPECT_EQ(bottom.axis, 1);
  EXPECT_EQ(bottom.side, -1);
  EXPECT_NEAR(bottom.position, 0.05, 1e-12);
  EXPECT_EQ(bottom.particles, 200u);  // two layers of 100
  EXPECT_DOUBLE_EQ(bottom.mass, 400.0);
  EXPECT_DOUBLE_EQ(bottom.broken_fraction, 0.5);
  EXPECT_DOUBLE_EQ(bottom.mean_damage, 0.75);
  const FaceDamage& top = faces[2];
  EXPECT_EQ(top.side, 1);
  EXPECT_NEAR(top.mean_damage, 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(top.broken_fraction, 0.0);
  // A side face (x = 1 m): its two layers hold every j, so the mean over j of the profile.
  EXPECT_NEAR(faces[0].mean_damage, (1.0 + 0.5 + 0.4) / 10.0, 1e-12);
  EXPECT_DOUBLE_EQ(faces[0].broken_fraction, 0.1);
}

// A 10 x 10 x 10 lattice (dp 0.1 m) with layer j = 6 broken whole and, normal to x, layer
// i = 2 broken in 70 of its 100 particles: the sections find both, and the body is broken through.
TEST(SectionDamage, TheMostBrokenLayerNormalToEachAxisAndBrokenThrough) {
  const double dp = 0.1;
  std::vector<FacePoint<3>> p;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 10; ++k) {
        const bool broken = j == 6 || (i == 2 && j < 7) || (i == 2 && j > 6 && k < 1);
        p.push_back({Vec<3>{{(i + 0.5) * dp, -1.0 + (j + 0.5) * dp, (k + 0.5) * dp}}, 2.0, broken ? 1.0 : 0.0, broken});
      }
  const auto s = weakest_sections<3>(p, dp);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].axis, 0);
  EXPECT_NEAR(s[0].position, 0.25, 1e-12);
  EXPECT_EQ(s[0].particles, 100u);
  EXPECT_DOUBLE_EQ(s[0].mass, 200.0);
  EXPECT_DOUBLE_EQ(s[0].broken_fraction, 0.73);  // 70 below and at j = 6, 3 more at k = 0
  EXPECT_NEAR(s[1].position, -1.0 + 0.65, 1e-12);
  EXPECT_EQ(s[1].broken_fraction, 1.0);           // every particle: broken through
  EXPECT_NEAR(s[2].position, 0.05, 1e-12);        // normal to z: k = 0 holds the extra three
  EXPECT_NEAR(s[2].broken_fraction, 0.19, 1e-12);  // 10 (j = 6) + 6 (i = 2, j < 6) + 3 (k = 0)
  // One particle of the layer intact: no longer broken through.
  for (auto& q : p)
    if (std::abs(q.x0[1] - (-1.0 + 0.65)) < 1e-9 && q.x0[0] > 0.9 && q.x0[2] > 0.9) q.broken = false;
  EXPECT_LT(weakest_sections<3>(p, dp)[1].broken_fraction, 1.0);
  EXPECT_TRUE(weakest_sections<3>({}, dp).empty());
}
