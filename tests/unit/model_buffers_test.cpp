// [[buffers]] (model/buffers.hpp) and the block mesh with a hole it stands on
// (geometry/structured_mesh.hpp, remove_elements in geometry/mesh_tools.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "boundary/transmitting.hpp"
#include "coupling/tied_interface.hpp"
#include "geometry/mesh_tools.hpp"
#include "geometry/structured_mesh.hpp"
#include "io/toml_params.hpp"
#include "model/build.hpp"

using namespace bastion;

TEST(BlockHole, FacesAroundTheHoleAreOutwardFromTheKeptElements) {
  // 4 x 4 unit cells with the middle 2 x 2 removed: 12 quads, the hole bounded by 8 edges.
  BlockSpec<2> spec;
  spec.lo = {0.0, 0.0};
  spec.hi = {4.0, 4.0};
  spec.axes = {AxisGrading::uniform_cells(4), AxisGrading::uniform_cells(4)};
  spec.has_hole = true;
  spec.hole_lo = {1.0, 1.0};
  spec.hole_hi = {3.0, 3.0};
  const Mesh<2> m = structured_mesh<2>(spec);
  EXPECT_EQ(count_elements<2>(m, ElementType::Quad4), 12u);
  EXPECT_EQ(m.nodes.size(), 25u - 1u);  // the centre node is used by no element any more
  const auto& hole = m.face_sets.at("hole");
  ASSERT_EQ(hole.size(), 8u);
  double length = 0.0;
  for (const auto& f : hole) {
    const Vec<2> n = face_area_normal<2>(m.nodes, f);
    const Vec<2> mid = 0.5 * (m.nodes[f[0]] + m.nodes[f[1]]);
    length += norm(n);
    EXPECT_GT(dot(n, Vec<2>{2.0, 2.0} - mid), 0.0);  // points into the hole
  }
  EXPECT_NEAR(length, 8.0, 1e-12);
  EXPECT_EQ(m.face_sets.at("xmin").size(), 4u);  // the outer faces are all kept
}

TEST(BlockHole, HoleOnTheBoundaryRemovesThoseOuterFaces) {
  BlockSpec<3> spec;
  spec.lo = {0.0, 0.0, 0.0};
  spec.hi = {3.0, 3.0, 3.0};
  spec.axes = {AxisGrading::uniform_cells(3), AxisGrading::uniform_cells(3), AxisGrading::uniform_cells(3)};
  spec.has_hole = true;
  spec.hole_lo = {0.0, 0.0, 2.0};  // a corner column of 1 x 1 x 1 ... reaching the top
  spec.hole_hi = {1.0, 1.0, 3.0};
  const Mesh<3> m = structured_mesh<3>(spec);
  EXPECT_EQ(count_elements<3>(m, ElementType::Hex8), 26u);
  EXPECT_EQ(m.face_sets.at("zmax").size(), 8u);  // 9 top faces less the removed one
  EXPECT_EQ(m.face_sets.at("xmin").size(), 8u);
  EXPECT_EQ(m.face_sets.at("hole").size(), 3u);  // its bottom and two inner sides
  for (const auto& f : m.face_sets.at("hole"))
    for (int n : f) EXPECT_LT(n, static_cast<int>(m.nodes.size()));
}

namespace {
const char* kScenario = R"(
[run]
dimension = 2
end_time = 1.0e-4
[materials.soil]
density = 1800.0
eos = { type = "linear", bulk_modulus = 1.0e9 }
strength = { type = "elastic", shear_modulus = 6.0e8 }
[[bodies]]
name = "soil"
material = "soil"
spacing = 0.05
shape = { type = "box", min = [0.0, -1.0], max = [1.0, 0.0] }
[[boundaries]]
type = "symmetry"
axis = "x"
position = 0.0
[[buffers]]
sph_body = "soil"
sides = ["xmax", "ymin"]
thickness = 1.0
growth = 1.2
max_element_size = 0.2
)";

std::string with(const std::string& from, const std::string& to) {
  std::string s = kScenario;
  const auto k = s.find(from);
  if (k == std::string::npos) return s;
  return s.replace(k, from.size(), to);
}

std::string error_of(const std::string& text) {
  try {
    build_model<2>(parse_toml_params(text, "buffer.toml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Buffers, ExpandIntoAPartATieTransmittingFacesAndTheMirroredPlane) {
  Model<2> model = build_model<2>(parse_toml_params(kScenario, "buffer.toml"));
  ASSERT_NE(model.fe, nullptr);
  ASSERT_EQ(model.fe_parts.size(), 1u);
  EXPECT_EQ(model.fe_parts[0].name, "soil_buffer");
  // The L-shaped layer: 2 m x 2 m less the 1 m x 1 m SPH box.
  EXPECT_NEAR(model.fe_parts[0].volume, 3.0, 1e-9);
  int ties = 0, transmitting = 0, symmetry = 0;
  for (const auto& i : model.sim->interactions) {
    if (dynamic_cast<const TiedInterface<2>*>(i.get())) ++ties;
    if (dynamic_cast<const TransmittingBoundary<2>*>(i.get())) ++transmitting;
    if (i->name().rfind("symmetry", 0) == 0) ++symmetry;
  }
  EXPECT_EQ(ties, 1);
  EXPECT_EQ(transmitting, 2);
  EXPECT_EQ(symmetry, 1);  // the FE layer's xmin nodes on the SPH plane x = 0
  // Element sizes: the spacing next to the body, growing by 1.2 up to 0.2 m outward.
  double hmin = 1e9, hmax = 0.0;
  const auto& b = model.fe->blocks[0];
  for (size_t e = 0; e < b.size(); ++e) {
    const double h = norm(model.fe->nodes.x0[b.conn[4 * e + 1]] - model.fe->nodes.x0[b.conn[4 * e]]);
    hmin = std::min(hmin, h);
    hmax = std::max(hmax, h);
  }
  EXPECT_NEAR(hmin, 0.05, 1e-3);
  EXPECT_LE(hmax, 0.2 * 1.35);
  model.sim->initialize();
  for (const auto& i : model.sim->interactions)
    if (auto* t = dynamic_cast<const TiedInterface<2>*>(i.get())) {
      EXPECT_EQ(t->bindings().size(), 39u);  // 20 + 20 rows, one corner particle
    }
}

TEST(Buffers, BadInputNamesTheBufferAndKey) {
  EXPECT_NE(error_of(with("sph_body = \"soil\"", "sph_body = \"rock\"")).find("buffers[0].sph_body"), std::string::npos);
  EXPECT_NE(error_of(with("sides = [\"xmax\", \"ymin\"]", "sides = [\"xmax\", \"zmin\"]")).find("buffers[0].sides"),
            std::string::npos);
  EXPECT_NE(error_of(with("thickness = 1.0", "thickness = -1.0")).find("buffers[0].thickness"), std::string::npos);
  EXPECT_NE(error_of(with("spacing = 0.05", "spacing = 0.03")).find("whole number of spacings"), std::string::npos);
  EXPECT_NE(error_of(with("shape = { type = \"box\", min = [0.0, -1.0], max = [1.0, 0.0] }",
                          "shape = { type = \"sphere\", center = [0.5, -0.5], radius = 0.4 }"))
                .find("box-shaped"),
            std::string::npos);
  EXPECT_NE(error_of(with("growth = 1.2", "growth = 1.2\ncolour = 3")).find("colour"), std::string::npos);
}
