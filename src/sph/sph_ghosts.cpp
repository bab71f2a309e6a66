// SphSystem: mirror ghosts of the symmetry planes and walls (see sph_system.hpp). A ghost is a
// reflected copy of a real particle (or of a ghost, for corners), rebuilt with the neighbour
// lists and refreshed every step from its source.
#include <algorithm>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "sph/sph_system.hpp"

namespace bastion {

namespace {
/// Mirror a symmetric tensor across the planes in `flip` (bit k: axis k): components with
/// exactly one index on a flipped axis change sign.
inline Sym3 mirror_tensor(Sym3 t, uint8_t flip) {
  auto f = [flip](int i) { return (flip >> i) & 1 ? -1.0 : 1.0; };
  t[Sym3::XY] *= f(0) * f(1);
  t[Sym3::YZ] *= f(1) * f(2);
  t[Sym3::ZX] *= f(2) * f(0);
  return t;
}
}  // namespace

template <int D>
void SphSystem<D>::rebuild_ghosts() {
  p.resize(p.n_real);
  if (planes_.empty()) return;
  double hmax = 0.0;
  for (size_t i = 0; i < p.n_real; ++i) hmax = std::max(hmax, p.h[i]);
  if (distributed()) hmax = comm_->max(hmax);  // the reach of one rank's ghosts: a subsequence of them
  // Planes one after another over all points so far: corner ghosts come out of the second plane.
  if (planes_.size() > 8) throw NumericalError("boundaries", 0.0, "at most 8 mirror planes are supported");
  for (size_t pi = 0; pi < planes_.size(); ++pi) {
    const auto& pl = planes_[pi];
    const size_t n_now = p.size();
    for (size_t k = 0; k < n_now; ++k) {
      const size_t src = k < p.n_real ? k : p.ghost_source[k];
      if (p.pt.status[src] & kEroded) continue;  // out of the continuum: no mirror image
      const uint8_t chain = k < p.n_real ? 0 : p.ghost_flip[k];
      if (axis_mask(chain) & (1u << pl.axis)) continue;  // never mirror twice across one axis
      const double dist = pl.distance(p.x[k][pl.axis]);
      const double reach = Kernel<D>::kSupport * 0.5 * (p.h[src] + hmax) * (1.0 + opt_.skin) * 1.05;
      if (dist < 0.0 || dist > reach) continue;
      const size_t g = p.size();
      p.resize(g + 1);
      p.ghost_source[g] = static_cast<uint32_t>(src);
      p.ghost_flip[g] = static_cast<uint8_t>(chain | (1u << pi));
      p.ghost_noslip[g] = static_cast<uint8_t>(pl.noslip || (k >= p.n_real && p.ghost_noslip[k]));
      // Position: reflect the point k (which may itself be a ghost).
      p.x[g] = p.x[k];
      p.x[g][pl.axis] = pl.mirror(p.x[k][pl.axis]);
    }
  }
  refresh_ghost_kinematics();
  refresh_ghost_state();
}

template <int D>
void SphSystem<D>::refresh_ghost_kinematics() {
  const size_t n = p.size();
#pragma omp parallel for schedule(static) if (p.n_real >= kParallelLight)
  for (size_t g = p.n_real; g < n; ++g) {
    const size_t s = p.ghost_source[g];
    const uint8_t chain = p.ghost_flip[g];
    Vec<D> x = p.x[s], v = p.v[s];
    for (size_t pi = 0; pi < planes_.size(); ++pi) {
      if (!((chain >> pi) & 1)) continue;
      const int k = planes_[pi].axis;
      x[k] = planes_[pi].mirror(x[k]);
      v[k] = -v[k];
    }
    p.x[g] = x;
    p.v[g] = v;
  }
}

template <int D>
void SphSystem<D>::refresh_ghost_state() {
  const size_t n = p.size();
  if (any_art_stress_) { art_stress_.resize(n); as_on_.resize(n); }
#pragma omp parallel for schedule(static) if (p.n_real >= kParallelLight)
  for (size_t g = p.n_real; g < n; ++g) {
    const size_t s = p.ghost_source[g];
    p.m[g] = p.m[s];
    p.h[g] = p.h[s];
    p.eta_w[g] = p.eta_w[s];
    p.material[g] = p.material[s];
    p.body[g] = p.body[s];
    p.id[g] = p.id[s];
    p.pt.copy(g, s);
    p.pt.s[g] = mirror_tensor(p.pt.s[s], axis_mask(p.ghost_flip[g]));
    p.Binv[g] = mirror_tensor(p.Binv[s], axis_mask(p.ghost_flip[g]));
    if (any_art_stress_) {
      art_stress_[g] = mirror_tensor(art_stress_[s], axis_mask(p.ghost_flip[g]));
      as_on_[g] = as_on_[s];
    }
  }
}

#define BASTION_SPH_GHOSTS(D)                                \
  template void SphSystem<D>::rebuild_ghosts();              \
  template void SphSystem<D>::refresh_ghost_kinematics();    \
  template void SphSystem<D>::refresh_ghost_state();
BASTION_SPH_GHOSTS(1)
BASTION_SPH_GHOSTS(2)
BASTION_SPH_GHOSTS(3)
#undef BASTION_SPH_GHOSTS

}  // namespace bastion
