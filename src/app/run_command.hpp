#pragma once
// `bastion run`, `bastion check` and `bastion estimate` (engineering formulas for the scenario).
#include <string>
#include <vector>

namespace bastion {

struct RunArgs {
  std::string scenario;
  std::string out_dir;  // default: results/<scenario stem>
  int threads = 0;      // 0 = OpenMP default
  bool quiet = false;
  std::string restart;  // checkpoint to continue from (same scenario), empty: start at t = 0
  std::vector<std::string> sets;  // --set KEY=VALUE overrides (io/overrides.hpp), in order
};

/// Exit codes: 0 normal, 2 bad input or a refused checkpoint (nothing written), 3 numerical
/// failure, 128 + signal number when SIGINT / SIGTERM stopped the run (after a checkpoint), 1
/// other error.
int run_scenario(const RunArgs& args);
/// Read the scenario, apply the overrides and build the model (no output): throws InputError
/// (or NumericalError for an invalid initial state) as `bastion check` would report it.
void validate_scenario(const std::string& scenario, const std::vector<std::string>& sets);
/// probe_cycles: the most cycles `check` steps to estimate the run's (-1: automatic, a few
/// seconds of work; 0: no probe).
int check_scenario(const std::string& scenario, const std::vector<std::string>& sets = {}, long probe_cycles = -1);
int estimate_scenario(const std::string& scenario, const std::vector<std::string>& sets = {});

}  // namespace bastion
