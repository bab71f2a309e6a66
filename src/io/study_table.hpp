#pragma once
// The comparison table of `bastion study`: study.csv has one row per case, one column per
// measurement (study.md the same transposed: a column per case); each measurement is taken
// from the case's summary.json. A measurement is a dotted path into summary.json; `*` stands
// for every key at its level ("gauges.*.peak_velocity" is one column per gauge). A path ending
// at a number gives it; at an object with "value" (or "peak", the SPH per-quantity peaks) gives
// that, with the object's "unit" in the header; at a string gives the string (termination);
// at any other object, every such leaf below it.
#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

namespace bastion {

struct StudyCell {
  bool present = false;
  bool is_text = false;
  double value = 0.0;
  std::string text;
  std::string unit;
};

struct StudyRow {
  std::string name;
  std::vector<std::string> sets;
  int exit_code = 0;
  std::map<std::string, StudyCell> cells;  // by concrete path
};

/// Expand `path` against one summary and add what it finds to `row` (in order to `columns`).
void collect_measurement(const nlohmann::json& summary, const std::string& path, StudyRow& row,
                         std::vector<std::string>& columns);
/// study.csv and study.md (Markdown) under `dir`.
void write_study_tables(const std::string& dir, const std::string& title, const std::vector<StudyRow>& rows,
                        const std::vector<std::string>& columns);

}  // namespace bastion
