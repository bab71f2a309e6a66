#pragma once
// Checks and small operations on a Mesh<D> shared by its producers (structured mesher, box
// culvert, Gmsh reader) and by the boundaries that act on its faces.
//
// Face convention (every producer here leaves face sets this way): a face's outward normal
// points away from the element it bounds. 2D: edge (a, b) has outward normal (dy, -dx) with
// (dx, dy) = x_b - x_a (the body lies on the left, boundary traversed counter-clockwise).
// 3D: quad (a, b, c, d) has outward normal (x_c - x_a) x (x_d - x_b) (right-hand rule).
#include <functional>
#include <string>
#include <vector>

#include "core/vec.hpp"
#include "geometry/mesh.hpp"

namespace bastion {

/// Smallest corner Jacobian determinant of element e of a block: 2D quad, the cross product
/// of the two edges leaving each corner (in the quad's natural coordinates, m^2); 3D hex, the
/// triple product of the three edges leaving each corner (m^3); truss: its length. A value
/// <= 0 means the element is inverted or degenerate at that corner.
template <int D>
double min_corner_jacobian(const std::vector<Vec<D>>& x, ElementType type, const int* conn);

/// First element (block, local index) with a non-positive corner Jacobian; {-1, -1} if none.
template <int D>
std::pair<int, long> find_inverted(const Mesh<D>& mesh);

/// Outward normal of a face (see the face convention above) scaled by its area (3D: m^2) or
/// length (2D: m). 1D faces are single nodes: the normal is +1 (callers orient it).
template <int D>
Vec<D> face_area_normal(const std::vector<Vec<D>>& x, const std::vector<int>& face);

/// Reorder the nodes of every face in every face set so that its normal points away from the
/// centroid of the (first) quad (2D) or hex (3D) of the mesh that holds all of the face's
/// nodes. Returns (face set, face index) of the faces that no element holds (left as they were).
template <int D>
std::vector<std::pair<std::string, size_t>> orient_face_sets(Mesh<D>& mesh);

/// Drop the nodes no element uses and renumber the blocks and sets (set entries and faces that
/// lose a node are dropped).
template <int D>
void drop_unused_nodes(Mesh<D>& mesh);

/// Remove the solid elements (quads 2D, hexes 3D) for which remove(centroid) is true, e.g. the
/// region an SPH body fills inside an FE buffer. Faces of the kept elements that the removed
/// ones shared become face set `cut_set` (outward from the kept elements, so into the hole;
/// node set of the same name); faces of removed elements leave every face set; nodes no element
/// uses any more are dropped and every set renumbered. Returns the number removed.
template <int D>
size_t remove_elements(Mesh<D>& mesh, const std::function<bool(const Vec<D>&)>& remove, const std::string& cut_set);

/// Number of elements of a mesh (all blocks) of one type.
template <int D>
size_t count_elements(const Mesh<D>& mesh, ElementType type);

}  // namespace bastion
