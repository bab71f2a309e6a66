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
void Simulation<D>::initialize() {
  if (sph) sph->initialize(time);
  for (auto& b : other_bodies) {
    b->prepare(time);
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
  compute_dt();
  if (run.dt_initial > 0.0) dt = std::min(dt, run.dt_initial);
}

template <int D>
void Simulation<D>::step() {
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
  for (auto* b : all) b->rates(dt);
  lap(&StepTimes::rates);
  for (auto* b : all) b->update_materials(dt, time);
  lap(&StepTimes::materials);
  for (auto* b : all) b->internal_forces(time);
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
  const double dt_old = dt;
  compute_dt();
  dt = std::min(dt, run.dt_growth * dt_old);
  lap(&StepTimes::finish);
  if (pt) ++pt->steps;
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
  StepLimit lim;
  for (auto* b : bodies()) b->stable_dt(lim);
  for (const auto& i : interactions) i->stable_dt(*this, lim);
  if (!std::isfinite(lim.dt)) throw NumericalError("time step", time, "no body or interaction limits the time step");
  if (run.dt_max > 0.0 && run.dt_max < lim.dt) lim = StepLimit{run.dt_max, "dt_max"};
  if (lim.dt < run.dt_min)
    throw NumericalError(lim.what, time,
                         fmt::format("time step collapsed: stable dt {:.4e} s < min_time_step {:.4e} s", lim.dt,
                                     run.dt_min));
  limit = lim;
  dt = lim.dt;
  // Land exactly on the end time.
  if (run.end_time > time && time + dt > run.end_time) dt = run.end_time - time;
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

template class Simulation<1>;
template class Simulation<2>;
template class Simulation<3>;

}  // namespace bastion
