#include "io/study_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace bastion {

namespace {
std::vector<std::string> split(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream ss(path);
  std::string p;
  while (std::getline(ss, p, '.')) parts.push_back(p);
  return parts;
}

void add(const std::string& path, const StudyCell& cell, StudyRow& row, std::vector<std::string>& columns) {
  row.cells[path] = cell;
  if (std::find(columns.begin(), columns.end(), path) == columns.end()) columns.push_back(path);
}

// A leaf: a number, a string, or an object holding "value" / "peak".
bool leaf(const nlohmann::json& j, StudyCell& c) {
  c.present = true;
  if (j.is_number()) return c.value = j.get<double>(), true;
  if (j.is_boolean()) return c.value = j.get<bool>() ? 1.0 : 0.0, true;
  if (j.is_string()) return c.is_text = true, c.text = j.get<std::string>(), true;
  if (j.is_object()) {
    for (const char* k : {"value", "peak"})
      if (j.contains(k) && j[k].is_number()) {
        c.value = j[k].get<double>();
        if (j.contains("unit") && j["unit"].is_string()) c.unit = j["unit"].get<std::string>();
        return true;
      }
  }
  c.present = false;
  return false;
}

void walk(const nlohmann::json& j, const std::vector<std::string>& parts, size_t k, const std::string& at, StudyRow& row,
          std::vector<std::string>& columns) {
  if (k == parts.size()) {
    StudyCell c;
    if (leaf(j, c)) return add(at, c, row, columns);
    if (j.is_object())
      for (const auto& [key, v] : j.items()) walk(v, parts, k, at + "." + key, row, columns);
    return;
  }
  if (!j.is_object()) return;
  const std::string& p = parts[k];
  const std::string prefix = at.empty() ? "" : at + ".";
  if (p == "*") {
    for (const auto& [key, v] : j.items()) walk(v, parts, k + 1, prefix + key, row, columns);
  } else if (j.contains(p)) {
    walk(j[p], parts, k + 1, prefix + p, row, columns);
  }
}

std::string cell_text(const StudyCell& c) {
  if (!c.present) return "";
  if (c.is_text) return c.text;
  return fmt::format("{:.6g}", c.value);
}

std::string csv_quote(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

std::string md_escape(const std::string& s) {
  std::string o;
  for (char ch : s) o += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return o;
}
}  // namespace

void collect_measurement(const nlohmann::json& summary, const std::string& path, StudyRow& row,
                         std::vector<std::string>& columns) {
  walk(summary, split(path), 0, "", row, columns);
}

void write_study_tables(const std::string& dir, const std::string& title, const std::vector<StudyRow>& rows,
                        const std::vector<std::string>& columns) {
  std::map<std::string, std::string> unit;
  for (const auto& r : rows)
    for (const auto& [k, c] : r.cells)
      if (!c.unit.empty()) unit[k] = c.unit;
  auto header = [&](const std::string& k) { return unit.count(k) ? fmt::format("{} ({})", k, unit[k]) : k; };
  std::ofstream csv(dir + "/study.csv");
  csv << "case,exit_code,set";
  for (const auto& k : columns) csv << "," << csv_quote(header(k));
  csv << "\n";
  for (const auto& r : rows) {
    std::string sets;
    for (const auto& s : r.sets) sets += (sets.empty() ? "" : "; ") + s;
    csv << csv_quote(r.name) << "," << r.exit_code << "," << csv_quote(sets);
    for (const auto& k : columns) {
      auto it = r.cells.find(k);
      csv << "," << csv_quote(it == r.cells.end() ? "" : cell_text(it->second));
    }
    csv << "\n";
  }
  if (!csv) throw std::runtime_error("cannot write " + dir + "/study.csv");
  std::ofstream md(dir + "/study.md");
  md << "# " << title << "\n\n";
  // Transposed: a study has few cases and many measurements (gauges x quantities).
  md << "| measurement |";
  for (const auto& r : rows) md << " " << md_escape(r.name) << " |";
  md << "\n|---|";
  for (size_t i = 0; i < rows.size(); ++i) md << "---:|";
  md << "\n| exit code |";
  for (const auto& r : rows) md << " " << r.exit_code << " |";
  md << "\n| set |";
  for (const auto& r : rows) {
    std::string sets;
    for (const auto& s : r.sets) sets += (sets.empty() ? "" : "<br>") + md_escape("`" + s + "`");
    md << " " << sets << " |";
  }
  md << "\n";
  for (const auto& k : columns) {
    md << "| " << md_escape(header(k)) << " |";
    for (const auto& r : rows) {
      auto it = r.cells.find(k);
      md << " " << md_escape(it == r.cells.end() ? "" : cell_text(it->second)) << " |";
    }
    md << "\n";
  }
  if (!md) throw std::runtime_error("cannot write " + dir + "/study.md");
}

}  // namespace bastion
