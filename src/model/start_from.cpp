#include "model/start_from.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <unordered_map>

#include "core/cell_index.hpp"
#include "core/error.hpp"
#include "fem/rigid_body.hpp"
#include "io/checkpoint.hpp"
#include "sph/particles_state.hpp"

namespace bastion {

namespace {

std::vector<std::string> split_lines(const std::string& s) {
  std::vector<std::string> out;
  size_t at = 0;
  while (at < s.size()) {
    const size_t nl = s.find('\n', at);
    if (nl == std::string::npos) break;
    out.push_back(s.substr(at, nl - at));
    at = nl + 1;
  }
  return out;
}

template <int D>
void copy_particle(Particles<D>& to, size_t i, const Particles<D>& from, size_t j) {
  to.x[i] = from.x[j]; to.v[i] = from.v[j]; to.a[i] = from.a[j]; to.vp[i] = from.vp[j]; to.m[i] = from.m[j];
  to.h[i] = from.h[j]; to.h0[i] = from.h0[j]; to.eta0[i] = from.eta0[j]; to.eta_w[i] = from.eta_w[j];
  to.h_next[i] = from.h_next[j]; to.drho[i] = from.drho[j]; to.de[i] = from.de[j]; to.L[i] = from.L[j];
  to.Binv[i] = from.Binv[j]; to.mu_max[i] = from.mu_max[j]; to.id[i] = from.id[j];
  to.material[i] = from.material[j]; to.body[i] = from.body[j];
  to.pt.scatter(i, from.pt.gather(j));
}

/// Carried particles overlapping the scenario's new ones: a hash grid over the new particles.
template <int D>
std::vector<uint8_t> overlaps(const Particles<D>& carried, const Particles<D>& fresh, double h_factor) {
  std::vector<uint8_t> out(carried.n_real, 0);
  if (fresh.n_real == 0) return out;
  double cell = 0.0;
  for (size_t i = 0; i < fresh.n_real; ++i) cell = std::max(cell, fresh.h0[i] / h_factor);
  double cmax = 0.0;
  for (size_t i = 0; i < carried.n_real; ++i) cmax = std::max(cmax, carried.h0[i] / h_factor);
  cell = 0.5 * (cell + cmax);
  auto key = [cell](const Vec<D>& x) {
    uint64_t k = 1469598103934665603ULL;
    for (int d = 0; d < D; ++d) k = (k ^ static_cast<uint64_t>(saturated_cell(x[d] / cell))) * 1099511628211ULL;
    return k;
  };
  std::unordered_multimap<uint64_t, size_t> grid;
  for (size_t i = 0; i < fresh.n_real; ++i) grid.emplace(key(fresh.x[i]), i);
  for (size_t j = 0; j < carried.n_real; ++j) {
    const double sj = carried.h0[j] / h_factor;
    std::array<int, D> off{};
    for (int d = 0; d < D; ++d) off[d] = -1;
    while (true) {
      Vec<D> y = carried.x[j];
      for (int d = 0; d < D; ++d) y[d] += off[d] * cell;
      auto [b, e] = grid.equal_range(key(y));
      for (auto it = b; it != e && !out[j]; ++it) {
        const size_t i = it->second;
        const double lim = 0.5 * (sj + fresh.h0[i] / h_factor);
        if (norm2(fresh.x[i] - carried.x[j]) < lim * lim) out[j] = 1;
      }
      int d = 0;
      while (d < D && ++off[d] > 1) off[d++] = -1;
      if (d == D || out[j]) break;
    }
  }
  return out;
}

// The carrying itself (below); apply_start_from turns its loaders' refusals into InputErrors.
template <int D>
std::vector<std::string> carry_state(Model<D>& model, const CheckpointFile& f, const SourceLoc& where);

}  // namespace

template <int D>
std::vector<std::string> apply_start_from(Model<D>& model, const std::string& path, const SourceLoc& where) {
  return apply_start_from<D>(model, read_checkpoint(path, D, 0, ""), where);
}

template <int D>
std::vector<std::string> apply_start_from(Model<D>& model, const CheckpointFile& f, const SourceLoc& where) {
  try {
    return carry_state<D>(model, f, where);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {  // a record the loaders reject (counts, indices)
    throw InputError(where, "start_from", fmt::format("cannot start from {}: {}", f.path, e.what()));
  }
}

namespace {

template <int D>
std::vector<std::string> carry_state(Model<D>& model, const CheckpointFile& f, const SourceLoc& where) {
  auto& sim = *model.sim;
  const std::string& path = f.path;
  std::vector<std::string> lines;
  const CheckpointSections secs(f);
  auto fail = [&](const std::string& why) -> void {
    throw InputError(where, "start_from", fmt::format("cannot start from {}: {}", path, why));
  };
  lines.push_back(fmt::format("start_from {}: the state of the bodies this scenario shares with it", path));

  // SPH bodies by name.
  if (secs.has("sph") && sim.sph) {
    auto rd = secs.reader("sph");
    uint32_t ranks = 1;  // a distributed run's file holds one rank's particles (format 4 on)
    if (secs.find("sph", "ranks")) rd->value("ranks", ranks);
    if (ranks != 1)
      fail(fmt::format("it is one of the {} files of a distributed run (a rank's share of the particles); start from "
                       "a checkpoint of a run on one rank", ranks));
    std::string bnames, mnames;
    rd->text("body_names", bnames);
    rd->text("material_names", mnames);
    const auto a_bodies = split_lines(bnames), a_mats = split_lines(mnames);
    Particles<D> a;
    const bool step_state = secs.find("sph", "a_int") != nullptr;  // format 6 on
    visit_particles(*rd, a, step_state);
    // Each array was read with its own count: one of another length is a corrupt file
    // (fuzz_checkpoint: a body array shorter than the positions was read past its end).
    a.order_key.resize(a.x.size());  // not stored: set at the next re-sort
    if (!step_state) {  // an older file: the held state starts afresh (initialize() resets it anyway)
      for (auto* arr : {&a.de_int, &a.tau, &a.dt_self, &a.dt_hold}) arr->assign(a.x.size(), 0.0);
      a.a_int.assign(a.x.size(), Vec<D>{});
      a.wake.assign(a.x.size(), 0);
    }
    a.for_each_array([&](const auto& v) {
      if (v.size() != a.x.size())
        fail(fmt::format("the SPH particle arrays have different lengths ({} and {})", v.size(), a.x.size()));
    });
    auto& sph = *sim.sph;
    const auto& b_bodies = sph.body_names();
    std::vector<int> body_map(a_bodies.size(), -1), mat_map(a_mats.size(), -1);
    for (size_t k = 0; k < a_bodies.size(); ++k)
      for (size_t l = 0; l < b_bodies.size(); ++l)
        if (a_bodies[k] == b_bodies[l]) body_map[k] = static_cast<int>(l);
    for (size_t k = 0; k < a_mats.size(); ++k)
      for (size_t l = 0; l < sph.materials().size(); ++l)
        if (a_mats[k] == sph.materials()[l]->name()) mat_map[k] = static_cast<int>(l);
    std::vector<uint8_t> b_carried(b_bodies.size(), 0);
    for (int m : body_map)
      if (m >= 0) b_carried[m] = 1;
    Particles<D>& p = sph.p;
    p.n_real = p.x.size();
    // The scenario's particles of bodies the checkpoint lacks stay.
    Particles<D> fresh;
    uint32_t next_id = 0;
    for (size_t i = 0; i < p.n_real; ++i) next_id = std::max(next_id, p.id[i] + 1);
    for (size_t i = 0; i < p.n_real; ++i)
      if (!b_carried[p.body[i]]) {
        const size_t k = fresh.x.size();
        fresh.resize(k + 1);
        copy_particle(fresh, k, p, i);
      }
    fresh.n_real = fresh.x.size();
    a.n_real = std::min(a.n_real, a.x.size());
    std::vector<uint8_t> over = overlaps(a, fresh, sph.options().h_factor);
    std::vector<size_t> removed(a_bodies.size(), 0), carried(a_bodies.size(), 0);
    Particles<D> np = fresh;
    np.n_real = fresh.n_real;
    for (size_t j = 0; j < a.n_real; ++j) {
      if (a.body[j] >= a_bodies.size() || a.material[j] >= a_mats.size()) fail("particle of an unknown body");
      const int bb = body_map[a.body[j]];
      if (bb < 0) continue;
      if (over[j]) { ++removed[a.body[j]]; continue; }
      const int mm = mat_map[a.material[j]];
      if (mm < 0)
        fail(fmt::format("body \"{}\" is of material \"{}\", which this scenario does not define",
                         a_bodies[a.body[j]], a_mats[a.material[j]]));
      const size_t k = np.x.size();
      np.resize(k + 1);
      copy_particle(np, k, a, j);
      np.body[k] = static_cast<uint16_t>(bb);
      np.material[k] = static_cast<uint16_t>(mm);
      np.id[k] = next_id++;
      ++carried[a.body[j]];
    }
    np.n_real = np.x.size();
    std::vector<uint8_t> mask(np.n_real, 0);
    for (size_t i = fresh.n_real; i < np.n_real; ++i) mask[i] = 1;
    p = std::move(np);
    sph.set_carried(std::move(mask));
    for (size_t k = 0; k < a_bodies.size(); ++k) {
      if (body_map[k] < 0) lines.push_back(fmt::format("  SPH body {}: not in this scenario, dropped", a_bodies[k]));
      else
        lines.push_back(fmt::format("  SPH body {}: {} particles carried{}", a_bodies[k], carried[k],
                                    removed[k] ? fmt::format(", {} removed where new bodies overlap", removed[k]) : ""));
    }
    for (auto& b : model.bodies) b.particles = 0, b.mass = 0.0, b.volume = 0.0;
    for (size_t i = 0; i < p.n_real; ++i) {
      auto& b = model.bodies[p.body[i]];
      ++b.particles;
      b.mass += p.m[i];
      b.volume += p.m[i] / p.pt.rho[i];
    }
  } else if (secs.has("sph")) {
    lines.push_back("  the checkpoint's SPH particles: this scenario has no SPH bodies, dropped");
  }

  // FE body and rigid bodies by name.
  std::vector<std::string> used;
  for (auto& b : sim.other_bodies) {
    const bool rigid = dynamic_cast<RigidBody<D>*>(b.get()) != nullptr;
    const std::string sec = (rigid ? "rigid " : "fe ") + b->name();
    if (!secs.has(sec)) {
      lines.push_back(fmt::format("  {} {}: new (not in the checkpoint)", rigid ? "rigid body" : "FE body", b->name()));
      continue;
    }
    try {
      b->visit_state(*secs.reader(sec));
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      fail(e.what());
    }
    used.push_back(sec);
    lines.push_back(fmt::format("  {} {}: state carried", rigid ? "rigid body" : "FE body", b->name()));
  }
  for (const auto& s : secs.sections())
    if ((s.rfind("rigid ", 0) == 0 || s.rfind("fe ", 0) == 0) && std::find(used.begin(), used.end(), s) == used.end())
      lines.push_back(fmt::format("  {}: not in this scenario, removed", s));
  return lines;
}

}  // namespace

template std::vector<std::string> apply_start_from<1>(Model<1>&, const std::string&, const SourceLoc&);
template std::vector<std::string> apply_start_from<1>(Model<1>&, const CheckpointFile&, const SourceLoc&);
template std::vector<std::string> apply_start_from<2>(Model<2>&, const std::string&, const SourceLoc&);
template std::vector<std::string> apply_start_from<2>(Model<2>&, const CheckpointFile&, const SourceLoc&);
template std::vector<std::string> apply_start_from<3>(Model<3>&, const std::string&, const SourceLoc&);
template std::vector<std::string> apply_start_from<3>(Model<3>&, const CheckpointFile&, const SourceLoc&);

}  // namespace bastion
