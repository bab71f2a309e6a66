#pragma once
// Loops shorter than these run on one thread (the `if` clause of their parallel regions):
// starting a region costs microseconds, and far more with OMP_WAIT_POLICY=PASSIVE, when the
// threads sleep between regions (the test suite runs so); a small model's loops are shorter
// than that. Results are the same either way: each item is independent, or per-thread results
// are merged in a fixed order (docs/validation.md, Speed: "Small meshes on two threads" and
// "Small SPH models on two threads").
#include <cstddef>

namespace bastion {

/// Items of 0.1-3 us: an element's rates, update and forces; a particle's pair sums or material
/// update.
inline constexpr size_t kParallelHeavy = 512;
/// Items of a few ns: nodes, kicks and drift, ghosts' copies, checks, the step size.
inline constexpr size_t kParallelLight = 8192;

}  // namespace bastion
