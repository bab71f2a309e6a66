#pragma once
// Programmed burn (the detonation of a high explosive at a prescribed velocity D).
//
// Lighting time. Each explosive particle is lit at t_L = t_s + d / D, d its distance to the
// nearest detonation source s (a point, a line segment or a plane, each with its own
// initiation time t_s). Two ways to measure d:
//   - "straight" (default): the straight-line distance (AUTODYN's "direct" detonation path;
//     LS-DYNA *INITIAL_DETONATION): right for convex charges;
//   - "around_obstacles": the shortest path through the explosive only (AUTODYN's "indirect"
//     path), for charges with holes or inert inclusions. Computed by a label-correcting
//     Dijkstra over the explosive particles' neighbour graph (pairs within 2 h0) in which every
//     particle keeps the source point ("anchor") its path comes straight from: relaxing j from
//     i tries t_anchor(i) + |x_j - anchor(i)| / D first, accepted when the segment from the
//     anchor to x_j stays inside the explosive (an occupancy grid: points within 0.55 sqrt(dim)
//     dx of an explosive particle), else i becomes the anchor of j (a corner of the path).
//     So d is exact (to round-off) wherever the source is in sight, and around an obstacle
//     the path bends at particles, which overestimates d by at most about one spacing per
//     corner. Holes narrower than about 1.5 spacings are not seen (they are not resolved).
//
// Burn fraction (written into pt.burn before each material update; the JWL EOS multiplies the
// products pressure by it, so unburnt explosive, F = 0, carries no pressure):
//     F = max(F_prev, clamp((t - t_L) D / (w h0), 0, 1))          [, F_v]
// i.e. the burn rises linearly over the time the front needs to cross w smoothing lengths.
// This is the time ("lighting") part of the LS-DYNA programmed burn, F1 = (t - t_L) D A_max /
// (1.5 v_e), which ramps over 1.5 element widths (LS-DYNA Theory Manual, "High explosive burn",
// after Wilkins 1964 and Giroux 1973), and of AUTODYN's JWL detonation; in SPH the front is
// smeared over the kernel support 2h anyway, so w = 2 (about 2.6 spacings at h = 1.3 dx) is
// the default: a narrower ramp only makes the pressure ahead of the front noisier (the unburnt
// neighbours of a burning particle are inside its kernel), a wider one lowers the peak.
// Optional volume burn (LS-DYNA's F2 = beta, Mader 1998 "Numerical Modeling of Explosives and
// Propellants", C-J volume burn): F_v = (1 - V) / (1 - V_CJ), V = rho0/rho, V_CJ = 1 - P_CJ /
// (rho0 D^2), applied only once the particle is lit; F = max of both.
//
// Scenario (in [[bodies]] of an explosive material, or in [[charges]]):
//   detonation = { points = [[x, y, z], ...],   detonation points (any number)
//                  times = [t1, ...],           initiation time of each point, s [0]
//                  line = [[x, y, z], [x, y, z]], line_time = t,   a detonation line (segment)
//                  plane = { point = [...], normal = [...] }, plane_time = t,  a plane wave
//                  lighting = "straight" | "around_obstacles",    ["straight"]
//                  burn_width = 2.0,            ramp width w in smoothing lengths h0
//                  volume_burn = false }        also burn by compression (F_v above)
// At least one of points, line, plane. Every point must lie in the explosive (within
// 0.55 sqrt(dim) spacings of an explosive particle), a line or plane must touch it.
// A [[charges]] table without `detonation` is lit at its centre. An explosive [[bodies]] table
// without one is not burnt progressively: its burn stays 1 (the whole body detonated at t = 0,
// a constant-volume explosion).
// Hook: an Interaction whose prepare() runs after the bodies' prepare (neighbour lists, Morton
// re-sort) and before the rates and material update of every step; lighting times are kept by
// particle id, so the re-sorts do not disturb them.
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/params.hpp"
#include "core/vec.hpp"
#include "solver/interaction.hpp"
#include "solver/simulation.hpp"

namespace bastion {

/// Burn fraction of the time ramp: clamp((t - t_L) D / width, 0, 1); width = w h0 (m).
inline double burn_ramp(double t, double t_light, double det_velocity, double width) {
  const double f = (t - t_light) * det_velocity / width;
  return f <= 0.0 ? 0.0 : (f >= 1.0 ? 1.0 : f);
}

template <int D>
struct DetonationSource {
  enum Kind { Point, Line, Plane } kind = Point;
  Vec<D> a{};       // the point; the line's first end; a point of the plane
  Vec<D> b{};       // the line's second end; the plane's unit normal
  double time = 0;  // initiation time, s
  /// Closest point of the source to x.
  Vec<D> foot(const Vec<D>& x) const;
  double distance(const Vec<D>& x) const { return norm(x - foot(x)); }
  std::string describe() const;
};

template <int D>
struct DetonationSpec {
  std::vector<DetonationSource<D>> sources;
  bool around_obstacles = false;
  double burn_width = 2.0;  // in smoothing lengths h0
  bool volume_burn = false;
};

/// Read a `detonation = {...}` table (keys above). Checks shapes, not the charge.
template <int D>
DetonationSpec<D> read_detonation(const Params& t);

/// Lighting times (s) of the explosive points x with lattice spacing dx and smoothing length
/// h0 each: straight-line or around obstacles (spec.around_obstacles). Sources that miss the
/// explosive are InputErrors raised through `where` (the detonation table) naming the source
/// and `owner` (the charge or body).
template <int D>
std::vector<double> lighting_times(const DetonationSpec<D>& spec, std::span<const Vec<D>> x,
                                   std::span<const double> dx, std::span<const double> h0, double det_velocity,
                                   const Params& where, const std::string& owner);

/// Sets pt.burn of the explosive particles it owns before each material update (prepare()).
/// Construction sets their burn to 0, so the initial state (t = 0) has no products pressure.
template <int D>
class ProgrammedBurn final : public Interaction<D> {
 public:
  /// ids: particle ids (SphSystem::p.id) of the explosive; t_light[k] their lighting times.
  ProgrammedBurn(std::string owner, SphSystem<D>& sph, std::vector<uint32_t> ids, std::vector<double> t_light,
                 double det_velocity, double burn_width, bool volume_burn, double rho0, double v_cj);
  std::string name() const override { return "programmed burn " + owner_; }
  void prepare(Simulation<D>& sim, double time) override;
  void visit_state(StateVisitor&) override {}  // lighting times come from the scenario; burn state is pt.burn
  /// Lighting time of particle id, or +inf when it is not this burn's.
  double lighting_time(uint32_t id) const {
    return id < tl_.size() ? tl_[id] : std::numeric_limits<double>::infinity();
  }
  double detonation_velocity() const { return dv_; }
  double burn_width() const { return w_; }

 private:
  std::string owner_;
  std::vector<double> tl_;  // by particle id; +inf: not lit by this burn
  double dv_, w_;
  bool volume_burn_;
  double rho0_, v_cj_;
};

/// From the scenario: the programmed burn of the explosive particles of SPH body `body`
/// (already in sim.sph->p). det: the detonation table (null: a single point at
/// default_point, e.g. a charge's centre). The body's material must be JWL with a detonation
/// velocity. Adds the interaction to sim.interactions; errors name `owner`.
template <int D>
ProgrammedBurn<D>& add_programmed_burn(Simulation<D>& sim, uint16_t body, const std::string& owner,
                                       const Params* det, const Params& owner_table,
                                       std::optional<Vec<D>> default_point = std::nullopt);

}  // namespace bastion
