#pragma once
// The engineering estimates (analysis/engineering_formulas.hpp) for one scenario, gathered from
// its tables and the built model, for `bastion estimate`:
//   * each [[charges]]: TM 5-855-1 peak particle velocity and stress at every gauge (range from
//     the charge centre), f = 1 and n = 2.5, 2.75, 3, with rho c of the soil around the charge
//     at its reference state; the depth of burial below a geostatic surface when there is one;
//   * each [[rigid_bodies]] with an ogive mesh and a [[contacts]] table to an SPH body of RHT
//     concrete: Forrestal's penetration depth (whole projectile: a quarter or half mesh counts
//     4 or 2 times).
// Planar 2D charges and projectiles are per unit length: the formulas do not apply, and a line
// says so.
#include <string>
#include <vector>

#include "core/params.hpp"
#include "model/build.hpp"

namespace bastion {

struct EstimateLine {
  std::string subject;  // "charge main at gauge side_0.6m", "projectile ogive"
  std::string formula;  // "TM 5-855-1, f = 1, n = 3"
  double value = 0.0;
  std::string unit;     // "m/s", "Pa", "m"
  std::string note;     // inputs used, or why it does not apply (value then NaN)
};

template <int D>
std::vector<EstimateLine> scenario_estimates(const Params& root, const Model<D>& model);

}  // namespace bastion
