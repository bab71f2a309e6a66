#include "geometry/ogive.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "core/size_limit.hpp"

namespace bastion {

double OgiveSpec::nose_length() const { return radius() * std::sqrt(4.0 * crh - 1.0); }

double OgiveSpec::profile_radius(double s) const {
  const double a = radius(), R = crh * diameter, L = nose_length();
  if (s < 0.0 || s > length()) return 0.0;
  if (s >= L) return a;
  return std::max(0.0, std::sqrt(std::max(0.0, R * R - (L - s) * (L - s))) - (R - a));
}

double OgiveSpec::volume(int dimension) const {
  const double a = radius(), R = crh * diameter, L = nose_length();
  const double I1 = 0.5 * (L * std::sqrt(std::max(0.0, R * R - L * L)) + R * R * std::asin(std::min(1.0, L / R)));
  if (dimension == 3) {
    const double nose = std::numbers::pi * ((R * R + (R - a) * (R - a)) * L - L * L * L / 3.0 - 2.0 * (R - a) * I1);
    return (nose + std::numbers::pi * a * a * shank_length) * (partial ? 0.25 : 1.0);
  }
  return (2.0 * (I1 - (R - a) * L) + 2.0 * a * shank_length) * (partial ? 0.5 : 1.0);
}

namespace {

// Arc length table of the nose outline: alpha(s) at s_i = L i / N (trapezoid; |r'| <= L / (R - a)
// is bounded).
void arc_table(const OgiveSpec& g, std::vector<double>& s, std::vector<double>& alpha) {
  const double L = g.nose_length();
  const int N = 4096;
  s.assign(N + 1, 0.0);
  alpha.assign(N + 1, 0.0);
  auto slope2 = [&](double x) {
    const double lo = std::max(0.0, x - 1e-7 * L), hi = std::min(L, x + 1e-7 * L);
    const double d = (g.profile_radius(hi) - g.profile_radius(lo)) / (hi - lo);
    return 1.0 + d * d;
  };
  for (int i = 0; i <= N; ++i) s[i] = L * i / N;
  for (int i = 1; i <= N; ++i)
    alpha[i] = alpha[i - 1] + 0.5 * (s[i] - s[i - 1]) * (std::sqrt(slope2(s[i - 1])) + std::sqrt(slope2(s[i])));
}

double nose_arc(const OgiveSpec& g) {
  std::vector<double> s, alpha;
  arc_table(g, s, alpha);
  return alpha.back();
}

// Axial stations (distance from the tip, m): equal arc length on the nose, equal steps on the shank.
std::vector<double> stations(const OgiveSpec& g, int n_nose, int n_shank) {
  const double L = g.nose_length();
  std::vector<double> s, alpha;
  arc_table(g, s, alpha);
  const int N = static_cast<int>(s.size()) - 1;
  std::vector<double> out{0.0};
  for (int k = 1; k < n_nose; ++k) {
    const double target = alpha[N] * k / n_nose;
    const size_t i = std::upper_bound(alpha.begin(), alpha.end(), target) - alpha.begin();
    const double w = (target - alpha[i - 1]) / (alpha[i] - alpha[i - 1]);
    out.push_back(s[i - 1] + w * (s[i] - s[i - 1]));
  }
  out.push_back(L);
  for (int k = 1; k <= n_shank; ++k) out.push_back(L + g.shank_length * k / n_shank);
  return out;
}

// Surface node spacing of a section of radius r with n cells per radius (2D: across; 3D: the
// 2n cells along a quarter circle).
double section_spacing(int D, double r, int n) { return D == 2 ? r / n : std::numbers::pi * r / (4.0 * n); }

}  // namespace

template <int D>
Mesh<D> ogive_mesh(const OgiveSpec& g) {
  static_assert(D == 2 || D == 3);
  if (!(g.diameter > 0.0)) throw std::invalid_argument("ogive: diameter must be positive");
  if (!(g.crh >= 0.5)) throw std::invalid_argument("ogive: crh must be at least 0.5");
  const double a = g.radius();
  // Element counts.
  int n_nose = g.nose_cells, n_shank = g.shank_cells, n_base = g.radial_cells;
  double spacing = g.size;
  if (g.size > 0.0) {
    const double arc = nose_arc(g);
    n_nose = std::max(1, static_cast<int>(std::ceil(arc / g.size)));
    n_shank = g.shank_length > 0.0 ? std::max(1, static_cast<int>(std::ceil(g.shank_length / g.size))) : 0;
    const int raw = std::max(1, static_cast<int>(std::ceil(a / (D == 2 ? g.size : 4.0 * g.size / std::numbers::pi))));
    // n_base = c 2^M with c in 2..4: several coarser levels for the tip, at most 50 % finer than asked.
    int M = 0;
    while ((raw >> (M + 2)) > 0) ++M;
    n_base = ((raw + (1 << M) - 1) >> M) << M;
  } else {
    if (n_nose < 1 || n_base < 1 || n_shank < 0 || (g.shank_length > 0.0 && n_shank < 1))
      throw std::invalid_argument("ogive: cells must be at least 1 (n_shank 0 only without a shank)");
    spacing = section_spacing(D, a, n_base) * (1.0 + 1e-9);
  }
  if (g.shank_length <= 0.0) n_shank = 0;
  const double most_nodes = std::min(5e7, static_cast<double>(model_size_limit()));
  if (static_cast<double>(n_nose + n_shank) * std::pow(2.0 * n_base + 1.0, D - 1) > most_nodes)
    throw std::invalid_argument(fmt::format("ogive: more than {:.3g} nodes; use a larger size", most_nodes));
  const std::vector<double> st = stations(g, n_nose, n_shank);
  const int K = static_cast<int>(st.size()) - 1;  // layers
  // Coarsest level per layer (surface spacing within `spacing` at the layer's wider end).
  std::vector<int> lev(K);
  for (int k = 0; k < K; ++k) {
    int n = n_base;
    const double r = g.profile_radius(st[k + 1]);
    while (n % 2 == 0 && section_spacing(D, r, n / 2) <= spacing) n /= 2;
    lev[k] = n;
  }
  // Frame: nose direction dn, transverse e1 (, e2).
  Vec<D> dn{}, e1{}, e2{};
  dn[g.axis] = g.sign;
  const int t1 = g.axis == 0 ? 1 : 0;
  const int t2 = D == 3 ? (g.axis == 2 ? 1 : 2) : 0;
  e1[t1] = 1.0;
  if constexpr (D == 3) e2[t2] = 1.0;
  Vec<D> tip{};
  for (int k = 0; k < D; ++k) tip[k] = g.tip[k];
  // Orientation of the logical (axial, u(, v)) frame; axial = -dn.
  double det;
  if constexpr (D == 2) {
    det = -dn[0] * e1[1] + dn[1] * e1[0];
  } else {
    const Vec<3> c{{e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]}};
    det = -dot(c, dn);
  }
  const bool flip = det < 0.0;

  Mesh<D> m;
  const int part = m.part_index(g.part);
  // Node grid per station: level = the finer of its two layers.
  const double u0 = g.partial ? 0.0 : -1.0;
  std::vector<int> offset(K + 1), level(K + 1), side(K + 1);
  m.nodes.push_back(tip);
  offset[0] = 0;
  level[0] = 0;
  side[0] = 1;
  for (int k = 1; k <= K; ++k) {
    const int n = k < K ? lev[k] : lev[K - 1];
    level[k] = n;
    side[k] = (g.partial ? n : 2 * n) + 1;  // nodes per logical direction
    offset[k] = static_cast<int>(m.nodes.size());
    const double r = g.profile_radius(st[k]);
    const Vec<D> c = tip - dn * st[k];
    const int nj = D == 3 ? side[k] : 1;
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < side[k]; ++i) {
        const double u = u0 + static_cast<double>(i) / n;
        if constexpr (D == 2) {
          m.nodes.push_back(c + e1 * (r * u));
        } else {
          const double v = u0 + static_cast<double>(j) / n;
          const double x = u * std::sqrt(std::max(0.0, 1.0 - 0.5 * v * v));
          const double y = v * std::sqrt(std::max(0.0, 1.0 - 0.5 * u * u));
          m.nodes.push_back(c + e1 * (r * x) + e2 * (r * y));
        }
      }
  }
  auto node = [&](int k, int n, int i, int j) {  // node (i, j) of level n at station k
    if (k == 0) return 0;
    const int stride = level[k] / n;
    return offset[k] + i * stride + (D == 3 ? j * stride * side[k] : 0);
  };
  typename Mesh<D>::Block blk;
  blk.type = D == 2 ? ElementType::Quad4 : ElementType::Hex8;
  blk.part = part;
  for (int k = 0; k < K; ++k) {
    const int n = lev[k], cells = g.partial ? n : 2 * n;
    const int nj = D == 3 ? cells : 1;
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < cells; ++i) {
        if constexpr (D == 2) {
          std::array<int, 4> q{node(k, n, i, 0), node(k + 1, n, i, 0), node(k + 1, n, i + 1, 0), node(k, n, i + 1, 0)};
          if (flip) std::swap(q[1], q[3]);
          blk.connectivity.insert(blk.connectivity.end(), q.begin(), q.end());
        } else {
          std::array<int, 8> h{node(k, n, i, j),         node(k, n, i + 1, j),         node(k, n, i + 1, j + 1),
                               node(k, n, i, j + 1),     node(k + 1, n, i, j),         node(k + 1, n, i + 1, j),
                               node(k + 1, n, i + 1, j + 1), node(k + 1, n, i, j + 1)};
          if (flip)
            for (int c = 0; c < 4; ++c) std::swap(h[c], h[c + 4]);
          blk.connectivity.insert(blk.connectivity.end(), h.begin(), h.end());
        }
      }
  }
  m.blocks.push_back(std::move(blk));
  auto& all = m.node_sets["all"];
  for (size_t i = 0; i < m.nodes.size(); ++i) all.push_back(static_cast<int>(i));
  m.node_sets["tip"] = {0};
  auto& base = m.node_sets["base"];
  for (int i = offset[K]; i < static_cast<int>(m.nodes.size()); ++i) base.push_back(i);
  return m;
}

template <int D>
OgiveSpec ogive_spec_from_params(const Params& t, const std::string& default_part) {
  OgiveSpec g;
  g.diameter = t.positive("diameter");
  g.crh = t.number_in("crh", 0.5, 1000.0);
  g.part = t.string("part", default_part);
  if (t.has("length") == t.has("shank_length"))
    t.fail("length", "expected one of length (total, m) or shank_length (m)");
  if (t.has("length")) {
    const double total = t.positive("length");
    if (total < g.nose_length())
      t.fail("length", fmt::format("found {}, shorter than the nose length a sqrt(4 crh - 1) = {} m", total, g.nose_length()));
    g.shank_length = total - g.nose_length();
    if (g.shank_length < 1e-12 * total) g.shank_length = 0.0;
  } else {
    g.shank_length = t.number_in("shank_length", 0.0, 1e6);
  }
  const auto tip = t.numbers("tip", D);
  for (int k = 0; k < D; ++k) g.tip[k] = tip[k];
  const std::vector<std::string> axes = D == 3 ? std::vector<std::string>{"x", "-x", "y", "-y", "z", "-z"}
                                               : std::vector<std::string>{"x", "-x", "y", "-y"};
  const std::string ax = t.choice("axis", "-y", axes);
  g.sign = ax[0] == '-' ? -1 : 1;
  g.axis = ax.back() - 'x';
  if (t.has("size") == t.has("cells"))
    t.fail("size", "expected one of size (largest surface node spacing, m) or cells = [n_nose, n_shank, n_radial]");
  if (t.has("size")) {
    g.size = t.positive("size");
    if (g.size > g.diameter) t.fail("size", fmt::format("found {}, expected at most the diameter {} m", g.size, g.diameter));
  } else {
    const auto c = t.numbers("cells", 3);
    for (int k = 0; k < 3; ++k)
      if (c[k] != std::floor(c[k]) || c[k] < (k == 1 ? 0 : 1) || c[k] > 1e6)
        t.fail("cells", fmt::format("found {}, expected whole numbers [n_nose >= 1, n_shank >= 0, n_radial >= 1]", c[k]));
    g.nose_cells = static_cast<int>(c[0]);
    g.shank_cells = static_cast<int>(c[1]);
    g.radial_cells = static_cast<int>(c[2]);
    if (g.shank_length > 0.0 && g.shank_cells < 1) t.fail("cells", "found n_shank = 0 for a body with a shank, expected >= 1");
  }
  if (D == 3) {
    if (t.has("half")) t.fail("half", "half is for planar 2D ogives; in 3D use quarter = true");
    g.partial = t.boolean("quarter", false);
  } else {
    if (t.has("quarter")) t.fail("quarter", "quarter is for 3D ogives; in planar 2D use half = true");
    g.partial = t.boolean("half", false);
  }
  return g;
}

template Mesh<2> ogive_mesh<2>(const OgiveSpec&);
template Mesh<3> ogive_mesh<3>(const OgiveSpec&);
template OgiveSpec ogive_spec_from_params<2>(const Params&, const std::string&);
template OgiveSpec ogive_spec_from_params<3>(const Params&, const std::string&);

}  // namespace bastion
