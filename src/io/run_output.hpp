#pragma once
// Everything a run writes under --out DIR: result.pvd + one .vtp (particles, part 0) and one .vtu
// (the FE body, part 1; fem/fe_output.hpp) per output time, glstat.csv, matsum.csv (FE parts),
// gauge_<name>.csv, rigid_<name>.csv, summary.json and listing.txt. Whole files (.vtp, .vtu, .pvd, summary.json)
// are written to a temporary name and renamed; appended files (the .csv, listing.txt) are
// flushed row by row and cut back to their last whole row when a write fails. So a run killed
// or out of disk mid-write leaves every earlier file readable; a failed write throws
// OutputError (core/error.hpp) naming the file and the reason.
#include <array>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "analysis/estimates.hpp"
#include "analysis/gauge_measures.hpp"
#include "io/csv_writer.hpp"
#include "io/pvd.hpp"
#include "io/rigid_history.hpp"
#include "model/build.hpp"

namespace bastion {

/// Listing: messages to stdout and DIR/listing.txt (never throws once open: see file_only).
class Listing {
 public:
  /// append: continue the listing of a restarted run.
  explicit Listing(const std::string& path, bool append = false);
  /// A listing that writes and prints nothing (the ranks of a distributed run but rank 0).
  Listing() = default;
  Listing(const Listing&) = delete;
  Listing& operator=(const Listing&) = delete;
  ~Listing();
  void line(const std::string& text);  // to both
  void file_only(const std::string& text);

 private:
  std::string path_;
  std::FILE* f_ = nullptr;
  bool failed_ = false;
};

template <int D>
class RunOutput {
 public:
  /// resume: continue the files of an earlier run (restart); nothing is created or cut until
  /// visit_state() loads the counters of a checkpoint.
  RunOutput(const std::string& dir, Model<D>& model, Listing& listing, bool resume = false);
  ~RunOutput();
  RunOutput(const RunOutput&) = delete;
  RunOutput& operator=(const RunOutput&) = delete;
  /// Field output (particles, FE, rigid bodies) at the current time. `pieces`: a distributed
  /// run's frame already written a piece per rank, the names of its indexes {FE, particles}.
  void write_fields(const std::array<std::string, 2>* pieces = nullptr);
  /// The frames written so far (the next frame's number).
  int frames() const { return frames_; }
  /// Whether the fields of the current time are written already.
  bool fields_current() const { return model_.sim->time == last_field_time_; }
  /// The particles' start positions by id (displacement output).
  const std::vector<Vec<D>>& x0_by_id() const { return x0_by_id_; }
  /// One .vtu per rigid body (parts 2, 3, ...), called by write_fields.
  void write_rigid_bodies(int frame);
  /// glstat and gauge rows at the current time; gauge peaks are tracked here.
  void write_history();
  /// Engineering estimates to list in summary.json beside the run's own results.
  void set_estimates(std::vector<EstimateLine> lines) { estimates_ = std::move(lines); }
  /// At a stop: a history row and the fields of the failed state (see Simulation::on_stop).
  void write_last();
  /// The run's --set KEY=VALUE overrides, recorded in summary.json ("overrides").
  void set_overrides(std::vector<std::string> sets) { overrides_ = std::move(sets); }
  /// summary.json; status "normal" or the error text.
  void write_summary(bool normal, const std::string& message, double wall_s);
  const std::string& dir() const { return dir_; }
  /// Checkpoint state (solver/state_visitor.hpp): frame counter, .pvd entries, gauge peaks and
  /// the length of every time-series file. Loading (resume mode) checks the files are there and
  /// long enough, then cuts them to those lengths and appends from there (run_output_state.cpp).
  void visit_state(StateVisitor& v);

 private:
  std::string dir_;
  Model<D>& model_;
  Listing& listing_;
  vtk::PvdCollection pvd_;
  std::FILE* glstat_ = nullptr;
  std::vector<io::CsvWriter> gauge_csv_;
  std::vector<io::CsvWriter> fe_gauge_csv_;
  RigidHistory<D> rigid_;                  // rigid_<name>.csv and summary entries (io/rigid_history.hpp)
  std::unique_ptr<io::CsvWriter> matsum_;  // per FE part energies and momentum (fem/fe_output.hpp)
  std::vector<std::vector<double>> gauge_peak_;  // largest |value| per gauge and quantity
  std::vector<std::vector<double>> gauge_peak_time_;
  std::vector<GaugeMeasures> gauge_measures_;     // SPH gauges, then FE gauges (analysis/gauge_measures.hpp)
  std::vector<Vec<D>> x0_by_id_;                  // initial particle positions (displacement output)
  /// Per-gauge measurements as JSON objects and listing lines (write_summary).
  void gauge_measurements(nlohmann::json& gauges) const;
  std::vector<EstimateLine> estimates_;
  std::vector<std::string> overrides_;
  int frames_ = 0;
  bool resume_ = false;
  std::vector<std::string> gauge_path_, fe_gauge_path_;  // resume: where the csv files are
  double last_field_time_ = -1.0;  // s; time of the last write_fields
};

}  // namespace bastion
