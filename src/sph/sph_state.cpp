// SphSystem checkpoint state (solver/state_visitor.hpp): every particle array, ghosts included
// (the ghost set is rebuilt only with the neighbour lists, so it is state), the neighbour lists
// with their build counter and the Morton re-sort counter, so that a restart rebuilds, re-sorts
// and sums in exactly the order of a run straight through; distributed, the rank's split too
// (sph_domain.cpp, visit_domain_state).
#include <stdexcept>

#include "sph/particles_state.hpp"
#include "sph/sph_system.hpp"

#include <fmt/format.h>

#include <cmath>

namespace bastion {

template <int D>
void SphSystem<D>::visit_state(StateVisitor& v) {
  v.section("sph");
  // Names first: a checkpoint of other bodies or materials is refused before any array is used.
  std::string bodies, mats;
  for (const auto& b : body_names_) bodies += b + "\n";
  for (const auto& m : materials_) mats += m->name() + "\n";
  const std::string want_bodies = bodies, want_mats = mats;
  v.text("body_names", bodies);
  v.text("material_names", mats);
  if (v.loading() && (bodies != want_bodies || mats != want_mats))
    throw std::runtime_error("SPH bodies and materials differ from the scenario's");
  visit_particles(v, p);
  v.array("art_stress", art_stress_);
  v.array("as_on", as_on_);
  v.array("active", active_);
  v.value("rebuilds_since_sort", rebuilds_since_sort_);
  v.value("evaluations", evaluations_);  // individual time steps' counters (the run's report)
  v.value("particle_steps", particle_steps_);
  nlist_.visit_state(v);
  if (v.loading()) {
    pair_cache_ok_ = false;
    const size_t n = p.size();
    for (auto sz : {p.v.size(), p.a.size(), p.h.size(), p.m.size(), p.id.size(), p.pt.size(), p.a_int.size(),
                    p.de_int.size(), p.tau.size(), p.dt_self.size(), p.dt_hold.size(), p.wake.size()})
      if (sz != n || p.n_real > n) throw std::runtime_error("SPH arrays of different lengths");
    for (auto mat : p.material)
      if (mat >= materials_.size()) throw std::runtime_error("SPH material index out of range");
    for (auto b : p.body)
      if (b >= body_names_.size()) throw std::runtime_error("SPH body index out of range");
    for (size_t g = p.n_real; g < n; ++g)
      if (p.ghost_source[g] >= p.n_real) throw std::runtime_error("SPH ghost source out of range");
    for (uint32_t j : nlist_.indices())
      if (j >= n) throw std::runtime_error("neighbour index out of range");
    if (nlist_.offsets().size() != p.n_real + 1 && nlist_.builds() > 0)
      throw std::runtime_error("neighbour list of a different particle count");
    const auto& off = nlist_.offsets();
    for (size_t i = 0; i + 1 < off.size(); ++i)
      if (off[i] > off[i + 1] || off[i + 1] > nlist_.indices().size())
        throw std::runtime_error("neighbour list offsets out of order or past its indices");
    // The values the neighbour search and the kernels divide by or sort on (found by
    // fuzz_checkpoint: a loaded h of -1.6e115 reached the Morton sort).
    for (size_t i = 0; i < n; ++i) {
      bool finite = std::isfinite(p.h[i]) && std::isfinite(p.m[i]);
      for (int k = 0; k < D; ++k) finite = finite && std::isfinite(p.x[i][k]);
      if (!finite || !(p.h[i] > 0.0) || !(p.m[i] > 0.0))
        throw std::runtime_error(fmt::format("SPH particle {} (id {}): position, smoothing length {} m or mass {} kg "
                                             "not finite and positive", i, p.id[i], p.h[i], p.m[i]));
    }
  }
  visit_domain_state(v);  // last: its checks index the store checked above
}

template void SphSystem<1>::visit_state(StateVisitor&);
template void SphSystem<2>::visit_state(StateVisitor&);
template void SphSystem<3>::visit_state(StateVisitor&);

}  // namespace bastion
