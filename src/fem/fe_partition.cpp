// FeBody in a distributed run (issue 15): the split of the elements among the ranks, the
// exchange of their corner forces and erosions, stops agreed on by all ranks, and the
// gathered view for output. Why nodes are not split: see fe_body.hpp; what it costs: docs/scaling.md.
#include <algorithm>
#include <cstring>
#include <limits>

#include "core/error.hpp"
#include "fem/fe_body.hpp"

namespace bastion {

namespace {

template <class T>
void put(std::vector<uint8_t>& out, const T* p, size_t n) {
  const size_t at = out.size();
  out.resize(at + n * sizeof(T));
  if (n) std::memcpy(out.data() + at, p, n * sizeof(T));
}

template <class T>
const uint8_t* take(const uint8_t* in, T* p, size_t n) {
  if (n) std::memcpy(p, in, n * sizeof(T));
  return in + n * sizeof(T);
}

/// f(array, values per element) for every per-element array of a block that output reads
/// (the material state, L, volume, length, bulk viscosity, stored hourglass forces, axial force).
template <class F>
void for_each_element_array(FeBlock& blk, F&& f) {
  auto one = [&](auto& v) { f(v, blk.size() ? v.size() / blk.size() : 0); };
  blk.pt.for_each_array(one);
  one(blk.L); one(blk.vol); one(blk.length); one(blk.q); one(blk.hg); one(blk.axial);
}

/// Rank q's stretch of n elements among R ranks.
std::pair<size_t, size_t> stretch(size_t n, int q, int R) {
  return {n * static_cast<size_t>(q) / static_cast<size_t>(R), n * static_cast<size_t>(q + 1) / static_cast<size_t>(R)};
}

}  // namespace

template <int D>
void FeBody<D>::set_comm(const Comm& comm) {
  comm_ = &comm;
  own_.clear();
  if (!comm.distributed()) return;
  for (const auto& b : blocks) own_.push_back(stretch(b.size(), comm.rank(), comm.size()));
}

template <int D>
void FeBody<D>::share_element_forces() {
  if (!distributed()) return;
  // Rank order, block by block: the corner forces of this rank's stretch, then its hourglass power.
  std::vector<uint8_t> mine;
  for (size_t bi = 0; bi < blocks.size(); ++bi) {
    const FeBlock& b = blocks[bi];
    const size_t lo = own_begin(bi), hi = own_end(bi), npe = b.nodes_per();
    put(mine, slot_force_.data() + b.slot_offset + lo * npe, (hi - lo) * npe);
    put(mine, hg_power_[bi].data() + lo, hi - lo);
  }
  const auto all = comm_->allgather(mine);
  for (int q = 0; q < comm_->size(); ++q) {
    if (q == comm_->rank()) continue;
    const uint8_t* in = all[q].data();
    for (size_t bi = 0; bi < blocks.size(); ++bi) {
      const FeBlock& b = blocks[bi];
      const auto [lo, hi] = stretch(b.size(), q, comm_->size());
      const size_t npe = b.nodes_per();
      in = take(in, slot_force_.data() + b.slot_offset + lo * npe, (hi - lo) * npe);
      in = take(in, hg_power_[bi].data() + lo, hi - lo);
    }
  }
}

template <int D>
void FeBody<D>::share_erosions(std::vector<std::pair<size_t, size_t>>& newly) {
  if (!distributed() || !comm_->any(!newly.empty())) return;
  std::vector<uint8_t> mine;
  for (const auto& [bi, e] : newly) {
    const uint64_t w[2] = {bi, e};
    put(mine, w, 2);
  }
  const auto all = comm_->allgather(mine);
  newly.clear();
  for (int q = 0; q < comm_->size(); ++q) {  // rank order is element order within each block
    const uint8_t* in = all[q].data();
    for (size_t k = 0; k < all[q].size() / 16; ++k) {
      uint64_t w[2];
      in = take(in, w, 2);
      newly.emplace_back(w[0], w[1]);
    }
  }
  std::sort(newly.begin(), newly.end());
  for (const auto& [bi, e] : newly) {  // the other ranks' elements on this rank's copy
    FeBlock& b = blocks[bi];
    if (e >= own_begin(bi) && e < own_end(bi)) continue;
    b.pt.status[e] |= kEroded;
    b.pt.s[e] = Sym3{};
    b.pt.p[e] = 0.0;
    b.q[e] = 0.0;
    if (b.type == ElementType::Truss2) b.axial[e] = 0.0;
  }
}

template <int D>
void FeBody<D>::agree_on_bad(const BadPoints& bad, const std::function<void()>& raise) const {
  if (!distributed()) {
    if (!bad.empty()) raise();
    return;
  }
  if (!comm_->any(!bad.empty())) return;
  // Each rank with bad elements words its stop; all raise the words of the rank whose worst
  // element is worst (the lowest such rank on a tie), so every rank's listing names it.
  std::string words;
  double severity = -std::numeric_limits<double>::infinity(), time = 0.0;
  if (!bad.empty()) {
    severity = bad.worst().front().severity;
    try {
      raise();
    } catch (const NumericalError& e) {
      words = e.what();
      time = e.time();
    }
  }
  const Comm::MinLoc w = comm_->min_loc(-severity);
  std::vector<uint8_t> bytes(words.begin(), words.end());
  put(bytes, &time, 1);
  comm_->broadcast(bytes, w.rank);
  double t = 0.0;
  std::memcpy(&t, bytes.data() + bytes.size() - sizeof t, sizeof t);
  throw NumericalError(NumericalError::Verbatim{}, std::string(bytes.begin(), bytes.end() - sizeof t), t);
}

template <int D>
FeBody<D>::AllElements::AllElements(FeBody& b, int root) : b_(b) {
  if (!b.distributed()) return;
  // Every element array, each rank's stretch to the root (whose copies of the other ranks'
  // elements are never read by its own updates, so they are simply overwritten).
  const Comm& comm = *b.comm_;
  std::vector<uint8_t> mine;
  for (size_t bi = 0; bi < b.blocks.size(); ++bi) {
    const size_t lo = b.own_begin(bi), hi = b.own_end(bi);
    for_each_element_array(b.blocks[bi], [&](auto& v, size_t w) { put(mine, v.data() + lo * w, (hi - lo) * w); });
  }
  const auto all = comm.allgather(mine);  // every rank's stretch, on every rank (gather: root only)
  if (comm.rank() == root) {
    for (int q = 0; q < comm.size(); ++q) {
      if (q == root) continue;
      const uint8_t* in = all[q].data();
      for (auto& blk : b.blocks) {
        const auto range = stretch(blk.size(), q, comm.size());
        const size_t lo = range.first, hi = range.second;  // (clang 14: no lambda capture of a binding)
        for_each_element_array(blk, [&](auto& v, size_t w) { in = take(in, v.data() + lo * w, (hi - lo) * w); });
      }
    }
    b.all_view_ = true;
    on_ = true;
  }
}

template <int D>
FeBody<D>::AllElements::~AllElements() {
  if (on_) b_.all_view_ = false;
}

#define BASTION_FE_PARTITION(D)                                                                  \
  template void FeBody<D>::set_comm(const Comm&);                                               \
  template void FeBody<D>::share_element_forces();                                              \
  template void FeBody<D>::share_erosions(std::vector<std::pair<size_t, size_t>>&);             \
  template void FeBody<D>::agree_on_bad(const BadPoints&, const std::function<void()>&) const;  \
  template class FeBody<D>::AllElements;
BASTION_FE_PARTITION(1)
BASTION_FE_PARTITION(2)
BASTION_FE_PARTITION(3)
#undef BASTION_FE_PARTITION

}  // namespace bastion
