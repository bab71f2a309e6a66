#include "geometry/mesh_tools.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>

namespace bastion {

namespace {
// Natural-coordinate signs of the corners: quad4 counter-clockwise, hex8 VTK/Gmsh order.
constexpr int kQuadSign[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
constexpr int kHexSign[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};

int quad_neighbor(int c, int axis) {  // the corner across edge direction `axis`
  for (int k = 0; k < 4; ++k) {
    bool ok = kQuadSign[k][axis] == -kQuadSign[c][axis];
    for (int a = 0; a < 2; ++a)
      if (a != axis && kQuadSign[k][a] != kQuadSign[c][a]) ok = false;
    if (ok) return k;
  }
  return -1;
}
int hex_neighbor(int c, int axis) {
  for (int k = 0; k < 8; ++k) {
    bool ok = kHexSign[k][axis] == -kHexSign[c][axis];
    for (int a = 0; a < 3; ++a)
      if (a != axis && kHexSign[k][a] != kHexSign[c][a]) ok = false;
    if (ok) return k;
  }
  return -1;
}

template <int D>
Vec<3> to3(const Vec<D>& a) {
  Vec<3> r{};
  for (int k = 0; k < D && k < 3; ++k) r[k] = a[k];
  return r;
}
Vec<3> cross(const Vec<3>& a, const Vec<3>& b) {
  return Vec<3>{{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}
}  // namespace

template <int D>
double min_corner_jacobian(const std::vector<Vec<D>>& x, ElementType type, const int* conn) {
  double jmin = std::numeric_limits<double>::infinity();
  if (type == ElementType::Truss2) return norm(x[conn[1]] - x[conn[0]]);
  if (type == ElementType::Quad4) {
    for (int c = 0; c < 4; ++c) {
      Vec<3> e[2];
      for (int a = 0; a < 2; ++a) {
        const int n = quad_neighbor(c, a);
        e[a] = to3<D>(x[conn[n]] - x[conn[c]]) * static_cast<double>(-kQuadSign[c][a]);
      }
      jmin = std::min(jmin, cross(e[0], e[1])[2]);
    }
    return jmin;
  }
  for (int c = 0; c < 8; ++c) {
    Vec<3> e[3];
    for (int a = 0; a < 3; ++a) {
      const int n = hex_neighbor(c, a);
      e[a] = to3<D>(x[conn[n]] - x[conn[c]]) * static_cast<double>(-kHexSign[c][a]);
    }
    jmin = std::min(jmin, dot(cross(e[0], e[1]), e[2]));
  }
  return jmin;
}

template <int D>
std::pair<int, long> find_inverted(const Mesh<D>& mesh) {
  for (size_t b = 0; b < mesh.blocks.size(); ++b) {
    const auto& blk = mesh.blocks[b];
    if (blk.type == ElementType::Hex8 && D < 3) continue;
    const int n = nodes_per_element(blk.type);
    for (size_t e = 0; e < blk.size(); ++e)
      if (!(min_corner_jacobian<D>(mesh.nodes, blk.type, blk.connectivity.data() + n * e) > 0.0))
        return {static_cast<int>(b), static_cast<long>(e)};
  }
  return {-1, -1};
}

template <int D>
Vec<D> face_area_normal(const std::vector<Vec<D>>& x, const std::vector<int>& face) {
  Vec<D> n{};
  if constexpr (D == 1) {
    n[0] = 1.0;
  } else if constexpr (D == 2) {
    const Vec<2> t = x[face[1]] - x[face[0]];
    n[0] = t[1];
    n[1] = -t[0];
  } else {
    if (face.size() == 3) {
      const Vec<3> c = cross(x[face[1]] - x[face[0]], x[face[2]] - x[face[0]]);
      return c * 0.5;
    }
    const Vec<3> c = cross(x[face[2]] - x[face[0]], x[face[3]] - x[face[1]]);
    return c * 0.5;
  }
  return n;
}

template <int D>
std::vector<std::pair<std::string, size_t>> orient_face_sets(Mesh<D>& mesh) {
  std::vector<std::pair<std::string, size_t>> orphans;
  if constexpr (D == 1) {
    return orphans;
  } else {
    const ElementType solid = D == 2 ? ElementType::Quad4 : ElementType::Hex8;
    // node -> (block, element) of the solid elements
    std::vector<std::vector<std::pair<int, int>>> adj(mesh.nodes.size());
    for (size_t b = 0; b < mesh.blocks.size(); ++b) {
      const auto& blk = mesh.blocks[b];
      if (blk.type != solid) continue;
      const int n = nodes_per_element(blk.type);
      for (size_t e = 0; e < blk.size(); ++e)
        for (int k = 0; k < n; ++k) adj[blk.connectivity[n * e + k]].push_back({static_cast<int>(b), static_cast<int>(e)});
    }
    for (auto& [name, faces] : mesh.face_sets) {
      for (size_t fi = 0; fi < faces.size(); ++fi) {
        auto& f = faces[fi];
        const auto& cand = adj[f[0]];
        int fb = -1, fe = -1;
        for (const auto& [b, e] : cand) {
          const auto& blk = mesh.blocks[b];
          const int n = nodes_per_element(blk.type);
          const int* c = blk.connectivity.data() + n * e;
          bool all = true;
          for (int node : f) all = all && std::find(c, c + n, node) != c + n;
          if (all) { fb = b; fe = e; break; }
        }
        if (fb < 0) {
          orphans.push_back({name, fi});
          continue;
        }
        const auto& blk = mesh.blocks[fb];
        const int n = nodes_per_element(blk.type);
        Vec<D> ce{}, cf{};
        for (int k = 0; k < n; ++k) ce += mesh.nodes[blk.connectivity[n * fe + k]];
        ce *= 1.0 / n;
        for (int node : f) cf += mesh.nodes[node];
        cf *= 1.0 / static_cast<double>(f.size());
        if (dot(face_area_normal<D>(mesh.nodes, f), cf - ce) < 0.0) {
          if constexpr (D == 2) std::swap(f[0], f[1]);
          else std::reverse(f.begin() + 1, f.end());  // (a, b, c, d) -> (a, d, c, b)
        }
      }
    }
    return orphans;
  }
}

template <int D>
void drop_unused_nodes(Mesh<D>& mesh) {
  std::vector<int> remap(mesh.nodes.size(), -1);
  for (const auto& blk : mesh.blocks)
    for (int nd : blk.connectivity) remap[nd] = 0;
  std::vector<Vec<D>> nodes;
  for (size_t i = 0; i < remap.size(); ++i)
    if (remap[i] == 0) { remap[i] = static_cast<int>(nodes.size()); nodes.push_back(mesh.nodes[i]); }
  mesh.nodes = std::move(nodes);
  for (auto& blk : mesh.blocks)
    for (int& nd : blk.connectivity) nd = remap[nd];
  for (auto& [name, ns] : mesh.node_sets) {
    std::vector<int> kept;
    for (int nd : ns)
      if (remap[nd] >= 0) kept.push_back(remap[nd]);
    ns = std::move(kept);
  }
  for (auto& [name, fs] : mesh.face_sets) {
    std::vector<std::vector<int>> kept;
    for (const auto& f : fs) {
      std::vector<int> g;
      for (int nd : f)
        if (remap[nd] >= 0) g.push_back(remap[nd]);
      if (g.size() == f.size()) kept.push_back(std::move(g));
    }
    fs = std::move(kept);
  }
}

template <int D>
size_t remove_elements(Mesh<D>& mesh, const std::function<bool(const Vec<D>&)>& remove, const std::string& cut_set) {
  if constexpr (D == 1) {
    return 0;
  } else {
    const ElementType solid = D == 2 ? ElementType::Quad4 : ElementType::Hex8;
    // Local faces of a quad (edges) and a hex (VTK order), as corner indices.
    static const std::vector<std::vector<int>> kQuadFaces = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
    static const std::vector<std::vector<int>> kHexFaces = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                                            {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
    const auto& local = D == 2 ? kQuadFaces : kHexFaces;
    using Key = std::array<int, 4>;
    auto key_of = [](std::vector<int> f) {
      std::sort(f.begin(), f.end());
      Key k{-1, -1, -1, -1};
      std::copy(f.begin(), f.end(), k.begin());
      return k;
    };
    // Face -> (kept users, removed users), over every solid element.
    struct Use { int kept = 0, removed = 0; std::vector<int> nodes; };
    std::map<Key, Use> faces;
    size_t removed = 0;
    for (auto& blk : mesh.blocks) {
      if (blk.type != solid) continue;
      const int n = nodes_per_element(blk.type);
      std::vector<int> kept_conn;
      for (size_t e = 0; e < blk.size(); ++e) {
        const int* c = blk.connectivity.data() + n * e;
        Vec<D> centroid{};
        for (int k = 0; k < n; ++k) centroid += mesh.nodes[c[k]];
        centroid *= 1.0 / n;
        const bool gone = remove(centroid);
        for (const auto& lf : local) {
          std::vector<int> f;
          for (int k : lf) f.push_back(c[k]);
          Use& u = faces[key_of(f)];
          (gone ? u.removed : u.kept)++;
          if (!gone) u.nodes = f;
        }
        if (gone) ++removed;
        else kept_conn.insert(kept_conn.end(), c, c + n);
      }
      blk.connectivity = std::move(kept_conn);
    }
    // Existing face sets keep only faces a kept element still holds.
    for (auto& [name, fs] : mesh.face_sets) {
      std::vector<std::vector<int>> kept;
      for (auto& f : fs) {
        auto it = faces.find(key_of(f));
        if (it == faces.end() || it->second.kept > 0) kept.push_back(f);
      }
      fs = std::move(kept);
    }
    // The cut: faces between a kept and a removed element.
    std::vector<std::vector<int>> cut;
    for (const auto& [k, u] : faces)
      if (u.kept == 1 && u.removed >= 1) cut.push_back(u.nodes);
    mesh.face_sets[cut_set] = cut;
    std::vector<int> cut_nodes;
    for (const auto& f : cut) cut_nodes.insert(cut_nodes.end(), f.begin(), f.end());
    std::sort(cut_nodes.begin(), cut_nodes.end());
    cut_nodes.erase(std::unique(cut_nodes.begin(), cut_nodes.end()), cut_nodes.end());
    mesh.node_sets[cut_set] = cut_nodes;
    drop_unused_nodes<D>(mesh);
    orient_face_sets(mesh);
    return removed;
  }
}

template <int D>
size_t count_elements(const Mesh<D>& mesh, ElementType type) {
  size_t n = 0;
  for (const auto& b : mesh.blocks)
    if (b.type == type) n += b.size();
  return n;
}

#define BASTION_MESH_TOOLS(D)                                                                       \
  template double min_corner_jacobian<D>(const std::vector<Vec<D>>&, ElementType, const int*);    \
  template std::pair<int, long> find_inverted<D>(const Mesh<D>&);                                 \
  template Vec<D> face_area_normal<D>(const std::vector<Vec<D>>&, const std::vector<int>&);       \
  template std::vector<std::pair<std::string, size_t>> orient_face_sets<D>(Mesh<D>&);            \
  template size_t count_elements<D>(const Mesh<D>&, ElementType);                               \
  template void drop_unused_nodes<D>(Mesh<D>&);                                                 \
  template size_t remove_elements<D>(Mesh<D>&, const std::function<bool(const Vec<D>&)>&, const std::string&);
BASTION_MESH_TOOLS(1)
BASTION_MESH_TOOLS(2)
BASTION_MESH_TOOLS(3)
#undef BASTION_MESH_TOOLS

}  // namespace bastion
