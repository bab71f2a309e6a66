// Gauge measurement arithmetic (analysis/gauge_measures.hpp) and the FE point location
// (fem/fe_gauge.hpp): exact answers for pulses and shapes where the integrals are exact.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/gauge_measures.hpp"
#include "fem/fe_gauge.hpp"

using namespace bastion;

TEST(GaugeMeasures, TriangularOverpressurePulseHasImpulseHalfPeakTimesDuration) {
  // Ambient 1e5 Pa, a triangle rising to 2e5 Pa over at 1 ms and back by 3 ms, then a
  // suction phase that must not count toward the positive-phase impulse.
  GaugeMeasures m;
  const double p0 = 1e5, peak = 2e5;
  for (int k = 0; k <= 500; ++k) {
    const double t = k * 1e-5;  // 0 .. 5 ms
    double op = 0.0;
    if (t <= 1e-3) op = peak * t / 1e-3;
    else if (t <= 3e-3) op = peak * (3e-3 - t) / 2e-3;
    else if (t <= 4e-3) op = -2e4;
    GaugeSample s;
    s.time = t;
    s.pressure = p0 + op;
    s.velocity = {0.0, -3.0 * std::sin(1000.0 * t), 0.0};
    s.displacement = {t, 0.0, 0.0};
    m.add(s);
  }
  EXPECT_DOUBLE_EQ(m.pressure0, p0);
  EXPECT_NEAR(m.overpressure.value, peak, 1e-6 * peak);
  EXPECT_NEAR(m.overpressure.time, 1e-3, 1e-12);
  // Positive phase: 0.5 * 2e5 * 3e-3 = 300 Pa s; the trapezoid misses only the bit of the
  // step from +0 to -2e4 at 3 ms, which is zero for the positive part.
  EXPECT_NEAR(m.impulse, 300.0, 1e-9 * 300.0);
  EXPECT_NEAR(m.velocity_c[1].value, -3.0, 1e-3);  // signed: the largest magnitude is negative
  EXPECT_NEAR(m.speed.value, 3.0, 1e-3);
  EXPECT_NEAR(m.residual_displacement[0], 5e-3, 1e-15);
  EXPECT_NEAR(m.displacement.value, 5e-3, 1e-15);
  EXPECT_NEAR(m.displacement.time, 5e-3, 1e-15);
}

TEST(FePointLocation, NaturalCoordinatesInvertADistortedQuadAndHex) {
  const std::vector<Vec<2>> quad{{0.0, 0.0}, {2.0, 0.3}, {2.5, 2.0}, {-0.2, 1.5}};
  for (const auto& xi0 : {std::array<double, 3>{0.3, -0.7, 0.0}, std::array<double, 3>{-0.95, 0.9, 0.0}}) {
    const auto N = shape_functions<2>(xi0);
    Vec<2> x{};
    for (int a = 0; a < 4; ++a) x += N[a] * quad[a];
    std::array<double, 3> xi{};
    ASSERT_TRUE(natural_coordinates<2>(quad, x, xi));
    EXPECT_NEAR(xi[0], xi0[0], 1e-10);
    EXPECT_NEAR(xi[1], xi0[1], 1e-10);
  }
  std::vector<Vec<3>> hex;
  const double s[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (int a = 0; a < 8; ++a) hex.push_back(Vec<3>{s[a][0] + 0.1 * s[a][1] * s[a][2], s[a][1] * 1.5, s[a][2] + 0.2 * s[a][0]});
  const std::array<double, 3> xi0{0.2, -0.4, 0.6};
  const auto N = shape_functions<3>(xi0);
  Vec<3> x{};
  for (int a = 0; a < 8; ++a) x += N[a] * hex[a];
  std::array<double, 3> xi{};
  ASSERT_TRUE(natural_coordinates<3>(hex, x, xi));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(xi[k], xi0[k], 1e-10);
  // Shape functions sum to one and reproduce a linear field exactly.
  double sum = 0.0;
  for (double n : N) sum += n;
  EXPECT_NEAR(sum, 1.0, 1e-14);
}
