#include "solver/simulation.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace bastion {

template <int D>
std::vector<Body<D>*> Simulation<D>::bodies() const {
  std::vector<Body<D>*> b;
  if (sph) b.push_back(sph.get());
  for (const auto& o : other_bodies) b.push_back(o.get());
  return b;
}

template <int D>
template <class F>
void Simulation<D>::guarded(F&& f) {
  try {
    f();
  } catch (const NumericalError& e) {
    if (on_stop) on_stop(e);
    throw;
  }
}

template <int D>
void Simulation<D>::initialize() {
  guarded([&] { initialize_unguarded(); });
}

template <int D>
void Simulation<D>::initialize_unguarded() {
  if (sph) sph->initialize(time);
  for (auto& b : other_bodies) {
    b->prepare(time);
    if (b->advance_points(0.0, time)) continue;
    b->rates(0.0);
    b->update_materials(0.0, time);
    b->internal_forces(time);
  }
  for (auto& i : interactions) i->setup(*this);
  for (auto& i : interactions) i->prepare(*this, time);
  for (auto& i : interactions) i->forces(*this, time);
  for (auto* b : bodies()) b->finish_forces(0.0);
  for (auto& i : interactions) i->constrain(*this, time);
  const EnergyReport e = energy();
  e0_ = e.total();
  e_scale_ = std::max(std::abs(e0_), std::abs(e.kinetic) + std::abs(e.internal));
  if (run.energy_reference_cycle <= cycle) {
    have_ref_ = true;
    e_ref_ = e.total() - e.external_work;
  }
  compute_dt();
  if (run.dt_initial > 0.0) dt = std::min(dt, run.dt_initial);
}

template <int D>
void Simulation<D>::step() {
  guarded([&] { step_unguarded(); });
}

template <int D>
void Simulation<D>::step_unguarded() {
  step_report.add(part_steps_);  // what set this step's dt (compute_dt, at the end of the last step)
  const auto all = bodies();
  const double h = 0.5 * dt;
  // Stage clock: adds the time since the last mark to one StepTimes field (no-op when off).
  StepTimes* const pt = phase_times;
  double mark = pt ? omp_get_wtime() : 0.0;
  auto lap = [&](double StepTimes::*slot) {
    if (!pt) return;
    const double now = omp_get_wtime();
    pt->*slot += now - mark;
    mark = now;
  };
  for (auto* b : all) b->kick(h);
  for (auto* b : all) b->drift(dt);
  time += dt;
  lap(&StepTimes::kick_drift);
  for (auto* b : all) b->prepare(time);
  for (auto& i : interactions) i->prepare(*this, time);
  lap(&StepTimes::prepare);
  std::vector<Body<D>*> staged;  // the bodies that work in three stages (SPH, rigid)
  for (auto* b : all)
    if (!b->advance_points(dt, time)) staged.push_back(b);
  lap(&StepTimes::one_pass);
  for (auto* b : staged) b->rates(dt);
  lap(&StepTimes::rates);
  for (auto* b : staged) b->update_materials(dt, time);
  lap(&StepTimes::materials);
  for (auto* b : staged) b->internal_forces(time);
  lap(&StepTimes::forces);
  for (auto& i : interactions) i->forces(*this, time);
  lap(&StepTimes::interactions);
  for (auto* b : all) b->finish_forces(dt);
  lap(&StepTimes::finish);
  for (auto& i : interactions) i->constrain(*this, time);
  lap(&StepTimes::interactions);
  for (auto* b : all) b->kick(h);
  lap(&StepTimes::kick_drift);
  for (auto& i : interactions) i->end_step(*this, dt);
  ++cycle;
  check_energy();
  const double dt_old = dt;
  compute_dt();
  dt = std::min(dt, run.dt_growth * dt_old);
  lap(&StepTimes::finish);
  if (pt) ++pt->steps;
}

template <int D>
void Simulation<D>::check_energy() {
  if (!have_ref_ && cycle >= run.energy_reference_cycle) {
    const EnergyReport e = energy();
    have_ref_ = true;
    e_ref_ = e.total() - e.external_work;
    return;
  }
  if (run.energy_limit <= 0.0 || !have_ref_) return;
  const double err = energy_error_since_reference();
  if (!(std::abs(err) <= run.energy_limit)) {
    const EnergyReport e = energy();
    // Where the energy went, as a rule: the fastest point of any body.
    std::string who;
    double top = -1.0;
    for (auto* b : bodies()) {
      double s = 0.0;
      std::string label = b->fastest(s);
      if (!label.empty() && s > top) { top = s; who = std::move(label); }
    }
    throw NumericalError(
        "energy balance", time,
        fmt::format("relative energy error {:+.4e} since cycle {} exceeds energy_error_limit {:.4e} "
                    "(total {:.6e} J, external work {:.6e} J, reference total - work {:.6e} J, cycle {}){}",
                    err, run.energy_reference_cycle, run.energy_limit, e.total(), e.external_work, e_ref_, cycle,
                    who.empty() ? std::string() : fmt::format("; fastest point: {} at {:.4g} m/s", who, top)));
  }
}

template <int D>
void Simulation<D>::advance_to(double t_end) {
  if (t_end < 0.0) t_end = run.end_time;
  const double saved = run.end_time;
  run.end_time = t_end;
  if (time + dt > t_end) dt = t_end - time;
  while (time < t_end * (1.0 - 1e-12)) step();
  run.end_time = saved;
}

template <int D>
void Simulation<D>::compute_dt() {
  const auto all = bodies();
  for (int eroded = 0;; ++eroded) {
    // Each body and interaction on its own, then the first smallest: the same winner as one
    // shared limit, and every part's own step for the time-step report (solver/step_report.hpp).
    StepLimit lim;
    part_steps_.clear();
    for (size_t k = 0; k < all.size(); ++k) {
      StepLimit own;
      all[k]->stable_dt(own);
      all[k]->part_steps(own, part_steps_);
      if (own.dt < lim.dt) {
        lim = own;
        lim.body = static_cast<int>(k);
      }
    }
    for (const auto& i : interactions) {
      StepLimit own;
      i->stable_dt(*this, own);
      if (std::isfinite(own.dt)) part_steps_.push_back(PartStep{i->name(), own.dt});
      if (own.dt < lim.dt) {
        lim = own;
        lim.body = -1;
      }
    }
    if (run.dt_max > 0.0) part_steps_.push_back(PartStep{"[run] max_time_step", run.dt_max});
    if (run.dt_max > 0.0 && run.dt_max < lim.dt) lim = StepLimit{run.dt_max, "dt_max"};
    if (!std::isfinite(lim.dt))
      throw NumericalError("time step", time, "no body or interaction limits the time step (set [run] max_time_step)");
    if (lim.dt < run.dt_min) {
      // Erode: the controlling point leaves the calculation (its energy booked as eroded) and
      // the step is found again; points of interactions (contacts) cannot be eroded.
      const bool erode = run.dt_floor_action == RunControls::DtFloorAction::Erode;
      if (erode && eroded < run.max_erosions_per_cycle && lim.body >= 0 && all[lim.body]->erode_limit(lim, time)) {
        ++dt_floor_erosions;
        if (on_note)
          on_note(fmt::format("t = {:.6e} s, cycle {}: {} eroded: stable dt {:.4e} s < min_time_step {:.4e} s",
                              time, cycle, lim.what, lim.dt, run.dt_min));
        continue;
      }
      std::string why;
      if (erode)
        why = eroded >= run.max_erosions_per_cycle
                  ? fmt::format(" after eroding {} points this cycle", eroded)
                  : "; it cannot be eroded (not a particle or element)";
      throw NumericalError(lim.what, time,
                           fmt::format("time step collapsed: stable dt {:.4e} s < min_time_step {:.4e} s{}", lim.dt,
                                       run.dt_min, why));
    }
    limit = lim;
    dt = lim.dt;
    // Land exactly on the end time.
    if (run.end_time > time && time + dt > run.end_time) dt = run.end_time - time;
    return;
  }
}

template <int D>
EnergyReport Simulation<D>::energy() const {
  EnergyReport e;
  for (auto* b : bodies()) e += b->energy();
  for (const auto& i : interactions) e += i->energy();
  return e;
}

template <int D>
Vec<D> Simulation<D>::momentum() const {
  Vec<D> m{};
  for (auto* b : bodies()) m += b->momentum();
  return m;
}

template <int D>
double Simulation<D>::energy_error() const {
  const EnergyReport e = energy();
  e_scale_ = std::max(e_scale_, std::abs(e.kinetic) + std::abs(e.internal));
  const double scale = std::max(e_scale_, 1e-300);
  return (e.total() - e0_ - e.external_work) / scale;
}

template <int D>
double Simulation<D>::energy_error_since_reference() const {
  if (!have_ref_) return 0.0;
  const EnergyReport e = energy();
  e_scale_ = std::max(e_scale_, std::abs(e.kinetic) + std::abs(e.internal));
  const double scale = std::max(e_scale_, 1e-300);
  return (e.total() - e.external_work - e_ref_) / scale;
}

template class Simulation<1>;
template class Simulation<2>;
template class Simulation<3>;

}  // namespace bastion
