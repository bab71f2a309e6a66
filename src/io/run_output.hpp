#pragma once
// Everything a run writes under --out DIR: result.pvd + one .vtp (particles, part 0) and one .vtu
// (the FE body, part 1; fem/fe_output.hpp) per output time, glstat.csv, matsum.csv (FE parts),
// gauge_<name>.csv, summary.json and listing.txt. Files are flushed as they grow and the .pvd
// is rewritten atomically, so a run that dies leaves readable output up to its last good step.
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
#include "model/build.hpp"

namespace bastion {

/// Listing: messages to stdout and DIR/listing.txt.
class Listing {
 public:
  explicit Listing(const std::string& path);
  ~Listing();
  void line(const std::string& text);  // to both
  void file_only(const std::string& text);

 private:
  std::FILE* f_ = nullptr;
};

template <int D>
class RunOutput {
 public:
  RunOutput(const std::string& dir, Model<D>& model, Listing& listing);
  ~RunOutput();
  RunOutput(const RunOutput&) = delete;
  RunOutput& operator=(const RunOutput&) = delete;
  /// Field output (particles) at the current time.
  void write_fields();
  /// One .vtu per rigid body (parts 2, 3, ...), called by write_fields.
  void write_rigid_bodies(int frame);
  /// glstat and gauge rows at the current time; gauge peaks are tracked here.
  void write_history();
  /// Engineering estimates to list in summary.json beside the run's own results.
  void set_estimates(std::vector<EstimateLine> lines) { estimates_ = std::move(lines); }
  /// The run's --set KEY=VALUE overrides, recorded in summary.json ("overrides").
  void set_overrides(std::vector<std::string> sets) { overrides_ = std::move(sets); }
  /// summary.json; status "normal" or the error text.
  void write_summary(bool normal, const std::string& message, double wall_s);
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
  Model<D>& model_;
  Listing& listing_;
  vtk::PvdCollection pvd_;
  std::FILE* glstat_ = nullptr;
  std::vector<io::CsvWriter> gauge_csv_;
  std::vector<io::CsvWriter> fe_gauge_csv_;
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
};

}  // namespace bastion
