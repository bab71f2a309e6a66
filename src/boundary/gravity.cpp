#include "boundary/gravity.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "core/exact_sum.hpp"
#include "fem/fe_body.hpp"
#include "fem/rigid_body.hpp"

namespace bastion {

// ---- Gravity -------------------------------------------------------------------------------

template <int D>
void Gravity<D>::setup(Simulation<D>& sim) {
  if (!sim.sph) return;
  const auto& sph = *sim.sph;
  const auto& p = sph.p;
  // The start positions of every particle by id: distributed, each rank holds a share, and a
  // particle may later move to any rank, so the table is assembled from every rank's.
  std::vector<uint8_t> mine((sph.own_end() - sph.own_begin()) * (sizeof(uint32_t) + sizeof(Vec<D>)));
  uint8_t* at = mine.data();
  for (size_t i = sph.own_begin(); i < sph.own_end(); ++i) {
    std::memcpy(at, &p.id[i], sizeof(uint32_t));
    std::memcpy(at + sizeof(uint32_t), &p.x[i], sizeof(Vec<D>));
    at += sizeof(uint32_t) + sizeof(Vec<D>);
  }
  const auto all = sph.distributed() ? sph.comm()->allgather(mine) : std::vector<std::vector<uint8_t>>{mine};
  x0_.clear();
  for (const auto& b : all)
    for (size_t k = 0; k + sizeof(uint32_t) + sizeof(Vec<D>) <= b.size(); k += sizeof(uint32_t) + sizeof(Vec<D>)) {
      uint32_t id = 0;
      Vec<D> x;
      std::memcpy(&id, b.data() + k, sizeof id);
      std::memcpy(&x, b.data() + k + sizeof id, sizeof x);
      if (id >= x0_.size()) x0_.resize(id + 1, Vec<D>{});
      x0_[id] = x;
    }
}

template <int D>
void Gravity<D>::forces(Simulation<D>& sim, double time) {
  if (sim.sph) {
    auto& sph = *sim.sph;
    const size_t i0 = sph.own_begin(), i1 = sph.own_end();
#pragma omp parallel for schedule(static)
    for (size_t i = i0; i < i1; ++i)
      sph.p.a[i] += g_;  // eroded particles too: they fly on under gravity (its work counts them)
  }
  // FE nodes and rigid bodies' nodes: m g into the node forces (a rigid body sums them into
  // its force and torque, so it falls with g and turns if its lumped masses are off-centre).
  auto load = [&](FeNodes<D>& nd) {
    for (size_t k = 0; k < nd.size(); ++k) nd.f[k] += nd.m[k] * g_;
  };
  for (auto& b : sim.other_bodies) {
    if (auto* fe = dynamic_cast<FeBody<D>*>(b.get())) load(fe->nodes);
    else if (auto* rb = dynamic_cast<RigidBody<D>*>(b.get())) load(rb->nodes);
  }
}

template <int D>
double Gravity<D>::current_work(const Simulation<D>& sim) const {
  double w = 0.0;
  if (sim.sph) {
    // An exact sum over the owned particles: the same bits on any number of ranks.
    const auto& sph = *sim.sph;
    const auto& p = sph.p;
    ExactSum ws;
    for (size_t i = sph.own_begin(); i < sph.own_end(); ++i)
      if (p.id[i] < x0_.size()) ws.add(p.m[i] * dot(g_, p.x[i] - x0_[p.id[i]]));
    if (sph.distributed()) sph.comm()->sum(ws);
    w = ws.value();
  }
  auto work = [&](const FeNodes<D>& nd) {
    double wf = 0.0;
    for (size_t k = 0; k < nd.size(); ++k) wf += nd.m[k] * dot(g_, nd.x[k] - nd.x0[k]);
    return wf;
  };
  for (const auto& b : sim.other_bodies) {
    if (const auto* fe = dynamic_cast<const FeBody<D>*>(b.get())) w += work(fe->nodes) * fe->ring_factor();
    else if (const auto* rb = dynamic_cast<const RigidBody<D>*>(b.get())) w += work(rb->nodes) * rb->ring_factor();
  }
  return w;
}

template <int D>
void Gravity<D>::end_step(Simulation<D>& sim, double dt) {
  work_ = current_work(sim);
}

// ---- geostatic stress ----------------------------------------------------------------------

GeostaticProfile::GeostaticProfile(double g, double k0, double max_depth,
                                   const std::function<double(double)>& pressure_density) {
  const int steps = 400;
  dz_ = std::max(max_depth, 1e-12) / steps;
  const double mean = (1.0 + 2.0 * k0) / 3.0;  // p / |sigma_v|
  auto rho = [&](double sv) { return pressure_density(mean * sv); };
  s_.assign(steps + 1, 0.0);
  for (int k = 0; k < steps; ++k) {
    const double half = s_[k] + 0.5 * dz_ * g * rho(s_[k]);
    s_[k + 1] = s_[k] + dz_ * g * rho(half);
  }
}

double GeostaticProfile::vertical(double d) const {
  if (d <= 0.0) return 0.0;
  const double q = d / dz_;
  const size_t k = static_cast<size_t>(q);
  if (k + 1 >= s_.size()) return s_.back();
  const double f = q - static_cast<double>(k);
  return (1.0 - f) * s_[k] + f * s_[k + 1];
}

template <int D>
std::optional<Vec<D>> read_gravity(const Params& root) {
  if (!root.has("gravity")) return std::nullopt;
  const Params& t = root.table("gravity");
  const auto a = t.numbers("acceleration", D);
  Vec<D> g;
  for (int k = 0; k < D; ++k) {
    if (!std::isfinite(a[k])) t.fail("acceleration", "found a non-finite component, expected m/s2");
    g[k] = a[k];
  }
  return g;
}

namespace {

/// Geostatic density, pressure and deviator at the points x of one material (one body or
/// part): the shared core of the SPH and FE set-ups. spacing: how far above the surface a
/// point may lie (m); rho_ref and e: the material's initial density and energy.
template <int D>
std::vector<GeostaticPoint> geostatic_states(const Params& geo, const Material& mat, double rho_ref, double e,
                                             const std::vector<Vec<D>>& x, double spacing, const std::string& owner,
                                             const Vec<D>& g, bool axisymmetric) {
  const double gmag = norm(g);
  if (!(gmag > 0.0)) geo.fail("surface", "needs a non-zero [gravity] acceleration");
  const Vec<D> up = g * (-1.0 / gmag);
  const double surface = geo.number("surface");
  const double k0 = geo.number_in("k0", 0.5, 0.0, 10.0);
  double max_depth = 0.0;
  for (const auto& xi : x) {
    const double d = surface - dot(xi, up);
    if (d < -0.5 * spacing)
      geo.fail("surface", fmt::format("{} reaches above the ground surface {} m: a point lies at height "
                                      "{:.6g} m; expected surface at or above the top",
                                      owner, surface, dot(xi, up)));
    max_depth = std::max(max_depth, d);
  }
  if (!mat.has_strength() && k0 != 1.0)
    geo.fail("k0", fmt::format("material \"{}\" of {} has no strength (no deviatoric stress): expected k0 = 1",
                               mat.name(), owner));
  if (axisymmetric && up[0] != 0.0)
    geo.fail("surface", "axisymmetric gravity must act along the axis (acceleration = [0, g])");
  // EOS pressure at density r (fresh history: the point is first placed at r).
  auto eos_p = [&](double r) {
    PointState st;
    st.rho = r;
    st.e = e;
    mat.init(st);
    return st.p;
  };
  auto density_for = [&](double target) {
    double lo = rho_ref, hi = rho_ref;
    for (int k = 0; k < 60 && eos_p(lo) > target; ++k) lo *= 0.98;
    for (int k = 0; k < 200 && eos_p(hi) < target; ++k) hi *= 1.02;
    if (eos_p(lo) > target || eos_p(hi) < target)
      geo.fail("surface", fmt::format("the EOS of material \"{}\" ({}) does not reach the geostatic pressure "
                                      "{:.4g} Pa between {:.4g} and {:.4g} kg/m3",
                                      mat.name(), owner, target, lo, hi));
    for (int it = 0; it < 80 && hi - lo > 1e-13 * hi; ++it) {
      const double mid = 0.5 * (lo + hi);
      (eos_p(mid) < target ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  const GeostaticProfile prof(gmag, k0, max_depth, density_for);
  const double mean = (1.0 + 2.0 * k0) / 3.0;
  std::vector<GeostaticPoint> out(x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    const double sv = prof.vertical(surface - dot(x[i], up));  // |sigma_v|, compression
    const double pr = mean * sv;
    // sigma = -K0 sv I - (1 - K0) sv u u  (3x3, u in the first D components)
    Sym3 sig = Sym3::diagonal(-k0 * sv);
    for (int a = 0; a < D; ++a)
      for (int b = a; b < D; ++b) sig(a, b) += -(1.0 - k0) * sv * up[a] * up[b];
    Sym3 dev = sig;
    dev[0] += pr; dev[1] += pr; dev[2] += pr;
    out[i].rho = density_for(pr);
    out[i].p = pr;
    out[i].s = mat.has_strength() ? dev : Sym3{};
  }
  return out;
}

}  // namespace

template <int D>
void apply_geostatic(const Params& geo, Simulation<D>& sim, uint16_t body, const std::string& owner, const Vec<D>& g) {
  auto& sph = *sim.sph;
  auto& p = sph.p;
  std::vector<size_t> idx;
  std::vector<Vec<D>> x;
  double spacing = 0.0;
  for (size_t i = 0; i < p.x.size(); ++i) {
    if (p.body[i] != body) continue;
    idx.push_back(i);
    x.push_back(p.x[i]);
    spacing = std::max(spacing, p.h0[i] / sph.options().h_factor);
  }
  if (idx.empty()) return;
  const Material& mat = *sph.materials()[p.material[idx[0]]];
  const auto st = geostatic_states<D>(geo, mat, p.pt.rho[idx[0]], p.pt.e[idx[0]], x, spacing,
                                      fmt::format("body \"{}\"", owner), g, sim.axisymmetric);
  for (size_t k = 0; k < idx.size(); ++k) {
    const size_t i = idx[k];
    p.m[i] *= st[k].rho / p.pt.rho[i];  // same lattice volume
    p.pt.rho[i] = st[k].rho;
    p.pt.p[i] = st[k].p;
    p.pt.s[i] = st[k].s;
  }
}

template <int D>
void apply_geostatic_fe(const Params& geo, FeBody<D>& fe, int part, const Vec<D>& g) {
  const FePart& fp = fe.parts[part];
  const Material& mat = *fp.material;
  const std::string owner = fmt::format("part \"{}\"", fp.name);
  std::vector<Vec<D>> x;             // element centres
  std::vector<std::pair<size_t, size_t>> where;
  double spacing = 0.0, top = -std::numeric_limits<double>::infinity(), top_node = top;
  const Vec<D> up = g * (-1.0 / std::max(norm(g), 1e-300));
  for (size_t bi = 0; bi < fe.blocks.size(); ++bi) {
    const FeBlock& b = fe.blocks[bi];
    if (b.part != part || b.type == ElementType::Truss2) continue;
    const int npe = b.nodes_per();
    for (size_t e = 0; e < b.size(); ++e) {
      Vec<D> c{};
      for (int k = 0; k < npe; ++k) {
        const Vec<D>& xn = fe.nodes.x0[b.conn[e * npe + k]];
        c += xn;
        top_node = std::max(top_node, dot(xn, up));
      }
      c *= 1.0 / npe;
      top = std::max(top, dot(c, up));
      x.push_back(c);
      where.push_back({bi, e});
    }
  }
  if (x.empty()) geo.fail("surface", fmt::format("{} has no solid elements to take a geostatic stress", owner));
  spacing = 2.0 * (top_node - top);  // about one element: nodes may reach the surface, centres lie below it
  const PointState first = fe.blocks[where[0].first].pt.gather(where[0].second);
  const auto st = geostatic_states<D>(geo, mat, first.rho, first.e, x, spacing, owner, g, fe.axisymmetric());
  for (size_t k = 0; k < where.size(); ++k) {
    auto [bi, e] = where[k];
    FeBlock& b = fe.blocks[bi];
    const int npe = b.nodes_per();
    const double m_new = st[k].rho * b.vol0[e];  // the mesh is drawn in the compressed state
    for (int c = 0; c < npe; ++c) fe.nodes.m[b.conn[e * npe + c]] += (m_new - b.mass[e]) / npe;
    b.mass[e] = m_new;
    PointState ps = b.pt.gather(e);
    ps.rho = st[k].rho;
    mat.init(ps);  // fresh history at the geostatic density
    ps.p = st[k].p;
    ps.s = st[k].s;
    b.pt.scatter(e, ps);
  }
}

template <int D>
void add_gravity(const Params& root, Simulation<D>& sim, const std::vector<std::shared_ptr<Params>>& body_tables,
                 const std::vector<std::string>& body_names) {
  const auto g = read_gravity<D>(root);
  if (g) sim.interactions.push_back(std::make_unique<Gravity<D>>(*g));
  for (size_t b = 0; b < body_tables.size(); ++b) {
    const Params& bt = *body_tables[b];
    if (!bt.has("geostatic")) continue;
    const Params& geo = bt.table("geostatic");
    if (!g) bt.fail("geostatic", fmt::format("body \"{}\": a geostatic stress needs [gravity] acceleration = [...]",
                                             body_names[b]));
    apply_geostatic<D>(geo, sim, static_cast<uint16_t>(b), body_names[b], *g);
  }
  for (const auto& tp : root.tables("parts")) {
    const Params& pt = *tp;
    if (!pt.has("geostatic")) continue;
    const Params& geo = pt.table("geostatic");
    const std::string name = pt.string("name");
    if (!g) pt.fail("geostatic", fmt::format("part \"{}\": a geostatic stress needs [gravity] acceleration = [...]", name));
    FeBody<D>* fe = nullptr;
    for (auto& b : sim.other_bodies)
      if (auto* f = dynamic_cast<FeBody<D>*>(b.get())) fe = f;
    const int part = fe ? fe->part_index(name) : -1;
    if (part < 0) pt.fail("geostatic", fmt::format("part \"{}\" was not built", name));
    apply_geostatic_fe<D>(geo, *fe, part, *g);
  }
}

#define BASTION_GRAVITY(D)                                                                                         \
  template class Gravity<D>;                                                                                       \
  template std::optional<Vec<D>> read_gravity<D>(const Params&);                                                   \
  template void apply_geostatic<D>(const Params&, Simulation<D>&, uint16_t, const std::string&, const Vec<D>&);    \
  template void apply_geostatic_fe<D>(const Params&, FeBody<D>&, int, const Vec<D>&);                            \
  template void add_gravity<D>(const Params&, Simulation<D>&, const std::vector<std::shared_ptr<Params>>&,          \
                               const std::vector<std::string>&);
BASTION_GRAVITY(1)
BASTION_GRAVITY(2)
BASTION_GRAVITY(3)
#undef BASTION_GRAVITY

}  // namespace bastion
