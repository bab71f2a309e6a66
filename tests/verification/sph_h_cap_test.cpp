// The smoothing-length cap per body ([[bodies]] / [[charges]] h_max_ratio, LS-DYNA's HMAX per
// part): two identical squares of compressed gas expand into vacuum side by side, far apart;
// one body caps h at 1.5 h0, the other keeps [sph] h_max_ratio (20). As the gas thins h grows
// as (rho0 / rho)^(1/2): the capped body stops at 1.5 h0 exactly, the other goes past it, and
// without the per-body key both go past.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include <fmt/format.h>

#include "io/toml_params.hpp"
#include "model/build.hpp"
#include "sph/sph_system.hpp"
#include "support/scenario_text.hpp"

using namespace bastion;

namespace {

struct Ratios {
  double capped = 0.0, free = 0.0;  // largest h / h0 of each body
};

Ratios expand(const std::string& cap_key) {
  const std::string text = test::two_gas_squares(1.0, "", cap_key);
  Params root = parse_toml_params(text, "h_cap.toml");
  Model<2> model = build_model<2>(root);
  auto& sim = *model.sim;
  sim.initialize();
  for (int k = 0; k < 400; ++k) sim.step();
  const auto& p = sim.sph->p;
  Ratios r;
  for (size_t i = 0; i < p.n_real; ++i) {
    double& m = p.body[i] == 0 ? r.capped : r.free;
    m = std::max(m, p.h[i] / p.h0[i]);
  }
  return r;
}

}  // namespace

TEST(SmoothingLengthCap, PerBodyCapHoldsItsBodyOnly) {
  const Ratios with = expand("h_max_ratio = 1.5");
  EXPECT_DOUBLE_EQ(with.capped, 1.5);
  EXPECT_GT(with.free, 1.8);
  const Ratios without = expand("");
  EXPECT_GT(without.capped, 1.8);
}
