#pragma once
// Ground-shock attenuation along a line of gauges ([ground_shock]; issue 9): the peak particle
// velocity v of each gauge against its range R from the charge centre, fitted by least squares
// as v = A R^-n (a straight line in log-log), beside TM 5-855-1's V0 = f 160 (R / W^(1/3))^-n
// ft/s (analysis/engineering_formulas.hpp). With the manual's n for the soil, the apparent
// coupling factor is the geometric mean of v / V0(f = 1): what f the run's peaks correspond to
// at the manual's slope. The formula is for a point charge; in plane strain the charge is a
// line charge (kg/m), whose shock spreads more weakly, and the comparison is not made.
#include <cstddef>
#include <string>
#include <vector>

namespace bastion {

struct GroundShockPoint {
  std::string gauge;
  double range = 0.0;          // m, from the charge centre to the gauge's start position
  double peak_velocity = 0.0;  // m/s, largest speed seen
  double time = 0.0;           // s, when
};

struct GroundShockFit {
  size_t points = 0;
  double n = 0.0;                 // attenuation exponent, v = A R^-n
  double amplitude = 0.0;         // A: m/s at R = 1 m
  double scaled_amplitude = 0.0;  // m/s at R / W^(1/3) = 1 m/kg^(1/3) (W in kg, or kg/m planar)
  double r2 = 0.0;                // coefficient of determination of the log-log fit
  // With the manual's n (manual_n > 0, not planar): TM 5-855-1 at f = 1 for each point, and the
  // apparent coupling factor.
  double manual_n = 0.0;
  std::vector<double> manual_velocity;  // m/s, per point
  double apparent_coupling = 0.0;
};

/// What [ground_shock] asks for, resolved at build time (model/build.cpp): the charge, and each
/// gauge's place among the run's gauge measures (SPH gauges first, then FE gauges) with its
/// range from the charge centre at the start.
struct GroundShockSettings {
  std::string charge;
  double charge_mass = 0.0;  // kg (kg/m planar): the mass the [[charges]] table asks for
  struct Gauge {
    std::string name;
    size_t measure = 0;  // index into the gauge measures
    double range = 0.0;  // m
  };
  std::vector<Gauge> gauges;
  double manual_n = 0.0;  // TM 5-855-1's n for the soil, 0 if not given
  bool planar = false;
};

/// The fit over `points` (at least two distinct ranges, every peak > 0; std::invalid_argument
/// otherwise, naming the gauge). charge_mass: kg of TNT (kg/m planar). manual_n <= 0 or
/// planar: no manual comparison.
GroundShockFit fit_ground_shock(const std::vector<GroundShockPoint>& points, double charge_mass, double manual_n,
                                bool planar);

}  // namespace bastion
