#pragma once
// What `bastion check` predicts of a run besides mass and dt: the cycles (from a probe of the
// first steps on the checked model, which is thrown away: analysis/cycle_estimate.hpp) and the
// size of the output (one frame and one history row written to a temporary folder, measured
// and removed), with a warning above kOutputFramesWarning frames or kOutputBytesWarning bytes
// (a mistyped output_interval = 1e-7 once wrote 958 frames without a word).
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <vector>

#include "analysis/cycle_estimate.hpp"
#include "core/error.hpp"
#include "io/run_output.hpp"
#include "model/build.hpp"

namespace bastion {

inline constexpr double kOutputFramesWarning = 500;
inline constexpr double kOutputBytesWarning = 2e9;

struct OutputSizes {
  double frame_bytes = 0.0;  // one field output: .vtp / .vtu files and the .pvd entry
  double row_bytes = 0.0;    // one history row: glstat, gauges, rigid bodies, matsum
};

/// Writes one frame and two history rows of the model's current state into a temporary folder
/// and measures them (the writers are the run's own, so every field and body is counted).
template <int D>
OutputSizes measure_output(Model<D>& model) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / fmt::format("bastion-check-{}", ::getpid());
  auto bytes = [&](auto&& keep) {
    double b = 0.0;
    for (const auto& f : fs::directory_iterator(dir))
      if (f.is_regular_file() && keep(f.path())) b += static_cast<double>(f.file_size());
    return b;
  };
  auto is_csv = [](const fs::path& p) { return p.extension() == ".csv"; };
  OutputSizes s;
  fs::remove_all(dir);
  fs::create_directories(dir);
  try {
    Listing listing((dir / "listing.txt").string());
    {
      RunOutput<D> out(dir.string(), model, listing);
      out.write_history();
      const double one = bytes(is_csv);
      out.write_history();
      s.row_bytes = bytes(is_csv) - one;
      const double before = bytes([](const fs::path& p) { return p.extension() == ".vtp" || p.extension() == ".vtu"; });
      out.write_fields();
      s.frame_bytes = bytes([](const fs::path& p) { return p.extension() == ".vtp" || p.extension() == ".vtu"; }) - before;
    }
  } catch (...) {
    fs::remove_all(dir);
    throw;
  }
  fs::remove_all(dir);
  return s;
}

struct Probe {
  CycleEstimate estimate;
  long cycles = 0;         // probe cycles run
  double time = 0.0;       // s, reached
  std::string stopped;     // the NumericalError that ended the probe, if one did
};

/// Steps the (checked, thrown-away) model to 5 % of end_time, at most kProbeWork point-cycles
/// (a few seconds; at least 5 cycles, at most 400; up to 4x that while a blast's step stalls
/// far below the solids'), and extrapolates the rest of the run.
/// max_cycles >= 0 (`check --probe-cycles N`) caps the probe instead; 0 runs none, and the
/// estimate is end_time / initial dt.
template <int D>
Probe probe_cycles(Model<D>& model, double points, long max_cycles = -1) {
  constexpr double kProbeWork = 3e6;
  auto& sim = *model.sim;
  const double end = sim.run.end_time;
  const long limit = max_cycles >= 0 ? max_cycles
                                     : std::clamp(static_cast<long>(kProbeWork / std::max(points, 1.0)), 5L, 400L);
  std::vector<double> times, dts;
  Probe p;
  // A contact or tie set dt (body -1; so does [run] max_time_step, "dt_max", which is not one).
  auto by_interaction = [&] { return sim.limit.body < 0 && sim.limit.what != "dt_max"; };
  bool interaction = by_interaction();
  // The solids' own step bounds the growth: FE elements and particles with strength do not
  // speed up as a blast's gas expands (the gas's step is left to the fit).
  auto solids_step = [&] {
    StepLimit solid;
    for (auto* b : sim.bodies())
      if (b != sim.sph.get()) b->stable_dt(solid);
    return std::min(solid.dt, sim.sph ? sim.sph->solid_stable_dt() : solid.dt);
  };
  // dt grew by half over the probe's second half: the growth is the fit's, not a dip's end.
  auto growing = [&] {
    size_t k = 0;
    while (k + 1 < times.size() && times[k] < 0.5 * times.back()) ++k;
    return !dts.empty() && dts.back() > 1.5 * dts[k];
  };
  auto step = [&] {
    sim.step();
    times.push_back(sim.time);
    dts.push_back(sim.dt);
    interaction |= by_interaction();
  };
  try {
    while (sim.time < 0.05 * end && static_cast<long>(times.size()) < limit) step();
    // A probe that ends while a blast's step still falls or stalls far below the solids' step
    // (the detonation running through the charge) cannot see the products' expansion that
    // follows: it goes on, up to 4x its work, until the step grows over its second half
    // (seed001/explosion-case-b: 55 cycles to 2.2e-4 s, dt falling to 3.7e-6 s, held there:
    // 2.7x the run's cycles, whose dt rose to the concrete's 1.04e-5 s by 2 ms).
    const long extended = 4 * limit;
    if (max_cycles < 0 && !interaction)
      while (sim.time < 0.05 * end && static_cast<long>(times.size()) < extended && !growing() &&
             sim.dt < 0.5 * solids_step())
        step();
  } catch (const NumericalError& e) {
    p.stopped = e.what();
  }
  p.cycles = static_cast<long>(times.size());
  p.time = sim.time;
  double ceiling = solids_step();
  // A soil whose compaction EOS stiffens many-fold (dry sand: 17x) compacts beside a charge,
  // and its wave speed then sets dt: its step at the probe's end is no ceiling, so no growth is
  // extrapolated (seed000/culvert: the probe ended at 6.7e-5 s on the products' growing dt; the
  // sand took dt over at 1.1e-4 s and held it at 1.0e-6 s to the end: the growth gave half the
  // cycles).
  constexpr double kStiffening = 2.0;
  if (sim.sph && !dts.empty()) {
    const auto& mats = sim.sph->materials();
    std::vector<char> stiffens(mats.size());
    for (size_t k = 0; k < mats.size(); ++k) stiffens[k] = mats[k]->eos().compaction_stiffening() > kStiffening;
    const auto& pts = sim.sph->p;
    for (size_t i = 0; i < pts.n_real; ++i)
      if (!(pts.pt.status[i] & kEroded) && stiffens[pts.material[i]]) {
        ceiling = std::min(ceiling, dts.back());
        break;
      }
  }
  p.estimate = extrapolate_cycles(times, dts, end, interaction, ceiling);
  if (times.empty()) p.estimate.cycles = end / sim.dt;
  if (sim.run.max_cycles > 0) p.estimate.cycles = std::min<double>(p.estimate.cycles, sim.run.max_cycles);
  return p;
}

}  // namespace bastion
