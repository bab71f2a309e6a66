// The penetration's damage measures (definitions in penetration_damage.hpp).
#include "analysis/penetration_damage.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <limits>
#include <stdexcept>

#include "materials/material.hpp"
#include "materials/material_point.hpp"
#include "sph/particles.hpp"

namespace bastion {

namespace {
/// Outer edge of the run of bins 0, 1, ... whose fraction is at least one half, passing over
/// empty bins (0: the first bin with material does not qualify).
double run_from_axis(const std::vector<double>& part, const std::vector<double>& whole, double bin) {
  size_t edge = 0;
  for (size_t k = 0; k < whole.size(); ++k) {
    if (!(whole[k] > 0.0)) continue;
    if (part[k] < 0.5 * whole[k]) break;
    edge = k + 1;
  }
  return static_cast<double>(edge) * bin;
}
}  // namespace

PenetrationDamage measure_penetration_damage(const std::vector<PenetrationSample>& target,
                                             const PenetrationDamageOptions& opt) {
  if (!(opt.spacing > 0.0)) throw std::invalid_argument("penetration damage: the spacing must be positive");
  const double bin = opt.spacing;
  PenetrationDamage out;
  out.bin = bin;
  double rmax = 0.0;
  for (const auto& s : target)
    if (s.d0 >= 0.0) rmax = std::max(rmax, s.r0);
  const size_t nr = static_cast<size_t>(rmax / bin) + 1;
  auto rbin = [&](double r0) { return std::min(static_cast<size_t>(std::max(r0, 0.0) / bin), nr - 1); };

  // Front-face crater: the face layer's mass by annulus, and the part gone from its place.
  std::vector<double> face(nr, 0.0), gone(nr, 0.0), gone_or_broken(nr, 0.0);
  // Crushed zone: per slice (by initial depth), the mass and the broken mass by annulus.
  std::map<size_t, std::pair<std::vector<double>, std::vector<double>>> slices;
  for (const auto& s : target) {
    if (s.d0 < 0.0) continue;  // not the target behind the face (nothing should start ahead of it)
    const size_t k = rbin(s.r0);
    const double dp = s.spacing > 0.0 ? s.spacing : opt.spacing;
    if (s.d0 < 2.0 * dp) {
      face[k] += s.mass;
      if (s.moved > dp) gone[k] += s.mass;
      if (s.moved > dp || s.broken) gone_or_broken[k] += s.mass;
    }
    auto& [m, b] = slices[static_cast<size_t>(s.d0 / bin)];
    if (m.empty()) { m.assign(nr, 0.0); b.assign(nr, 0.0); }
    m[k] += s.mass;
    if (s.broken) b[k] += s.mass;
  }
  out.crater_diameter = 2.0 * run_from_axis(gone, face, bin);
  out.broken_face_diameter = 2.0 * run_from_axis(gone_or_broken, face, bin);

  // The slices from the face down: the largest crushed radius, and the channel's run.
  bool channel = true;
  size_t expect = 0;
  std::vector<double> along;  // 2 r_c of the channel's slices
  for (const auto& [j, mb] : slices) {
    const double rc = run_from_axis(mb.second, mb.first, bin);
    if (2.0 * rc > out.crushed_diameter) {
      out.crushed_diameter = 2.0 * rc;
      out.crushed_diameter_depth = (static_cast<double>(j) + 0.5) * bin;
    }
    if (channel) {
      if (j == expect && rc > 0.0) {
        out.crushed_length = static_cast<double>(j + 1) * bin;
        along.push_back(2.0 * rc);
        ++expect;
      } else {
        channel = false;
      }
    }
  }
  if (!along.empty()) {  // the median (the lower middle one of an even count)
    std::nth_element(along.begin(), along.begin() + (along.size() - 1) / 2, along.end());
    out.channel_crushed_diameter = along[(along.size() - 1) / 2];
  }
  return out;
}

template <int D>
PenetrationDamage measure_target(const Particles<D>& p, const std::vector<std::shared_ptr<const Material>>& materials,
                                 double h_factor, const std::vector<Vec<D>>& x0_by_id, const Vec<D>& point,
                                 const Vec<D>& e, double face, bool& found) {
  auto in_target = [&](size_t i) { return materials[p.material[i]]->has_strength() && p.id[i] < x0_by_id.size(); };
  // The target's own motion (its mass-weighted mean displacement): a free target takes the
  // round's momentum and moves as a whole, which takes nothing off its face.
  Vec<D> shift{};
  double mass = 0.0;
  for (size_t i = 0; i < p.n_real; ++i)
    if (in_target(i)) {
      shift += p.m[i] * (p.x[i] - x0_by_id[p.id[i]]);
      mass += p.m[i];
    }
  if (mass > 0.0) shift = (1.0 / mass) * shift;
  std::vector<PenetrationSample> samples;
  PenetrationDamageOptions opt;
  opt.spacing = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < p.n_real; ++i) {
    if (!in_target(i)) continue;  // products, gas
    PenetrationSample s;
    const Vec<D>& x0 = x0_by_id[p.id[i]];
    const Vec<D> q = x0 - point;
    s.d0 = dot(x0, e) - face;
    s.r0 = norm(q - dot(q, e) * e);
    s.moved = norm(p.x[i] - x0 - shift);
    s.spacing = p.h0[i] / h_factor;
    s.mass = p.m[i];
    s.broken = point_broken(p.pt.status[i], p.pt.damage[i], 0.9);
    opt.spacing = std::min(opt.spacing, s.spacing);
    samples.push_back(s);
  }
  found = !samples.empty();
  return found ? measure_penetration_damage(samples, opt) : PenetrationDamage{};
}

#define BASTION_MEASURE_TARGET(D)                                                                               \
  template PenetrationDamage measure_target<D>(const Particles<D>&, const std::vector<std::shared_ptr<const Material>>&, \
                                               double, const std::vector<Vec<D>>&, const Vec<D>&, const Vec<D>&,      \
                                               double, bool&);
BASTION_MEASURE_TARGET(1)
BASTION_MEASURE_TARGET(2)
BASTION_MEASURE_TARGET(3)
#undef BASTION_MEASURE_TARGET

}  // namespace bastion
