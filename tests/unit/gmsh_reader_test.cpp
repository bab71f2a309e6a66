// Gmsh .msh 4.1 ASCII import: counts of nodes, elements, parts, node sets and face sets on
// committed meshes made by Gmsh (tests/data/gmsh/*.geo), face orientation, and errors that
// name the file and line (missing node, inverted element, unknown or unsupported element type,
// truncated file, version, binary).
#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "geometry/mesh_tools.hpp"
#include "io/gmsh_reader.hpp"

namespace bastion {
namespace {

std::string data(const std::string& f) { return std::string(BASTION_SOURCE_DIR) + "/tests/data/gmsh/" + f; }

size_t part_elements(const Mesh<2>& m, const std::string& part) {
  size_t n = 0;
  for (const auto& b : m.blocks)
    if (m.part_names[b.part] == part) n += b.size();
  return n;
}

TEST(GmshReader, QuadMeshWithPhysicalGroups) {
  const Mesh<2> m = read_gmsh<2>(data("quad2d.msh"));
  EXPECT_EQ(m.nodes.size(), 21u);
  ASSERT_EQ(m.part_names.size(), 2u);
  EXPECT_EQ(m.part_names[0], "soil");
  EXPECT_EQ(m.part_names[1], "plate");
  EXPECT_EQ(part_elements(m, "soil"), 8u);
  EXPECT_EQ(part_elements(m, "plate"), 4u);
  EXPECT_EQ(count_elements(m, ElementType::Quad4), 12u);
  EXPECT_EQ(m.node_sets.at("soil").size(), 15u);
  EXPECT_EQ(m.node_sets.at("plate").size(), 9u);
  EXPECT_EQ(m.node_sets.at("bottom").size(), 7u);
  EXPECT_EQ(m.node_sets.at("left").size(), 3u);
  EXPECT_EQ(m.node_sets.at("right").size(), 3u);
  ASSERT_EQ(m.node_sets.at("corner").size(), 1u);
  EXPECT_EQ(m.nodes[m.node_sets.at("corner")[0]][0], 0.0);
  EXPECT_EQ(m.face_sets.at("bottom").size(), 6u);
  EXPECT_EQ(m.face_sets.at("left").size(), 2u);
  EXPECT_EQ(m.face_sets.at("right").size(), 2u);
  EXPECT_EQ(m.face_sets.count("soil"), 0u);  // groups of dimension D are parts, not face sets
  for (int i : m.node_sets.at("bottom")) EXPECT_EQ(m.nodes[i][1], 0.0);
  // Faces point out of the mesh; no element is inverted.
  for (const auto& f : m.face_sets.at("bottom")) EXPECT_LT(face_area_normal<2>(m.nodes, f)[1], 0.0);
  for (const auto& f : m.face_sets.at("left")) EXPECT_LT(face_area_normal<2>(m.nodes, f)[0], 0.0);
  for (const auto& f : m.face_sets.at("right")) EXPECT_GT(face_area_normal<2>(m.nodes, f)[0], 0.0);
  EXPECT_EQ(find_inverted(m).first, -1);
  double area = 0.0;
  for (const auto& f : m.face_sets.at("bottom")) area += norm(face_area_normal<2>(m.nodes, f));
  EXPECT_NEAR(area, 3.0, 1e-12);
}

TEST(GmshReader, HexMeshWithPhysicalGroups) {
  const Mesh<3> m = read_gmsh<3>(data("hex3d.msh"));
  EXPECT_EQ(m.nodes.size(), 45u);
  ASSERT_EQ(m.part_names.size(), 1u);
  EXPECT_EQ(m.part_names[0], "block");
  EXPECT_EQ(count_elements(m, ElementType::Hex8), 16u);
  EXPECT_EQ(m.face_sets.at("zmin").size(), 8u);
  EXPECT_EQ(m.face_sets.at("zmax").size(), 8u);
  EXPECT_EQ(m.face_sets.at("xmax").size(), 4u);
  EXPECT_EQ(m.node_sets.at("zmin").size(), 15u);
  EXPECT_EQ(m.node_sets.at("xmax").size(), 9u);
  EXPECT_EQ(m.node_sets.at("edge").size(), 5u);  // a curve group: node set only
  EXPECT_EQ(m.face_sets.count("edge"), 0u);
  EXPECT_EQ(m.node_sets.at("block").size(), 45u);
  EXPECT_EQ(find_inverted(m).first, -1);
  double azmin = 0.0, azmax = 0.0, axmax = 0.0;
  for (const auto& f : m.face_sets.at("zmin")) {
    const Vec<3> n = face_area_normal<3>(m.nodes, f);
    EXPECT_LT(n[2], 0.0);
    azmin += norm(n);
  }
  for (const auto& f : m.face_sets.at("zmax")) {
    const Vec<3> n = face_area_normal<3>(m.nodes, f);
    EXPECT_GT(n[2], 0.0);
    azmax += norm(n);
  }
  for (const auto& f : m.face_sets.at("xmax")) {
    const Vec<3> n = face_area_normal<3>(m.nodes, f);
    EXPECT_GT(n[0], 0.0);
    axmax += norm(n);
  }
  EXPECT_NEAR(azmin, 2.0, 1e-12);
  EXPECT_NEAR(azmax, 2.0, 1e-12);
  EXPECT_NEAR(axmax, 1.0, 1e-12);
}

/// The error names the file and the line, and says what is wrong.
void expect_error(const std::string& file, int line, const std::string& what) {
  try {
    read_gmsh<2>(data(file));
    FAIL() << file << ": expected an InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(file), std::string::npos) << msg;
    EXPECT_EQ(e.where().line, line) << msg;
    EXPECT_NE(msg.find(":" + std::to_string(line) + ":"), std::string::npos) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
  }
}

TEST(GmshReader, MissingNodeNamesFileAndLine) { expect_error("bad_missing_node.msh", 113, "refers to node 99"); }
TEST(GmshReader, InvertedElementNamesFileAndLine) { expect_error("bad_inverted.msh", 112, "element 14 is inverted"); }
TEST(GmshReader, UnknownElementTypeNamesFileAndLine) { expect_error("bad_unknown_type.msh", 109, "unknown element type 99"); }
TEST(GmshReader, TrianglesAreRefusedWithAReason) {
  expect_error("bad_triangle.msh", 109, "element type 2 (3-node triangle) is not supported");
}
TEST(GmshReader, TruncatedFile) { expect_error("bad_truncated.msh", 116, "ends inside $Elements"); }
TEST(GmshReader, VersionNot41) { expect_error("bad_version.msh", 2, "version 2.2 is not supported"); }
TEST(GmshReader, BinaryIsNotSupported) { expect_error("bad_binary.msh", 2, "binary .msh files are not supported"); }

TEST(GmshReader, TruncatedSectionAndCountMismatch) {
  const std::string good =
      "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 4 1 4\n2 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0 0\n1 1 0\n$EndNodes\n";
  try {
    parse_gmsh<2>(good, "mem.msh");
    FAIL();
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("mem.msh:14:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("truncated $Nodes section"), std::string::npos) << msg;
  }
  // A 2D run refuses a mesh off z = 0; a 3D mesh read in 2D is refused by element dimension.
  EXPECT_THROW(read_gmsh<2>(data("hex3d.msh")), InputError);
}

TEST(GmshReader, ClockwiseSurfaceIsReorientedNotRejected) {
  // Every quad of an entity clockwise (a surface with normal -z) is a mirrored orientation, not
  // an inverted element: the reader reverses them.
  const std::string msh =
      "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
      "$Nodes\n1 4 1 4\n2 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n$EndNodes\n"
      "$Elements\n1 1 1 1\n2 1 3 1\n1 1 4 3 2\n$EndElements\n";
  const Mesh<2> m = parse_gmsh<2>(msh, "cw.msh");
  ASSERT_EQ(count_elements(m, ElementType::Quad4), 1u);
  EXPECT_EQ(m.part_names[0], "mesh");
  EXPECT_GT(min_corner_jacobian<2>(m.nodes, ElementType::Quad4, m.blocks[0].connectivity.data()), 0.0);
}

}  // namespace
}  // namespace bastion

// Inputs the fuzzer (tests/fuzz/fuzz_gmsh.cpp) found: each must be an InputError naming the file
// and a line, in 2D and 3D alike. gmsh_corrupt_count.msh: a $Nodes block of -3 nodes, which the
// reader allocated for (std::vector(-3): std::length_error, not an InputError) before counts
// were checked: not negative, and no more records than the rest of the file can hold.
namespace bastion {
TEST(GmshReader, FuzzerFindingsAreInputErrors) {
  const std::string dir = std::string(BASTION_SOURCE_DIR) + "/tests/data/malformed/";
  for (const char* f : {"gmsh_corrupt_count.msh"}) {
    for (int dim : {2, 3}) {
      try {
        if (dim == 2) read_gmsh<2>(dir + f);
        else read_gmsh<3>(dir + f);
        ADD_FAILURE() << f << " read without error";
      } catch (const InputError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find(std::string(f) + ":"), std::string::npos) << msg;
        if (std::string(f) == "gmsh_corrupt_count.msh")
          EXPECT_NE(msg.find("gmsh_corrupt_count.msh:35:21: in $Nodes: the number of nodes in the block is -3, negative"),
                    std::string::npos) << msg;
      }
    }
  }
  // A count larger than the file can hold is refused before anything is allocated for it.
  try {
    parse_gmsh<2>("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 72057594037927936 1 4\n$EndNodes\n", "big.msh");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("more than the rest of the file can hold"), std::string::npos) << e.what();
  }
  // A negative count in a header too.
  try {
    parse_gmsh<2>("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 -4 1 4\n$EndNodes\n", "neg.msh");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("neg.msh:5:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("is -4, negative"), std::string::npos) << e.what();
  }
}
}  // namespace bastion
