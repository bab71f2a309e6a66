#include "geometry/box_culvert.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "core/size_limit.hpp"
#include "geometry/mesh_tools.hpp"

namespace bastion {

namespace {

// Grid coordinates through the given lines, each interval cut into round(len / h) elements.
std::vector<double> lines_through(std::vector<double> lines, double h) {
  std::sort(lines.begin(), lines.end());
  const double tol = 1e-9 * (lines.back() - lines.front());
  lines.erase(std::unique(lines.begin(), lines.end(), [tol](double a, double b) { return std::abs(a - b) <= tol; }),
              lines.end());
  std::vector<double> x{lines.front()};
  for (size_t i = 0; i + 1 < lines.size(); ++i) {
    const double a = lines[i], b = lines[i + 1];
    const long n = std::max(1L, std::lround((b - a) / h));
    for (long k = 1; k < n; ++k) x.push_back(a + (b - a) * static_cast<double>(k) / n);
    x.push_back(b);
  }
  return x;
}

// Soil lines strictly inside (a, b): element size h(x) = min(hmax, h0 + (g - 1) dist(x, fine))
// (what a chain growing by g from h0 at the fine intervals gives), nodes at equal steps of
// s(x) = int dx / h(x) (the structured mesher's focus grading, with intervals for points).
std::vector<double> graded_fill(double a, double b, double h0, double g, double hmax,
                                const std::vector<std::pair<double, double>>& fine) {
  auto h = [&](double x) {
    double d = std::numeric_limits<double>::infinity();
    for (auto [lo, hi] : fine) d = std::min(d, x < lo ? lo - x : (x > hi ? x - hi : 0.0));
    return std::min(hmax, h0 + (g - 1.0) * d);
  };
  constexpr int kSteps = 4000;
  std::vector<double> sx(kSteps + 1, 0.0);
  const double dx = (b - a) / kSteps;
  for (int k = 1; k <= kSteps; ++k) sx[k] = sx[k - 1] + 0.5 * dx * (1.0 / h(a + (k - 1) * dx) + 1.0 / h(a + k * dx));
  const long n = std::max(1L, std::lround(sx[kSteps]));
  std::vector<double> x;
  int k = 1;
  for (long i = 1; i < n; ++i) {
    const double target = sx[kSteps] * static_cast<double>(i) / static_cast<double>(n);
    while (sx[k] < target) ++k;
    const double f = (target - sx[k - 1]) / (sx[k] - sx[k - 1]);
    x.push_back(a + (k - 1 + f) * dx);
  }
  return x;
}

// One axis of the culvert with soil: the culvert's lines (with the hole's edges that fall in
// its extent) at element_size, and graded soil lines from the culvert and the hole outward.
std::vector<double> soil_axis(std::vector<double> culvert_lines, double lo, double hi, double hole_lo, double hole_hi,
                              bool hole, double h_culvert, double h0, double g, double hmax) {
  const double c0 = *std::min_element(culvert_lines.begin(), culvert_lines.end());
  const double c1 = *std::max_element(culvert_lines.begin(), culvert_lines.end());
  std::vector<double> fixed{lo, hi};
  std::vector<std::pair<double, double>> fine{{c0, c1}};
  if (hole) {
    fine.push_back({hole_lo, hole_hi});
    for (double e : {hole_lo, hole_hi}) {
      if (e > c0 && e < c1) culvert_lines.push_back(e);
      else if (e > lo && e < hi) fixed.push_back(e);
    }
  }
  std::vector<double> x = lines_through(culvert_lines, h_culvert);
  fixed.push_back(c0);
  fixed.push_back(c1);
  std::sort(fixed.begin(), fixed.end());
  fixed.erase(std::unique(fixed.begin(), fixed.end()), fixed.end());
  for (size_t i = 0; i + 1 < fixed.size(); ++i) {
    const double a = fixed[i], b = fixed[i + 1];
    if (a >= c0 && b <= c1) continue;  // the culvert's own lines
    if (a != c0 && a != c1) x.push_back(a);
    for (double v : graded_fill(a, b, h0, g, hmax, fine)) x.push_back(v);
  }
  if (hi != c1) x.push_back(hi);
  std::sort(x.begin(), x.end());
  return x;
}

int index_of(const std::vector<double>& x, double v) {
  const double tol = 1e-9 * (x.back() - x.front());
  for (size_t i = 0; i < x.size(); ++i)
    if (std::abs(x[i] - v) <= tol) return static_cast<int>(i);
  throw std::logic_error(fmt::format("box culvert: no mesh line at {}", v));
}

}  // namespace

BoxCulvert box_culvert(const BoxCulvertSpec& s) {
  auto positive = [](double v, const char* what) {
    if (!(v > 0.0) || !std::isfinite(v)) throw std::invalid_argument(fmt::format("{} must be positive, found {}", what, v));
  };
  positive(s.span, "span");
  positive(s.height, "height");
  positive(s.wall, "wall");
  positive(s.slab, "slab");
  positive(s.element_size, "element_size");
  const double o = s.cover + 0.5 * s.bar_diameter;  // bar axis from its face
  if (s.rebar) {
    positive(s.bar_diameter, "bar_diameter");
    positive(s.bar_spacing, "bar_spacing");
    if (!(s.cover >= 0.0)) throw std::invalid_argument(fmt::format("cover must be >= 0, found {}", s.cover));
    const double t = std::min(s.wall, s.slab);
    if (2.0 * (s.cover + s.bar_diameter) > t)
      throw std::invalid_argument(fmt::format(
          "two bar layers with cover {} m and bar diameter {} m need a wall and slab at least {} m thick, found {} m",
          s.cover, s.bar_diameter, 2.0 * (s.cover + s.bar_diameter), t));
  }
  if (s.near_side != -1 && s.near_side != 1) throw std::invalid_argument("near_side must be -1 (x min) or +1 (x max)");

  const double cx = s.center[0], cy = s.center[1];
  const double bx = 0.5 * s.span, by = 0.5 * s.height;  // inner faces at cx +- bx, cy +- by
  const double ox = bx + s.wall, oy = by + s.slab;      // outer faces
  std::vector<double> lx{-ox, -(bx + 0.5 * s.wall), -bx, 0.0, bx, bx + 0.5 * s.wall, ox};
  std::vector<double> ly{-oy, -(by + 0.5 * s.slab), -by, 0.0, by, by + 0.5 * s.slab, oy};
  if (s.rebar) {
    for (double v : {-(ox - o), -(bx + o), bx + o, ox - o}) lx.push_back(v);
    for (double v : {-(oy - o), -(by + o), by + o, oy - o}) ly.push_back(v);
  }
  for (auto& v : lx) v += cx;
  for (auto& v : ly) v += cy;
  std::vector<double> xs, ys;
  if (s.has_soil) {
    if (!(s.soil_lo[0] < cx - ox && cx + ox < s.soil_hi[0] && s.soil_lo[1] < cy - oy && cy + oy < s.soil_hi[1]))
      throw std::invalid_argument(fmt::format(
          "the soil block [{}, {}] x [{}, {}] m must hold the culvert [{}, {}] x [{}, {}] m inside it", s.soil_lo[0],
          s.soil_hi[0], s.soil_lo[1], s.soil_hi[1], cx - ox, cx + ox, cy - oy, cy + oy));
    if (s.has_hole && s.hole_lo[0] < cx + ox && s.hole_hi[0] > cx - ox && s.hole_lo[1] < cy + oy && s.hole_hi[1] > cy - oy)
      throw std::invalid_argument("the soil's hole overlaps the culvert: expected soil between them");
    const double h0 = s.soil_element_size > 0.0 ? s.soil_element_size : s.element_size;
    if (!(s.soil_growth >= 1.0) || !(s.soil_max_element_size >= h0))
      throw std::invalid_argument(fmt::format("soil growth must be >= 1 and max_element_size >= element_size ({} m)", h0));
    for (int k = 0; k < 2; ++k) {
      auto& out_lines = k == 0 ? xs : ys;
      out_lines = soil_axis(k == 0 ? lx : ly, s.soil_lo[k], s.soil_hi[k], s.hole_lo[k], s.hole_hi[k], s.has_hole,
                            s.element_size, h0, s.soil_growth, s.soil_max_element_size);
    }
  } else {
    xs = lines_through(lx, s.element_size);
    ys = lines_through(ly, s.element_size);
  }
  const int nx = static_cast<int>(xs.size()), ny = static_cast<int>(ys.size());
  const int ixa = index_of(xs, cx - bx), ixb = index_of(xs, cx + bx);
  const int iya = index_of(ys, cy - by), iyb = index_of(ys, cy + by);
  const int ic0 = index_of(xs, cx - ox), ic1 = index_of(xs, cx + ox);  // the culvert's outer faces
  const int jc0 = index_of(ys, cy - oy), jc1 = index_of(ys, cy + oy);
  auto in_opening = [&](int i, int j) { return i >= ixa && i < ixb && j >= iya && j < iyb; };  // cell (i, j)
  auto in_culvert = [&](int i, int j) { return i >= ic0 && i < ic1 && j >= jc0 && j < jc1 && !in_opening(i, j); };

  BoxCulvert out;
  Mesh<2>& m = out.mesh;
  std::vector<int> id(static_cast<size_t>(nx) * ny, -1);
  auto node = [&](int i, int j) -> int {
    int& k = id[static_cast<size_t>(j) * nx + i];
    if (k < 0) {
      k = static_cast<int>(m.nodes.size());
      m.nodes.push_back(Vec<2>{{xs[i], ys[j]}});
    }
    return k;
  };
  // One quad block of the cells (i, j) in [i0, i1) x [j0, j1) that keep(i, j) takes.
  auto quads = [&](const std::string& part, int i0, int i1, int j0, int j1, auto&& keep) {
    Mesh<2>::Block b;
    b.type = ElementType::Quad4;
    b.part = m.part_index(part);
    for (int j = j0; j < j1; ++j)
      for (int i = i0; i < i1; ++i)
        if (keep(i, j))
          for (int c : {node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)}) b.connectivity.push_back(c);
    m.blocks.push_back(std::move(b));
  };
  quads(s.concrete_part, ic0, ic1, jc0, jc1, in_culvert);
  if (s.has_soil)  // every cell outside the culvert's outer faces (the hole is cut out below)
    quads(s.soil_part, 0, nx - 1, 0, ny - 1,
          [&](int i, int j) { return !(i >= ic0 && i < ic1 && j >= jc0 && j < jc1); });

  // Faces: outer boundary counter-clockwise (normal out of the concrete into the soil); the
  // opening's boundary clockwise (normal out of the concrete into the opening).
  auto edge_run = [&](const std::string& name, int i0, int j0, int i1, int j1) {
    auto& fs = m.face_sets[name];
    auto& ns = m.node_sets[name];
    const int di = (i1 > i0) - (i1 < i0), dj = (j1 > j0) - (j1 < j0);
    int i = i0, j = j0;
    ns.push_back(node(i, j));
    while (i != i1 || j != j1) {
      const int a = node(i, j);
      i += di;
      j += dj;
      const int b = node(i, j);
      fs.push_back({a, b});
      ns.push_back(b);
    }
  };
  edge_run("outer_ymin", ic0, jc0, ic1, jc0);
  edge_run("outer_xmax", ic1, jc0, ic1, jc1);
  edge_run("outer_ymax", ic1, jc1, ic0, jc1);
  edge_run("outer_xmin", ic0, jc1, ic0, jc0);
  if (s.has_soil) {  // the soil block's faces, outward from the soil
    edge_run("ymin", 0, 0, nx - 1, 0);
    edge_run("xmax", nx - 1, 0, nx - 1, ny - 1);
    edge_run("ymax", nx - 1, ny - 1, 0, ny - 1);
    edge_run("xmin", 0, ny - 1, 0, 0);
  }
  edge_run("inner_ymin", ixb, iya, ixa, iya);
  edge_run("inner_xmin", ixa, iya, ixa, iyb);
  edge_run("inner_ymax", ixa, iyb, ixb, iyb);
  edge_run("inner_xmax", ixb, iyb, ixb, iya);
  for (const char* group : {"outer", "inner"}) {
    auto& fs = m.face_sets[group];
    auto& ns = m.node_sets[group];
    for (const char* side : {"_ymin", "_xmax", "_ymax", "_xmin"}) {
      const std::string n = std::string(group) + side;
      fs.insert(fs.end(), m.face_sets[n].begin(), m.face_sets[n].end());
      ns.insert(ns.end(), m.node_sets[n].begin(), m.node_sets[n].end());
    }
  }

  // Rebar: a closed loop of trusses along each layer, on mesh lines through concrete nodes.
  if (s.rebar) {
    Mesh<2>::Block bars;
    bars.type = ElementType::Truss2;
    bars.part = m.part_index(s.rebar_part);
    auto loop = [&](const std::string& set, double hx, double hy) {
      const int i0 = index_of(xs, cx - hx), i1 = index_of(xs, cx + hx);
      const int j0 = index_of(ys, cy - hy), j1 = index_of(ys, cy + hy);
      auto& ns = m.node_sets[set];
      std::vector<std::pair<int, int>> path;
      for (int i = i0; i < i1; ++i) path.push_back({i, j0});
      for (int j = j0; j < j1; ++j) path.push_back({i1, j});
      for (int i = i1; i > i0; --i) path.push_back({i, j1});
      for (int j = j1; j > j0; --j) path.push_back({i0, j});
      for (size_t k = 0; k < path.size(); ++k) {
        const auto [ia, ja] = path[k];
        const auto [ib, jb] = path[(k + 1) % path.size()];
        const int a = id[static_cast<size_t>(ja) * nx + ia], b = id[static_cast<size_t>(jb) * nx + ib];
        if (a < 0 || b < 0) throw std::logic_error("box culvert: a bar node lies outside the concrete");
        bars.connectivity.push_back(a);
        bars.connectivity.push_back(b);
        ns.push_back(a);
      }
    };
    loop("rebar_inner", bx + o, by + o);
    loop("rebar_outer", ox - o, oy - o);
    m.blocks.push_back(std::move(bars));
    auto& all_bars = m.node_sets["rebar"];
    all_bars = m.node_sets["rebar_inner"];
    all_bars.insert(all_bars.end(), m.node_sets["rebar_outer"].begin(), m.node_sets["rebar_outer"].end());
    out.rebar_area = std::numbers::pi * s.bar_diameter * s.bar_diameter / 4.0 / s.bar_spacing;
    out.bar_offset = o;
  }

  // Gauges 1-7 (our choice of places; see the header).
  const double xn = cx + s.near_side * (bx + 0.5 * s.wall), xf = cx - s.near_side * (bx + 0.5 * s.wall);
  const double yt = cy + by + 0.5 * s.slab, yb = cy - by - 0.5 * s.slab;
  const std::vector<Vec<2>> g{{{xn, cy + by}}, {{xn, cy}}, {{xn, cy - by}}, {{cx, yt}},
                              {{xf, yt}},      {{cx, yb}}, {{xf, yb}}};
  for (size_t k = 0; k < g.size(); ++k) {
    const int n = id[static_cast<size_t>(index_of(ys, g[k][1])) * nx + index_of(xs, g[k][0])];
    if (n < 0) throw std::logic_error("box culvert: a gauge lies outside the concrete");
    out.gauges.push_back({std::to_string(k + 1), g[k]});
    out.gauge_nodes.push_back(n);
    m.node_sets["gauge_" + std::to_string(k + 1)] = {n};
  }

  for (auto& [name, set] : m.node_sets) {
    std::sort(set.begin(), set.end());
    set.erase(std::unique(set.begin(), set.end()), set.end());
  }
  auto& all = m.node_sets["all"];
  all.resize(m.nodes.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  if (!s.has_soil) {
    orient_face_sets(m);  // already outward by construction; this only confirms it
    return out;
  }
  // With soil the culvert's outer faces are shared with soil quads: orienting them by the first
  // quad holding them could turn them into the concrete, so they keep their construction order.
  if (s.has_hole) {
    const Vec<2> lo = s.hole_lo, hi = s.hole_hi;  // checked against the culvert above: only soil goes
    const size_t gone = remove_elements<2>(
        m, [&](const Vec<2>& c) { return c[0] > lo[0] && c[0] < hi[0] && c[1] > lo[1] && c[1] < hi[1]; }, "hole");
    if (gone == 0) throw std::invalid_argument("the soil's hole holds no element centre: expected a hole larger than an element");
  }
  out.gauge_nodes.clear();  // renumbered by the cut
  for (size_t k = 0; k < out.gauges.size(); ++k) out.gauge_nodes.push_back(m.node_sets["gauge_" + std::to_string(k + 1)].at(0));
  return out;
}

BoxCulvertSpec box_culvert_spec_from_params(const Params& t) {
  BoxCulvertSpec s;
  s.span = t.positive("span", s.span);
  s.height = t.positive("height", s.height);
  s.wall = t.positive("wall", s.wall);
  s.slab = t.positive("slab", s.slab);
  if (t.has("center")) {
    const auto c = t.numbers("center", 2);
    s.center = Vec<2>{{c[0], c[1]}};
  }
  s.element_size = t.positive("element_size", s.element_size);
  const double smallest = std::min({s.span, s.height, s.wall, s.slab});
  if (s.element_size > smallest)
    t.fail("element_size", fmt::format("found {} m, expected at most the smallest dimension {} m", s.element_size, smallest));
  s.rebar = t.boolean("rebar", s.rebar);
  s.cover = t.number_in("cover", s.cover, 0.0, 1e3);
  s.bar_diameter = t.positive("bar_diameter", s.bar_diameter);
  s.bar_spacing = t.positive("bar_spacing", s.bar_spacing);
  s.near_side = t.choice("near_side", "xmin", {"xmin", "xmax"}) == "xmin" ? -1 : 1;
  s.concrete_part = t.string("concrete_part", s.concrete_part);
  s.rebar_part = t.string("rebar_part", s.rebar_part);
  if (s.concrete_part == s.rebar_part) t.fail("rebar_part", "expected a name different from concrete_part");
  if (t.has("soil")) {
    const Params& so = t.table("soil");
    s.has_soil = true;
    const auto a = so.numbers("min", 2), b = so.numbers("max", 2);
    s.soil_lo = Vec<2>{{a[0], a[1]}};
    s.soil_hi = Vec<2>{{b[0], b[1]}};
    s.soil_element_size = so.positive("element_size", s.element_size);
    s.soil_growth = so.number_in("growth", s.soil_growth, 1.0, 10.0);
    s.soil_max_element_size = so.positive("max_element_size", s.soil_max_element_size);
    if (s.soil_max_element_size < s.soil_element_size)
      so.fail("max_element_size", fmt::format("found {} m, expected at least element_size = {} m", s.soil_max_element_size,
                                              s.soil_element_size));
    s.soil_part = so.string("part", s.soil_part);
    if (s.soil_part == s.concrete_part || s.soil_part == s.rebar_part)
      so.fail("part", "expected a name different from concrete_part and rebar_part");
    if (so.has("hole")) {
      const Params& h = so.table("hole");
      const auto c = h.numbers("min", 2), d = h.numbers("max", 2);
      if (!(c[0] < d[0] && c[1] < d[1])) h.fail("max", "expected max above min on both axes");
      s.has_hole = true;
      s.hole_lo = Vec<2>{{c[0], c[1]}};
      s.hole_hi = Vec<2>{{d[0], d[1]}};
    }
  }
  return s;
}

BoxCulvert box_culvert_from_params(const Params& t) {
  const BoxCulvertSpec s = box_culvert_spec_from_params(t);
  const long cells = std::lround((s.span + 2 * s.wall) / s.element_size) * std::lround((s.height + 2 * s.slab) / s.element_size);
  const double most = std::min(5e7, static_cast<double>(model_size_limit()));
  if (static_cast<double>(cells) > most)
    t.fail("element_size", fmt::format("about {} elements: expected at most {:.3g}", cells, most));
  try {
    return box_culvert(s);
  } catch (const std::invalid_argument& e) {  // the soil's messages name the soil
    const std::string what = e.what();
    if (s.has_soil && what.find("soil") != std::string::npos)
      t.table("soil").fail(what.find("hole") != std::string::npos ? "hole" : "min", what);
    t.fail(s.rebar ? "cover" : "element_size", what);
  }
}

}  // namespace bastion
