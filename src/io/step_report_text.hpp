#pragma once
// The time-step report (solver/step_report.hpp) as listing lines and as summary.json's
// "time_step" object; `bastion check` prints the lines for its probe.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "solver/step_report.hpp"

namespace bastion {

/// A heading and one line per part; none when no cycle was counted. `what` names the span
/// ("this run", "the probe").
std::vector<std::string> step_report_lines(const StepReport& r, const std::string& what);
nlohmann::json step_report_json(const StepReport& r);
/// Individual time steps ([sph] individual_steps = limit): the share of the SPH particle-steps
/// evaluated, as a listing line and as summary.json's "individual_steps".
std::string individual_steps_line(int limit, uint64_t evaluations, uint64_t particle_steps);
nlohmann::json individual_steps_json(int limit, uint64_t evaluations, uint64_t particle_steps);

}  // namespace bastion
