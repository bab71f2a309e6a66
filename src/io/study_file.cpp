#include "io/study_file.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <set>

#include "io/toml_params.hpp"

namespace bastion {

const std::vector<std::string>& default_measurements() {
  static const std::vector<std::string> m{"termination", "end_time_s", "cycles", "wall_time_s",
                                          "energy.relative_error", "gauges.*.peak_velocity",
                                          "gauges.*.peak_displacement", "gauges.*.residual_displacement",
                                          "gauges.*.peak_stress_xx", "gauges.*.peak_overpressure", "gauges.*.impulse"};
  return m;
}

StudySpec read_study(const std::string& path) {
  namespace fs = std::filesystem;
  const Params root = read_toml_params(path);
  const Params& st = root.table("study");
  StudySpec s;
  s.file = path;
  const fs::path here = fs::path(path).parent_path();
  const std::string base = st.string("base");
  s.base = fs::path(base).is_absolute() ? base : (here / base).lexically_normal().string();
  if (!fs::exists(s.base)) st.fail("base", fmt::format("the base scenario {} does not exist", s.base));
  s.out = st.string("out", "results/" + fs::path(path).stem().string());
  const std::vector<std::string> common = st.has("set") ? st.strings("set") : std::vector<std::string>{};
  for (const auto& c : common) (void)parse_override(c);
  if (st.has("measurements")) {
    s.measurements = st.strings("measurements");
    s.default_measurements = false;
    if (s.measurements.empty()) st.fail("measurements", "empty: list summary.json paths or leave the key out");
  } else {
    s.measurements = default_measurements();
  }
  if (st.has("plot_gauges")) s.plot_gauges = st.strings("plot_gauges");
  s.threads = st.integer("threads", 0, 1, 4096);
  std::set<std::string> names;
  for (const auto& cp : root.tables("cases")) {
    const Params& c = *cp;
    StudyCase k;
    k.name = c.string("name");
    if (k.name.empty() || k.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_.") !=
                              std::string::npos || k.name == "." || k.name == ".." || k.name == "plots")
      c.fail("name", fmt::format("\"{}\": a case name is a folder name: letters, digits, '-', '_', '.' (not \"plots\")", k.name));
    if (!names.insert(k.name).second) c.fail("name", fmt::format("\"{}\" names two cases", k.name));
    k.sets = common;
    for (const auto& x : c.has("set") ? c.strings("set") : std::vector<std::string>{}) {
      (void)parse_override(x);
      k.sets.push_back(x);
    }
    s.cases.push_back(std::move(k));
  }
  if (s.cases.empty()) root.fail("cases", "no [[cases]]: a study needs at least one case");
  root.finish();
  return s;
}

}  // namespace bastion
