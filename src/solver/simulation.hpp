#pragma once
// Simulation: owns the bodies and interactions of one run and advances them in time with the
// kick-drift-kick leapfrog. One step (step()) reads as the list of stages of DESIGN.md:
//   1 kick v by dt/2           5 forces: bodies' internal, then interactions
//   2 drift x by dt            6 constraints
//   3 prepare (neighbours)     7 kick v by dt/2
//   4 rates, material update   8 next stable dt
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "solver/body.hpp"
#include "solver/interaction.hpp"
#include "sph/sph_system.hpp"

namespace bastion {

struct RunControls {
  std::string title;
  double end_time = 0.0;         // s
  double output_interval = 0.0;  // s between field outputs (0: start and end only)
  double history_interval = 0.0; // s between glstat/gauge rows
  double cfl = 0.3;
  double dt_initial = 0.0;       // s; 0 = from the stable step
  double dt_max = 0.0;           // s; 0 = none
  double dt_min = 0.0;           // s; a smaller stable step stops the run
  double dt_growth = 1.1;        // largest dt_new / dt_old
  long max_cycles = 0;           // 0 = no limit
  double energy_warning = 0.05;  // relative energy error that triggers a warning
};

/// Wall time of each stage of step(), summed over steps (s); filled only when
/// Simulation::phase_times points to one (bench/, profiling).
struct StepTimes {
  double kick_drift = 0.0;    // kicks and drift
  double prepare = 0.0;       // bodies' and interactions' prepare (neighbour lists)
  double rates = 0.0;         // velocity gradients, density
  double materials = 0.0;     // material update (EOS, strength, failure)
  double forces = 0.0;        // bodies' internal forces
  double interactions = 0.0;  // interaction forces and constraints (contact, ties, boundaries)
  double finish = 0.0;        // finish_forces, end_step and the next stable dt
  long steps = 0;
  double total() const { return kick_drift + prepare + rates + materials + forces + interactions + finish; }
};

template <int D>
class Simulation {
 public:
  RunControls run;
  bool axisymmetric = false;
  std::unique_ptr<SphSystem<D>> sph;                      // may be null (FE-only runs)
  std::vector<std::unique_ptr<Body<D>>> other_bodies;     // FE meshes, rigid bodies
  std::vector<std::unique_ptr<Interaction<D>>> interactions;

  double time = 0.0;  // s
  double dt = 0.0;    // s, the step about to be taken
  long cycle = 0;
  StepLimit limit;    // what set dt
  StepTimes* phase_times = nullptr;  // when set, step() adds its stage times there

  /// Call once all bodies and interactions exist.
  void initialize();
  /// One full leapfrog step of size dt; then dt for the next one.
  void step();

  /// Steps until `t_end` (or run.end_time when t_end < 0), no output. For tests and tools.
  void advance_to(double t_end = -1.0);

  std::vector<Body<D>*> bodies() const;
  EnergyReport energy() const;
  Vec<D> momentum() const;
  double initial_energy() const { return e0_; }
  /// (E - E0 - W_ext) / max(|E0|, largest kinetic + internal magnitude seen).
  double energy_error() const;

 private:
  void compute_dt();
  double e0_ = 0.0;
  mutable double e_scale_ = 0.0;
};

}  // namespace bastion
