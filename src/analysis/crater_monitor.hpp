#pragma once
// [crater]: the crater and camouflet measurements (analysis/crater.hpp) of a 2D run, taken at
// its end. The monitor keeps each soil particle's initial position and volume (by particle
// id: the particles are reordered during the run) from the moment the model is built.
//
//   [crater]
//   soil = "soil"            the [[bodies]] name of the soil
//   ground = 0.0             original ground level y, m
//   charge = "charge"        the [[charges]] whose centre starts the cavity search [the first]
//   airborne_speed = 2.0     m/s: slower soil is never in flight [2]
//   free_fall = 0.5          in flight: acceleration within this many g of gravity [0.5]
//   bin = 0.05               radial bin, m [the soil's spacing]
// The fall-back uses the scenario's [gravity].
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "analysis/crater.hpp"
#include "core/params.hpp"
#include "sph/particles.hpp"

namespace bastion {

class CraterMonitor {
 public:
  CraterMonitor(const CraterOptions& opt, uint16_t soil_body, const Particles<2>& p);
  /// The measurements for the particles' current state.
  CraterResult measure(const Particles<2>& p) const;
  const CraterOptions& options() const { return opt_; }

 private:
  CraterOptions opt_;
  uint16_t body_;
  std::vector<Vec<2>> x0_;       // by particle id
  std::vector<double> volume0_;  // by particle id
};

/// Read [crater]: soil body index from body_names, charge centres by name (charge_names[i] at
/// charge_centers[i]), gravity from root's [gravity]; spacing: the soil body's. InputError on
/// unknown names or a missing [gravity].
std::shared_ptr<CraterMonitor> read_crater(const Params& root, const std::vector<std::string>& body_names,
                                           const std::vector<double>& body_spacings,
                                           const std::vector<std::string>& charge_names,
                                           const std::vector<Vec<2>>& charge_centers, bool axisymmetric,
                                           const Particles<2>& p);

}  // namespace bastion
