#include "io/step_report_text.hpp"

#include <fmt/format.h>

#include <cmath>

namespace bastion {

namespace {
bool several(const StepReport& r) { return r.shares().size() > 1; }
double share(const StepReport& r, const PartStepShare& s) {
  return static_cast<double>(s.cycles) / static_cast<double>(r.cycles());
}
}  // namespace

std::vector<std::string> step_report_lines(const StepReport& r, const std::string& what) {
  std::vector<std::string> out;
  if (r.cycles() == 0) return out;
  out.push_back(fmt::format("time step over the {} cycles of {} (which part set it; \"sub-cycled\": the cycles the rest "
                            "of the model would take at its own step if that part took its own):",
                            r.cycles(), what));
  for (size_t k = 0; k < r.shares().size(); ++k) {
    const PartStepShare& s = r.shares()[k];
    std::string sub;
    if (several(r) && s.cycles > 0) {
      const double without = r.cycles_without(k);
      sub = fmt::format("; sub-cycled: about {:.0f} cycles (x{:.2f} fewer)", without,
                        without > 0.0 ? static_cast<double>(r.cycles()) / without : 0.0);
    }
    out.push_back(fmt::format("  {:<28} set it in {} cycles ({:.1f} %), smallest {}{}", s.name, s.cycles,
                              100.0 * share(r, s),
                              std::isfinite(s.smallest_dt) ? fmt::format("{:.4g} s", s.smallest_dt) : "none", sub));
  }
  return out;
}

nlohmann::json step_report_json(const StepReport& r) {
  nlohmann::json parts = nlohmann::json::array();
  for (size_t k = 0; k < r.shares().size() && r.cycles() > 0; ++k) {
    const PartStepShare& s = r.shares()[k];
    nlohmann::json p{{"part", s.name}, {"cycles_set", s.cycles}, {"share", share(r, s)}};
    p["smallest_dt_s"] = std::isfinite(s.smallest_dt) ? nlohmann::json(s.smallest_dt) : nlohmann::json(nullptr);
    if (several(r) && s.cycles > 0) p["cycles_if_subcycled"] = r.cycles_without(k);
    parts.push_back(p);
  }
  return nlohmann::json{{"cycles", r.cycles()}, {"parts", parts}};
}

namespace {
double evaluated_share(uint64_t ev, uint64_t ps) { return ps > 0 ? static_cast<double>(ev) / static_cast<double>(ps) : 1.0; }
}  // namespace

std::string individual_steps_line(int limit, uint64_t ev, uint64_t ps) {
  const double share = evaluated_share(ev, ps);
  return fmt::format("individual time steps (at most {} steps held): {} particle evaluations in {} particle-steps "
                     "({:.1f} %, x{:.2f} fewer)",
                     limit, ev, ps, 100.0 * share, share > 0.0 ? 1.0 / share : 1.0);
}

nlohmann::json individual_steps_json(int limit, uint64_t ev, uint64_t ps) {
  return {{"limit", limit}, {"evaluations", ev}, {"particle_steps", ps}, {"share", evaluated_share(ev, ps)}};
}

}  // namespace bastion
