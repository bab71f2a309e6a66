// The cycle estimate of `bastion check` (analysis/cycle_estimate.hpp) on synthetic probes whose
// exact cycle count is known: a power-law dt (a blast's dt ~ t^p) and a constant dt.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analysis/cycle_estimate.hpp"

using namespace bastion;

namespace {
// Steps dt = a t^p (dt0 at t = 0) until t >= t_end; the times and next dts of each step.
long march(double a, double p, double dt0, double t_end, std::vector<double>* t_out, std::vector<double>* dt_out,
           double t_stop) {
  double t = 0.0, dt = dt0;
  long n = 0;
  while (t < t_end) {
    t += dt;
    ++n;
    dt = std::max(dt0, a * std::pow(t, p));
    if (t_out && t < t_stop) {
      t_out->push_back(t);
      dt_out->push_back(dt);
    }
  }
  return n;
}
}  // namespace

TEST(CycleEstimate, PowerLawDtIsIntegrated) {
  // dt = 1e-3 t^0.5 (the 2D Sedov law): a probe over the first 5 % of the run predicts the rest.
  std::vector<double> t, dt;
  const long exact = march(1e-3, 0.5, 1e-6, 1.0, &t, &dt, 0.05);
  const CycleEstimate e = extrapolate_cycles(t, dt, 1.0);
  std::printf("exact %ld cycles, estimate %.0f, p %.3f (probe %zu cycles)\n", exact, e.cycles, e.exponent, t.size());
  EXPECT_TRUE(e.fitted);
  EXPECT_NEAR(e.exponent, 0.5, 0.02);
  EXPECT_NEAR(e.cycles / exact, 1.0, 0.05);
}

TEST(CycleEstimate, ConstantAndFallingDtAreHeld) {
  std::vector<double> t, dt;
  for (int k = 1; k <= 50; ++k) {
    t.push_back(k * 1e-3);
    dt.push_back(1e-3);
  }
  CycleEstimate e = extrapolate_cycles(t, dt, 1.0);
  EXPECT_NEAR(e.exponent, 0.0, 1e-12);
  EXPECT_NEAR(e.cycles, 1000.0, 1e-6);
  // A falling dt is held at its last value (p clamped at 0), not extrapolated downwards.
  for (int k = 0; k < 50; ++k) dt[k] = 1e-3 * (1.0 - 0.005 * k);
  e = extrapolate_cycles(t, dt, 1.0);
  EXPECT_EQ(e.exponent, 0.0);
  EXPECT_NEAR(e.cycles, 50 + (1.0 - t.back()) / dt.back(), 1e-6);
  // No samples: nothing to say (the caller uses end_time / dt0).
  EXPECT_EQ(extrapolate_cycles({}, {}, 1.0).cycles, 0.0);
}

TEST(CycleEstimate, InteractionLimitedDtTakesTheLateMean) {
  // A contact's dt rises in the probe (the projectile approaching): no growth is extrapolated;
  // the rest of the run goes at the mean step of the probe's second half.
  std::vector<double> t, dt;
  double time = 0.0;
  for (int k = 0; k < 40; ++k) {
    const double step = 1e-6 * (1.0 + 0.1 * k);
    time += step;
    t.push_back(time);
    dt.push_back(1e-6 * (1.0 + 0.1 * (k + 1)));
  }
  const CycleEstimate free = extrapolate_cycles(t, dt, 1e-2);
  const CycleEstimate held = extrapolate_cycles(t, dt, 1e-2, true);
  EXPECT_TRUE(held.held_min);
  EXPECT_EQ(held.exponent, 0.0);
  size_t first = 0;
  while (t[first] < 0.5 * t.back()) ++first;
  const double mean = (t.back() - t[first - 1]) / static_cast<double>(t.size() - first);
  EXPECT_NEAR(held.cycles, 40 + (1e-2 - t.back()) / mean, 1e-6);
  EXPECT_GT(held.cycles, free.cycles);  // the fitted growth would have predicted fewer
}

TEST(CycleEstimate, GrowthIsHeldAtTheSolidsStep) {
  // dt = 1e-3 t^0.5 until it meets a ceiling of 2e-4 s (the solids' own step: t = 0.04 s), then
  // constant: the exact count is the law's cycles to 0.04 s plus 0.96 / 2e-4 = 4 800.
  std::vector<double> t, dt;
  double time = 0.0, step = 1e-6;
  long exact = 0;
  while (time < 1.0) {
    time += step;
    ++exact;
    step = std::min(2e-4, std::max(1e-6, 1e-3 * std::sqrt(time)));
    if (time < 0.005) t.push_back(time), dt.push_back(step);
  }
  const CycleEstimate free_growth = extrapolate_cycles(t, dt, 1.0);
  const CycleEstimate held = extrapolate_cycles(t, dt, 1.0, false, 2e-4);
  std::printf("exact %ld cycles; free growth %.0f, held at the ceiling %.0f\n", exact, free_growth.cycles, held.cycles);
  EXPECT_FALSE(free_growth.capped);
  EXPECT_LT(free_growth.cycles / exact, 0.5);  // the unbounded law runs away from the run
  EXPECT_TRUE(held.capped);
  EXPECT_NEAR(held.cycles / exact, 1.0, 0.05);
  // A ceiling above every step of the run changes nothing.
  EXPECT_DOUBLE_EQ(extrapolate_cycles(t, dt, 1.0, false, 1.0).cycles, free_growth.cycles);
}

TEST(CycleEstimate, ACeilingAtTheProbesStepHoldsItThere) {
  // A growing dt (dt ~ t^0.5) with the ceiling at the probe's last step (a compacting soil's,
  // app/check_estimates.hpp): no growth, the rest at that step.
  std::vector<double> t, dt;
  double time = 0.0;
  for (int k = 1; k <= 40; ++k) {
    const double step = 1e-6 * std::sqrt(static_cast<double>(k));
    time += step;
    t.push_back(time);
    dt.push_back(step);
  }
  const CycleEstimate e = extrapolate_cycles(t, dt, 1e-2, false, dt.back());
  EXPECT_GT(e.exponent, 0.3);
  EXPECT_TRUE(e.capped);
  EXPECT_NEAR(e.cycles, 40 + (1e-2 - t.back()) / dt.back(), 1e-6);
}

TEST(CycleEstimate, AnInteractionsStepIsAtLeastHalfTheSolidsStep) {
  // A contact's dt dipping to a tenth of the solids' 1e-5 s step through the probe (a coarse
  // penetrator pressing on one particle): the rest at half the solids' step, not at the dip.
  std::vector<double> t, dt;
  double time = 0.0;
  for (int k = 0; k < 40; ++k) {
    time += 1e-6;
    t.push_back(time);
    dt.push_back(1e-6);
  }
  const CycleEstimate dip = extrapolate_cycles(t, dt, 1e-2, true);
  EXPECT_NEAR(dip.cycles, 40 + (1e-2 - t.back()) / 1e-6, 1e-6);
  const CycleEstimate floored = extrapolate_cycles(t, dt, 1e-2, true, 1e-5);
  EXPECT_TRUE(floored.held_min);
  EXPECT_NEAR(floored.cycles, 40 + (1e-2 - t.back()) / 5e-6, 1e-6);
  // A late mean above half the solids' step is kept.
  const CycleEstimate kept = extrapolate_cycles(t, dt, 1e-2, true, 1.5e-6);
  EXPECT_NEAR(kept.cycles, dip.cycles, 1e-6);
}

TEST(CycleEstimate, AStepThatFellAndGrowsIsFittedFromItsDip) {
  // dt falls linearly to a third (a detonation running through the charge), then grows as
  // t^0.6 from the dip on (the products expanding): the fit starts at the dip, so the growth is
  // extrapolated, not averaged with the fall (the whole second half fits 0.29).
  std::vector<double> t, dt;
  double time = 0.0, step = 3e-6;
  while (time < 2e-4) {
    time += step;
    t.push_back(time);
    step = time < 1.2e-4 ? 3e-6 * (1.0 - time / 1.8e-4) : 1e-6 * std::pow(time / 1.2e-4, 0.6);
    dt.push_back(step);
  }
  const CycleEstimate e = extrapolate_cycles(t, dt, 1e-2);
  EXPECT_TRUE(e.fitted);
  EXPECT_NEAR(e.exponent, 0.6, 1e-3);
}
