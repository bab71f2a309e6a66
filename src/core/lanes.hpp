#pragma once
// A point's D-vector (position, velocity, a column of a D x D matrix) in one SIMD register, for
// the pair loops: GCC/Clang vector extensions, one double per lane. In 3D the register has four
// lanes and the fourth carries a scalar of the same record (smoothing length, sound speed, ...),
// so a 3D record packs its vectors and scalars into 4-double rows without padding; that lane is
// never read back as a component. Each lane's arithmetic is the scalar arithmetic of the same
// component in the same order (the build sets -ffp-contract=off), so a loop written in lanes gives
// the bits of the component-by-component loop, on any vector width the target has (x86-64-v2
// lowers a 4-lane operation to two 2-lane ones).
#include <cstring>

#include "core/vec.hpp"

namespace bastion {

template <int D> struct LanesOf;
template <> struct LanesOf<1> { typedef double type __attribute__((vector_size(8))); };
template <> struct LanesOf<2> { typedef double type __attribute__((vector_size(16))); };
template <> struct LanesOf<3> { typedef double type __attribute__((vector_size(32))); };

/// D components in lanes 0..D-1 (4 lanes in 3D, the last one a record's scalar).
template <int D> using Lanes = typename LanesOf<D>::type;
/// Lanes of a Lanes<D> (4 in 3D, D otherwise).
template <int D> inline constexpr int kLaneWidth = D == 3 ? 4 : D;

/// Lanes from kLaneWidth<D> doubles at p (any alignment).
template <int D> inline Lanes<D> load_lanes(const double* p) {
  Lanes<D> v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

/// The D components of a Lanes<D> as a Vec<D>.
template <int D> inline Vec<D> to_vec(const Lanes<D>& v) {
  Vec<D> r;
  for (int d = 0; d < D; ++d) r[d] = v[d];
  return r;
}

/// sum_d a_d b_d over the D components, in the order of dot() (0 + a0 b0 + a1 b1 + ...): the same
/// bits as dot(Vec, Vec).
template <int D> inline double dot_lanes(const Lanes<D>& a, const Lanes<D>& b) {
  const Lanes<D> ab = a * b;
  double s = 0.0;
  for (int d = 0; d < D; ++d) s += ab[d];
  return s;
}

}  // namespace bastion
