#pragma once
// Single-cell reinforced-concrete box culvert in 2D plane strain (seed 000, section 3, and
// the seed cases' geometry choices, docs/validation.md): a square ring of 4-node quads around the clear opening,
// with two layers of rebar (inner and outer face of every wall and slab) as 2-node trusses
// that share nodes with the concrete ("the bars and the concrete elements are co-noded",
// seed 000 section 2.4).
//
// Mesh lines pass through every outer and inner face, both bar layers, the centreline of each
// wall and slab, and the centre of the opening; each interval between them is cut into
// round(length / element_size) (at least 1) equal elements. The bar axis lies at
// cover + bar_diameter / 2 from its face (cover = clear cover to the bar surface). In 2D the
// bar spacing only sets the truss cross-section: the bar area per metre of culvert length,
// rebar_area = (pi d^2 / 4) / spacing (m^2 per m), the truss area of a plane-strain slice.
//
// Scenario table (a part's `mesh = { type = "box_culvert", ... }`), defaults = seed 000 with
// the choices of docs/reference-data.md:
//   span = 4.4, height = 4.4          clear opening, m
//   wall = 0.5, slab = 0.5            side-wall and top/bottom-slab thickness, m (our choice)
//   center = [0.0, 0.0]               centre of the clear opening, m
//   element_size = 0.1                target concrete element size, m
//   rebar = true                      two bar layers
//   cover = 0.05, bar_diameter = 0.02, bar_spacing = 0.2   m (cover: seed; bars: our choice)
//   near_side = "xmin"                the wall that faces the charge ("xmin" or "xmax"): gauges 1-3
//   concrete_part = "culvert", rebar_part = "rebar"
//
//   soil = { min = [x, y], max = [x, y], ... }   the soil around it on the same nodes (below)
//
// The soil (seed 000: the culvert and the soil around it are FE, the interface fully bonded):
// the culvert's mesh lines run on through a soil block [min, max] (the ground at max y), so
// soil and concrete share the nodes of the culvert's outer faces. Outside the culvert the lines
// are graded: element size element_size (the culvert's) within the culvert's and the hole's
// extent on each axis, growing by `growth` per element away from them up to max_element_size.
//   element_size = (the culvert's)   m
//   growth = 1.1, max_element_size = 1.0 (m)
//   hole = { min = [x, y], max = [x, y] }   no soil there (the SPH region around the charge);
//                                           its edges are mesh lines; face/node set "hole"
//   part = "soil"                           name of the soil element group
// Soil sets: xmin, xmax, ymin, ymax (the block's faces, outward from the soil), hole.
//
// Sets (node sets and face sets, faces outward from the concrete, see mesh_tools.hpp):
//   outer, outer_xmin, outer_xmax, outer_ymin, outer_ymax   faces against the soil
//   inner, inner_xmin, inner_xmax, inner_ymin, inner_ymax   faces of the opening
//   node sets rebar_inner, rebar_outer, rebar (both), all, gauge_1 .. gauge_7
//
// Gauges 1-7 (our choice of exact places, docs/reference-data.md): 1, 2, 3 on the centreline of the near
// wall at the soffit level of the top slab (top corner), at mid-height, and at the top level of
// the bottom slab (bottom corner); 4 top slab centreline at mid-span; 5 top slab centreline over
// the far wall; 6 bottom slab centreline at mid-span; 7 bottom slab centreline under the far
// wall. Each lies on a mesh node.
#include <string>
#include <utility>
#include <vector>

#include "core/params.hpp"
#include "core/vec.hpp"
#include "geometry/mesh.hpp"

namespace bastion {

struct BoxCulvertSpec {
  double span = 4.4;          // clear width, m
  double height = 4.4;        // clear height, m
  double wall = 0.5;          // side-wall thickness, m (our choice)
  double slab = 0.5;          // top/bottom slab thickness, m (our choice)
  Vec<2> center{};            // centre of the opening, m
  double element_size = 0.1;  // m
  bool rebar = true;
  double cover = 0.05;        // clear cover, m (seed 000)
  double bar_diameter = 0.02; // m (our choice)
  double bar_spacing = 0.2;   // m (our choice)
  int near_side = -1;         // -1: wall at x min faces the charge; +1: x max
  std::string concrete_part = "culvert";
  std::string rebar_part = "rebar";
  // The surrounding soil (header): none unless has_soil.
  bool has_soil = false;
  Vec<2> soil_lo{}, soil_hi{};  // m
  double soil_element_size = 0.0;  // m, 0: element_size
  double soil_growth = 1.1;
  double soil_max_element_size = 1.0;  // m
  bool has_hole = false;
  Vec<2> hole_lo{}, hole_hi{};  // m
  std::string soil_part = "soil";
};

struct BoxCulvert {
  Mesh<2> mesh;
  double rebar_area = 0.0;  // truss cross-section: bar area per metre of culvert, m^2 (per m)
  std::vector<std::pair<std::string, Vec<2>>> gauges;  // "1" .. "7"
  std::vector<int> gauge_nodes;                        // the node at each gauge
  /// Offsets of the bar axes from their faces, m (cover + d / 2).
  double bar_offset = 0.0;
};

/// Throws std::invalid_argument when the bars do not fit (cover + d > thickness / 2).
BoxCulvert box_culvert(const BoxCulvertSpec& spec);

/// Read a `{ type = "box_culvert", ... }` table (keys above) into a spec (no mesh built).
BoxCulvertSpec box_culvert_spec_from_params(const Params& t);

/// Read a `{ type = "box_culvert", ... }` table and build the mesh.
BoxCulvert box_culvert_from_params(const Params& t);

}  // namespace bastion
