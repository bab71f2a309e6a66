#pragma once
// The largest model a builder makes: particles of a lattice (cells of its bounding box, the
// loop's cost) and elements of a generated mesh, per body or mesh. A spacing or element size
// typed 100x too small would otherwise run for hours or exhaust memory before any message;
// with the limit it is an input error naming the key. The default is past any one machine (a
// 3D particle takes about 3 kB, so 2e8 of them about 600 GB); the fuzz targets lower it so that
// each input stays fast.
#include <atomic>
#include <cstddef>

namespace bastion {

inline std::atomic<size_t>& model_size_limit_storage() {
  static std::atomic<size_t> limit{200000000};
  return limit;
}
/// Points (lattice cells, mesh elements or nodes) one generated body or mesh may have.
inline size_t model_size_limit() { return model_size_limit_storage().load(std::memory_order_relaxed); }
inline void set_model_size_limit(size_t n) { model_size_limit_storage().store(n, std::memory_order_relaxed); }

}  // namespace bastion
