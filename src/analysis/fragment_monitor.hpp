#pragma once
// [fragments]: how a body breaks (analysis/fragments.hpp). Sampled at every history row: the
// broken mass fraction and the mean damage, so the summary says when the damage stopped
// growing; at the end: the fragments (connected intact particles), counted for the whole body
// across the model's symmetry planes, the damage on each outer face of the body (the
// particles within two initial spacings of it, by initial position), and the most broken
// section normal to each axis (one lattice layer, by initial position: broken through when
// every particle of one is broken).
//
//   [fragments]
//   body = "cube"          the SPH body (required)
//   damage = 0.9           a particle at this damage or above is broken [0.9]; so is one
//                          cracked in tension (strength.tensile_failure "principal" cracks
//                          without setting the damage) or eroded
//   link = 1.5             intact particles closer than this many initial spacings are joined [1.5]
//   min_particles = 2      smaller connected sets are debris [2]
//   supports = ["y"]       axes of symmetry planes that support the body rather than mirror it
//                          (a base held normal): not mirrored in the whole-body counts [none]
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "analysis/fragments.hpp"
#include "core/params.hpp"
#include "sph/particles.hpp"
#include "sph/sph_options.hpp"

namespace bastion {

class StateVisitor;

struct FragmentsSettings {
  std::string body;
  double damage = 0.9;   // broken at or above
  double spacing = 0.0;  // m, the body's initial spacing
  FragmentOptions find;
};

struct FragmentsReport {
  FragmentResult fragments;
  double broken_fraction = 0.0;  // of the body's mass, now
  double mean_damage = 0.0;      // mass-weighted, now
  double settled_time = 0.0;     // s: the broken fraction within 1 % of its last value from here on
  bool still_growing = false;    // settled only in the last tenth of the run (or not at all)
  std::vector<FaceDamage> faces; // the body's outer faces: particles within two initial spacings
  std::vector<SectionDamage> sections;  // the most broken layer normal to each axis
  bool broken_through = false;   // a layer every particle of which is broken
};

template <int D>
class FragmentMonitor {
 public:
  FragmentMonitor(FragmentsSettings s, uint16_t body) : s_(std::move(s)), body_(body) {}
  void sample(const Particles<D>& p, double time);
  /// x0_by_id: every particle's initial position by id (the faces are of the initial body).
  FragmentsReport report(const Particles<D>& p, const std::vector<Vec<D>>& x0_by_id) const;
  const FragmentsSettings& settings() const { return s_; }
  const DamageHistory& history() const { return history_; }
  void visit_state(StateVisitor& v);

 private:
  /// Broken: eroded, damage at or above the threshold, or cracked in tension (kFailedTension).
  bool broken(const Particles<D>& p, size_t i) const;
  void fractions(const Particles<D>& p, double& broken_fraction, double& mean) const;
  FragmentsSettings s_;
  uint16_t body_;
  DamageHistory history_;
};

/// Read [fragments] (2D or 3D, SPH bodies): the body by name, its spacing, the model's
/// symmetry planes (walls and the axis of an axisymmetric run are not mirrors of the body).
template <int D>
std::shared_ptr<FragmentMonitor<D>> read_fragments(const Params& root, const std::vector<std::string>& body_names,
                                                   const std::vector<double>& body_spacings,
                                                   const std::vector<MirrorPlane>& planes, bool axisymmetric);

}  // namespace bastion
