#include "analysis/culvert.hpp"

#include <cmath>

namespace bastion {

const char* culvert_member_name(CulvertMember m) {
  switch (m) {
    case CulvertMember::kNearWall: return "near_wall";
    case CulvertMember::kFarWall: return "far_wall";
    case CulvertMember::kTopSlab: return "top_slab";
    case CulvertMember::kBottomSlab: return "bottom_slab";
    case CulvertMember::kCorner: return "corners";
    default: return "outside";
  }
}

CulvertMember culvert_member(const CulvertOutline& o, const Vec<2>& c) {
  const double x = c[0], y = c[1];
  if (x < o.x_lo - o.wall || x > o.x_hi + o.wall || y < o.y_lo - o.slab || y > o.y_hi + o.slab)
    return CulvertMember::kOutside;
  const bool in_x = x > o.x_lo && x < o.x_hi, in_y = y > o.y_lo && y < o.y_hi;
  if (in_x && in_y) return CulvertMember::kOutside;  // the opening
  if (!in_x && !in_y) return CulvertMember::kCorner;
  if (in_x) return y > o.y_hi ? CulvertMember::kTopSlab : CulvertMember::kBottomSlab;
  const bool xmin_wall = x < o.x_lo;
  return xmin_wall == (o.near_side < 0) ? CulvertMember::kNearWall : CulvertMember::kFarWall;
}

DamagedAreas damaged_areas(const CulvertOutline& o, const std::vector<ElementSample>& elements) {
  DamagedAreas d;
  for (const auto& e : elements) {
    const auto m = culvert_member(o, e.centre0);
    if (m == CulvertMember::kOutside) continue;
    const int k = static_cast<int>(m);
    d.area[k] += e.area;
    if (e.damage > 0.5) d.above_half[k] += e.area;
    if (e.damage > 0.9) d.above_09[k] += e.area;
  }
  return d;
}

void WallDisplacement::sample(double time, const std::vector<Vec<2>>& x0, const std::vector<Vec<2>>& u) {
  if (x0.empty()) return;
  // Wall ends: the lowest and highest nodes; their mean u_x is the wall's rigid translation.
  size_t lo = 0, hi = 0;
  for (size_t k = 1; k < x0.size(); ++k) {
    if (x0[k][1] < x0[lo][1]) lo = k;
    if (x0[k][1] > x0[hi][1]) hi = k;
  }
  const double rigid = 0.5 * (u[lo][0] + u[hi][0]);
  for (size_t k = 0; k < x0.size(); ++k) {
    const double d = sign_ * u[k][0], f = sign_ * (u[k][0] - rigid);
    if (std::abs(d) > std::abs(disp_.value)) disp_ = {d, time, x0[k][1], d}, disp_node_ = k;
    if (std::abs(f) > std::abs(defl_.value)) defl_ = {f, time, x0[k][1], f}, defl_node_ = k;
  }
  disp_.final = sign_ * u[disp_node_][0];
  defl_.final = sign_ * (u[defl_node_][0] - rigid);
}

std::vector<double> WallDisplacement::pack() const {
  return {disp_.value, disp_.time, disp_.height, disp_.final, defl_.value, defl_.time, defl_.height, defl_.final,
          static_cast<double>(disp_node_), static_cast<double>(defl_node_)};
}

void WallDisplacement::unpack(const std::vector<double>& v) {
  if (v.size() != 10) return;
  disp_ = {v[0], v[1], v[2], v[3]};
  defl_ = {v[4], v[5], v[6], v[7]};
  disp_node_ = static_cast<size_t>(v[8]);
  defl_node_ = static_cast<size_t>(v[9]);
}

void PeakStress::sample(double t, const std::vector<Vec<2>>& centres, const std::vector<double>& sxx) {
  for (size_t k = 0; k < sxx.size(); ++k)
    if (sxx[k] < value) value = sxx[k], time = t, where = centres[k];
}

}  // namespace bastion
