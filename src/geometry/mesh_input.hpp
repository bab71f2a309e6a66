#pragma once
// One place that turns a scenario's `mesh = { type = ... }` table into a Mesh<D>:
//   { type = "block", ... }         structured quads/hexes with grading (geometry/structured_mesh.hpp)
//   { type = "box_culvert", ... }   2D reinforced box culvert (geometry/box_culvert.hpp)
//   { type = "ogive", ... }         tangent-ogive projectile, 2D profile or 3D body (geometry/ogive.hpp)
//   { type = "gmsh", file = "part.msh", scale = 1.0 }   Gmsh .msh 4.1 ASCII (io/gmsh_reader.hpp);
//                                   file relative to the scenario's folder; scale multiplies
//                                   the coordinates (0.001 for a mesh drawn in mm)
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/params.hpp"
#include "geometry/mesh.hpp"

namespace bastion {

template <int D>
struct MeshInput {
  Mesh<D> mesh;
  std::map<std::string, double> truss_area;            // part -> truss cross-section, m^2 (per m planar)
  std::vector<std::pair<std::string, Vec<D>>> gauges;  // named points the generator defines
};

/// default_part names the elements of generators that make one part (block), unless the
/// table has `part`.
template <int D>
MeshInput<D> mesh_from_params(const Params& t, const std::string& default_part);

/// Path of `file` in table t, relative to the folder of the scenario file that set it (a --set
/// override's relative path stays relative to the current folder, where the user typed it).
std::string scenario_relative_path(const Params& t, const std::string& key);

}  // namespace bastion
