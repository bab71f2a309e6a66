#pragma once
// The study file of `bastion study` (TOML): one base scenario run over a table of cases, each
// a name and a list of --set overrides (io/overrides.hpp), then one comparison table of the
// cases' summary.json measurements and overlay plots.
//   [study]
//   base = "culvert.toml"           the base scenario, relative to the study file
//   out = "results/culvert-study"   optional; default results/<study file stem>; case k runs in OUT/<name>
//   set = ["run.end_time=0.04"]     optional; overrides for every case, before the case's own
//   measurements = ["gauges.*.peak_velocity", "energy.relative_error"]
//                                   optional; summary.json paths (io/study_table.hpp); default
//                                   default_measurements()
//   threads = 1                     optional; OpenMP threads per case (default: cores / jobs)
//   plot_gauges = ["1", "2"]        optional; gauges to overlay (default: all)
//   [[cases]]
//   name = "d1-h6"                  letters, digits, '-', '_', '.'; unique
//   set = ["charges[0].center=[0, -1]"]
#include <string>
#include <vector>

#include "io/overrides.hpp"

namespace bastion {

struct StudyCase {
  std::string name;
  std::vector<std::string> sets;  // KEY=VALUE, the study's common sets first
};

struct StudySpec {
  std::string file;        // the study file
  std::string base;        // base scenario path (resolved against the study file's folder)
  std::string out;         // output folder
  std::vector<std::string> measurements;
  bool default_measurements = true;  // no `measurements` given: skip the ones a case lacks
  std::vector<std::string> plot_gauges;
  int threads = 0;         // 0: cores / jobs
  std::vector<StudyCase> cases;
};

/// The measurements a study lists when its file names none.
const std::vector<std::string>& default_measurements();
/// Read and check a study file (unknown keys, bad names, duplicate cases: InputError).
StudySpec read_study(const std::string& path);

}  // namespace bastion
