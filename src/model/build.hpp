#pragma once
// From a scenario (Params tree) to a ready Simulation: run controls, materials, SPH bodies
// (shapes filled with particles), mirror boundaries, energy deposits, gauges. Every key is
// read through Params, so unknown keys and bad values are InputErrors naming file, line, key.
#include <memory>
#include <string>
#include <vector>

#include "analysis/crater_monitor.hpp"
#include "analysis/culvert_monitor.hpp"
#include "analysis/fragment_monitor.hpp"
#include "analysis/ground_shock.hpp"
#include "core/params.hpp"
#include "model/build_fe.hpp"
#include "solver/gauges.hpp"
#include "solver/simulation.hpp"

namespace bastion {

/// What a scenario declares, independent of dimension.
struct ScenarioHeader {
  int dimension = 0;
  bool axisymmetric = false;
};
ScenarioHeader read_header(const Params& root);

struct BodySummary {
  std::string name;
  std::string material;
  size_t particles = 0;
  double mass = 0.0;    // kg (kg/m planar 2D, kg/m2 1D)
  double volume = 0.0;  // m^3 (m^2 per metre planar 2D)
  double requested_mass = 0.0;  // [[charges]]: the mass asked for (mass differs by the lattice error); 0 otherwise
};

template <int D>
struct Model {
  std::unique_ptr<Simulation<D>> sim;
  std::vector<Gauge<D>> gauges;
  std::vector<BodySummary> bodies;
  FeBody<D>* fe = nullptr;              // the FE body (owned by sim->other_bodies), null without [[parts]]
  std::vector<FePartSummary> fe_parts;  // one per [[parts]] table
  std::vector<FeGauge<D>> fe_gauges;    // [[gauges]] with a `part`
  std::vector<std::string> start_notes; // [run] start_from: what was carried (model/start_from.hpp)
  std::shared_ptr<CraterMonitor> crater;  // [crater] (2D only), null without one
  std::shared_ptr<CulvertMonitor> culvert;  // [culvert] (2D planar only), null without one
  std::shared_ptr<FragmentMonitor<D>> fragments;  // [fragments] (2D, 3D), null without one
  std::shared_ptr<GroundShockSettings> ground_shock;  // [ground_shock], null without one
};

/// Build everything and run root.finish() (unknown keys). Nothing is written to disk.
template <int D>
Model<D> build_model(const Params& root);

}  // namespace bastion
