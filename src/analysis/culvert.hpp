#pragma once
// Box-culvert response measurements (seed 000 sec. 4.3-4.4, Figs. 7-9), from plain samples of
// the culvert's nodes and elements so that they are tested on synthetic data:
//  * members: each concrete element belongs, by its initial centre, to the near side wall, the
//    far side wall, the top slab, the bottom slab, or a corner (where a wall and a slab
//    overlap: the seed's damage is worst there);
//  * damaged area per member: the area (m^2 per metre of culvert, planar 2D) of its elements
//    with damage above 0.5 and above 0.9;
//  * near-wall displacement: over the run, the largest horizontal displacement of any node of
//    the near side wall (signed, towards the opening positive when the charge is on the x-min
//    side), where (the node's initial height) and when; its value at the end of the run
//    (the permanent part, once the wall has stopped moving); and the same for the wall's
//    deflection, u_x less the mean u_x of its two ends (the rigid-body part removed);
//  * peak horizontal stress: the most compressive sigma_xx of any culvert element, with time
//    and place.
#include <array>
#include <string>
#include <vector>

#include "core/vec.hpp"

namespace bastion {

/// The culvert's concrete outline: clear opening [x_lo, x_hi] x [y_lo, y_hi], wall and slab
/// thicknesses, and which wall faces the charge (-1: the wall at x min, +1: at x max).
struct CulvertOutline {
  double x_lo = -2.2, x_hi = 2.2, y_lo = -2.2, y_hi = 2.2;  // m
  double wall = 0.5, slab = 0.5;                             // m
  int near_side = -1;
};

enum class CulvertMember { kNearWall = 0, kFarWall, kTopSlab, kBottomSlab, kCorner, kOutside };
inline constexpr int kCulvertMembers = 5;
const char* culvert_member_name(CulvertMember m);

CulvertMember culvert_member(const CulvertOutline& o, const Vec<2>& centre);

struct ElementSample {
  Vec<2> centre0;      // initial centre, m
  double area = 0.0;   // m^2
  double damage = 0.0; // 0-1
};

struct DamagedAreas {
  std::array<double, kCulvertMembers> area{}, above_half{}, above_09{};  // m^2 per member
};
DamagedAreas damaged_areas(const CulvertOutline& o, const std::vector<ElementSample>& elements);

/// Near-wall horizontal displacement over a run: call sample() at each history time with the
/// near wall's nodes (initial positions, displacements; the same nodes in the same order).
class WallDisplacement {
 public:
  explicit WallDisplacement(int near_side) : sign_(near_side < 0 ? 1.0 : -1.0) {}
  void sample(double time, const std::vector<Vec<2>>& x0, const std::vector<Vec<2>>& u);
  struct Peak {
    double value = 0.0;   // m, towards the opening positive
    double time = 0.0;    // s
    double height = 0.0;  // initial y of the node, m
    double final = 0.0;   // m, the same node at the last sample: the permanent part
  };
  const Peak& displacement() const { return disp_; }
  const Peak& deflection() const { return defl_; }
  /// The peaks and their nodes as plain values (a checkpoint), and back.
  std::vector<double> pack() const;
  void unpack(const std::vector<double>& v);

 private:
  double sign_;
  size_t disp_node_ = 0, defl_node_ = 0;
  Peak disp_, defl_;
};

/// Most compressive sigma_xx over a run: sample() with element centres and sigma_xx (Pa).
class PeakStress {
 public:
  void sample(double time, const std::vector<Vec<2>>& centres, const std::vector<double>& sxx);
  double value = 0.0;  // Pa (negative: compression)
  double time = 0.0;   // s
  Vec<2> where{};      // m
};

}  // namespace bastion
