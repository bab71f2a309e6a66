// The particle travel limit of the SPH time step ([sph] travel_fraction): dt <= f h / |v|.
// Two squares of compressed gas 10 m apart expand into vacuum; their corner jets (about
// 1 080 m/s, h grown to 20 h0 = 0.26 m, sound speed a few tens of m/s) meet half-way at 4.8 ms.
// The sound-speed step alone had grown to 4e-4 s there, so the jets closed 0.8 m in one step,
// inside each other's support before any force acted: the collision threw 3.4e7 J into a
// 4e4 J system and the run stopped at the 5 % energy limit. With the limit (default 0.25) the
// run ends normally and its energy closes to a few 1e-3.
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>

#include "core/error.hpp"
#include "io/toml_params.hpp"
#include "model/build.hpp"
#include "support/scenario_text.hpp"

using namespace bastion;

namespace {

double run_to_end(double travel) {
  Params root = parse_toml_params(test::two_gas_squares(6.0e-3, fmt::format("travel_fraction = {}", travel), ""), "jets.toml");
  Model<2> model = build_model<2>(root);
  auto& sim = *model.sim;
  sim.initialize();
  while (sim.time < sim.run.end_time * (1.0 - 1e-12)) sim.step();
  return sim.energy_error();
}

}  // namespace

TEST(SphTravelLimit, CrossingJetsStayInBalance) {
  const double err = run_to_end(0.25);
  EXPECT_LT(std::abs(err), 5e-3);
}

TEST(SphTravelLimit, WithoutItTheJetsPassThroughEachOther) {
  EXPECT_THROW(run_to_end(0.0), NumericalError);  // the energy limit stops the run
}
