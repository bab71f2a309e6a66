#include "geometry/structured_mesh.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>

#include "core/size_limit.hpp"
#include "geometry/mesh_tools.hpp"

namespace bastion {

namespace {

// The focus metric s(d) = number of elements between the focus and distance d (see header):
// growth region: s = ln(1 + k d / h0) / ln g, k = g - 1, which puts nodes exactly on the chain
// d_j = h0 (g^j - 1) / k; its size field is h(d) = (ln g / k)(h0 + k d), capped at h1 beyond d*.
struct FocusMetric {
  double h0, h1, g, k, lng, dstar, sstar;
  FocusMetric(double h0_, double h1_, double g_) : h0(h0_), h1(h1_), g(g_) {
    k = g - 1.0;
    lng = std::log(g);
    if (k < 1e-12) {  // no growth: uniform at h0
      dstar = 0.0;
      sstar = 0.0;
      h1 = h0;
      return;
    }
    dstar = std::max(0.0, (h1 * k / lng - h0) / k);
    sstar = std::log1p(k * dstar / h0) / lng;
  }
  double s(double d) const {  // d >= 0
    if (d <= dstar) return std::log1p(k * d / h0) / lng;
    return sstar + (d - dstar) / h1;
  }
  double d(double s) const {  // inverse, s >= 0
    if (s <= sstar) return h0 * std::expm1(lng * s) / k;
    return dstar + (s - sstar) * h1;
  }
};

void check_positive(double v, const char* what) {
  if (!(v > 0.0) || !std::isfinite(v)) throw std::invalid_argument(fmt::format("{} must be positive, found {}", what, v));
}

}  // namespace

std::vector<double> axis_coordinates(double lo, double hi, const AxisGrading& g) {
  if (!(hi > lo)) throw std::invalid_argument(fmt::format("the interval [{}, {}] is empty: expected max > min", lo, hi));
  const double L = hi - lo;
  std::vector<double> x;
  using K = AxisGrading::Kind;
  if (g.kind == K::Explicit) {
    const auto& c = g.coordinates;
    const double tol = 1e-9 * L;
    if (c.size() < 2) throw std::invalid_argument("coordinates needs at least two values (the ends)");
    if (std::abs(c.front() - lo) > tol || std::abs(c.back() - hi) > tol)
      throw std::invalid_argument(fmt::format("coordinates run from {} to {}, expected from {} to {}", c.front(),
                                              c.back(), lo, hi));
    for (size_t i = 1; i < c.size(); ++i)
      if (!(c[i] > c[i - 1])) throw std::invalid_argument(fmt::format("coordinates must increase: {} follows {}", c[i], c[i - 1]));
    x = c;
    x.front() = lo;
    x.back() = hi;
    return x;
  }
  if (g.kind == K::Geometric || (g.kind == K::Uniform && g.cells > 0)) {
    if (!g.through.empty())
      throw std::invalid_argument("'through' needs a size or focus grading (cells fixes the element count)");
    if (g.cells < 1) throw std::invalid_argument(fmt::format("cells must be at least 1, found {}", g.cells));
    const int n = g.cells;
    const double r = g.kind == K::Geometric ? g.ratio : 1.0;
    check_positive(r, "ratio");
    x.resize(n + 1);
    if (std::abs(r - 1.0) < 1e-12) {
      for (int i = 0; i <= n; ++i) x[i] = lo + L * i / n;
    } else {
      const double h0 = L * (r - 1.0) / (std::pow(r, n) - 1.0);
      double xi = lo, h = h0;
      for (int i = 0; i < n; ++i) {
        x[i] = xi;
        xi += h;
        h *= r;
      }
    }
    x[0] = lo;
    x[n] = hi;
    return x;
  }
  // Size field meshed between breakpoints.
  std::vector<double> breaks{lo, hi};
  for (double t : g.through) {
    if (!std::isfinite(t) || t < lo || t > hi)
      throw std::invalid_argument(fmt::format("through coordinate {} lies outside [{}, {}]", t, lo, hi));
    breaks.push_back(t);
  }
  std::function<double(double)> s;  // metric: number of elements from lo
  std::function<double(double)> sinv;
  if (g.kind == K::Uniform) {
    check_positive(g.size, "size");
    s = [&](double xx) { return (xx - lo) / g.size; };
    sinv = [&](double ss) { return lo + ss * g.size; };
  } else {
    check_positive(g.min_size, "min_size");
    check_positive(g.max_size, "max_size");
    if (g.max_size < g.min_size)
      throw std::invalid_argument(fmt::format("max_size {} is smaller than min_size {}", g.max_size, g.min_size));
    if (!(g.growth >= 1.0) || !std::isfinite(g.growth))
      throw std::invalid_argument(fmt::format("growth must be at least 1, found {}", g.growth));
    if (g.focus > lo && g.focus < hi) breaks.push_back(g.focus);
    auto m = std::make_shared<FocusMetric>(g.min_size, g.max_size, g.growth);
    const double xf = g.focus;
    s = [m, xf](double xx) { return xx >= xf ? m->s(xx - xf) : -m->s(xf - xx); };
    sinv = [m, xf](double ss) { return ss >= 0 ? xf + m->d(ss) : xf - m->d(-ss); };
  }
  std::sort(breaks.begin(), breaks.end());
  const double tol = 1e-12 * L;
  breaks.erase(std::unique(breaks.begin(), breaks.end(), [tol](double a, double b) { return std::abs(a - b) <= tol; }),
               breaks.end());
  breaks.front() = lo;
  breaks.back() = hi;
  x.push_back(lo);
  for (size_t i = 0; i + 1 < breaks.size(); ++i) {
    const double a = breaks[i], b = breaks[i + 1];
    const double sa = s(a), sb = s(b);
    const long n = std::max(1L, std::lround(sb - sa));
    if (static_cast<double>(n) + static_cast<double>(x.size()) > static_cast<double>(model_size_limit()))
      throw std::invalid_argument(fmt::format("more than {:.3g} elements along [{}, {}] (the model size limit)",
                                              static_cast<double>(model_size_limit()), a, b));
    for (long j = 1; j < n; ++j) x.push_back(sinv(sa + (sb - sa) * static_cast<double>(j) / n));
    x.push_back(b);
  }
  return x;
}

template <int D>
Mesh<D> structured_mesh(const std::array<std::vector<double>, D>& coords, const std::string& part) {
  static_assert(D == 2 || D == 3, "structured meshes are 2D (quads) or 3D (hexes)");
  Mesh<D> m;
  std::array<int, 3> nn{1, 1, 1};
  for (int k = 0; k < D; ++k) {
    if (coords[k].size() < 2) throw std::invalid_argument("a structured mesh needs at least two nodes per axis");
    nn[k] = static_cast<int>(coords[k].size());
  }
  const double elements = static_cast<double>(nn[0] - 1) * (D > 1 ? nn[1] - 1 : 1) * (D > 2 ? nn[2] - 1 : 1);
  if (elements > static_cast<double>(model_size_limit()))
    throw std::invalid_argument(fmt::format("{:.3g} elements: more than the model size limit of {:.3g}", elements,
                                            static_cast<double>(model_size_limit())));
  auto id = [&](int i, int j, int k) { return i + nn[0] * (j + nn[1] * k); };
  m.nodes.resize(static_cast<size_t>(nn[0]) * nn[1] * nn[2]);
  for (int k = 0; k < nn[2]; ++k)
    for (int j = 0; j < nn[1]; ++j)
      for (int i = 0; i < nn[0]; ++i) {
        Vec<D> p;
        p[0] = coords[0][i];
        p[1] = coords[1][j];
        if constexpr (D == 3) p[2] = coords[2][k];
        m.nodes[id(i, j, k)] = p;
      }
  typename Mesh<D>::Block blk;
  blk.type = D == 2 ? ElementType::Quad4 : ElementType::Hex8;
  blk.part = m.part_index(part);
  if constexpr (D == 2) {
    blk.connectivity.reserve(4 * (nn[0] - 1) * (nn[1] - 1));
    for (int j = 0; j + 1 < nn[1]; ++j)
      for (int i = 0; i + 1 < nn[0]; ++i)
        for (int c : {id(i, j, 0), id(i + 1, j, 0), id(i + 1, j + 1, 0), id(i, j + 1, 0)}) blk.connectivity.push_back(c);
  } else {
    blk.connectivity.reserve(8 * static_cast<size_t>(nn[0] - 1) * (nn[1] - 1) * (nn[2] - 1));
    for (int k = 0; k + 1 < nn[2]; ++k)
      for (int j = 0; j + 1 < nn[1]; ++j)
        for (int i = 0; i + 1 < nn[0]; ++i)
          for (int c : {id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k), id(i, j, k + 1),
                        id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)})
            blk.connectivity.push_back(c);
  }
  m.blocks.push_back(std::move(blk));

  // Node and face sets of the six (four) block faces.
  const char* names[3][2] = {{"xmin", "xmax"}, {"ymin", "ymax"}, {"zmin", "zmax"}};
  for (int a = 0; a < D; ++a) {
    const int b = (a + 1) % D, c = (a + 2) % D;  // the other axes (c unused in 2D)
    for (int side = 0; side < 2; ++side) {
      const int fixed = side == 0 ? 0 : nn[a] - 1;
      auto node_at = [&](int ia, int ib, int ic) {
        std::array<int, 3> ijk{0, 0, 0};
        ijk[a] = ia;
        ijk[b] = ib;
        if (D == 3) ijk[c] = ic;
        return id(ijk[0], ijk[1], ijk[2]);
      };
      auto& ns = m.node_sets[names[a][side]];
      auto& fs = m.face_sets[names[a][side]];
      const int nc = D == 3 ? nn[c] : 1;
      for (int ic = 0; ic < nc; ++ic)
        for (int ib = 0; ib < nn[b]; ++ib) ns.push_back(node_at(fixed, ib, ic));
      std::sort(ns.begin(), ns.end());
      if constexpr (D == 2) {
        for (int ib = 0; ib + 1 < nn[b]; ++ib) fs.push_back({node_at(fixed, ib, 0), node_at(fixed, ib + 1, 0)});
      } else {
        for (int ic = 0; ic + 1 < nn[c]; ++ic)
          for (int ib = 0; ib + 1 < nn[b]; ++ib)
            fs.push_back({node_at(fixed, ib, ic), node_at(fixed, ib + 1, ic), node_at(fixed, ib + 1, ic + 1),
                          node_at(fixed, ib, ic + 1)});
      }
    }
  }
  auto& all = m.node_sets["all"];
  all.resize(m.nodes.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  orient_face_sets(m);
  return m;
}

template <int D>
Mesh<D> structured_mesh(const BlockSpec<D>& spec) {
  std::array<std::vector<double>, D> coords;
  for (int k = 0; k < D; ++k) coords[k] = axis_coordinates(spec.lo[k], spec.hi[k], spec.axes[k]);
  Mesh<D> m = structured_mesh<D>(coords, spec.part);
  if (spec.has_hole) {
    const auto lo = spec.hole_lo, hi = spec.hole_hi;
    const size_t gone = remove_elements<D>(
        m,
        [&](const Vec<D>& c) {
          for (int k = 0; k < D; ++k)
            if (c[k] < lo[k] || c[k] > hi[k]) return false;
          return true;
        },
        "hole");
    if (gone == 0) throw std::invalid_argument("the hole holds no element centre: expected a hole larger than an element");
    if (count_elements<D>(m, D == 2 ? ElementType::Quad4 : ElementType::Hex8) == 0)
      throw std::invalid_argument("the hole covers the whole block: expected elements left around it");
  }
  return m;
}

AxisGrading read_axis_grading(const Params& t, double lo, double hi) {
  AxisGrading g;
  const bool has_focus = t.has("focus") || t.has("min_size") || t.has("max_size") || t.has("growth");
  const bool has_cells = t.has("cells"), has_size = t.has("size"), has_ratio = t.has("ratio");
  const bool has_coords = t.has("coordinates");
  const int kinds = (has_focus ? 1 : 0) + (has_cells ? 1 : 0) + (has_size ? 1 : 0) + (has_coords ? 1 : 0);
  if (kinds != 1)
    t.fail(has_cells ? "cells" : (has_size ? "size" : (has_coords ? "coordinates" : "focus")),
           "expected exactly one of: cells (with optional ratio), size, focus with min_size, max_size and growth, "
           "or coordinates");
  if (has_coords) {
    g.kind = AxisGrading::Kind::Explicit;
    g.coordinates = t.numbers("coordinates");
    try {
      axis_coordinates(lo, hi, g);
    } catch (const std::invalid_argument& e) {
      t.fail("coordinates", e.what());
    }
    if (t.has("through")) t.fail("through", "coordinates already lists every mesh line: expected no through");
    return g;
  }
  if (has_ratio && !has_cells) t.fail("ratio", "ratio needs cells (geometric grading of a given element count)");
  if (has_cells) {
    g.cells = t.integer("cells", 1, 1, 100000000);
    if (has_ratio) {
      g.kind = AxisGrading::Kind::Geometric;
      g.ratio = t.number_in("ratio", 1e-3, 1e3);
    }
  } else if (has_size) {
    g.size = t.positive("size");
  } else {
    g.kind = AxisGrading::Kind::Focus;
    g.focus = t.number("focus");
    g.min_size = t.positive("min_size");
    g.max_size = t.positive("max_size");
    g.growth = t.number_in("growth", 1.0, 10.0);
    if (g.max_size < g.min_size) t.fail("max_size", fmt::format("found {}, expected at least min_size = {}", g.max_size, g.min_size));
  }
  if (t.has("through")) {
    g.through = t.numbers("through");
    for (double v : g.through)
      if (v < lo || v > hi) t.fail("through", fmt::format("found {}, expected coordinates in [{}, {}]", v, lo, hi));
  }
  return g;
}

template <int D>
Mesh<D> structured_mesh_from_params(const Params& t, const std::string& default_part) {
  if constexpr (D == 1) {
    t.fail("type", "a block mesh needs dimension 2 or 3");
  } else {
    BlockSpec<D> spec;
    const auto lo = t.numbers("min", D), hi = t.numbers("max", D);
    for (int k = 0; k < D; ++k) {
      spec.lo[k] = lo[k];
      spec.hi[k] = hi[k];
      if (!(hi[k] > lo[k])) t.fail("max", fmt::format("found max[{}] = {} <= min[{}] = {}, expected max > min", k, hi[k], k, lo[k]));
    }
    spec.part = t.string("part", default_part);
    const char* axis_names[3] = {"x", "y", "z"};
    bool per_axis = false;
    for (int k = 0; k < D; ++k) per_axis = per_axis || t.has(axis_names[k]);
    const int global = (t.has("size") ? 1 : 0) + (t.has("cells") ? 1 : 0) + (t.has("focus") ? 1 : 0);
    if (global > 1) t.fail("size", "expected one of size, cells or focus for the whole block");
    for (int k = 0; k < D; ++k) {
      if (t.has(axis_names[k])) {
        spec.axes[k] = read_axis_grading(t.table(axis_names[k]), lo[k], hi[k]);
      } else if (t.has("size")) {
        spec.axes[k] = AxisGrading::uniform_size(t.positive("size"));
      } else if (t.has("cells")) {
        const auto c = t.numbers("cells", D);
        if (c[k] < 1 || c[k] != std::floor(c[k])) t.fail("cells", fmt::format("found {}, expected positive integers", c[k]));
        spec.axes[k] = AxisGrading::uniform_cells(static_cast<int>(c[k]));
      } else if (t.has("focus")) {
        const auto f = t.numbers("focus", D);
        spec.axes[k] = AxisGrading::focused(f[k], t.positive("min_size"), t.positive("max_size"),
                                            t.number_in("growth", 1.0, 10.0));
        if (spec.axes[k].max_size < spec.axes[k].min_size) t.fail("max_size", "expected max_size >= min_size");
      } else {
        t.fail(per_axis ? axis_names[k] : "size",
               fmt::format("missing; expected the grading of axis {} (a table {} = {{...}}) or size, cells or focus "
                           "for the whole block",
                           axis_names[k], axis_names[k]));
      }
    }
    if (t.has("hole")) {
      const Params& h = t.table("hole");
      const auto a = h.numbers("min", D), b = h.numbers("max", D);
      spec.has_hole = true;
      for (int k = 0; k < D; ++k) {
        spec.hole_lo[k] = a[k];
        spec.hole_hi[k] = b[k];
        if (!(b[k] > a[k])) h.fail("max", fmt::format("found max[{}] = {} <= min[{}] = {}, expected max > min", k, b[k], k, a[k]));
      }
    }
    try {
      return structured_mesh<D>(spec);
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      // Too many elements: the key that set the element count.
      std::string key = "type";
      if (what.find("model size limit") != std::string::npos) {
        for (const char* k : {"size", "cells", "min_size", "x", "y", "z"})
          if (t.has(k)) { key = k; break; }
      } else if (spec.has_hole && what.find("hole") != std::string::npos) {
        key = "hole";
      }
      t.fail(key, what);
    }
  }
}

template Mesh<2> structured_mesh<2>(const std::array<std::vector<double>, 2>&, const std::string&);
template Mesh<3> structured_mesh<3>(const std::array<std::vector<double>, 3>&, const std::string&);
template Mesh<2> structured_mesh<2>(const BlockSpec<2>&);
template Mesh<3> structured_mesh<3>(const BlockSpec<3>&);
template Mesh<1> structured_mesh_from_params<1>(const Params&, const std::string&);
template Mesh<2> structured_mesh_from_params<2>(const Params&, const std::string&);
template Mesh<3> structured_mesh_from_params<3>(const Params&, const std::string&);

}  // namespace bastion
