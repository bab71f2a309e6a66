// The time-step report (solver/step_report.hpp): which part set each cycle's stable step, and
// the cycles the rest of the model would need if that part took its own steps.
//  - Arithmetic: parts with known steps; ties go to the first (the order compute_dt uses).
//  - A run: two blocks of one steel at rest, one at half the other's particle spacing. The
//    particle step is cfl h / (c + 1.2 alpha c) with the same c, so the fine block sets every
//    cycle and the coarse one allows twice its step: sub-cycling the fine block would halve the
//    coarse block's cycles. The reported steps are those the run took.
#include <gtest/gtest.h>

#include <cmath>

#include "io/toml_params.hpp"
#include "model/build.hpp"
#include "solver/step_report.hpp"
#include "support/scenario_text.hpp"

using namespace bastion;

TEST(StepReport, CountsTheControllerAndTheRestsStep) {
  StepReport r;
  for (int k = 0; k < 6; ++k) r.add({{"a", 1.0}, {"b", 4.0}, {"c", 2.0}});  // a sets it, rest 2
  for (int k = 0; k < 4; ++k) r.add({{"a", 3.0}, {"b", 1.0}, {"c", 2.0}});  // b sets it, rest 2
  r.add({{"a", 2.0}, {"b", 5.0}, {"c", 2.0}});                              // a tie: a, rest 2
  ASSERT_EQ(r.cycles(), 11);
  ASSERT_EQ(r.shares().size(), 3u);
  EXPECT_EQ(r.shares()[0].name, "a");
  EXPECT_EQ(r.shares()[0].cycles, 7);
  EXPECT_EQ(r.shares()[1].cycles, 4);
  EXPECT_EQ(r.shares()[2].cycles, 0);
  EXPECT_DOUBLE_EQ(r.shares()[0].smallest_dt, 1.0);
  EXPECT_DOUBLE_EQ(r.shares()[1].smallest_dt, 1.0);
  EXPECT_DOUBLE_EQ(r.shares()[2].smallest_dt, 2.0);
  // a: 6 cycles at 1/2 of the rest's step and one at 2/2.
  EXPECT_DOUBLE_EQ(r.shares()[0].rest_cycles, 6 * 0.5 + 1.0);
  EXPECT_DOUBLE_EQ(r.cycles_without(0), 4 + 4.0);
  EXPECT_DOUBLE_EQ(r.cycles_without(1), 7 + 4 * 0.5);
}

TEST(StepReport, PartsAreMatchedByNameAndAnUnlimitedCycleSetsNothing) {
  StepReport r;
  r.add({{"a", 1.0}, {"b", 2.0}});
  r.add({{"b", 0.5}, {"a", 1.0}});  // another order (an interaction that starts to limit)
  r.add({{"a", INFINITY}});          // nothing limits: counted, set by no part
  ASSERT_EQ(r.shares().size(), 2u);
  EXPECT_EQ(r.cycles(), 3);
  EXPECT_EQ(r.shares()[0].cycles, 1);
  EXPECT_EQ(r.shares()[1].cycles, 1);
  EXPECT_DOUBLE_EQ(r.shares()[1].rest_cycles, 0.5);
}

TEST(StepReport, TheFineBlockSetsTheStepAndTheCoarseOneAllowsTwice) {
  const std::string text = test::steel_2d(5.0e8) + R"(
[[bodies]]
name = "fine"
material = "steel"
spacing = 0.0005
shape = { type = "box", min = [0.0, 0.0], max = [0.01, 0.01] }
[[bodies]]
name = "coarse"
material = "steel"
spacing = 0.001
shape = { type = "box", min = [0.02, 0.0], max = [0.04, 0.02] }
)";
  Model<2> m = build_model<2>(parse_toml_params(text, "step_report.toml"));
  m.sim->initialize();
  const int steps = 20;
  double taken = 0.0;
  for (int k = 0; k < steps; ++k) {
    taken += m.sim->dt;
    m.sim->step();
  }
  const StepReport& r = m.sim->step_report;
  ASSERT_EQ(r.cycles(), steps);
  ASSERT_EQ(r.shares().size(), 2u);
  EXPECT_EQ(r.shares()[0].name, "SPH body fine");
  EXPECT_EQ(r.shares()[1].name, "SPH body coarse");
  EXPECT_EQ(r.shares()[0].cycles, steps);
  EXPECT_EQ(r.shares()[1].cycles, 0);
  // At rest the steps do not change: each cycle took the fine block's smallest step.
  EXPECT_NEAR(taken / steps, r.shares()[0].smallest_dt, 1e-12 * taken);
  EXPECT_NEAR(r.shares()[1].smallest_dt / r.shares()[0].smallest_dt, 2.0, 1e-9);
  EXPECT_NEAR(r.cycles_without(0), 0.5 * steps, 1e-9);
}
