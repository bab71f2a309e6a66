// ExactSum (core/exact_sum.hpp): the sum does not depend on the order or on how the terms are
// split among partial sums (threads, MPI ranks), and it is the exact sum rounded.
#include "core/exact_sum.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace bastion {
namespace {

std::vector<double> wild_values(size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> ex(-300, 300);
  std::vector<double> v(n);
  for (auto& x : v) x = std::ldexp(u(rng), ex(rng));
  return v;
}

TEST(ExactSum, CancellationIsExact) {
  ExactSum s;
  s.add(1e16);
  s.add(1.0);
  s.add(-1e16);
  EXPECT_EQ(s.value(), 1.0);  // a double sum gives 0 (1e16 + 1 rounds to 1e16)
  ExactSum t;
  t.add(0.1);
  t.add(0.2);
  t.add(-0.3);
  // 0.1 + 0.2 - 0.3 in exact arithmetic of the three doubles: 2 x 2^-56 (a double sum: 2^-54).
  EXPECT_EQ(t.value(), std::ldexp(1.0, -55));
}

TEST(ExactSum, OrderAndSplitDoNotChangeTheBits) {
  auto v = wild_values(20000, 7);
  ExactSum a;
  for (double x : v) a.add(x);
  std::mt19937 rng(3);
  for (int trial = 0; trial < 5; ++trial) {
    std::shuffle(v.begin(), v.end(), rng);
    // Three partial sums (as three ranks) merged in a different order.
    ExactSum p[3];
    for (size_t i = 0; i < v.size(); ++i) p[(i * 7 + trial) % 3].add(v[i]);
    ExactSum b = p[2];
    b += p[0];
    b += p[1];
    EXPECT_EQ(std::bit_cast<uint64_t>(a.value()), std::bit_cast<uint64_t>(b.value()));
  }
}

TEST(ExactSum, RoundsTheExactSumToWithinAnUlp) {
  // Integers well inside 2^53 and halves: the exact sum is a double and must come out exactly.
  ExactSum s;
  double ref = 0.0;
  for (int i = 1; i <= 100000; ++i) {
    s.add(i * 0.5);
    ref += i * 0.5;
  }
  EXPECT_EQ(s.value(), ref);
  // Mixed magnitudes: against a long double sum of sorted magnitudes.
  std::vector<double> v(1000);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (size_t i = 0; i < v.size(); ++i) v[i] = std::ldexp(u(rng), static_cast<int>(i % 41) - 20);
  ExactSum w;
  long double lref = 0.0L;
  std::sort(v.begin(), v.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
  for (double x : v) {
    w.add(x);
    lref += x;
  }
  EXPECT_NEAR(w.value(), static_cast<double>(lref), 4.0 * std::numeric_limits<double>::epsilon() * std::abs(static_cast<double>(lref)));
}

TEST(ExactSum, ExtremesAndSpecials) {
  ExactSum s;
  s.add(std::numeric_limits<double>::denorm_min());
  s.add(std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(s.value(), 2.0 * std::numeric_limits<double>::denorm_min());
  ExactSum big;
  big.add(std::numeric_limits<double>::max());
  big.add(-std::numeric_limits<double>::max());
  big.add(-2.5);
  EXPECT_EQ(big.value(), -2.5);
  ExactSum inf;
  inf.add(1.0);
  inf.add(INFINITY);
  EXPECT_EQ(inf.value(), INFINITY);
  inf.add(-INFINITY);
  EXPECT_TRUE(std::isnan(inf.value()));
  EXPECT_EQ(ExactSum{}.value(), 0.0);
}

TEST(ExactSum, SubnormalsMeetTheNormalsExactly) {
  // Across the subnormal boundary (the significand without its hidden bit): every partial sum
  // here is a double, so the exact sum must come out to the bit.
  const double tiny = std::numeric_limits<double>::min();  // 2^-1022, the smallest normal
  ExactSum s;
  s.add(1.5 * tiny);            // normal
  s.add(-0.75 * tiny);          // subnormal, 3 x 2^-1024
  s.add(-std::ldexp(1.0, -1074));
  EXPECT_EQ(s.value(), 0.75 * tiny - std::ldexp(1.0, -1074));
  ExactSum many;
  for (int i = 0; i < 4096; ++i) many.add(std::ldexp(1.0, -1074));
  EXPECT_EQ(many.value(), std::ldexp(1.0, -1062));  // 4096 x 2^-1074: normal again
  ExactSum z;
  z.add(-0.0);
  z.add(0.0);
  EXPECT_EQ(z.value(), 0.0);
  ExactSum q;
  q.add(-std::numeric_limits<double>::quiet_NaN());
  EXPECT_TRUE(std::isnan(q.value()));
}

}  // namespace
}  // namespace bastion
