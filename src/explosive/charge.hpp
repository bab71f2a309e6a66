#pragma once
// Explosive charges placed inside SPH bodies: a charge is sized from its mass and the
// explosive's reference density, takes the lattice points of the bodies it covers (or fills its
// shape at its own spacing, removing the host points it covers) and becomes an SPH body of its
// own, named after the charge. The realised mass differs from the requested one by the lattice
// error (points are kept or dropped whole); `bastion check` prints both.
//
// Scenario:
//   [[charges]]
//   name = "main"                 [charge1, charge2, ... in order]
//   material = "TNT"              a [materials] key whose EOS is JWL with a detonation velocity
//   mass = 80.0                   kg (kg/m in planar 2D, kg/m2 in 1D: per unit length / area)
//   shape = "sphere" | "cylinder"
//   center = [x, y, z]
//   axis = [0, 0, 1]              cylinder axis [the last coordinate axis]
//   length_diameter = 1.0         cylinder length / diameter [1]
//   spacing = 0.01                m: its own lattice [the host body's lattice]
//   detonation = { points = [[...]], ... }   explosive/burn.hpp [a point at the centre]
// Sizes (V = mass / density): sphere R = (3V/4pi)^(1/3) in 3D and 2D axisymmetric, a disc
// R = (V/pi)^(1/2) in planar 2D (a long cylinder seen end-on), an interval of half-width V/2 in
// 1D; cylinder of L = 2 R length_diameter: R = (V / (2 pi L/D))^(1/3) in 3D and axisymmetric,
// a rectangle 2R x L with R = (V / (4 L/D))^(1/2) in planar 2D, an interval of length V in 1D.
// Axisymmetric charges sit on the axis (center x = 0; cylinders along y).
#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/params.hpp"
#include "core/vec.hpp"
#include "geometry/shape.hpp"
#include "materials/material.hpp"

namespace bastion {

template <int D>
struct ChargeSpec {
  std::string name;
  std::string material_name;
  size_t material = 0;  // index into the scenario's materials
  double density = 0.0; // kg/m3 (the explosive's reference density)
  double mass = 0.0;    // requested, kg (kg/m planar 2D, kg/m2 1D)
  Vec<D> center{};
  std::unique_ptr<Shape<D>> shape;
  std::string description;  // "sphere of radius 0.2282 m at [0, 0, -1]"
  double spacing = 0.0;     // own lattice spacing, m; 0: the host's
  const Params* detonation = nullptr;  // the detonation table, null: a point at the centre
  const Params* table = nullptr;
};

/// Read and size the index-th (0-based) [[charges]] table.
template <int D>
ChargeSpec<D> read_charge(const Params& t, size_t index, const std::map<std::string, size_t>& mat_index,
                          const std::vector<std::shared_ptr<const Material>>& materials, bool axisymmetric);

/// An SPH body's lattice before the particle system exists.
template <int D>
struct HostLattice {
  std::string name;
  std::vector<Vec<D>>* x = nullptr;
  double dx = 0.0;
  Vec<D> v{};
};

template <int D>
struct ChargeCut {
  std::vector<Vec<D>> x;  // the charge's particles
  double dx = 0.0;        // their spacing
  Vec<D> v{};             // initial velocity (the host's)
  double mass = 0.0;      // realised mass
};

/// Take the charge's points out of the host lattices (InputError naming the charge when it
/// covers no host particle, or hosts of different spacings without its own spacing).
/// A charge with its own spacing fills its shape on a lattice aligned like the bodies' (align,
/// aligned: fill_lattice), so a mirror plane through it cuts it between two rows.
template <int D>
ChargeCut<D> cut_charge(const ChargeSpec<D>& ch, std::vector<HostLattice<D>>& hosts, bool axisymmetric,
                        const std::array<double, D>* align = nullptr, const std::array<bool, D>* aligned = nullptr);

/// Fraction of the charge's shape volume on the material side of the mirror planes (axis,
/// position, side: +1 keeps x[axis] >= position), sampled on a lattice 4x finer than `dx`
/// (at most ~10^6 samples; axisymmetric: ring-weighted). 1 when no plane cuts it.
template <int D>
double inside_fraction(const ChargeSpec<D>& ch, double dx, const std::vector<std::array<double, 3>>& planes,
                       bool axisymmetric);

/// Mass of lattice points of spacing dx at density rho (axisymmetric: rings 2 pi r dx^2).
template <int D>
double lattice_mass(const std::vector<Vec<D>>& x, double dx, double rho, bool axisymmetric);

}  // namespace bastion
