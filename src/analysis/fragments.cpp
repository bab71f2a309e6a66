#include "analysis/fragments.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace bastion {

namespace {

struct UnionFind {
  std::vector<uint32_t> parent, size;
  explicit UnionFind(size_t n) : parent(n), size(n, 1) { std::iota(parent.begin(), parent.end(), 0u); }
  uint32_t find(uint32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];  // path halving
    return a;
  }
  void join(uint32_t a, uint32_t b) {
    a = find(a), b = find(b);
    if (a == b) return;
    if (size[a] < size[b]) std::swap(a, b);
    parent[b] = a;
    size[a] += size[b];
  }
};

constexpr int kCellBits = 21;  // per axis: 2e6 cells of the link size along a side
constexpr int64_t kCellMax = (int64_t{1} << kCellBits) - 1;

}  // namespace

template <int D>
FragmentResult find_fragments(const std::vector<FragmentPoint<D>>& points, const FragmentOptions& opt) {
  if (!(opt.link > 0.0)) throw std::invalid_argument("find_fragments: the link distance must be positive");
  FragmentResult r;
  Vec<D> lo;
  for (int d = 0; d < D; ++d) lo[d] = std::numeric_limits<double>::infinity();
  std::vector<uint32_t> intact;
  for (size_t i = 0; i < points.size(); ++i) {
    r.body_mass += points[i].mass;
    if (!points[i].intact) continue;
    intact.push_back(static_cast<uint32_t>(i));
    for (int d = 0; d < D; ++d) lo[d] = std::min(lo[d], points[i].x[d]);
  }
  // Cell of each intact point, sorted by cell key; neighbours in the 3^D cells around.
  auto cell = [&](const Vec<D>& x, int d) {
    return std::clamp(static_cast<int64_t>(std::floor((x[d] - lo[d]) / opt.link)), int64_t{0}, kCellMax);
  };
  auto key_of = [&](const int64_t (&c)[3]) {
    uint64_t k = 0;
    for (int d = 0; d < D; ++d) k = (k << kCellBits) | static_cast<uint64_t>(c[d]);
    return k;
  };
  std::vector<std::pair<uint64_t, uint32_t>> keyed;
  keyed.reserve(intact.size());
  for (uint32_t i : intact) {
    int64_t c[3] = {0, 0, 0};
    for (int d = 0; d < D; ++d) c[d] = cell(points[i].x, d);
    keyed.push_back({key_of(c), i});
  }
  std::sort(keyed.begin(), keyed.end());
  UnionFind uf(points.size());
  const double link2 = opt.link * opt.link;
  int offsets = 1;
  for (int d = 0; d < D; ++d) offsets *= 3;
  for (uint32_t i : intact) {
    int64_t c[3] = {0, 0, 0};
    for (int d = 0; d < D; ++d) c[d] = cell(points[i].x, d);
    for (int o = 0; o < offsets; ++o) {
      int64_t cn[3] = {0, 0, 0};
      bool inside = true;
      for (int d = 0, rest = o; d < D; ++d, rest /= 3) {
        cn[d] = c[d] + rest % 3 - 1;
        inside = inside && cn[d] >= 0 && cn[d] <= kCellMax;
      }
      if (!inside) continue;
      const uint64_t k = key_of(cn);
      auto it = std::lower_bound(keyed.begin(), keyed.end(), std::make_pair(k, uint32_t{0}));
      for (; it != keyed.end() && it->first == k; ++it) {
        const uint32_t j = it->second;
        if (j <= i) continue;  // each pair once
        if (norm2(points[i].x - points[j].x) < link2) uf.join(i, j);
      }
    }
  }
  // Sets: mass, count and the planes each touches.
  std::vector<int> set_of(points.size(), -1);
  struct Acc {
    size_t n = 0;
    double mass = 0.0;
    unsigned planes = 0;
  };
  std::vector<Acc> sets;
  for (uint32_t i : intact) {
    const uint32_t root = uf.find(i);
    if (set_of[root] < 0) {
      set_of[root] = static_cast<int>(sets.size());
      sets.push_back({});
    }
    Acc& a = sets[static_cast<size_t>(set_of[root])];
    ++a.n;
    a.mass += points[i].mass;
    for (size_t p = 0; p < opt.planes.size(); ++p)
      if (std::abs(points[i].x[opt.planes[p].axis] - opt.planes[p].position) < opt.plane_band) a.planes |= 1u << p;
  }
  const int n_planes = static_cast<int>(opt.planes.size());
  for (const Acc& a : sets) {
    if (a.n < opt.min_particles) {
      ++r.debris_sets;
      continue;
    }
    Fragment f;
    f.particles = a.n;
    f.mass = a.mass;
    f.planes_touched = __builtin_popcount(a.planes);
    f.whole_mass = std::ldexp(a.mass, f.planes_touched);
    f.copies = std::ldexp(1.0, n_planes - f.planes_touched);
    r.whole_count += f.copies;
    r.intact_mass += a.mass;
    r.fragments.push_back(f);
  }
  r.debris_mass = std::max(r.body_mass - r.intact_mass, 0.0);
  std::sort(r.fragments.begin(), r.fragments.end(),
            [](const Fragment& a, const Fragment& b) { return a.whole_mass > b.whole_mass; });
  return r;
}

template FragmentResult find_fragments<2>(const std::vector<FragmentPoint<2>>&, const FragmentOptions&);
template FragmentResult find_fragments<3>(const std::vector<FragmentPoint<3>>&, const FragmentOptions&);

template <int D>
std::vector<FaceDamage> face_damage(const std::vector<FacePoint<D>>& points, double band,
                                    const std::vector<FragmentPlane>& planes, double plane_band) {
  std::vector<FaceDamage> faces;
  if (points.empty()) return faces;
  Vec<D> lo = points[0].x0, hi = points[0].x0;
  for (const auto& q : points)
    for (int a = 0; a < D; ++a) {
      lo[a] = std::min(lo[a], q.x0[a]);
      hi[a] = std::max(hi[a], q.x0[a]);
    }
  for (int a = 0; a < D; ++a)
    for (int side : {-1, 1}) {
      const double pos = side < 0 ? lo[a] : hi[a];
      // A symmetry plane stands half a spacing beyond the outermost centres.
      bool on_plane = false;
      for (const auto& pl : planes) on_plane |= pl.axis == a && std::abs(pl.position - pos) < plane_band;
      if (on_plane) continue;
      FaceDamage f;
      f.axis = a;
      f.side = side;
      f.position = pos;
      double mb = 0.0, md = 0.0;
      for (const auto& q : points) {
        if (std::abs(q.x0[a] - pos) > band) continue;
        ++f.particles;
        f.mass += q.mass;
        md += q.mass * q.damage;
        if (q.broken) mb += q.mass;
      }
      if (f.mass > 0.0) {
        f.broken_fraction = mb / f.mass;
        f.mean_damage = md / f.mass;
      }
      faces.push_back(f);
    }
  return faces;
}

template std::vector<FaceDamage> face_damage<2>(const std::vector<FacePoint<2>>&, double,
                                                const std::vector<FragmentPlane>&, double);
template std::vector<FaceDamage> face_damage<3>(const std::vector<FacePoint<3>>&, double,
                                                const std::vector<FragmentPlane>&, double);

template <int D>
std::vector<SectionDamage> weakest_sections(const std::vector<FacePoint<D>>& points, double thickness) {
  std::vector<SectionDamage> out;
  if (points.empty() || !(thickness > 0.0)) return out;
  for (int a = 0; a < D; ++a) {
    double lo = points[0].x0[a], hi = lo;
    for (const auto& q : points) {
      lo = std::min(lo, q.x0[a]);
      hi = std::max(hi, q.x0[a]);
    }
    // Layer k holds the centres within half a thickness of lo + k thickness.
    const size_t layers = static_cast<size_t>(std::floor((hi - lo) / thickness + 0.5)) + 1;
    std::vector<double> mass(layers, 0.0), broken(layers, 0.0);
    std::vector<size_t> count(layers, 0);
    for (const auto& q : points) {
      const size_t k = std::min(layers - 1, static_cast<size_t>(std::floor((q.x0[a] - lo) / thickness + 0.5)));
      mass[k] += q.mass;
      ++count[k];
      if (q.broken) broken[k] += q.mass;
    }
    SectionDamage best;
    best.axis = a;
    best.broken_fraction = -1.0;
    for (size_t k = 0; k < layers; ++k) {
      if (!(mass[k] > 0.0)) continue;
      const double f = broken[k] / mass[k];
      if (f > best.broken_fraction)
        best = SectionDamage{a, lo + static_cast<double>(k) * thickness, count[k], mass[k], f};
    }
    out.push_back(best);
  }
  return out;
}

template std::vector<SectionDamage> weakest_sections<2>(const std::vector<FacePoint<2>>&, double);
template std::vector<SectionDamage> weakest_sections<3>(const std::vector<FacePoint<3>>&, double);

void DamageHistory::add(double time, double broken_fraction, double mean_damage) {
  time_.push_back(time);
  broken_.push_back(broken_fraction);
  mean_.push_back(mean_damage);
}

double DamageHistory::settled_time(double tolerance) const {
  if (time_.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double last = broken_.back();
  const double band = tolerance * std::abs(last);
  size_t k = time_.size() - 1;
  while (k > 0 && std::abs(broken_[k - 1] - last) <= band) --k;
  return time_[k];
}

bool DamageHistory::still_growing(double tolerance) const {
  if (time_.size() < 2) return false;
  const double t_from = time_.back() - 0.1 * (time_.back() - time_.front());
  return settled_time(tolerance) > t_from;
}

std::vector<double> DamageHistory::pack() const {
  std::vector<double> v;
  v.reserve(3 * time_.size());
  for (size_t k = 0; k < time_.size(); ++k) v.insert(v.end(), {time_[k], broken_[k], mean_[k]});
  return v;
}

void DamageHistory::unpack(const std::vector<double>& v) {
  time_.clear(), broken_.clear(), mean_.clear();
  for (size_t k = 0; k + 2 < v.size(); k += 3) add(v[k], v[k + 1], v[k + 2]);
}

}  // namespace bastion
