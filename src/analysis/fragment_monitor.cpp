#include "analysis/fragment_monitor.hpp"

#include <fmt/format.h>

#include "core/params_vec.hpp"
#include "materials/material_point.hpp"
#include "solver/state_visitor.hpp"

namespace bastion {

template <int D>
bool FragmentMonitor<D>::broken(const Particles<D>& p, size_t i) const {
  return point_broken(p.pt.status[i], p.pt.damage[i], s_.damage);
}

template <int D>
void FragmentMonitor<D>::fractions(const Particles<D>& p, double& broken_fraction, double& mean) const {
  double m = 0.0, mb = 0.0, md = 0.0;
  for (size_t i = 0; i < p.n_real; ++i) {
    if (p.body[i] != body_) continue;
    const double d = (p.pt.status[i] & kEroded) ? 1.0 : p.pt.damage[i];
    m += p.m[i];
    md += p.m[i] * d;
    if (broken(p, i)) mb += p.m[i];
  }
  broken_fraction = m > 0.0 ? mb / m : 0.0;
  mean = m > 0.0 ? md / m : 0.0;
}

template <int D>
void FragmentMonitor<D>::sample(const Particles<D>& p, double time) {
  if (history_.size() > 0 && time <= history_.time().back()) return;  // a repeated row (the last output)
  double broken = 0.0, mean = 0.0;
  fractions(p, broken, mean);
  history_.add(time, broken, mean);
}

template <int D>
FragmentsReport FragmentMonitor<D>::report(const Particles<D>& p, const std::vector<Vec<D>>& x0_by_id) const {
  FragmentsReport r;
  std::vector<FragmentPoint<D>> pts;
  std::vector<FacePoint<D>> face_pts;
  for (size_t i = 0; i < p.n_real; ++i) {
    if (p.body[i] != body_) continue;
    const bool b = broken(p, i);
    pts.push_back({p.x[i], p.m[i], !b});
    if (p.id[i] < x0_by_id.size())
      face_pts.push_back({x0_by_id[p.id[i]], p.m[i], (p.pt.status[i] & kEroded) ? 1.0 : p.pt.damage[i], b});
  }
  r.fragments = find_fragments<D>(pts, s_.find);
  // Two layers: the outermost particles and the ones behind them (centres 0.5 and 1.5 spacings in).
  r.faces = face_damage<D>(face_pts, 1.01 * s_.spacing, s_.find.planes, s_.find.plane_band);
  r.sections = weakest_sections<D>(face_pts, s_.spacing);
  for (const SectionDamage& sd : r.sections) r.broken_through |= sd.broken_fraction >= 1.0;
  fractions(p, r.broken_fraction, r.mean_damage);
  r.settled_time = history_.settled_time();
  r.still_growing = history_.still_growing();
  return r;
}

template <int D>
void FragmentMonitor<D>::visit_state(StateVisitor& v) {
  v.section("fragment_monitor");
  std::vector<double> h = history_.pack();
  v.array("damage_history", h);
  if (v.loading()) history_.unpack(h);
}

template <int D>
std::shared_ptr<FragmentMonitor<D>> read_fragments(const Params& root, const std::vector<std::string>& body_names,
                                                   const std::vector<double>& body_spacings,
                                                   const std::vector<MirrorPlane>& planes, bool axisymmetric) {
  const Params& t = root.table("fragments");
  FragmentsSettings s;
  s.body = t.string("body");
  size_t b = 0;
  while (b < body_spacings.size() && body_names[b] != s.body) ++b;
  if (b == body_spacings.size()) {
    std::string known;
    for (size_t k = 0; k < body_spacings.size(); ++k) known += (k ? ", " : "") + body_names[k];
    t.fail("body", fmt::format("found \"{}\", expected an SPH body name ({})", s.body, known.empty() ? "none" : known));
  }
  s.spacing = body_spacings[b];
  s.damage = t.number_in("damage", 0.9, 1e-6, 1.0);
  s.find.link = t.number_in("link", 1.5, 1.0, 10.0) * s.spacing;
  s.find.min_particles = static_cast<size_t>(t.integer("min_particles", 2, 1, 1000000000));
  s.find.plane_band = 0.75 * s.spacing;
  // Symmetry planes that hold the body up (a dam head's base: normal held, free slip) are
  // supports, not mirrors: the body is not doubled across them.
  std::vector<bool> support(3, false);
  if (t.has("supports"))
    for (int k : read_axes(t, "supports", D)) support[k] = true;
  for (const auto& pl : planes) {
    if (pl.noslip) continue;                                          // a wall: the body ends there
    if (axisymmetric && pl.axis == 0 && pl.position == 0.0) continue;  // the axis: particles are rings already
    if (support[pl.axis]) continue;                                   // a support: the body ends there too
    s.find.planes.push_back({pl.axis, pl.position});
  }
  return std::make_shared<FragmentMonitor<D>>(std::move(s), static_cast<uint16_t>(b));
}

template class FragmentMonitor<2>;
template class FragmentMonitor<3>;
template std::shared_ptr<FragmentMonitor<2>> read_fragments<2>(const Params&, const std::vector<std::string>&,
                                                               const std::vector<double>&,
                                                               const std::vector<MirrorPlane>&, bool);
template std::shared_ptr<FragmentMonitor<3>> read_fragments<3>(const Params&, const std::vector<std::string>&,
                                                               const std::vector<double>&,
                                                               const std::vector<MirrorPlane>&, bool);

}  // namespace bastion
