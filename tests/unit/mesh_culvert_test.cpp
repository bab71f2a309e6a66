// Box culvert generator (seed 000 culvert, docs/reference-data.md dimensions): element counts, concrete
// area, rebar trusses co-noded with the concrete on the bar lines (cover + d/2 from each face),
// bar area per metre, outer/inner face sets, gauges 1-7 on nodes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "core/error.hpp"
#include "geometry/box_culvert.hpp"
#include "geometry/mesh_tools.hpp"
#include "io/toml_params.hpp"

namespace bastion {
namespace {

double quad_area(const Mesh<2>& m, const int* c) {
  const auto &a = m.nodes[c[0]], &b = m.nodes[c[1]], &d = m.nodes[c[2]], &f = m.nodes[c[3]];
  return 0.5 * ((d[0] - a[0]) * (f[1] - b[1]) - (d[1] - a[1]) * (f[0] - b[0]));
}

TEST(MeshCulvert, SeedCulvertCountsAreasAndRebar) {
  BoxCulvertSpec s;  // 4.4 x 4.4 clear, 0.5 m walls and slabs, cover 50 mm, 20 mm bars at 200 mm
  s.element_size = 0.05;
  s.center = Vec<2>{{10.0, -3.7}};
  const BoxCulvert bc = box_culvert(s);
  const Mesh<2>& m = bc.mesh;
  ASSERT_EQ(m.part_names.size(), 2u);
  EXPECT_EQ(m.part_names[0], "culvert");
  EXPECT_EQ(m.part_names[1], "rebar");
  // Across a wall: 0.06 | 0.19 | 0.19 | 0.06 -> 1 + 4 + 4 + 1 elements; the opening 2 x 2.2 m -> 88.
  const size_t n = 10 + 88 + 10;
  EXPECT_EQ(count_elements(m, ElementType::Quad4), n * n - 88 * 88);
  double area = 0.0;
  const auto& q = m.blocks[0];
  for (size_t e = 0; e < q.size(); ++e) {
    const double a = quad_area(m, q.connectivity.data() + 4 * e);
    EXPECT_GT(a, 0.0);
    area += a;
  }
  EXPECT_NEAR(area, 5.4 * 5.4 - 4.4 * 4.4, 1e-9);
  EXPECT_EQ(find_inverted(m).first, -1);
  // Bars: the inner loop at 2.2 + 0.06 from the centre, 90 elements a side; the outer loop at
  // 2.7 - 0.06, 106 a side.
  EXPECT_EQ(count_elements(m, ElementType::Truss2), 4u * 90u + 4u * 106u);
  EXPECT_NEAR(bc.bar_offset, 0.06, 1e-15);
  EXPECT_NEAR(bc.rebar_area, std::numbers::pi * 0.02 * 0.02 / 4.0 / 0.2, 1e-15);
  EXPECT_NEAR(bc.rebar_area, 1.5708e-3, 1e-7);
  // Every bar node is a concrete node; bars lie on their lines and have no gaps.
  std::set<int> concrete(q.connectivity.begin(), q.connectivity.end());
  const auto& t = m.blocks[1];
  ASSERT_EQ(t.type, ElementType::Truss2);
  double length = 0.0;
  for (size_t e = 0; e < t.size(); ++e) {
    const int a = t.connectivity[2 * e], b = t.connectivity[2 * e + 1];
    EXPECT_TRUE(concrete.count(a) && concrete.count(b)) << "truss " << e;
    length += norm(m.nodes[a] - m.nodes[b]);
    for (int i : {a, b}) {
      const double dx = std::abs(m.nodes[i][0] - 10.0), dy = std::abs(m.nodes[i][1] + 3.7);
      const double r = std::max(dx, dy);  // on a square loop around the centre
      EXPECT_TRUE(std::abs(r - 2.26) < 1e-9 || std::abs(r - 2.64) < 1e-9) << r;
    }
  }
  EXPECT_NEAR(length, 8 * 2.26 + 8 * 2.64, 1e-9);
  EXPECT_EQ(m.node_sets.at("rebar_inner").size(), 360u);
  EXPECT_EQ(m.node_sets.at("rebar_outer").size(), 424u);
  // Faces: outer perimeter 4 x 5.4 m with outward normals, the opening 4 x 4.4 m facing inward.
  double outer = 0.0, inner = 0.0;
  for (const auto& f : m.face_sets.at("outer")) {
    const Vec<2> nrm = face_area_normal<2>(m.nodes, f);
    const Vec<2> mid = (m.nodes[f[0]] + m.nodes[f[1]]) * 0.5 - Vec<2>{{10.0, -3.7}};
    EXPECT_GT(dot(nrm, mid), 0.0);
    outer += norm(nrm);
  }
  for (const auto& f : m.face_sets.at("inner")) {
    const Vec<2> nrm = face_area_normal<2>(m.nodes, f);
    const Vec<2> mid = (m.nodes[f[0]] + m.nodes[f[1]]) * 0.5 - Vec<2>{{10.0, -3.7}};
    EXPECT_LT(dot(nrm, mid), 0.0);
    inner += norm(nrm);
  }
  EXPECT_NEAR(outer, 4 * 5.4, 1e-9);
  EXPECT_NEAR(inner, 4 * 4.4, 1e-9);
  EXPECT_NEAR(m.face_sets.at("outer_xmin").size() * 0.05, 5.4, 0.3);
  for (int i : m.node_sets.at("outer_ymax")) EXPECT_NEAR(m.nodes[i][1], -3.7 + 2.7, 1e-12);
  // Gauges on nodes: 1-3 on the near (x min) wall centreline, 4-7 on the slab centrelines.
  ASSERT_EQ(bc.gauges.size(), 7u);
  for (size_t k = 0; k < 7; ++k) {
    EXPECT_EQ(bc.gauges[k].first, std::to_string(k + 1));
    EXPECT_NEAR(norm(m.nodes[bc.gauge_nodes[k]] - bc.gauges[k].second), 0.0, 1e-12);
    EXPECT_EQ(m.node_sets.at("gauge_" + std::to_string(k + 1)).size(), 1u);
  }
  EXPECT_NEAR(bc.gauges[1].second[0], 10.0 - 2.45, 1e-12);
  EXPECT_NEAR(bc.gauges[1].second[1], -3.7, 1e-12);
  EXPECT_NEAR(bc.gauges[3].second[1], -3.7 + 2.45, 1e-12);
  EXPECT_NEAR(bc.gauges[4].second[0], 10.0 + 2.45, 1e-12);
}

TEST(MeshCulvert, CoarseWithoutRebarAndScenarioErrors) {
  BoxCulvertSpec s;
  s.element_size = 0.25;
  s.rebar = false;
  const BoxCulvert bc = box_culvert(s);
  EXPECT_EQ(count_elements(bc.mesh, ElementType::Truss2), 0u);
  EXPECT_EQ(bc.rebar_area, 0.0);
  const Params p = parse_toml_params(R"(
ok = { type = "box_culvert", element_size = 0.1, near_side = "xmax" }
thin = { type = "box_culvert", wall = 0.12, element_size = 0.05 }
side = { type = "box_culvert", near_side = "left" }
)", "culvert.toml");
  const BoxCulvert ok = box_culvert_from_params(p.table("ok"));
  EXPECT_GT(ok.gauges[1].second[0], 0.0);  // near wall at x max
  try {
    box_culvert_from_params(p.table("thin"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("culvert.toml:3:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("need a wall and slab at least"), std::string::npos) << e.what();
  }
  EXPECT_THROW(box_culvert_from_params(p.table("side")), InputError);
}

// The culvert in its soil (seed 000: fully bonded, the culvert and the far soil FE): the soil
// shares the concrete's outer-face nodes, fills the block less the opening and the SPH hole,
// keeps element_size within the culvert's and the hole's extent and grows by at most `growth`
// per element beyond them; the hole's faces point out of the soil into the hole.
TEST(MeshCulvert, SoilAroundTheCulvertSharesItsNodesAndGradesOutward) {
  BoxCulvertSpec s;
  s.element_size = 0.1;
  s.center = Vec<2>{{8.7, -3.7}};  // near wall outer face at x = 6 (h = 6 m), top slab 1 m deep
  s.has_soil = true;
  s.soil_lo = Vec<2>{{-12.0, -16.0}};
  s.soil_hi = Vec<2>{{22.0, 0.0}};
  s.soil_growth = 1.15;
  s.soil_max_element_size = 1.0;
  s.has_hole = true;
  s.hole_lo = Vec<2>{{-4.0, -5.0}};
  s.hole_hi = Vec<2>{{4.0, 0.0}};
  const BoxCulvert bc = box_culvert(s);
  const Mesh<2>& m = bc.mesh;
  ASSERT_EQ(m.part_names.size(), 3u);
  const int soil = static_cast<int>(std::find(m.part_names.begin(), m.part_names.end(), "soil") - m.part_names.begin());
  ASSERT_LT(soil, 3);
  EXPECT_EQ(find_inverted(m).first, -1);
  std::vector<double> area(3, 0.0);
  std::vector<std::set<int>> nodes(3);
  double hmin_soil_near = 1e9, hmax_soil = 0.0;
  for (const auto& b : m.blocks) {
    if (b.type != ElementType::Quad4) continue;
    for (size_t e = 0; e < b.size(); ++e) {
      const int* c = b.connectivity.data() + 4 * e;
      area[b.part] += quad_area(m, c);
      for (int k = 0; k < 4; ++k) nodes[b.part].insert(c[k]);
      const double w = std::abs(m.nodes[c[1]][0] - m.nodes[c[0]][0]);
      if (b.part == soil) hmax_soil = std::max(hmax_soil, w);
      if (b.part == soil && m.nodes[c[0]][0] > 4.0 && m.nodes[c[1]][0] < 6.0) hmin_soil_near = std::min(hmin_soil_near, w);
    }
  }
  EXPECT_NEAR(area[0], 5.4 * 5.4 - 4.4 * 4.4, 1e-9);
  EXPECT_NEAR(area[soil], 34.0 * 16.0 - 5.4 * 5.4 - 8.0 * 5.0, 1e-8);
  // Bonded: every node of the culvert's outer faces is a soil node too, and no other concrete node is.
  const auto& outer = m.node_sets.at("outer");
  size_t shared = 0;
  for (int n : nodes[0]) shared += nodes[soil].count(n);
  EXPECT_EQ(shared, outer.size());
  for (int n : outer) EXPECT_EQ(nodes[soil].count(n), 1u);
  // Between the hole (x = 4) and the culvert (x = 6) the soil keeps the element size; the
  // largest reaches max_element_size far away.
  EXPECT_NEAR(hmin_soil_near, 0.1, 0.01);
  EXPECT_LE(hmax_soil, 1.0 * 1.05);  // up to the rounding of the element count
  EXPECT_GT(hmax_soil, 0.8);
  // Neighbour sizes along the bottom row grow by at most the growth factor (and rounding) in
  // the soil (inside the culvert's extent its own lines hold: the bar layers at 0.06 m).
  std::vector<double> xs;
  for (int n : m.node_sets.at("ymin")) xs.push_back(m.nodes[n][0]);
  std::sort(xs.begin(), xs.end());
  for (size_t i = 2; i < xs.size(); ++i)
    if (xs[i] <= 6.0 + 1e-9 || xs[i - 2] >= 11.4 - 1e-9)
      EXPECT_LE((xs[i] - xs[i - 1]) / (xs[i - 1] - xs[i - 2]), 1.15 * 1.05) << xs[i];
  // The hole: its three faces in the soil, pointing into the hole; the ground above it is open.
  double hole_len = 0.0;
  for (const auto& f : m.face_sets.at("hole")) {
    const Vec<2> n = face_area_normal<2>(m.nodes, f);
    const Vec<2> mid = 0.5 * (m.nodes[f[0]] + m.nodes[f[1]]);
    hole_len += norm(n);
    if (std::abs(mid[0] + 4.0) < 1e-9) EXPECT_GT(n[0], 0.0);
    else if (std::abs(mid[0] - 4.0) < 1e-9) EXPECT_LT(n[0], 0.0);
    else { EXPECT_NEAR(mid[1], -5.0, 1e-9); EXPECT_GT(n[1], 0.0); }
  }
  EXPECT_NEAR(hole_len, 5.0 + 8.0 + 5.0, 1e-9);
  for (const char* f : {"xmin", "xmax", "ymin", "ymax"}) EXPECT_FALSE(m.face_sets.at(f).empty()) << f;
  for (size_t k = 0; k < 7; ++k) EXPECT_NEAR(norm(m.nodes[bc.gauge_nodes[k]] - bc.gauges[k].second), 0.0, 1e-12);
  // Rebar still on concrete nodes after the cut renumbered them.
  for (const auto& b : m.blocks)
    if (b.type == ElementType::Truss2)
      for (int n : b.connectivity) EXPECT_EQ(nodes[0].count(n), 1u);
  // A hole over the culvert, or a culvert outside the soil, is refused.
  BoxCulvertSpec bad = s;
  bad.hole_hi = Vec<2>{{7.0, 0.0}};
  EXPECT_THROW(box_culvert(bad), std::invalid_argument);
  bad = s;
  bad.soil_hi = Vec<2>{{10.0, 0.0}};
  EXPECT_THROW(box_culvert(bad), std::invalid_argument);
}

}  // namespace
}  // namespace bastion
