#include "geometry/mesh_input.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "geometry/box_culvert.hpp"
#include "geometry/mesh_tools.hpp"
#include "geometry/ogive.hpp"
#include "geometry/structured_mesh.hpp"
#include "io/gmsh_reader.hpp"

namespace bastion {

std::string scenario_relative_path(const Params& t, const std::string& key) {
  const std::filesystem::path p(t.string(key));
  // A path from the scenario file is the file's; one from --set is the shell's, as typed.
  if (p.is_absolute() || t.loc(key).command_line) return p.string();
  const std::filesystem::path scen(t.loc(key).file);
  return (scen.parent_path() / p).lexically_normal().string();
}

template <int D>
MeshInput<D> mesh_from_params(const Params& t, const std::string& default_part) {
  MeshInput<D> in;
  const std::string type = t.choice("type", {"block", "box_culvert", "gmsh", "ogive"});
  if (type == "block") {
    in.mesh = structured_mesh_from_params<D>(t, default_part);
  } else if (type == "box_culvert") {
    if constexpr (D != 2) {
      t.fail("type", "the box culvert generator is 2D (plane strain): expected dimension = 2");
    } else {
      BoxCulvert bc = box_culvert_from_params(t);
      in.mesh = std::move(bc.mesh);
      if (bc.rebar_area > 0.0) in.truss_area[t.string("rebar_part", "rebar")] = bc.rebar_area;
      in.gauges = std::move(bc.gauges);
    }
  } else if (type == "ogive") {
    if constexpr (D == 1) {
      t.fail("type", "an ogive mesh needs dimension 2 or 3");
    } else {
      const OgiveSpec g = ogive_spec_from_params<D>(t, default_part);
      try {
        in.mesh = ogive_mesh<D>(g);
      } catch (const std::invalid_argument& e) {
        t.fail("type", e.what());
      }
    }
  } else {
    if constexpr (D == 1) {
      t.fail("type", "Gmsh meshes need dimension 2 or 3");
    } else {
      const std::string path = scenario_relative_path(t, "file");
      // A missing file is the scenario's mistake: name its line and key, and where we looked.
      if (std::ifstream probe(path, std::ios::binary); !probe)
        t.fail("file", fmt::format("cannot open the Gmsh mesh file \"{}\" (looked for {}, relative to the scenario's folder)",
                                   t.string("file"), std::filesystem::absolute(path).lexically_normal().string()));
      in.mesh = read_gmsh<D>(path);
      const double s = t.positive("scale", 1.0);
      if (s != 1.0)
        for (auto& x : in.mesh.nodes) x *= s;
    }
  }
  return in;
}

template MeshInput<1> mesh_from_params<1>(const Params&, const std::string&);
template MeshInput<2> mesh_from_params<2>(const Params&, const std::string&);
template MeshInput<3> mesh_from_params<3>(const Params&, const std::string&);

}  // namespace bastion
