#include "fem/fe_body.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>

#include <omp.h>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "fem/fe_body_detail.hpp"
#include "fem/fe_element_stages.hpp"
#include "fem/fe_geometry_cache.hpp"
#include "fem/fe_kernels.hpp"
#include "solver/bad_points.hpp"

namespace bastion {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
}  // namespace
using fe::detail::kNone;
using fe::detail::FirstBad;

// ---- construction ------------------------------------------------------------------------

template <int D>
FeBody<D>::FeBody(std::string name, const Mesh<D>& mesh, std::vector<FePart> parts_in, FeOptions opt)
    : parts(std::move(parts_in)), name_(std::move(name)), opt_(opt) {
  // D = 1 holds trusses only (bars along x); quads need D = 2, hexes D = 3 (checked below).
  if (parts.size() < mesh.part_names.size())
    throw std::invalid_argument(fmt::format("FE body {}: the mesh names {} parts, {} given", name_,
                                            mesh.part_names.size(), parts.size()));
  const size_t nn = mesh.nodes.size();
  nodes.resize(nn);
  for (size_t i = 0; i < nn; ++i) {
    nodes.x0[i] = mesh.nodes[i];
    nodes.x[i] = mesh.nodes[i];
  }
  node_sets = mesh.node_sets;
  face_sets = mesh.face_sets;
  node_part_.assign(nn, -1);

  size_t global = 0, slots = 0;
  for (const auto& mb : mesh.blocks) {
    if (mb.part < 0 || static_cast<size_t>(mb.part) >= parts.size())
      throw std::invalid_argument(fmt::format("FE body {}: a mesh block refers to part {} of {}", name_, mb.part,
                                              parts.size()));
    const FePart& part = parts[mb.part];
    if (mb.type == ElementType::Quad4 && D != 2)
      throw std::invalid_argument(fmt::format("part {}: 4-node quads need dimension = 2", part.name));
    if (mb.type == ElementType::Hex8 && D != 3)
      throw std::invalid_argument(fmt::format("part {}: 8-node hexes need dimension = 3", part.name));
    if (mb.type == ElementType::Truss2 && !(part.truss_area > 0.0))
      throw std::invalid_argument(fmt::format("part {}: truss elements need a positive cross-section area", part.name));
    if (!part.material) throw std::invalid_argument(fmt::format("part {}: no material", part.name));
    FeBlock b;
    b.type = mb.type;
    b.part = mb.part;
    b.conn = mb.connectivity;
    const int npe = b.nodes_per();
    const size_t ne = b.size();
    for (int n : b.conn)
      if (n < 0 || static_cast<size_t>(n) >= nn)
        throw std::invalid_argument(fmt::format("part {}: element node {} outside the {} mesh nodes", part.name, n, nn));
    b.pt.resize(ne);
    b.L.assign(ne, Mat3{});
    b.vol0.assign(ne, 0.0);
    b.vol.assign(ne, 0.0);
    b.mass.assign(ne, 0.0);
    b.length.assign(ne, 0.0);
    b.q.assign(ne, 0.0);
    b.axial.assign(ne, 0.0);
    const size_t stride = b.type == ElementType::Quad4 ? 2 : (b.type == ElementType::Hex8 ? 12 : 0);
    if (part.hourglass.type == HourglassOptions::Type::Stiffness) b.hg.assign(ne * stride, 0.0);
    b.global_offset = global;
    b.slot_offset = slots;
    global += ne;
    slots += ne * npe;
    blocks.push_back(std::move(b));
  }
  slot_force_.assign(slots, Vec<D>{});
  hg_power_.resize(blocks.size());
  eroded_in_pass_.resize(blocks.size());
  hg_energy_.assign(blocks.size(), 0.0);
  for (size_t bi = 0; bi < blocks.size(); ++bi) hg_power_[bi].assign(blocks[bi].size(), 0.0);

  // Axisymmetric: nodes on the axis r = 0 cannot move radially.
  if (opt_.axisymmetric)
    for (size_t i = 0; i < nn; ++i) {
      if (nodes.x[i][0] < 0.0)
        throw std::invalid_argument(fmt::format("FE body {}: axisymmetric node {} at r = {} < 0", name_, i + 1,
                                                nodes.x[i][0]));
      if (nodes.x[i][0] == 0.0) nodes.fixed[i] |= 1u;
    }

  // Initial geometry, material state and lumped masses.
  prepare(0.0);
  rates(0.0);
  for (size_t bi = 0; bi < blocks.size(); ++bi) {
    FeBlock& b = blocks[bi];
    const FePart& part = parts[b.part];
    const double rho0 = part.material->reference_density();
    const int npe = b.nodes_per();
    for (size_t e = 0; e < b.size(); ++e) {
      if (!(b.vol[e] > 0.0)) bad_element(bi, e, 0.0, fmt::format("initial volume {:.6g} is not positive (node order?)", b.vol[e]));
      b.vol0[e] = b.vol[e];
      const double vol_mass = b.type == ElementType::Truss2 ? part.truss_area * b.vol[e] : b.vol[e];
      b.mass[e] = rho0 * vol_mass;
      PointState st;
      st.rho = rho0;
      part.material->init(st);
      b.pt.scatter(e, st);
      for (int c = 0; c < npe; ++c) {
        const int n = b.conn[e * npe + c];
        nodes.m[n] += b.mass[e] / npe;
        if (node_part_[n] < 0) node_part_[n] = b.part;
      }
    }
  }

  // Node -> corner-slot CSR (ascending slot order: a fixed summation order).
  node_slot_start_.assign(nn + 1, 0);
  for (const auto& b : blocks)
    for (int n : b.conn) node_slot_start_[n + 1]++;
  for (size_t i = 0; i < nn; ++i) node_slot_start_[i + 1] += node_slot_start_[i];
  node_slot_.assign(node_slot_start_[nn], 0);
  std::vector<uint32_t> fill(node_slot_start_.begin(), node_slot_start_.end() - 1);
  for (const auto& b : blocks)
    for (size_t k = 0; k < b.conn.size(); ++k) node_slot_[fill[b.conn[k]]++] = static_cast<uint32_t>(b.slot_offset + k);
  node_live_.assign(nn, 0);
  for (const auto& b : blocks)
    for (int n : b.conn) node_live_[n]++;
}

template <int D>
double FeBody<D>::ring_factor() const {
  return opt_.axisymmetric ? kTwoPi : 1.0;
}

template <int D>
const std::vector<int>* FeBody<D>::find_node_set(const std::string& part, const std::string& set) const {
  if (auto it = node_sets.find(part + "." + set); it != node_sets.end()) return &it->second;
  if (auto it = node_sets.find(set); it != node_sets.end()) return &it->second;
  return nullptr;
}

template <int D>
const std::vector<std::vector<int>>* FeBody<D>::find_face_set(const std::string& part, const std::string& set) const {
  if (auto it = face_sets.find(part + "." + set); it != face_sets.end()) return &it->second;
  if (auto it = face_sets.find(set); it != face_sets.end()) return &it->second;
  return nullptr;
}

template <int D>
int FeBody<D>::part_index(const std::string& name) const {
  for (size_t i = 0; i < parts.size(); ++i)
    if (parts[i].name == name) return static_cast<int>(i);
  return -1;
}

template <int D>
size_t FeBody<D>::element_count() const {
  size_t n = 0;
  for (const auto& b : blocks) n += b.size();
  return n;
}

template <int D>
std::pair<size_t, size_t> FeBody<D>::locate(size_t global) const {
  for (size_t bi = 0; bi < blocks.size(); ++bi)
    if (global >= blocks[bi].global_offset && global < blocks[bi].global_offset + blocks[bi].size())
      return {bi, global - blocks[bi].global_offset};
  throw std::out_of_range(fmt::format("FE body {}: no element {}", name_, global + 1));
}

template <int D>
std::string FeBody<D>::describe(size_t block, size_t e) const {
  const FeBlock& b = blocks[block];
  return fmt::format("element {} (part {})", b.global_offset + e + 1, parts[b.part].name);
}

template <int D>
std::string FeBody<D>::describe_node(size_t i) const {
  return fmt::format("node {} (part {}) of FE body {}", i + 1, node_part_[i] >= 0 ? parts[node_part_[i]].name : "none",
                     name_);
}

template <int D>
std::string FeBody<D>::node_positions(size_t block, size_t e) const {
  const FeBlock& b = blocks[block];
  const int npe = b.nodes_per();
  std::string xs;
  for (int c = 0; c < npe; ++c) {
    const auto& x = nodes.x[b.conn[e * npe + c]];
    xs += c ? "; " : "";
    for (int k = 0; k < D; ++k) xs += fmt::format("{}{:.6g}", k ? ", " : "", x[k]);
  }
  return xs;
}

template <int D>
void FeBody<D>::bad_element(size_t block, size_t e, double time, const std::string& what) const {
  throw NumericalError(fmt::format("{} of FE body {}", describe(block, e), name_), time,
                       fmt::format("{}; nodes at [{}]", what, node_positions(block, e)));
}

template <int D>
void FeBody<D>::bad_elements(const BadPoints& bad, double time,
                             const std::function<std::string(size_t, size_t)>& state) const {
  // The worst element is the error's subject (with its nodes); the five worst are listed.
  const auto& w = bad.worst().front();
  const auto [wb, we] = locate(w.index);
  const std::string list = bad.summary("element", [&](const BadPoints::Entry& en) {
    const auto [bi, e] = locate(en.index);
    return fmt::format("{}: {} ({})", describe(bi, e), en.what, state(bi, e));
  });
  throw NumericalError(fmt::format("{} of FE body {}", describe(wb, we), name_), time,
                       fmt::format("{} ({}); nodes at [{}]; {}", w.what, state(wb, we), node_positions(wb, we), list));
}

// ---- leapfrog ------------------------------------------------------------------------------

template <int D>
void FeBody<D>::kick(double dt) {
  const size_t n = nodes.size();
#pragma omp parallel for schedule(static) if (n >= kParallelLight)
  for (size_t i = 0; i < n; ++i) nodes.v[i] += dt * nodes.a[i];
}

template <int D>
void FeBody<D>::drift(double dt) {
  const size_t n = nodes.size();
#pragma omp parallel for schedule(static) if (n >= kParallelLight)
  for (size_t i = 0; i < n; ++i) nodes.x[i] += dt * nodes.v[i];
}

template <int D>
void FeBody<D>::prepare(double time) {
  time_ = time;
}

// ---- rates: volume and velocity gradient at the element centre ------------------------------

template <int D>
void FeBody<D>::rates_stage(double dt, bool one_pass) {
  BadPoints bad;  // over all blocks, by global element number
  for (size_t bi = 0; bi < blocks.size(); ++bi) {
    FeBlock& b = blocks[bi];
    const size_t lo = own_begin(bi), hi = own_end(bi);  // this rank's elements (all on one rank)
    const size_t g0 = b.global_offset;
    const bool hourglass = parts[b.part].hourglass.coefficient > 0.0;
    if (b.type != ElementType::Truss2 && one_pass) {
      element_pass(bi, dt, bad);
    } else if (b.type == ElementType::Quad4) {
      if constexpr (D == 2) {
        const bool axi = opt_.axisymmetric;
        b.geom.resize(fe::kQuadGeomStride * b.size());
        double* const geom = b.geom.data();
#pragma omp parallel for schedule(static) if (hi - lo >= kParallelHeavy)
        for (size_t e = lo; e < hi; ++e) {
          if (b.pt.status[e] & kEroded) continue;  // eroded: no shape check, no rates
          fe::QuadGeom g;
          double rc, q[2];
          if (fe::detail::quad_rates(b, e, nodes, axi, hourglass, g, rc, q, g0, bad))
            fe::store_quad_geometry(geom + fe::kQuadGeomStride * e, g, rc, hourglass ? q : nullptr);
        }
      }
    } else if (b.type == ElementType::Hex8) {
      if constexpr (D == 3) {
        b.geom.resize(fe::kHexGeomStride * b.size());
        double* const geom = b.geom.data();
#pragma omp parallel for schedule(static) if (hi - lo >= kParallelHeavy)
        for (size_t e = lo; e < hi; ++e) {
          if (b.pt.status[e] & kEroded) continue;
          fe::HexGeom g;
          double hv[12];
          if (fe::detail::hex_rates(b, e, nodes, hourglass, g, hv, g0, bad))
            fe::store_hex_geometry(geom + fe::kHexGeomStride * e, g, hourglass ? hv : nullptr);
        }
      }
    } else {  // truss: axial rate in the bar's own frame, L(0,0) = (v2 - v1).n / l
      const int* conn = b.conn.data();
#pragma omp parallel for schedule(static) if (hi - lo >= kParallelHeavy)
      for (size_t e = lo; e < hi; ++e) {
        if (b.pt.status[e] & kEroded) continue;
        const int n1 = conn[2 * e], n2 = conn[2 * e + 1];
        const Vec<D> dx = nodes.x[n2] - nodes.x[n1];
        const double l = norm(dx);
        if (!(l > 0.0)) {
          b.vol[e] = l;
          bad.offer(g0 + e, BadPoints::below_zero(l), "zero length truss");
          continue;
        }
        Mat3 L;
        L(0, 0) = dot(nodes.v[n2] - nodes.v[n1], dx) / (l * l);
        b.L[e] = L;
        // Axisymmetric: the bar is a ring of meridional bars, truss_area per metre of
        // circumference; its "volume" l r_c (per radian, times the area) as the quads' r_c A.
        b.vol[e] = l * truss_ring_radius(n1, n2);
        b.length[e] = l;
      }
    }
  }
  agree_on_bad(bad, [&] {
    bad_elements(bad, time_, [&](size_t bi, size_t e) {
      const char* q = blocks[bi].type == ElementType::Quad4 ? "area" : blocks[bi].type == ElementType::Hex8 ? "volume" : "length";
      return fmt::format("{} {:.6g}", q, blocks[bi].vol[e]);
    });
  });
}

// ---- material update: the one material-point update, one point per element -------------------

template <int D>
void FeBody<D>::materials_stage(double dt, double time, bool one_pass) {
  last_dt_ = dt;
  std::vector<std::pair<size_t, size_t>> eroded_now;
  for (size_t bi = 0; bi < blocks.size(); ++bi) {
    FeBlock& b = blocks[bi];
    const FePart& part = parts[b.part];
    const Material& mat = *part.material;
    const size_t ne = b.size(), lo = own_begin(bi), hi = own_end(bi);  // this rank's elements
    std::vector<uint8_t>& erode_flag = eroded_in_pass_[bi];
    if (b.type == ElementType::Truss2) {
      erode_flag.assign(ne, 0);
#pragma omp parallel for schedule(dynamic, 64) if (hi - lo >= kParallelHeavy)
      for (size_t e = lo; e < hi; ++e) {
        if (b.pt.status[e] & kEroded) continue;
        update_truss(b, e, dt);
        if (b.pt.status[e] & kEroded) erode_flag[e] = 1;
      }
    } else if (!one_pass) {  // one pass: element_pass has updated them and set the flags
      erode_flag.assign(ne, 0);
#pragma omp parallel for schedule(static) if (hi - lo >= kParallelHeavy)
      for (size_t e = lo; e < hi; ++e) {
        if (b.pt.status[e] & kEroded) continue;
        if (fe::detail::update_point(b, part, mat, e, dt).status & kEroded) erode_flag[e] = 1;
      }
    }
    for (size_t e = lo; e < hi; ++e)
      if (erode_flag[e]) eroded_now.emplace_back(bi, e);
  }
  share_erosions(eroded_now);  // distributed: every rank's, on every rank
  if (!eroded_now.empty()) erode_bookkeeping(eroded_now);
  check_state(time);
}

template <int D>
void FeBody<D>::update_truss(FeBlock& b, size_t e, double dt) {
  // Uniaxial stress through the same Material::update: L = diag(eps_dot, l, l) in the bar frame,
  // with the lateral rate l found by secant iteration so that the lateral stress
  // s_yy - p vanishes (the bar's sides are free). The axial stress then gives the axial force
  // N = (s_xx - p) A. The energy uses the bar's own volume A l (so the internal energy equals
  // the work of the nodal forces N dl).
  const FePart& part = parts[b.part];
  const Material& mat = *part.material;
  PointState st0 = b.pt.gather(e);
  const double eps = b.L[e](0, 0);
  if (dt <= 0.0) {
    mat.evaluate_eos(st0);
    b.pt.scatter(e, st0);
    b.axial[e] = (st0.s[0] - st0.p) * part.truss_area;
    return;
  }
  const double sig_ax0 = st0.s[0] - st0.p;
  const double vpm = part.truss_area * b.vol[e] / b.mass[e];  // volume per mass of the bar, m3/kg
  auto trial = [&](double lat) {
    PointState t = st0;
    Mat3 L;
    L(0, 0) = eps; L(1, 1) = lat; L(2, 2) = lat;
    t.rho = st0.rho * std::exp(-dt * (eps + 2.0 * lat));
    t.e = st0.e + dt * vpm * sig_ax0 * eps;
    mat.update(t, StepInput{L, dt, b.length[e]});
    return t;
  };
  auto lateral = [](const PointState& t) { return t.s[1] - t.p; };
  double l0 = 0.0;
  PointState t0 = trial(l0);
  double f0 = lateral(t0);
  PointState best = t0;
  const double scale = std::abs(eps) > 0.0 ? std::abs(eps) : 1.0;
  double l1 = -0.3 * eps;
  if (eps != 0.0 && f0 != 0.0) {
    PointState t1 = trial(l1);
    double f1 = lateral(t1);
    best = std::abs(f1) < std::abs(f0) ? t1 : t0;
    for (int it = 0; it < 12; ++it) {
      const double tol = 1e-9 * (std::abs(best.s[0] - best.p) + std::abs(best.p)) + 1e-6;
      if (std::abs(lateral(best)) <= tol || f1 == f0) break;
      const double l2 = l1 - f1 * (l1 - l0) / (f1 - f0);
      if (!std::isfinite(l2) || std::abs(l2) > 1e3 * scale) break;
      PointState t2 = trial(l2);
      const double f2 = lateral(t2);
      if (std::abs(f2) < std::abs(lateral(best))) best = t2;
      l0 = l1; f0 = f1; l1 = l2; f1 = f2;
    }
  }
  const double sig_ax1 = best.s[0] - best.p;
  best.e = st0.e + dt * vpm * 0.5 * (sig_ax0 + sig_ax1) * eps;
  if (part.erode_plastic_strain > 0.0 && best.eps_p >= part.erode_plastic_strain) best.status |= kEroded;
  if (best.status & kEroded) {
    best.s = Sym3{};
    best.p = 0.0;
  }
  b.pt.scatter(e, best);
  b.axial[e] = (best.status & kEroded) ? 0.0 : (best.s[0] - best.p) * part.truss_area;
}

template <int D>
void FeBody<D>::erode_bookkeeping(const std::vector<std::pair<size_t, size_t>>& newly) {
  for (const auto& [bi, e] : newly) {
    const FeBlock& b = blocks[bi];
    const int npe = b.nodes_per();
    for (int c = 0; c < npe; ++c) node_live_[b.conn[e * npe + c]]--;
  }
}

template <int D>
void FeBody<D>::finish_forces(double dt) {
  const size_t nn = nodes.size();
#pragma omp parallel for schedule(static) if (nn >= kParallelLight)
  for (size_t i = 0; i < nn; ++i) {
    const double m = nodes.m[i];
    Vec<D> a = m > 0.0 ? (1.0 / m) * nodes.f[i] : Vec<D>{};
    const uint8_t fx = nodes.fixed[i];
    if (fx)
      for (int k = 0; k < D; ++k)
        if ((fx >> k) & 1u) { a[k] = 0.0; nodes.v[i][k] = 0.0; }
    nodes.a[i] = a;
  }
}

// ---- time step, energy, checks -----------------------------------------------------------

template <int D>
void FeBody<D>::stable_dt(StepLimit& limit) const {
  // dt = TSSFAC L / (Q + sqrt(Q^2 + c^2)), Q = Q1 c + Q2 L |D_kk| in compression
  // [LSD "Time step control" with bulk viscosity], L the characteristic length.
  // Per block the smallest (lowest element among equals); distributed, each rank's candidate
  // per block is shared, and the lowest rank wins among equals: the element a serial loop finds.
  struct Best {
    double dt;
    uint64_t who;
  };
  std::vector<Best> best(blocks.size(), Best{limit.dt, kNone});
  const int nt = omp_get_max_threads();
  std::vector<Best> of_thread(static_cast<size_t>(nt));
  for (size_t bi = 0; bi < blocks.size(); ++bi) {
    const FeBlock& b = blocks[bi];
    const BulkViscosity& bv = parts[b.part].bulk_viscosity;
    const size_t lo = own_begin(bi), hi = own_end(bi);
    // Each thread the first smallest of its contiguous static share; merged in thread order
    // with a strict <, that is the first smallest of the block: the serial loop's element.
    std::fill(of_thread.begin(), of_thread.end(), Best{limit.dt, kNone});
#pragma omp parallel num_threads(nt) if (hi - lo >= kParallelLight)
    {
      Best mine{limit.dt, kNone};
#pragma omp for schedule(static) nowait
      for (size_t e = lo; e < hi; ++e) {
        if (b.pt.status[e] & kEroded) continue;
        const double c = b.pt.c[e];
        const double l = b.length[e];
        const double dkk = b.type == ElementType::Truss2 ? 0.0 : b.L[e].trace();
        const double Q = dkk < 0.0 ? bv.linear * c + bv.quadratic * l * std::abs(dkk) : 0.0;
        const double denom = Q + std::sqrt(Q * Q + c * c);
        if (!(denom > 0.0)) continue;
        const double dt = opt_.cfl * l / denom;
        if (dt < mine.dt) mine = Best{dt, e};
      }
      of_thread[static_cast<size_t>(omp_get_thread_num())] = mine;
    }
    for (const Best& t : of_thread)
      if (t.who != kNone && t.dt < best[bi].dt) best[bi] = t;
  }
  if (distributed()) {
    std::vector<uint8_t> mine(best.size() * sizeof(Best));
    std::memcpy(mine.data(), best.data(), mine.size());
    const auto all = comm_->allgather(mine);
    for (size_t bi = 0; bi < blocks.size(); ++bi) {
      best[bi] = Best{limit.dt, kNone};
      for (const auto& r : all) {
        Best q;
        std::memcpy(&q, r.data() + bi * sizeof(Best), sizeof q);
        if (q.who != kNone && q.dt < best[bi].dt) best[bi] = q;
      }
    }
  }
  part_dt_.assign(parts.size(), std::numeric_limits<double>::infinity());  // the time-step report's
  for (size_t bi = 0; bi < blocks.size(); ++bi)
    if (best[bi].who != kNone) {
      part_dt_[blocks[bi].part] = std::min(part_dt_[blocks[bi].part], best[bi].dt);
      limit.consider_lazy(best[bi].dt, [&] { return describe(bi, best[bi].who); }, blocks[bi].global_offset + best[bi].who);
    }
}

template <int D>
void FeBody<D>::part_steps(const StepLimit&, std::vector<PartStep>& out) const {
  for (size_t k = 0; k < parts.size(); ++k)
    out.push_back(PartStep{"FE part " + parts[k].name,
                           k < part_dt_.size() ? part_dt_[k] : std::numeric_limits<double>::infinity()});
}

template <int D>
bool FeBody<D>::erode_point(size_t index, double time) {
  if (index >= element_count()) return false;
  const auto [bi, e] = locate(index);
  FeBlock& b = blocks[bi];
  if (b.pt.status[e] & kEroded) return false;
  // As an element eroded by its material (update_materials): no stress, no bulk viscosity.
  b.pt.status[e] |= kEroded;
  b.pt.s[e] = Sym3{};
  b.pt.p[e] = 0.0;
  b.q[e] = 0.0;
  if (b.type == ElementType::Truss2) b.axial[e] = 0.0;
  erode_bookkeeping({{bi, e}});
  return true;
}

template <int D>
void FeBody<D>::check_state(double time) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  BadPoints bad;
  for (size_t bi = 0; bi < blocks.size(); ++bi) {
    const FeBlock& b = blocks[bi];
    const size_t lo = own_begin(bi), hi = own_end(bi), g0 = b.global_offset;
#pragma omp parallel for schedule(static) if (hi - lo >= kParallelLight)
    for (size_t e = lo; e < hi; ++e) {
      if (b.pt.status[e] & kEroded) continue;
      const double rho = b.pt.rho[e];
      if (!(std::isfinite(rho) && rho > 0.0)) bad.offer(g0 + e, BadPoints::below_zero(rho), "density is not finite and positive");
      else if (!std::isfinite(b.pt.e[e])) bad.offer(g0 + e, kInf, "specific internal energy is not finite");
      else if (!std::isfinite(b.pt.p[e])) bad.offer(g0 + e, kInf, "pressure is not finite");
      else if (!std::isfinite(b.pt.s[e][0] + b.pt.s[e][1] + b.pt.s[e][2] + b.pt.s[e][3] + b.pt.s[e][4] + b.pt.s[e][5]))
        bad.offer(g0 + e, kInf, "deviatoric stress is not finite");
    }
  }
  agree_on_bad(bad, [&] {
    bad_elements(bad, time, [&](size_t bi, size_t e) {
      const FeBlock& b = blocks[bi];
      return fmt::format("rho = {:.6g}, e = {:.6g}, p = {:.6g}", b.pt.rho[e], b.pt.e[e], b.pt.p[e]);
    });
  });
  FirstBad bad_node;  // the lowest-numbered node, as a serial loop would name
  const size_t nn = nodes.size();
#pragma omp parallel for schedule(static) if (nn >= kParallelLight)
  for (size_t i = 0; i < nn; ++i) {
    bool ok = true;
    for (int k = 0; k < D; ++k) ok = ok && std::isfinite(nodes.x[i][k]) && std::isfinite(nodes.v[i][k]);
    if (!ok) bad_node.offer(i, "position or velocity is not finite");
  }
  if (bad_node.index != kNone) throw NumericalError(describe_node(bad_node.index), time, bad_node.what);
}

template class FeBody<1>;
template class FeBody<2>;
template class FeBody<3>;

}  // namespace bastion
