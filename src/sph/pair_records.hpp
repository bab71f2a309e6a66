#pragma once
// What the SPH pair loops read of a partner, packed into one record per point so that the
// random access to partners (the cost of these loops, not the arithmetic) touches as few cache
// lines as possible, and laid out in lane rows (core/lanes.hpp) so that a vector loads with one
// instruction. In 3D each row is four doubles: three components and one of the record's scalars.
#include "core/lanes.hpp"
#include "core/vec.hpp"

namespace bastion::sph {

/// The rates stage's partner: position, predicted velocity, smoothing length (m), volume (m^3,
/// planar: r-weighted axisymmetric). 64 bytes in 2D and 3D.
template <int D>
struct RatesRecord {
  static constexpr int W = kLaneWidth<D>;
  static constexpr int kX = 0, kV = W, kH = D == 3 ? 3 : 2 * W, kVol = D == 3 ? 7 : 2 * W + 1;
  alignas(64) double d[D == 3 ? 8 : 2 * W + 2];

  RatesRecord() = default;
  RatesRecord(const Vec<D>& x, const Vec<D>& v, double h, double vol) {
    for (int a = 0; a < D; ++a) { d[kX + a] = x[a]; d[kV + a] = v[a]; }
    d[kH] = h;
    d[kVol] = vol;
  }
  Lanes<D> x() const { return load_lanes<D>(d + kX); }
  Lanes<D> v() const { return load_lanes<D>(d + kV); }
  double h() const { return d[kH]; }
  double vol() const { return d[kVol]; }
};

/// The forces stage's partner: position, velocity, the stress matrix A = sigma B^-1 (D x D, by
/// columns), smoothing length h (m), sound speed c (m/s), weight density eta (kg/m^3) and its
/// inverse, mass m (kg, planar), viscosity switch factor q. 192 bytes in 3D, 128 in 2D.
template <int D>
struct ForcesRecord {
  static constexpr int W = kLaneWidth<D>;
  static constexpr int kX = 0, kV = W, kA = 2 * W;  // column b of A at kA + b W
  static constexpr int kS = kA + D * W;               // the scalars' block (2D, 1D)
  static constexpr int kH = D == 3 ? 3 : kS, kC = D == 3 ? 7 : kS + 1, kEta = D == 3 ? 11 : kS + 2,
                       kIeta = D == 3 ? 15 : kS + 3, kM = D == 3 ? 19 : kS + 4, kQ = D == 3 ? 20 : kS + 5;
  alignas(64) double d[kQ + 1];

  Lanes<D> x() const { return load_lanes<D>(d + kX); }
  Lanes<D> v() const { return load_lanes<D>(d + kV); }
  Lanes<D> A(int b) const { return load_lanes<D>(d + kA + b * W); }
  double& A(int a, int b) { return d[kA + b * W + a]; }
  double h() const { return d[kH]; }
  double c() const { return d[kC]; }
  double eta() const { return d[kEta]; }
  double ieta() const { return d[kIeta]; }
  double m() const { return d[kM]; }
  double q() const { return d[kQ]; }
};

}  // namespace bastion::sph
