// RigidHistory checkpoint state: the start motion and peak deceleration of each track, and the
// length and row count of each rigid_<name>.csv, which a restart cuts back to and continues.
#include <filesystem>
#include <stdexcept>

#include "io/rigid_history.hpp"

namespace bastion {

template <int D>
void RigidHistory<D>::visit_state(StateVisitor& v) {
  v.section("rigid history");
  size_t n = tracks_.size();
  v.value("tracks", n);
  if (v.loading() && n != tracks_.size()) throw std::runtime_error("checkpoint: another set of rigid bodies");
  std::vector<long> bytes;
  std::vector<size_t> rows;
  for (const auto& c : csv_) {
    bytes.push_back(c.bytes());
    rows.push_back(c.rows());
  }
  for (size_t k = 0; k < n; ++k) {
    const std::string q = "track" + std::to_string(k) + ".";
    v.value(q + "x0", tracks_[k].x0); v.value(q + "v0", tracks_[k].v0);
    v.value(q + "peak_decel", tracks_[k].peak_decel); v.value(q + "peak_time", tracks_[k].peak_time);
  }
  v.value("started", started_);
  v.array("bytes", bytes);
  v.array("rows", rows);
  if (!v.loading()) return;
  if (bytes.size() != n || rows.size() != n) throw std::runtime_error("checkpoint: rigid history files");
  for (size_t k = 0; k < n; ++k) {  // all checked before any is cut
    std::error_code ec;
    const auto len = std::filesystem::file_size(paths_[k], ec);
    if (ec || static_cast<long>(len) < bytes[k])
      throw std::runtime_error("cannot continue '" + paths_[k] + "': missing or shorter than the checkpoint recorded");
  }
  csv_.clear();
  for (size_t k = 0; k < n; ++k) csv_.emplace_back(paths_[k], columns_[k], bytes[k], rows[k]);
}

template void RigidHistory<1>::visit_state(StateVisitor&);
template void RigidHistory<2>::visit_state(StateVisitor&);
template void RigidHistory<3>::visit_state(StateVisitor&);

}  // namespace bastion
