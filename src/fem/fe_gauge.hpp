#pragma once
// Gauges on FE material: a node (moves with it), an element (its integration point), or a
// point of a part (interpolated with the element's shape functions), either attached to the
// material (follow = true: the material point there at the start) or fixed in space
// (follow = false: whatever material is at the point now).
// Scenario ([[gauges]] with a `part`; without one a gauge is an SPH point, solver/gauges.hpp):
//   [[gauges]]
//   name = "mid"
//   part = "column"
//   node_near = [x, y(, z)]      the part's node nearest the point (initial position), or
//   element_near = [x, y(, z)]   the part's element whose centre is nearest, or
//   node_set = "gauge_1"         the first node of a node set (e.g. the box culvert's gauges), or
//   position = [x, y(, z)]       a point inside the part (quads and hexes), with
//   follow = true                (default) attached to the material, or false: fixed in space
// A point outside the part (node_near / element_near farther than the nearest element's size,
// a position in no element) is an input error.
// CSV columns (gauge_<name>.csv, after time):
//   node:    x, y(, z) (m), displacement_x.. (m), velocity_x.. (m/s), acceleration_x.. (m/s2),
//            stress_xx.._zx (Pa: the mean over the part's live quads / hexes at the node)
//   element: stress_xx, _yy, _zz, _xy, _yz, _zx (Pa, sigma = s - p I, global frame; trusses
//            sigma_axial n n), pressure (Pa),
//            density (kg/m3), plastic_strain (-), damage (-), status (PointStatus bits),
//            velocity_x.. (m/s), displacement_x.. (m) of the element centre (mean of its nodes)
//   point:   x, y(, z) (m, where the gauge is now), displacement_x.. (m), velocity_x.. (m/s),
//            stress_xx.._zx (Pa), pressure (Pa), density (kg/m3), plastic_strain, damage (-),
//            covered (1 while the point lies in the part)
#include <array>
#include <string>
#include <vector>

#include "analysis/gauge_measures.hpp"
#include "fem/fe_body.hpp"

namespace bastion {

/// Natural coordinates of x in a quad (D = 2) or hex (D = 3) with corner positions xs (VTK
/// order); false if the Newton iteration fails. Inside means every |xi| <= 1.
template <int D>
bool natural_coordinates(const std::vector<Vec<D>>& xs, const Vec<D>& x, std::array<double, 3>& xi);
/// Bilinear / trilinear shape functions at xi (4 or 8 values).
template <int D>
std::vector<double> shape_functions(const std::array<double, 3>& xi);

template <int D>
class FeGauge {
 public:
  enum class Kind { Node, Element, Point };
  /// part: the part whose elements give a node gauge its stress (-1: none).
  FeGauge(std::string name, Kind kind, size_t index, std::string where, int part = -1)
      : name_(std::move(name)), kind_(kind), index_(index), where_(std::move(where)), part_(part) {}
  /// A Point gauge in element `global` at natural coordinates xi (found by locate_point).
  FeGauge(std::string name, size_t global, std::array<double, 3> xi, Vec<D> x, int part, bool follow, std::string where)
      : name_(std::move(name)), kind_(Kind::Point), index_(global), where_(std::move(where)), xi_(xi), x_(x),
        part_(part), follow_(follow) {}
  const std::string& name() const { return name_; }
  Kind kind() const { return kind_; }
  bool follows() const { return kind_ != Kind::Point || follow_; }
  /// Node index, or global element index (Point: the element it is in now).
  size_t index() const { return index_; }
  /// Where the gauge starts (m): its node's, its element centre's (mean of its nodes) or its
  /// point's initial position.
  Vec<D> start_position(const FeBody<D>& body) const;
  /// "node 12 of part column at [..]" for the CSV title.
  const std::string& where() const { return where_; }
  std::vector<std::string> columns() const;
  std::string units() const;
  /// The CSV row (columns()); a fixed Point gauge moves to the element holding it now.
  std::vector<double> sample(const FeBody<D>& body) const;
  /// The same state as a measurement sample (analysis/gauge_measures.hpp).
  GaugeSample measure(const FeBody<D>& body, double time) const;

 private:
  /// Point gauges: find the element of part_ holding x_ now (current positions).
  bool relocate(const FeBody<D>& body) const;
  /// Node gauges: the mean stress of the part's live quads / hexes at the node, Pa.
  std::array<double, 6> node_stress(const FeBody<D>& body) const;
  std::string name_;
  Kind kind_;
  // A fixed point gauge moves to the element holding its point when sampled (mutable: a
  // sample reads the body, it only updates where the gauge looks next).
  mutable size_t index_;
  std::string where_;
  mutable std::array<double, 3> xi_{};
  Vec<D> x_{};
  int part_ = -1;
  bool follow_ = true;
  mutable bool covered_ = true;
  mutable std::vector<std::pair<size_t, size_t>> adjacent_;  // node gauges: (block, element) at the node
  mutable bool adjacent_done_ = false;
};

/// The element of part `part` holding x at the initial (current = false) or current node
/// positions: (global element index, natural coordinates); index = size_t(-1) if none.
template <int D>
std::pair<size_t, std::array<double, 3>> locate_point(const FeBody<D>& body, int part, const Vec<D>& x, bool current,
                                                      size_t hint = static_cast<size_t>(-1));

}  // namespace bastion
