#include "analysis/crater_monitor.hpp"

#include <fmt/format.h>

#include <cmath>

namespace bastion {

CraterMonitor::CraterMonitor(const CraterOptions& opt, uint16_t soil_body, const Particles<2>& p)
    : opt_(opt), body_(soil_body) {
  uint32_t n = 0;
  for (size_t i = 0; i < p.n_real; ++i) n = std::max(n, p.id[i] + 1);
  x0_.assign(n, Vec<2>{});
  volume0_.assign(n, 0.0);
  for (size_t i = 0; i < p.n_real; ++i) {
    x0_[p.id[i]] = p.x[i];
    volume0_[p.id[i]] = p.m[i] / p.pt.rho[i];
  }
}

CraterResult CraterMonitor::measure(const Particles<2>& p) const {
  std::vector<CraterSample> soil;
  soil.reserve(p.n_real);
  for (size_t i = 0; i < p.n_real; ++i) {
    if (p.body[i] != body_ || p.id[i] >= x0_.size()) continue;
    soil.push_back({x0_[p.id[i]], p.x[i], p.v[i], p.a[i], volume0_[p.id[i]]});
  }
  return measure_crater(soil, opt_);
}

std::shared_ptr<CraterMonitor> read_crater(const Params& root, const std::vector<std::string>& body_names,
                                           const std::vector<double>& body_spacings,
                                           const std::vector<std::string>& charge_names,
                                           const std::vector<Vec<2>>& charge_centers, bool axisymmetric,
                                           const Particles<2>& p) {
  if (!root.has("crater")) return nullptr;
  const Params& t = root.table("crater");
  CraterOptions opt;
  opt.axisymmetric = axisymmetric;
  const std::string soil = t.string("soil");
  size_t b = 0;
  while (b < body_spacings.size() && body_names[b] != soil) ++b;
  if (b == body_spacings.size()) {
    std::string known;
    for (size_t k = 0; k < body_spacings.size(); ++k) known += (k ? ", " : "") + body_names[k];
    t.fail("soil", fmt::format("found \"{}\", expected a [[bodies]] name ({})", soil, known.empty() ? "none" : known));
  }
  opt.spacing = body_spacings[b];
  opt.ground = t.number("ground");
  opt.bin = t.positive("bin", opt.spacing);
  opt.airborne_speed = t.positive("airborne_speed", opt.airborne_speed);
  opt.free_fall = t.positive("free_fall", opt.free_fall);
  if (charge_names.empty()) t.fail("charge", "no [[charges]] in the scenario: the cavity search starts at a charge");
  size_t c = 0;
  if (t.has("charge")) {
    const std::string name = t.string("charge");
    while (c < charge_names.size() && charge_names[c] != name) ++c;
    if (c == charge_names.size()) t.fail("charge", fmt::format("found \"{}\", expected a [[charges]] name", name));
  }
  opt.charge_center = charge_centers[c];
  if (!root.has("gravity")) t.fail("soil", "the ejecta's fall-back needs [gravity] acceleration = [...]");
  const auto g = root.table("gravity").numbers("acceleration", 2);
  opt.gravity = std::hypot(g[0], g[1]);
  return std::make_shared<CraterMonitor>(opt, static_cast<uint16_t>(b), p);
}

}  // namespace bastion
