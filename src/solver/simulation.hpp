#pragma once
// Simulation: owns the bodies and interactions of one run and advances them in time with the
// kick-drift-kick leapfrog. One step (step()) reads as the list of stages of docs/architecture.md:
//   1 kick v by dt/2           5 forces: bodies' internal, then interactions
//   2 drift x by dt            6 constraints
//   3 prepare (neighbours)     7 kick v by dt/2
//   4 rates, material update   8 next stable dt
// After each step it checks the stops a long run needs (AUTODYN's wrap-up criteria): the
// energy error against run.energy_limit and the stable step against run.dt_min, whose action
// is to stop or to erode the point that controls the step; bodies stop on NaN or negative
// volume themselves (Body::check_state). Every stop is a NumericalError; on_stop sees it first.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "solver/body.hpp"
#include "solver/interaction.hpp"
#include "sph/sph_system.hpp"

namespace bastion {

struct RunControls {
  std::string title;
  double end_time = 0.0;         // s
  double output_interval = 0.0;  // s between field outputs (0: start and end only)
  bool output_per_rank = false;  // distributed: every rank writes its piece of a frame (.pvtp/.pvtu index)
  double history_interval = 0.0; // s between glstat/gauge rows
  double cfl = 0.3;
  double dt_initial = 0.0;       // s; 0 = from the stable step
  double dt_max = 0.0;           // s; 0 = none
  double dt_min = 0.0;           // s; a smaller stable step stops the run, or erodes (below)
  enum class DtFloorAction { Stop, Erode };
  DtFloorAction dt_floor_action = DtFloorAction::Stop;
  int max_erosions_per_cycle = 100;  // Erode: more points than this below dt_min in one cycle stop the run
  double dt_growth = 1.1;        // largest dt_new / dt_old
  long max_cycles = 0;           // 0 = no limit
  double energy_warning = 0.05;  // relative energy error that triggers a warning
  bool checkpoint = true;        // write DIR/checkpoint.bcp (at the end, every interval, on a stop)
  double checkpoint_interval = 0.0;  // s of simulated time between checkpoints (0: at the end only)
  std::string start_from;        // checkpoint of another scenario's run to take the bodies' state from
  SourceLoc start_from_where;    // the key, for errors
  // Relative energy error since the reference cycle that stops the run (0: off). Off here, for
  // Simulations built in code (tests of static or energy-free states, where the error is noise
  // on a zero energy); a scenario's [run] defaults to 0.05 from cycle 10 (model/build.cpp).
  double energy_limit = 0.0;
  long energy_reference_cycle = 10;  // cycle whose energy is the reference of energy_limit
};

/// Wall time of each stage of step(), summed over steps (s); filled only when
/// Simulation::phase_times points to one (bench/, profiling).
struct StepTimes {
  double kick_drift = 0.0;    // kicks and drift
  double prepare = 0.0;       // bodies' and interactions' prepare (neighbour lists)
  double rates = 0.0;         // velocity gradients, density
  double materials = 0.0;     // material update (EOS, strength, failure)
  double forces = 0.0;        // bodies' internal forces
  double one_pass = 0.0;      // rates, materials and forces of bodies that do them in one pass (FE)
  double interactions = 0.0;  // interaction forces and constraints (contact, ties, boundaries)
  double finish = 0.0;        // finish_forces, end_step and the next stable dt
  long steps = 0;
  double total() const { return kick_drift + prepare + rates + materials + forces + one_pass + interactions + finish; }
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
  StepReport step_report;  // which part set the step, cycle by cycle, since this run began
  StepTimes* phase_times = nullptr;  // when set, step() adds its stage times there

  /// Call once all bodies and interactions exist.
  void initialize();
  /// One full leapfrog step of size dt; then dt for the next one.
  void step();

  /// Steps until `t_end` (or run.end_time when t_end < 0), no output. For tests and tools.
  void advance_to(double t_end = -1.0);

  /// Called with the error before any stop propagates out of initialize() or step(), while the
  /// state is still the failed one: the run writes its last output here (app/run_command.cpp),
  /// and a checkpoint writer can hook in beside it. Must not throw NumericalError itself.
  std::function<void(const NumericalError&)> on_stop;
  /// Notes worth a line in the listing (points eroded by the time-step floor).
  std::function<void(const std::string&)> on_note;
  /// Points eroded by the time-step floor so far.
  long dt_floor_erosions = 0;

  std::vector<Body<D>*> bodies() const;
  EnergyReport energy() const;
  Vec<D> momentum() const;
  double initial_energy() const { return e0_; }
  /// (E - E0 - W_ext) / max(|E0|, largest kinetic + internal magnitude seen).
  double energy_error() const;
  /// Checkpoint state (solver/state_visitor.hpp): time, step, cycle, energy reference, then
  /// every body and interaction in order; simulation_state.cpp. Loading expects the same bodies
  /// and interactions, built from the same scenario and initialize()d.
  void visit_state(StateVisitor& v);
  /// The same measured from the reference cycle: (E - W_ext - (E - W_ext)_ref) / scale, scale
  /// as energy_error()'s; 0 before the reference cycle. This is what run.energy_limit bounds.
  double energy_error_since_reference() const;

 private:
  void initialize_unguarded();
  void step_unguarded();
  void compute_dt();
  void check_energy();
  template <class F>
  void guarded(F&& f);
  std::vector<PartStep> part_steps_;  // every part's step from the last compute_dt
  double e0_ = 0.0;
  mutable double e_scale_ = 0.0;
  bool have_ref_ = false;
  double e_ref_ = 0.0;  // E - W_ext at the reference cycle, J
};

}  // namespace bastion
