// RunOutput checkpoint state: what lets a restarted run continue its output folder as if it had
// never stopped. The time-series files are cut back to their lengths at the checkpoint (rows
// written after it by the run that stopped go: the restart writes them again, the same).
#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include <unistd.h>

#include "core/error.hpp"
#include "fem/fe_output.hpp"
#include "io/run_output.hpp"

namespace bastion {

template <int D>
void RunOutput<D>::visit_state(StateVisitor& v) {
  v.section("output");
  v.value("frames", frames_);
  std::vector<double> times;
  std::vector<int> parts;
  std::string files;
  for (const auto& e : pvd_.entries()) {
    times.push_back(e.time);
    parts.push_back(e.part);
    files += e.file + "\n";
  }
  v.array("pvd.times", times);
  v.array("pvd.parts", parts);
  v.text("pvd.files", files);
  v.arrays("gauge_peak", gauge_peak_);
  v.arrays("gauge_peak_time", gauge_peak_time_);
  // The gauges' measurements so far and the particles' initial positions (displacements): the
  // restarted model holds the checkpoint's positions, not the initial ones.
  const size_t n_measures = gauge_measures_.size();
  v.array("gauge_measures", gauge_measures_);
  v.array("x0_by_id", x0_by_id_);
  if (v.loading() && gauge_measures_.size() != n_measures)
    throw InputError(SourceLoc{dir_}, "", "checkpoint refused: it holds the output of a model with other gauges");
  // File lengths and row counts, in a fixed order: glstat, matsum, SPH gauges, FE gauges.
  std::vector<long> bytes;
  std::vector<size_t> rows, columns;
  if (!v.loading()) {
    bytes.push_back(glstat_ ? std::ftell(glstat_) : 0);
    rows.push_back(0);
    columns.push_back(0);
    bytes.push_back(matsum_ ? matsum_->bytes() : -1);
    rows.push_back(matsum_ ? matsum_->rows() : 0);
    columns.push_back(matsum_ ? matsum_->columns() : 0);
    for (const auto* set : {&gauge_csv_, &fe_gauge_csv_})
      for (const auto& c : *set) {
        bytes.push_back(c.bytes());
        rows.push_back(c.rows());
        columns.push_back(c.columns());
      }
  }
  v.array("files.bytes", bytes);
  v.array("files.rows", rows);
  v.array("files.columns", columns);
  rigid_.visit_state(v);  // loading: checks its files, cuts nothing yet
  if constexpr (D == 2)
    if (model_.culvert) model_.culvert->visit_state(v);
  if constexpr (D >= 2)
    if (model_.fragments) model_.fragments->visit_state(v);
  if (!v.loading()) return;

  // Restart: entries back, files checked first (nothing is cut unless all are there), then cut.
  const size_t n_fe_gauges = fe_gauge_path_.size();
  if (bytes.size() != 2 + gauge_path_.size() + n_fe_gauges || times.size() != parts.size() ||
      gauge_peak_.size() != gauge_path_.size())
    throw InputError(SourceLoc{dir_}, "", "checkpoint refused: it holds the output of a model with other gauges");
  std::vector<std::string> paths{dir_ + "/glstat.csv", dir_ + "/matsum.csv"};
  for (const auto& p : gauge_path_) paths.push_back(p);
  for (const auto& p : fe_gauge_path_) paths.push_back(p);
  for (size_t k = 0; k < paths.size(); ++k) {
    if (bytes[k] < 0) continue;  // not written by that run (no FE body)
    std::error_code ec;
    const auto len = std::filesystem::file_size(paths[k], ec);
    if (ec || static_cast<long>(len) < bytes[k])
      throw InputError(SourceLoc{paths[k]}, "",
                       fmt::format("cannot continue the output folder: this file {} (the checkpoint needs {} bytes); "
                                   "restart into the folder the checkpointed run wrote (--out)",
                                   ec ? "is missing" : fmt::format("has {} bytes", len), bytes[k]));
  }
  std::vector<vtk::PvdCollection::Entry> entries;
  size_t at = 0;
  for (size_t k = 0; k < times.size(); ++k) {
    const size_t nl = files.find('\n', at);
    if (nl == std::string::npos) throw InputError(SourceLoc{dir_}, "", "checkpoint refused: bad .pvd entry list");
    entries.push_back({times[k], files.substr(at, nl - at), parts[k]});
    at = nl + 1;
  }
  pvd_.restore(std::move(entries));
  glstat_ = std::fopen(paths[0].c_str(), "r+");
  if (!glstat_ || ::ftruncate(::fileno(glstat_), bytes[0]) != 0 || std::fseek(glstat_, bytes[0], SEEK_SET) != 0)
    throw std::runtime_error("cannot continue '" + paths[0] + "': " + std::strerror(errno));
  if constexpr (D >= 2)
    if (model_.fe && bytes[1] >= 0) matsum_ = std::make_unique<io::CsvWriter>(paths[1], columns[1], bytes[1], rows[1]);
  for (size_t g = 0; g < gauge_path_.size(); ++g)
    gauge_csv_.emplace_back(gauge_path_[g], columns[2 + g], bytes[2 + g], rows[2 + g]);
  for (size_t g = 0; g < n_fe_gauges; ++g) {
    const size_t k = 2 + gauge_path_.size() + g;
    fe_gauge_csv_.emplace_back(fe_gauge_path_[g], columns[k], bytes[k], rows[k]);
  }
  rigid_.continue_files();
  resume_ = false;
}

template void RunOutput<1>::visit_state(StateVisitor&);
template void RunOutput<2>::visit_state(StateVisitor&);
template void RunOutput<3>::visit_state(StateVisitor&);

}  // namespace bastion
