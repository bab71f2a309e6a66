#include "io/gmsh_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string_view>
#include <unordered_map>

#include "core/error.hpp"
#include "geometry/mesh_tools.hpp"

namespace bastion {

namespace {

struct Tok {
  std::string_view text;
  int line = 0;
  int col = 0;
};

// Whitespace-separated tokens with their line and column; "quoted strings" are one token.
class Lexer {
 public:
  Lexer(const std::string& s, std::string file) : s_(s), file_(std::move(file)) {}

  bool next(Tok& t) {
    skip_space();
    if (pos_ >= s_.size()) return false;
    const size_t start = pos_;
    t.line = line_;
    t.col = static_cast<int>(start - line_start_) + 1;
    if (s_[pos_] == '"') {
      ++pos_;
      while (pos_ < s_.size() && s_[pos_] != '"' && s_[pos_] != '\n') ++pos_;
      if (pos_ >= s_.size() || s_[pos_] != '"') fail(t, "unterminated quoted name");
      ++pos_;
    } else {
      while (pos_ < s_.size() && !is_space(s_[pos_])) ++pos_;
    }
    t.text = std::string_view(s_).substr(start, pos_ - start);
    last_line_ = t.line;
    return true;
  }

  [[noreturn]] void fail(const Tok& t, const std::string& msg) const {
    throw InputError(SourceLoc{file_, t.line, t.col}, "", msg);
  }
  [[noreturn]] void fail_line(int line, const std::string& msg) const {
    throw InputError(SourceLoc{file_, line, 1}, "", msg);
  }
  [[noreturn]] void fail_eof(const std::string& section, const std::string& what) const {
    throw InputError(SourceLoc{file_, last_line_ > 0 ? last_line_ : 1, 1}, "",
                     fmt::format("the file ends inside {} (truncated): expected {}", section, what));
  }

  /// Next token that must be data of `section` (not a $keyword, not EOF).
  Tok data(const std::string& section, const std::string& what) {
    Tok t;
    if (!next(t)) fail_eof(section, what);
    if (!t.text.empty() && t.text[0] == '$')
      fail(t, fmt::format("truncated {} section: expected {}, found {}", section, what, std::string(t.text)));
    return t;
  }
  long integer(const std::string& section, const std::string& what, Tok* where = nullptr) {
    Tok t = data(section, what);
    long v = 0;
    const auto* b = t.text.data();
    const auto r = std::from_chars(b, b + t.text.size(), v);
    if (r.ec != std::errc() || r.ptr != b + t.text.size())
      fail(t, fmt::format("in {}: expected {} (an integer), found '{}'", section, what, std::string(t.text)));
    if (where) *where = t;
    return v;
  }
  /// A record count: not negative, and no more records than the rest of the file can hold (each
  /// takes at least two characters), so a corrupt count is an error, not a huge allocation.
  long count(const std::string& section, const std::string& what) {
    Tok t;
    const long v = integer(section, what, &t);
    const size_t left = s_.size() - pos_;
    if (v < 0 || static_cast<unsigned long>(v) > left / 2 + 1)
      fail(t, fmt::format("in {}: {} is {}, {} (a corrupt count)", section, what, v,
                          v < 0 ? "negative" : "more than the rest of the file can hold"));
    return v;
  }
  double real(const std::string& section, const std::string& what) {
    Tok t = data(section, what);
    double v = 0;
    const auto* b = t.text.data();
    const auto r = std::from_chars(b, b + t.text.size(), v);
    if (r.ec != std::errc() || r.ptr != b + t.text.size() || !std::isfinite(v))
      fail(t, fmt::format("in {}: expected {} (a number), found '{}'", section, what, std::string(t.text)));
    return v;
  }
  void expect_end(const std::string& section) {
    Tok t;
    const std::string end = "$End" + section.substr(1);
    if (!next(t)) fail_eof(section, end);
    if (t.text != end)
      fail(t, fmt::format("in {}: expected {} after the last record, found '{}' (a count in the section "
                          "header does not match its records)",
                          section, end, std::string(t.text)));
  }
  void skip_section(const std::string& section) {
    const std::string end = "$End" + section.substr(1);
    Tok t;
    while (next(t))
      if (t.text == end) return;
    fail_eof(section, end);
  }
  const std::string& file() const { return file_; }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }
  void skip_space() {
    while (pos_ < s_.size() && is_space(s_[pos_])) {
      if (s_[pos_] == '\n') {
        ++line_;
        line_start_ = pos_ + 1;
      }
      ++pos_;
    }
  }
  const std::string& s_;
  std::string file_;
  size_t pos_ = 0;
  size_t line_start_ = 0;
  int line_ = 1;
  int last_line_ = 0;
};

struct ElemTypeInfo {
  int nodes;
  int dim;
  const char* name;
};
// Gmsh element types (gmsh.info, MSH format, "elementType"). Types we read: 1, 3, 5, 15; 2 and
// 4 are refused with a reason; the others are known only to name them in the message.
const std::map<int, ElemTypeInfo>& gmsh_types() {
  static const std::map<int, ElemTypeInfo> t{
      {1, {2, 1, "2-node line"}},        {2, {3, 2, "3-node triangle"}},     {3, {4, 2, "4-node quadrangle"}},
      {4, {4, 3, "4-node tetrahedron"}},  {5, {8, 3, "8-node hexahedron"}},   {6, {6, 3, "6-node prism"}},
      {7, {5, 3, "5-node pyramid"}},      {8, {3, 1, "3-node line"}},         {9, {6, 2, "6-node triangle"}},
      {10, {9, 2, "9-node quadrangle"}},  {11, {10, 3, "10-node tetrahedron"}}, {12, {27, 3, "27-node hexahedron"}},
      {13, {18, 3, "18-node prism"}},     {14, {14, 3, "14-node pyramid"}},   {15, {1, 0, "1-node point"}},
      {16, {8, 2, "8-node quadrangle"}},  {17, {20, 3, "20-node hexahedron"}}, {18, {15, 3, "15-node prism"}},
      {19, {13, 3, "13-node pyramid"}},   {20, {9, 2, "9-node triangle"}},    {21, {10, 2, "10-node triangle"}},
      {26, {4, 1, "4-node line"}},        {27, {5, 1, "5-node line"}},        {28, {6, 1, "6-node line"}},
      {29, {20, 3, "20-node tetrahedron"}}, {92, {64, 3, "64-node hexahedron"}}, {93, {125, 3, "125-node hexahedron"}}};
  return t;
}

struct RawNode {
  double x[3];
  int line;
};
struct RawBlock {
  int dim, entity, type;
  int line;                         // line of the block header
  std::vector<long> tags;           // element tags
  std::vector<long> nodes;          // node tags, nodes-per-element each
  std::vector<int> lines;           // line of each element
};

template <int D>
Mesh<D> parse(const std::string& text, const std::string& name) {
  static_assert(D == 2 || D == 3, "Gmsh meshes are read for 2D and 3D runs");
  if (text.find('\0') != std::string::npos && text.find("$MeshFormat") == std::string::npos)
    throw InputError(SourceLoc{name, 1, 1}, "", "not a Gmsh .msh file: binary data and no $MeshFormat section");
  Lexer lx(text, name);
  bool have_format = false, have_nodes = false, have_elements = false;
  std::map<std::pair<int, int>, std::string> phys_names;  // (dim, tag) -> name
  std::map<std::pair<int, int>, std::vector<int>> entity_phys;  // (dim, entity) -> physical tags
  std::unordered_map<long, int> node_index;  // tag -> raw index
  std::vector<RawNode> raw_nodes;
  std::vector<long> raw_node_tags;
  std::vector<RawBlock> blocks;

  Tok t;
  while (lx.next(t)) {
    if (t.text.empty() || t.text[0] != '$')
      lx.fail(t, fmt::format("expected a section ($MeshFormat, $Nodes, ...), found '{}'", std::string(t.text)));
    const std::string sec(t.text);
    if (!have_format && sec != "$MeshFormat")
      lx.fail(t, fmt::format("expected $MeshFormat first, found {}: not a Gmsh .msh file?", sec));
    if (sec == "$MeshFormat") {
      Tok v = lx.data(sec, "the version number");
      const long ftype = lx.integer(sec, "the file type (0 = ASCII, 1 = binary)");
      if (ftype == 1)
        lx.fail(v, "binary .msh files are not supported: save the mesh as ASCII (Gmsh: Mesh.Binary = 0, or "
                   "File > Export with 'Save in binary format' unchecked)");
      if (v.text != "4.1")
        lx.fail(v, fmt::format("Gmsh format version {} is not supported: expected 4.1 (Gmsh: Mesh.MshFileVersion = "
                               "4.1, or gmsh -format msh41)",
                               std::string(v.text)));
      if (ftype != 0) lx.fail(v, fmt::format("file type {}: expected 0 (ASCII)", ftype));
      lx.integer(sec, "the data size");
      lx.expect_end(sec);
      have_format = true;
    } else if (sec == "$PhysicalNames") {
      const long n = lx.count(sec, "the number of physical names");
      for (long i = 0; i < n; ++i) {
        const int dim = static_cast<int>(lx.integer(sec, "the dimension of a physical name"));
        const int tag = static_cast<int>(lx.integer(sec, "a physical tag"));
        Tok q = lx.data(sec, "a quoted physical name");
        std::string nm(q.text);
        if (nm.size() >= 2 && nm.front() == '"') nm = nm.substr(1, nm.size() - 2);
        if (nm.empty()) lx.fail(q, "empty physical name");
        phys_names[{dim, tag}] = nm;
      }
      lx.expect_end(sec);
    } else if (sec == "$Entities") {
      long counts[4];
      for (int d = 0; d < 4; ++d) counts[d] = lx.count(sec, "the number of entities of each dimension");
      for (int d = 0; d < 4; ++d)
        for (long i = 0; i < counts[d]; ++i) {
          const int tag = static_cast<int>(lx.integer(sec, "an entity tag"));
          for (int k = 0; k < (d == 0 ? 3 : 6); ++k) lx.real(sec, d == 0 ? "point coordinates" : "a bounding box");
          const long np = lx.count(sec, "the number of physical tags");
          auto& ph = entity_phys[{d, tag}];
          for (long k = 0; k < np; ++k) ph.push_back(static_cast<int>(std::abs(lx.integer(sec, "a physical tag"))));
          if (d > 0) {
            const long nb = lx.count(sec, "the number of bounding entities");
            for (long k = 0; k < nb; ++k) lx.integer(sec, "a bounding entity tag");
          }
        }
      lx.expect_end(sec);
    } else if (sec == "$Nodes") {
      const long nblocks = lx.count(sec, "the number of entity blocks");
      const long nnodes = lx.count(sec, "the number of nodes");
      lx.integer(sec, "the smallest node tag");
      lx.integer(sec, "the largest node tag");
      if (nnodes < 0 || nblocks < 0) lx.fail_line(t.line, "negative count in the $Nodes header");
      raw_nodes.reserve(nnodes);
      long seen = 0;
      for (long b = 0; b < nblocks; ++b) {
        const int edim = static_cast<int>(lx.integer(sec, "an entity dimension"));
        lx.integer(sec, "an entity tag");
        const long param = lx.integer(sec, "the parametric flag");
        const long n = lx.count(sec, "the number of nodes in the block");
        std::vector<long> tags(n);
        std::vector<int> lines(n);
        for (long i = 0; i < n; ++i) {
          Tok tt;
          tags[i] = lx.integer(sec, "a node tag", &tt);
          lines[i] = tt.line;
        }
        for (long i = 0; i < n; ++i) {
          RawNode rn;
          for (int k = 0; k < 3; ++k) rn.x[k] = lx.real(sec, "node coordinates x y z");
          if (param) for (int k = 0; k < edim; ++k) lx.real(sec, "parametric coordinates");
          rn.line = lines[i];
          if (!node_index.emplace(tags[i], static_cast<int>(raw_nodes.size())).second)
            lx.fail_line(lines[i], fmt::format("node tag {} appears twice in $Nodes", tags[i]));
          raw_nodes.push_back(rn);
          raw_node_tags.push_back(tags[i]);
        }
        seen += n;
      }
      if (seen != nnodes)
        lx.fail_line(t.line, fmt::format("$Nodes header says {} nodes, its blocks hold {}", nnodes, seen));
      lx.expect_end(sec);
      have_nodes = true;
    } else if (sec == "$Elements") {
      const long nblocks = lx.count(sec, "the number of entity blocks");
      const long nelem = lx.count(sec, "the number of elements");
      lx.integer(sec, "the smallest element tag");
      lx.integer(sec, "the largest element tag");
      long seen = 0;
      for (long b = 0; b < nblocks; ++b) {
        RawBlock rb;
        Tok head;
        rb.dim = static_cast<int>(lx.integer(sec, "an entity dimension", &head));
        rb.line = head.line;
        rb.entity = static_cast<int>(lx.integer(sec, "an entity tag"));
        Tok tt;
        rb.type = static_cast<int>(lx.integer(sec, "an element type", &tt));
        const long n = lx.count(sec, "the number of elements in the block");
        const auto& types = gmsh_types();
        auto it = types.find(rb.type);
        if (it == types.end())
          lx.fail(tt, fmt::format("unknown element type {}: expected a Gmsh element type (read: 1 line2, 3 quad4, 5 hex8, "
                                  "15 point)",
                                  rb.type));
        const ElemTypeInfo info = it->second;
        const bool kept = rb.type == 1 || rb.type == 3 || rb.type == 5 || rb.type == 15;
        if (rb.type == 2 || rb.type == 4)
          lx.fail(tt, fmt::format("element type {} ({}) is not supported: fem/ has 4-node quads, 8-node hexes and "
                                  "trusses only; recombine the mesh into quads/hexes (Gmsh: Mesh.RecombineAll = 1, "
                                  "Mesh.Recombine3DAll = 1, or transfinite surfaces and volumes)",
                                  rb.type, info.name));
        if (!kept)
          lx.fail(tt, fmt::format("element type {} ({}) is not supported: expected first-order elements (1 line2, "
                                  "3 quad4, 5 hex8, 15 point); set Mesh.ElementOrder = 1",
                                  rb.type, info.name));
        if (info.dim > D)
          lx.fail(tt, fmt::format("element type {} ({}) has dimension {}, but the run is {}D", rb.type, info.name,
                                  info.dim, D));
        rb.tags.resize(n);
        rb.lines.resize(n);
        rb.nodes.resize(static_cast<size_t>(n) * info.nodes);
        for (long e = 0; e < n; ++e) {
          Tok et;
          rb.tags[e] = lx.integer(sec, "an element tag", &et);
          rb.lines[e] = et.line;
          for (int k = 0; k < info.nodes; ++k) {
            Tok nt;
            rb.nodes[e * info.nodes + k] = lx.integer(sec, fmt::format("node {} of {} element {}", k + 1, info.name,
                                                                       rb.tags[e]), &nt);
            if (nt.line != et.line)
              lx.fail(nt, fmt::format("{} element {} has fewer than {} node tags on its line", info.name, rb.tags[e],
                                      info.nodes));
          }
        }
        seen += n;
        blocks.push_back(std::move(rb));
      }
      if (seen != nelem)
        lx.fail_line(t.line, fmt::format("$Elements header says {} elements, its blocks hold {}", nelem, seen));
      lx.expect_end(sec);
      have_elements = true;
    } else {
      if (sec.rfind("$End", 0) == 0) lx.fail(t, fmt::format("{} without its opening section", sec));
      lx.skip_section(sec);
    }
  }
  if (!have_format) throw InputError(SourceLoc{name, 1, 1}, "", "empty file: expected a Gmsh .msh 4.1 ASCII mesh");
  if (!have_nodes) throw InputError(SourceLoc{name, 1, 1}, "", "no $Nodes section");
  if (!have_elements) throw InputError(SourceLoc{name, 1, 1}, "", "no $Elements section");

  // Resolve node references.
  for (const auto& rb : blocks) {
    const int npe = gmsh_types().at(rb.type).nodes;
    for (size_t e = 0; e < rb.tags.size(); ++e)
      for (int k = 0; k < npe; ++k) {
        const long nt = rb.nodes[e * npe + k];
        if (!node_index.count(nt))
          lx.fail_line(rb.lines[e], fmt::format("{} element {} refers to node {}, which is not in $Nodes",
                                                gmsh_types().at(rb.type).name, rb.tags[e], nt));
      }
  }

  auto group_name = [&](int dim, int tag) {
    auto it = phys_names.find({dim, tag});
    return it != phys_names.end() ? it->second : fmt::format("group_{}", tag);
  };
  auto phys_of = [&](int dim, int entity) -> const std::vector<int>& {
    static const std::vector<int> none;
    auto it = entity_phys.find({dim, entity});
    return it == entity_phys.end() ? none : it->second;
  };
  const int solid_type = D == 2 ? 3 : 5;
  const int face_type = D == 2 ? 1 : 3;
  const ElementType solid = D == 2 ? ElementType::Quad4 : ElementType::Hex8;

  // Nodes used by the solid elements, numbered in $Nodes order.
  std::vector<int> used(raw_nodes.size(), 0);
  size_t n_solid = 0;
  for (const auto& rb : blocks)
    if (rb.dim == D && rb.type == solid_type) {
      for (long nt : rb.nodes) used[node_index[nt]] = 1;
      n_solid += rb.tags.size();
    }
  if (n_solid == 0)
    throw InputError(SourceLoc{name, 1, 1}, "",
                     fmt::format("no {} elements of dimension {}: a {}D run needs a {} mesh", D == 2 ? "quad4" : "hex8",
                                 D, D, D == 2 ? "surface (quadrangle)" : "volume (hexahedron)"));
  Mesh<D> m;
  std::vector<int> new_index(raw_nodes.size(), -1);
  double extent = 0.0;
  for (size_t i = 0; i < raw_nodes.size(); ++i)
    if (used[i])
      for (int k = 0; k < 3; ++k) extent = std::max(extent, std::abs(raw_nodes[i].x[k]));
  for (size_t i = 0; i < raw_nodes.size(); ++i) {
    if (!used[i]) continue;
    if (D == 2 && std::abs(raw_nodes[i].x[2]) > 1e-9 * std::max(extent, 1.0))
      lx.fail_line(raw_nodes[i].line, fmt::format("node {} has z = {}: a 2D mesh must lie in the plane z = 0",
                                                   raw_node_tags[i], raw_nodes[i].x[2]));
    new_index[i] = static_cast<int>(m.nodes.size());
    Vec<D> p;
    for (int k = 0; k < D; ++k) p[k] = raw_nodes[i].x[k];
    m.nodes.push_back(p);
  }
  auto node_of = [&](long tag) { return new_index[node_index.at(tag)]; };

  // Parts: solid elements by the first physical group of their entity.
  std::map<int, size_t> part_block;  // part index -> block index in m.blocks
  const int npe_solid = nodes_per_element(solid);
  for (const auto& rb : blocks) {
    if (!(rb.dim == D && rb.type == solid_type)) continue;
    const auto& ph = phys_of(rb.dim, rb.entity);
    const std::string part = ph.empty() ? std::string("mesh") : group_name(D, ph[0]);
    const int pi = m.part_index(part);
    if (!part_block.count(pi)) {
      part_block[pi] = m.blocks.size();
      typename Mesh<D>::Block b;
      b.type = solid;
      b.part = pi;
      m.blocks.push_back(std::move(b));
    }
    auto& blk = m.blocks[part_block[pi]];
    // Gmsh orients elements with their entity: a surface whose normal is -z gives clockwise
    // quads. An entity block whose every element is inside out at every corner is reversed;
    // any other non-positive corner Jacobian is an inverted element.
    std::vector<int> conn(rb.nodes.size());
    for (size_t k = 0; k < conn.size(); ++k) conn[k] = node_of(rb.nodes[k]);
    bool all_negative = true;
    const size_t ne = rb.tags.size();
    for (size_t e = 0; e < ne && all_negative; ++e) {
      std::vector<int> rev(conn.begin() + e * npe_solid, conn.begin() + (e + 1) * npe_solid);
      if (D == 2) std::reverse(rev.begin() + 1, rev.end());
      else { std::swap_ranges(rev.begin(), rev.begin() + 4, rev.begin() + 4); }
      all_negative = min_corner_jacobian<D>(m.nodes, solid, rev.data()) > 0.0 &&
                     !(min_corner_jacobian<D>(m.nodes, solid, conn.data() + e * npe_solid) > 0.0);
    }
    for (size_t e = 0; e < ne; ++e) {
      int* c = conn.data() + e * npe_solid;
      if (all_negative) {
        if (D == 2) std::reverse(c + 1, c + 4);
        else std::swap_ranges(c, c + 4, c + 4);
      }
      const double j = min_corner_jacobian<D>(m.nodes, solid, c);
      if (!(j > 0.0))
        lx.fail_line(rb.lines[e],
                     fmt::format("{} element {} is inverted or degenerate (corner Jacobian {:.3e} <= 0): its nodes must "
                                 "go {} without crossing",
                                 D == 2 ? "quad4" : "hex8", rb.tags[e], j,
                                 D == 2 ? "counter-clockwise" : "bottom face counter-clockwise seen from the top face, then the top face"));
      blk.connectivity.insert(blk.connectivity.end(), c, c + npe_solid);
    }
  }

  // Node sets (every physical group) and face sets (groups of dimension D - 1).
  std::map<std::string, std::vector<int>> face_lines;
  for (const auto& rb : blocks) {
    const auto& ph = phys_of(rb.dim, rb.entity);
    if (ph.empty()) continue;
    const int npe = gmsh_types().at(rb.type).nodes;
    for (int tag : ph) {
      const std::string gname = group_name(rb.dim, tag);
      auto& ns = m.node_sets[gname];
      for (size_t e = 0; e < rb.tags.size(); ++e)
        for (int k = 0; k < npe; ++k) {
          const long nt = rb.nodes[e * npe + k];
          const int ni = node_of(nt);
          if (ni < 0)
            lx.fail_line(rb.lines[e],
                         fmt::format("physical group '{}' (dimension {}) holds node {}, which belongs to no {} element: "
                                     "a node set or face set must lie on the {}D mesh",
                                     gname, rb.dim, nt, D == 2 ? "quad4" : "hex8", D));
          ns.push_back(ni);
        }
      if (rb.dim == D - 1 && rb.type == face_type) {
        auto& fs = m.face_sets[gname];
        auto& fl = face_lines[gname];
        for (size_t e = 0; e < rb.tags.size(); ++e) {
          std::vector<int> f(npe);
          for (int k = 0; k < npe; ++k) f[k] = node_of(rb.nodes[e * npe + k]);
          fs.push_back(std::move(f));
          fl.push_back(rb.lines[e]);
        }
      }
    }
  }
  for (auto& [n, s] : m.node_sets) {
    std::sort(s.begin(), s.end());
    s.erase(std::unique(s.begin(), s.end()), s.end());
  }
  const auto orphans = orient_face_sets(m);
  if (!orphans.empty()) {
    const auto& [set, fi] = orphans.front();
    lx.fail_line(face_lines[set][fi], fmt::format("face set '{}': this {} is not a side of any {} element", set,
                                                  D == 2 ? "line" : "quadrangle", D == 2 ? "quad4" : "hex8"));
  }
  return m;
}

}  // namespace

template <int D>
Mesh<D> parse_gmsh(const std::string& text, const std::string& name) {
  return parse<D>(text, name);
}

template <int D>
Mesh<D> read_gmsh(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLoc{path}, "", "cannot open the Gmsh mesh file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse<D>(ss.str(), path);
}

template Mesh<2> parse_gmsh<2>(const std::string&, const std::string&);
template Mesh<3> parse_gmsh<3>(const std::string&, const std::string&);
template Mesh<2> read_gmsh<2>(const std::string&);
template Mesh<3> read_gmsh<3>(const std::string&);

}  // namespace bastion
