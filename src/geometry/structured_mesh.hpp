#pragma once
// Structured (tensor-product) meshes of a block: quads in 2D, hexes in 3D, with grading per
// axis so that elements are small near a point of interest (a charge, a structure) and grow
// away from it, as the culvert model of seed 000 section 3 does ("dense near the charge and
// the culvert, coarser away").
//
// Grading of one axis [lo, hi] (AxisGrading), one of:
//   uniform    `cells = n` or `size = h` (n = round(L / h), at least 1)
//   geometric  `cells = n, ratio = r`: h_{k+1} = r h_k from lo to hi (r < 1: dense at hi);
//              h_0 = L (r - 1) / (r^n - 1)
//   focus      `focus = xf, min_size = h0, max_size = h1, growth = g`: the size field
//              h(x) = min(h1, h0 + (g - 1) |x - xf|), which is what a chain of elements growing
//              by g from h0 at xf gives (element k at distance h0 (g^k - 1) / (g - 1) has size
//              h0 g^k); nodes are placed at equal steps of s(x) = int dx / h(x), so neighbour
//              ratios stay within g (up to rounding of the element count)
//   explicit   `coordinates = [x0, x1, ..., xn]`: the mesh lines themselves (strictly
//              increasing, x0 = lo, xn = hi), e.g. from a generator that grades its own way
// plus `through = [x1, x2, ...]`: coordinates that must be mesh lines (interfaces, bar
// positions, gauges). Each interval between them is meshed with the same size field.
//
// Scenario table (a part's `mesh = { type = "block", ... }`):
//   min = [x, y(, z)], max = [...]           the block, m
//   size = h | cells = [nx, ny(, nz)]         uniform on every axis, or
//   focus = [x, y(, z)], min_size, max_size, growth   focus grading on every axis, or
//   x = { <axis grading keys> }, y = {...}, z = {...}   per axis (cells, size, ratio, focus,
//                                                        min_size, max_size, growth, through)
//   part = "name"                            part name of the elements (default: the caller's)
//   hole = { min = [...], max = [...] }      remove the elements whose centre lies inside this
//                                            box (where an SPH body sits); its faces become the
//                                            face and node set "hole" (geometry/mesh_tools.hpp)
// Node sets and face sets "xmin", "xmax", "ymin", "ymax" (and "zmin", "zmax" in 3D): the
// nodes on each face of the block and its boundary faces (outward, see mesh_tools.hpp);
// node set "all".
#include <array>
#include <string>
#include <vector>

#include "core/params.hpp"
#include "geometry/mesh.hpp"

namespace bastion {

struct AxisGrading {
  enum class Kind { Uniform, Geometric, Focus, Explicit };
  Kind kind = Kind::Uniform;
  int cells = 0;         // uniform/geometric: element count (uniform: 0 = from size)
  double size = 0.0;     // uniform: target element size, m
  double ratio = 1.0;    // geometric: h_{k+1} / h_k
  double focus = 0.0;    // focus: coordinate of the smallest elements, m
  double min_size = 0.0, max_size = 0.0;  // focus: m
  double growth = 1.2;   // focus: largest neighbour size ratio (> 1)
  std::vector<double> through;  // coordinates that must be mesh lines (uniform and focus)
  std::vector<double> coordinates;  // explicit: the mesh lines, m

  static AxisGrading uniform_cells(int n) { AxisGrading g; g.cells = n; return g; }
  static AxisGrading uniform_size(double h) { AxisGrading g; g.size = h; return g; }
  static AxisGrading geometric(int n, double r) {
    AxisGrading g; g.kind = Kind::Geometric; g.cells = n; g.ratio = r; return g;
  }
  static AxisGrading focused(double xf, double h0, double h1, double growth) {
    AxisGrading g; g.kind = Kind::Focus; g.focus = xf; g.min_size = h0; g.max_size = h1; g.growth = growth;
    return g;
  }
};

/// Node coordinates along [lo, hi] (sorted, first lo, last hi). Throws std::invalid_argument
/// on inconsistent input (builders turn it into an InputError with the key).
std::vector<double> axis_coordinates(double lo, double hi, const AxisGrading& g);

template <int D>
struct BlockSpec {
  std::array<double, D> lo{}, hi{};
  std::array<AxisGrading, D> axes{};
  std::string part = "block";
  bool has_hole = false;               // remove the elements with their centre in [hole_lo, hole_hi]
  std::array<double, D> hole_lo{}, hole_hi{};
};

/// Mesh of the block from node coordinates per axis (each sorted, at least two).
template <int D>
Mesh<D> structured_mesh(const std::array<std::vector<double>, D>& coords, const std::string& part);

template <int D>
Mesh<D> structured_mesh(const BlockSpec<D>& spec);

/// Read a `{ type = "block", ... }` table (keys above). default_part names the elements when
/// the table has no `part` key.
template <int D>
Mesh<D> structured_mesh_from_params(const Params& t, const std::string& default_part);

/// Read one axis's grading table (keys cells, size, ratio, focus, min_size, max_size, growth,
/// through) for the interval [lo, hi].
AxisGrading read_axis_grading(const Params& t, double lo, double hi);

}  // namespace bastion
