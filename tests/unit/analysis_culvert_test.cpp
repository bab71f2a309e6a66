// Box-culvert measurements (analysis/culvert.hpp) on synthetic data with known answers: member
// classification of the seed's 4.4 m culvert with 0.5 m walls, damaged areas per member, the
// near wall's largest displacement (where, when, permanent part; deflection without the
// rigid-body part) and the peak compressive horizontal stress.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/culvert.hpp"

using namespace bastion;

TEST(Culvert, MembersOfTheBox) {
  const CulvertOutline o;  // opening +-2.2 m, 0.5 m walls and slabs, charge on the x-min side
  EXPECT_EQ(culvert_member(o, {-2.45, 0.0}), CulvertMember::kNearWall);
  EXPECT_EQ(culvert_member(o, {2.45, 1.0}), CulvertMember::kFarWall);
  EXPECT_EQ(culvert_member(o, {0.0, 2.45}), CulvertMember::kTopSlab);
  EXPECT_EQ(culvert_member(o, {1.0, -2.45}), CulvertMember::kBottomSlab);
  EXPECT_EQ(culvert_member(o, {-2.45, 2.45}), CulvertMember::kCorner);
  EXPECT_EQ(culvert_member(o, {0.0, 0.0}), CulvertMember::kOutside);  // the opening
  EXPECT_EQ(culvert_member(o, {-3.0, 0.0}), CulvertMember::kOutside);  // the soil
  CulvertOutline flip = o;
  flip.near_side = 1;
  EXPECT_EQ(culvert_member(flip, {2.45, 0.0}), CulvertMember::kNearWall);
}

TEST(Culvert, DamagedAreaPerMember) {
  const CulvertOutline o;
  // A 0.1 m grid over the whole concrete ring; damage 1 in the near wall's top corner square,
  // 0.7 in the near wall's upper half, 0 elsewhere.
  std::vector<ElementSample> el;
  for (double x = -2.65; x < 2.7; x += 0.1)
    for (double y = -2.65; y < 2.7; y += 0.1) {
      const Vec<2> c{x, y};
      if (culvert_member(o, c) == CulvertMember::kOutside) continue;
      double d = 0.0;
      if (x < -2.2 && y > 2.2) d = 1.0;
      else if (x < -2.2 && y > 0.0) d = 0.7;
      el.push_back({c, 0.01, d});
    }
  const DamagedAreas a = damaged_areas(o, el);
  const int corner = static_cast<int>(CulvertMember::kCorner), wall = static_cast<int>(CulvertMember::kNearWall);
  EXPECT_NEAR(a.area[corner], 4 * 0.25, 1e-9);           // four 0.5 m squares
  EXPECT_NEAR(a.area[wall], 0.5 * 4.4, 1e-9);
  EXPECT_NEAR(a.above_09[corner], 0.25, 1e-9);
  EXPECT_NEAR(a.above_half[corner], 0.25, 1e-9);
  EXPECT_NEAR(a.above_half[wall], 0.5 * 2.2, 1e-9);
  EXPECT_NEAR(a.above_09[wall], 0.0, 1e-12);
  double total = 0.0;
  for (double v : a.area) total += v;
  EXPECT_NEAR(total, 5.4 * 5.4 - 4.4 * 4.4, 1e-9);
}

TEST(Culvert, NearWallDisplacementPeakAndPermanentPart) {
  // The wall (x = -2.45, y from -2.2 to 2.2) translates by r(t) and bows by b(t) (half cosine):
  // u_x = r + b cos(pi y / 4.4). b peaks at 12 mm at t = 10 ms and settles to 4 mm; r = 1 mm.
  WallDisplacement w(-1);
  std::vector<Vec<2>> x0;
  for (double y = -2.2; y <= 2.2 + 1e-9; y += 0.2) x0.push_back({-2.45, y});
  for (int i = 0; i <= 40; ++i) {
    const double t = i * 1e-3;
    const double b = t <= 0.01 ? 0.012 * t / 0.01 : 0.004 + 0.008 * std::exp(-(t - 0.01) / 0.005);
    std::vector<Vec<2>> u;
    for (const auto& x : x0) u.push_back({0.001 + b * std::cos(M_PI * x[1] / 4.4), 0.0});
    w.sample(t, x0, u);
  }
  const auto& d = w.displacement();
  EXPECT_NEAR(d.value, 0.013, 1e-12);  // at mid-height
  EXPECT_NEAR(d.height, 0.0, 1e-9);
  EXPECT_NEAR(d.time, 0.01, 1e-12);
  EXPECT_NEAR(d.final, 0.001 + 0.004 + 0.008 * std::exp(-6.0), 1e-12);
  const auto& f = w.deflection();  // rigid part (the ends' mean, r) removed
  EXPECT_NEAR(f.value, 0.012, 1e-12);
  EXPECT_NEAR(f.final, 0.004 + 0.008 * std::exp(-6.0), 1e-12);
  // The charge on the other side: towards the opening is -x.
  WallDisplacement m(1);
  m.sample(0.0, {{2.45, 0.0}, {2.45, 1.0}}, {{-0.002, 0.0}, {-0.001, 0.0}});
  EXPECT_NEAR(m.displacement().value, 0.002, 1e-15);
}

TEST(Culvert, PeakCompressiveStress) {
  PeakStress s;
  s.sample(0.001, {{0.0, 1.0}, {-2.4, 0.0}}, {-5e6, 2e6});
  s.sample(0.002, {{0.0, 1.0}, {-2.4, 0.0}}, {-1e6, -33e6});
  s.sample(0.003, {{0.0, 1.0}, {-2.4, 0.0}}, {-2e6, -10e6});
  EXPECT_DOUBLE_EQ(s.value, -33e6);
  EXPECT_DOUBLE_EQ(s.time, 0.002);
  EXPECT_DOUBLE_EQ(s.where[0], -2.4);
}
