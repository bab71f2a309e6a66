#pragma once
// Fragments of a broken body and the growth of its damage (seed 001 validation 2: the 1 m cube
// "broken into several pieces"; issue 12 item 5).
//
// A fragment is a connected set of intact particles: damage below the threshold and not eroded.
// Two intact particles are connected when their centres are closer than the link distance
// (default 1.5 initial spacings: the lattice's face and face-diagonal neighbours, not the ones
// across a broken layer one particle thick, which are 2 spacings apart). Broken particles and
// fragments smaller than min_particles count as debris.
//
// Quarter and half models: a fragment that touches a symmetry plane (a particle centre within
// 0.75 spacings of it; the first lattice row sits at 0.5) joins its mirror image there, so in
// the whole body it is 2^k times its mass (k planes touched) and appears once for every 2^k of
// the model's 2^n mirror copies (n planes): whole-body count = sum over fragments of 2^(n - k).
// Without planes both are the model's own.
#include <cstddef>
#include <vector>

#include "core/vec.hpp"

namespace bastion {

template <int D>
struct FragmentPoint {
  Vec<D> x;            // current position, m
  double mass = 0.0;   // kg (the model's: kg/m planar 2D, ring mass axisymmetric)
  bool intact = true;  // damage below the threshold and not eroded
};

struct FragmentPlane {
  int axis = 0;
  double position = 0.0;  // m
};

struct FragmentOptions {
  double link = 0.0;          // m: intact particles closer than this are connected
  double plane_band = 0.0;    // m: a fragment touches a plane with a centre this close to it
  size_t min_particles = 2;   // smaller connected sets are debris
  std::vector<FragmentPlane> planes;  // the model's mirror planes (none: the model is the body)
};

struct Fragment {
  size_t particles = 0;        // in the model
  double mass = 0.0;           // kg in the model (kg/m planar 2D, ring mass axisymmetric)
  double whole_mass = 0.0;     // kg in the whole body (mass x 2^planes_touched)
  int planes_touched = 0;
  double copies = 1.0;         // how many times it appears in the whole body: 2^(n - k)
};

struct FragmentResult {
  std::vector<Fragment> fragments;  // the model's, largest whole mass first
  double whole_count = 0.0;         // fragments in the whole body
  double body_mass = 0.0;           // kg, model
  double intact_mass = 0.0;         // kg, model: in fragments
  double debris_mass = 0.0;         // kg, model: broken particles and sets below min_particles
  size_t debris_sets = 0;           // connected intact sets below min_particles (model)
};

/// The damage on one face of a body's initial bounding box: the particles whose initial
/// position lies within `band` of it (seed 001: "the side nearer the charge more damaged"; the
/// seed's "damage region on the flank and bottom surfaces"). Faces on a symmetry plane are the
/// body's inside, not a surface, and are left out.
struct FaceDamage {
  int axis = 0;
  int side = -1;                 // -1: the face at the smallest coordinate, +1: the largest
  double position = 0.0;         // m, of the outermost initial particle centres
  size_t particles = 0;
  double mass = 0.0;             // kg, model
  double broken_fraction = 0.0;  // of the band's mass
  double mean_damage = 0.0;      // mass-weighted (eroded: 1)
};

template <int D>
struct FacePoint {
  Vec<D> x0;           // initial position, m
  double mass = 0.0;   // kg (model)
  double damage = 0.0;
  bool broken = false;
};

/// Damage on the 2D faces of the points' initial bounding box, in the order xmin, xmax, ymin,
/// ... (those within plane_band of one of `planes` left out): points within `band` (m) of each.
template <int D>
std::vector<FaceDamage> face_damage(const std::vector<FacePoint<D>>& points, double band,
                                    const std::vector<FragmentPlane>& planes, double plane_band);

/// The most broken section of a body normal to one axis: the body cut, by initial position,
/// into layers one initial spacing thick (a lattice layer each), and the layer whose broken
/// mass fraction is the largest. The and the seed's "broken through": some section
/// broken across its whole area, i.e. a layer every particle of which is broken (fraction 1).
/// A crack that wanders across layers leaves each below 1; the fragments then tell the rest.
struct SectionDamage {
  int axis = 0;
  double position = 0.0;         // m, the layer's centre (initial)
  size_t particles = 0;
  double mass = 0.0;             // kg, model
  double broken_fraction = 0.0;  // of the layer's mass
};

/// The most broken layer normal to each axis (the first of equals, from the smallest
/// coordinate), layers `thickness` (m) thick counted from the smallest initial centre.
template <int D>
std::vector<SectionDamage> weakest_sections(const std::vector<FacePoint<D>>& points, double thickness);

/// Connected intact sets of points (a cell grid of the link size and union-find: O(N)).
template <int D>
FragmentResult find_fragments(const std::vector<FragmentPoint<D>>& points, const FragmentOptions& opt);

/// The broken mass fraction of a body over time and when it stopped growing.
class DamageHistory {
 public:
  void add(double time, double broken_fraction, double mean_damage);
  size_t size() const { return time_.size(); }
  const std::vector<double>& time() const { return time_; }
  const std::vector<double>& broken_fraction() const { return broken_; }
  const std::vector<double>& mean_damage() const { return mean_; }
  /// The first time from which the broken fraction stays within `tolerance` (a fraction of its
  /// last value) of the last value; the first sample when it never grew; NaN without samples.
  double settled_time(double tolerance = 0.01) const;
  /// Whether it settled only in the last tenth of the sampled time: the run ended before the
  /// damage stopped growing.
  bool still_growing(double tolerance = 0.01) const;
  /// For checkpoints: time, broken, mean interleaved.
  std::vector<double> pack() const;
  void unpack(const std::vector<double>& v);

 private:
  std::vector<double> time_, broken_, mean_;
};

}  // namespace bastion
