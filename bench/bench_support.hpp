#pragma once
// Helpers of the whole-case and scaling benchmarks: scenario text from examples/ with edits,
// process CPU time and resident memory, and the stage split of Simulation::step.
#include <fmt/format.h>
#include <sys/resource.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "solver/simulation.hpp"

namespace bastion::bench {

inline std::string read_example(const std::string& name) {
  const std::string path = std::string(BASTION_SOURCE_DIR) + "/examples/" + name;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The elastic steel block of sph_bench and scaling_bench: a unit square or cube of von Mises
/// steel at 5 m/s against a wall at x = 1 m (strength, artificial stress, corrected gradients).
/// skin: the Verlet skin as a fraction of the support (negative: the default).
inline std::string block_scenario(int dim, double spacing, double skin = -1.0) {
  const std::string lo = dim == 2 ? "[0.0, 0.0]" : "[0.0, 0.0, 0.0]";
  const std::string hi = dim == 2 ? "[1.0, 1.0]" : "[1.0, 1.0, 1.0]";
  const std::string v = dim == 2 ? "[5.0, 0.0]" : "[5.0, 0.0, 0.0]";
  const std::string sph = skin >= 0.0 ? fmt::format("[sph]\nneighbor_skin = {}\n", skin) : "";
  return fmt::format(R"(
[run]
dimension = {}
end_time = 1.0
{}[materials.steel]
density = 7850.0
eos = {{ type = "linear", bulk_modulus = 1.6e11 }}
strength = {{ type = "von_mises", shear_modulus = 8.0e10, yield_stress = 3.5e8 }}
[[bodies]]
name = "block"
material = "steel"
spacing = {}
velocity = {}
shape = {{ type = "box", min = {}, max = {} }}
[[boundaries]]
type = "wall"
axis = "x"
position = 1.0
)", dim, sph, spacing, v, lo, hi);
}

/// Replace the first occurrence of `from` (which must be there) by `to`.
inline void replace(std::string& s, const std::string& from, const std::string& to) {
  const auto k = s.find(from);
  if (k == std::string::npos) throw std::runtime_error("bench: scenario text lacks \"" + from + "\"");
  s.replace(k, from.size(), to);
}

/// CPU seconds of the whole process (all threads), user + system.
inline double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + 1e-6 * u.ru_utime.tv_usec + u.ru_stime.tv_sec + 1e-6 * u.ru_stime.tv_usec;
}

/// Resident set size now (VmRSS) or at its peak (VmHWM), bytes.
inline double resident_bytes(bool peak = false) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::string key = peak ? "VmHWM:" : "VmRSS:";
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) return 1024.0 * std::stod(line.substr(key.size()));
  return 0.0;
}

/// "prepare 12% rates 30% ..." of a StepTimes.
inline std::string split(const StepTimes& t) {
  const double T = t.total() > 0.0 ? t.total() : 1.0;
  return fmt::format("kick/drift {:.0f}%, prepare {:.0f}%, rates {:.0f}%, materials {:.0f}%, forces {:.0f}%, "
                     "FE elements {:.0f}%, interactions {:.0f}%, finish+dt {:.0f}%",
                     100 * t.kick_drift / T, 100 * t.prepare / T, 100 * t.rates / T, 100 * t.materials / T,
                     100 * t.forces / T, 100 * t.one_pass / T, 100 * t.interactions / T, 100 * t.finish / T);
}

/// The same split in milliseconds per step (compares thread counts stage by stage).
inline std::string split_ms(const StepTimes& t) {
  const double s = t.steps > 0 ? 1e3 / t.steps : 0.0;
  return fmt::format("ms/step: kick/drift {:.2f}, prepare {:.2f}, rates {:.2f}, materials {:.2f}, forces {:.2f}, "
                     "FE elements {:.2f}, interactions {:.2f}, finish+dt {:.2f}",
                     s * t.kick_drift, s * t.prepare, s * t.rates, s * t.materials, s * t.forces, s * t.one_pass,
                     s * t.interactions, s * t.finish);
}

}  // namespace bastion::bench
