#pragma once
// Four independent points (elements) in one SIMD register, one per lane: the element loops'
// SIMD across elements (core/lanes.hpp holds the other layout, one point's components across
// lanes). A kernel written as a template on its scalar type T runs on T = double for one element
// and on T = Batch for four; each lane does the scalar code's operations in the scalar code's
// order (the build sets -ffp-contract=off, and +, -, *, /, sqrt are correctly rounded in every
// lane), so the four lanes give the bits of four scalar calls.
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace bastion {

typedef double Batch __attribute__((vector_size(32)));
/// A lane comparison's result: all bits set where true (the compiler's own type for it).
using BatchMask = decltype(Batch{} < Batch{});
inline constexpr int kBatch = 4;

/// The scalar helpers a kernel template calls, for T = double and T = Batch.
inline double batch_select(bool m, double a, double b) { return m ? a : b; }
inline Batch batch_select(BatchMask m, Batch a, Batch b) {
  return reinterpret_cast<Batch>((m & reinterpret_cast<BatchMask>(a)) | (~m & reinterpret_cast<BatchMask>(b)));
}
/// std::max(a, b) lane by lane: b where a < b, else a (so a NaN b gives a, as std::max).
inline double batch_max(double a, double b) { return std::max(a, b); }
inline Batch batch_max(Batch a, Batch b) { return batch_select(a < b, b, a); }
inline double batch_sqrt(double a) { return std::sqrt(a); }
inline Batch batch_sqrt(Batch a) {
  Batch r;
  for (int l = 0; l < kBatch; ++l) r[l] = std::sqrt(a[l]);
  return r;
}
inline double batch_cbrt(double a) { return std::cbrt(a); }
inline Batch batch_cbrt(Batch a) {
  Batch r;
  for (int l = 0; l < kBatch; ++l) r[l] = std::cbrt(a[l]);
  return r;
}

}  // namespace bastion
