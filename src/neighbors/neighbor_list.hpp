#pragma once
// Verlet neighbour lists for variable smoothing length, built on a uniform cell grid.
//
// Pair rule (kappa = kernel support in units of h, s = fractional skin):
//   (i, j), i != j, is listed when |x_i - x_j| < kappa (h_i + h_j) / 2 (1 + s).
// This is symmetric in i and j, so the lists describe an undirected graph; the SPH gather loops
// evaluate W(r, h_ij) or (W(r, h_i) + W(r, h_j)) / 2, both of which vanish beyond the pair
// radius kappa (h_i + h_j) / 2.
//
// How it is built (see neighbor_list.cpp for the details):
//  1. The points are counting-sorted into a uniform grid whose cell size is half the search
//     radius of the median point, kappa (1 + s) h_median / 2. The grid is dense over the bounding
//     box when that costs at most ~4 cells per point, else hashed (a few far-apart clusters, one
//     stray particle), so memory stays O(N) whatever the bounding box.
//  2. Every point p searches only its own radius kappa h_p (1 + s) and keeps the partners q
//     with h_q <= h_p (the pair radius is then <= its own radius, so none is missed).
//  3. Symmetrise: a pair found only by the larger point (h_q < h_p) is added to q's list too.
//     Ghost points (index >= n_query) search as well, so a query point next to a larger ghost
//     still gets it, but they get no list of their own.
//  4. Each list is put in ascending j, so the lists (and every gather sum over them) are the
//     same whatever the thread count and the scheduling. No comparison sort: among query points
//     the relation is symmetric, so row j is rebuilt by visiting its partners i in ascending
//     order (a transpose, striped over threads); only the few ghost entries are sorted.
// Cost: O(N) for uniform h (counting sorts, a bounded number of candidates per point), and
// output-sensitive for variable h: a point 10x larger than the median scans cells covering its
// own (large) sphere, a small point next to it does not. Memory: O(N + pairs).
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "core/vec.hpp"
#include "solver/state_visitor.hpp"

namespace bastion {

template <int D>
class NeighborList {
 public:
  /// kappa: kernel support in units of h (2 for our kernels); skin: fractional Verlet skin.
  /// Throws std::invalid_argument unless kappa > 0 and skin >= 0 (both finite).
  explicit NeighborList(double kappa = 2.0, double skin = 0.15);

  /// Build pair lists. x, h: all points (real particles first, then ghost copies); lists are
  /// made for points [0, n_query). Pair (i,j), i != j, is listed when
  ///   |x_i - x_j| < kappa * (h_i + h_j) / 2 * (1 + skin).
  /// Each list is sorted by ascending j (fixed order => bit-identical results for any thread
  /// count). OpenMP-parallel; gives the same lists for any thread count.
  /// Throws std::invalid_argument (naming the point) if x.size() != h.size(), n_query > x.size(),
  /// there are 2^32 - 1 points or more, a coordinate is not finite or an h is not finite and > 0;
  /// std::length_error if the lists would hold 2^32 or more entries.
  void build(std::span<const Vec<D>> x, std::span<const double> h, size_t n_query);

  /// True when some point moved or grew enough since build() that a pair inside
  /// kappa*(h_i+h_j)/2 could be missing: per point, |x - x_build| + kappa*max(0, h - h_build)/2
  /// >= skin * kappa * h_build / 2 ; also true if sizes changed, before the first build and
  /// when a value is NaN. O(N), parallel.
  bool needs_rebuild(std::span<const Vec<D>> x, std::span<const double> h) const;

  /// Neighbours of query point i < n_query (CSR slice), ascending.
  std::span<const uint32_t> neighbors(size_t i) const {
    return {indices_.data() + offsets_[i], indices_.data() + offsets_[i + 1]};
  }
  const std::vector<uint32_t>& offsets() const { return offsets_; }  // size n_query + 1
  const std::vector<uint32_t>& indices() const { return indices_; }
  size_t pair_count() const { return indices_.size(); }  // number of directed entries
  size_t builds() const { return builds_; }               // how many times build() ran

  double kappa() const { return kappa_; }
  double skin() const { return skin_; }
  size_t n_query() const { return offsets_.size() - 1; }

  /// Checkpoint state: the lists, the positions and h they were built from and the build count
  /// (so a restart rebuilds on the same steps as a run straight through); neighbor_list_state.cpp.
  void visit_state(StateVisitor& v);

 private:
  double kappa_;
  double skin_;
  size_t builds_ = 0;
  std::vector<uint32_t> offsets_{0};
  std::vector<uint32_t> indices_;
  std::vector<Vec<D>> x_build_;
  std::vector<double> h_build_;

  // Scratch kept between builds so that a rebuild does not reallocate (see neighbor_list.cpp).
  struct Point {
    Vec<D> x;
    double h;
  };
  /// Allocator whose resize() leaves new elements uninitialised (for write-only scratch).
  template <class T>
  struct NoInitAlloc : std::allocator<T> {
    using value_type = T;
    template <class U>
    struct rebind {
      using other = NoInitAlloc<U>;
    };
    NoInitAlloc() = default;
    template <class U>
    NoInitAlloc(const NoInitAlloc<U>&) noexcept {}
    template <class U>
    void construct(U* p) noexcept {
      ::new (static_cast<void*>(p)) U;
    }
    template <class U, class... A>
    void construct(U* p, A&&... a) {
      ::new (static_cast<void*>(p)) U(std::forward<A>(a)...);
    }
  };
  using Buf = std::vector<uint32_t, NoInitAlloc<uint32_t>>;

  std::vector<uint32_t> order_;                  // sorted position -> point index
  std::vector<Point> pts_;                       // positions and h in sorted order
  std::vector<uint64_t> key_;                    // cell (dense) or bucket (hashed) of each point
  std::vector<uint32_t> cell_start_;             // CSR over cells (dense) or buckets (hashed)
  std::vector<std::array<int64_t, D>> cell_of_;  // hashed grid: cell of each sorted point
  std::vector<Buf> thread_buf_;                  // per-thread one-sided pair runs
  std::vector<std::vector<uint64_t>> bitmap_;    // per-thread row-source marks
  std::vector<int> block_tid_;                   // which thread searched each block
  std::vector<size_t> seg_start_;                // per sorted point: its run in thread_buf_
  std::vector<uint32_t> seg_count_;
  std::vector<uint32_t> fwd_count_;              // per query point: found by its own search
  std::vector<uint32_t> rev_count_;              // per query point: added by symmetrisation
  Buf unsorted_;                                 // the lists before ordering, CSR by offsets_
};

/// Permutation that sorts points along a Morton (Z-order) curve of a grid over their bounding
/// box, for memory locality: new[k] = old[perm[k]]. Deterministic (stable for ties).
/// If the grid has more cells per axis than the code has bits (2^63, 2^31, 2^21 for D = 1, 2, 3)
/// the grid is coarsened by powers of two. Throws std::invalid_argument unless cell_size > 0 and
/// all coordinates are finite.
template <int D>
std::vector<uint32_t> morton_order(std::span<const Vec<D>> x, double cell_size);

/// The Morton grid itself, for callers that hold the points in pieces (MPI ranks: lo and extent
/// reduced over all of them first): code(x) is the Z-order code of x's cell, the key
/// morton_order sorts by. morton_grid throws std::invalid_argument unless cell_size > 0.
template <int D>
struct MortonGrid {
  static constexpr int kBits = D == 1 ? 63 : (D == 2 ? 31 : 21);
  static constexpr double kMaxCoord = static_cast<double>((uint64_t{1} << kBits) - 1);
  Vec<D> lo;   // lower corner of the points' bounding box, m
  double inv;  // 1 / cell size (coarsened by powers of two to fit kBits per axis), 1/m
  uint64_t code(const Vec<D>& x) const;
};
/// extent: the largest x[d] - lo[d] over the points and axes, m.
template <int D>
MortonGrid<D> morton_grid(const Vec<D>& lo, double extent, double cell_size);

extern template class NeighborList<1>;
extern template class NeighborList<2>;
extern template class NeighborList<3>;
extern template std::vector<uint32_t> morton_order<1>(std::span<const Vec<1>>, double);
extern template std::vector<uint32_t> morton_order<2>(std::span<const Vec<2>>, double);
extern template std::vector<uint32_t> morton_order<3>(std::span<const Vec<3>>, double);

}  // namespace bastion
