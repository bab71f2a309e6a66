#include "model/build_fe.hpp"

#include "geometry/mesh_tools.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <set>

#include "core/params_vec.hpp"
#include "geometry/mesh_input.hpp"

namespace bastion {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();


/// First clamped-free Euler-Bernoulli mode shape at s = x / L (Timoshenko, Vibration Problems
/// in Engineering; beta L = 1.87510407).
double cantilever_mode(double s) {
  const double b = 1.87510407;
  const double k = (std::cosh(b) + std::cos(b)) / (std::sinh(b) + std::sin(b));
  const double z = b * s;
  return std::cosh(z) - std::cos(z) - k * (std::sinh(z) - std::sin(z));
}

/// A mesh read once and shared by the parts that take groups of it.
template <int D>
struct Source {
  Mesh<D> mesh;
  std::string label;          // for messages: "block of part x", "gmsh file y"
  std::map<std::string, double> truss_area;  // generator's truss areas by mesh part (box culvert bars)
  std::string default_group;  // group taken when a part names none
  bool whole = false;         // block meshes: the part takes every element
};

struct PartSpec {
  const Params* table = nullptr;
  std::string name;
  int source = -1;          // index into sources; -1 for rebar-from-host parts
  std::string from;         // mesh = { from = ... } before resolution
  std::string group;
  bool rebar = false;
};

std::string known_groups(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "none" : s;
}
}  // namespace

template <int D>
FeBody<D>* build_fe(const Params& root, Simulation<D>& sim,
                    const std::map<std::string, std::shared_ptr<const Material>>& materials,
                    std::vector<FePartSummary>& summaries) {
  const auto part_tables = root.tables("parts");
  FeOptions opt;
  opt.axisymmetric = sim.axisymmetric;
  if (root.has("fe")) {
    const Params& f = root.table("fe");
    opt.cfl = f.number_in("time_step_scale", opt.cfl, 1e-3, 1.0);
  }
  if (part_tables.empty()) return nullptr;
  if constexpr (D == 1) {
    part_tables.front()->fail("mesh", "FE parts need dimension = 2 or 3");
  } else {
    std::vector<Source<D>> sources;
    std::map<std::string, int> gmsh_files;  // resolved path -> source
    std::vector<PartSpec> specs;
    std::map<std::string, int> part_of;      // name -> index
    for (const auto& tp : part_tables) {
      const Params& t = *tp;
      PartSpec ps;
      ps.table = tp.get();
      ps.name = t.string("name");
      if (part_of.count(ps.name)) t.fail("name", fmt::format("found \"{}\" twice, expected unique part names", ps.name));
      if (t.has("mesh") && t.has("rebar")) t.fail("rebar", "found both mesh and rebar, expected one of them");
      if (t.has("rebar")) {
        ps.rebar = true;
      } else {
        if (!t.has("mesh")) t.fail("mesh", "missing; expected mesh = { type = \"block\" | \"gmsh\" | \"box_culvert\", ... } or rebar = { ... }");
        const Params& m = t.table("mesh");
        if (m.has("from")) {
          ps.from = m.string("from");
          ps.group = m.string("group");
        } else {
          // One reader for every mesh kind (geometry/mesh_input.hpp); a Gmsh file named by
          // several parts is read once, so those parts share its nodes.
          const std::string type = m.string("type");
          std::string key;
          if (type == "gmsh") {
            key = std::filesystem::path(scenario_relative_path(m, "file")).lexically_normal().string();
            ps.group = m.string("group");
          } else {
            ps.group = m.string("group", "");
          }
          if (auto it = gmsh_files.find(key); !key.empty() && it != gmsh_files.end()) {
            ps.source = it->second;
            m.touch("type");
            m.touch("file");
            if (m.has("scale")) m.touch("scale");
          } else {
            MeshInput<D> in = mesh_from_params<D>(m, ps.name);
            Source<D> s;
            s.mesh = std::move(in.mesh);
            s.truss_area = std::move(in.truss_area);
            s.label = type == "gmsh" ? fmt::format("gmsh file {}", key) : fmt::format("{} mesh of part {}", type, ps.name);
            s.whole = type == "block" && ps.group.empty();
            for (const auto& b : s.mesh.blocks)
              if (b.type != ElementType::Truss2) { s.default_group = s.mesh.part_names[b.part]; break; }
            ps.source = static_cast<int>(sources.size());
            if (!key.empty()) gmsh_files[key] = ps.source;
            sources.push_back(std::move(s));
          }
        }
      }
      part_of[ps.name] = static_cast<int>(specs.size());
      specs.push_back(ps);
    }
    // Resolve mesh = { from = ... } and default groups.
    for (auto& ps : specs) {
      if (ps.rebar) continue;
      if (!ps.from.empty()) {
        const Params& m = ps.table->table("mesh");
        auto it = part_of.find(ps.from);
        if (it == part_of.end() || specs[it->second].source < 0 || !specs[it->second].from.empty())
          m.fail("from", fmt::format("found \"{}\", expected a part that reads a mesh itself (gmsh or box_culvert)", ps.from));
        ps.source = specs[it->second].source;
      }
      if (ps.group.empty() && !sources[ps.source].whole) ps.group = sources[ps.source].default_group;
    }

    // Assemble one mesh: sources in order, each part's group of elements, sets under both names.
    Mesh<D> mesh;
    for (const auto& ps : specs) mesh.part_index(ps.name);
    std::vector<int> node_offset(sources.size(), -1);
    std::vector<std::string> element_kind(specs.size());
    for (size_t si = 0; si < sources.size(); ++si) {
      const Source<D>& s = sources[si];
      const int off = static_cast<int>(mesh.nodes.size());
      node_offset[si] = off;
      mesh.nodes.insert(mesh.nodes.end(), s.mesh.nodes.begin(), s.mesh.nodes.end());
      for (size_t pi = 0; pi < specs.size(); ++pi) {
        const PartSpec& ps = specs[pi];
        if (ps.rebar || ps.source != static_cast<int>(si)) continue;
        size_t found = 0;
        for (const auto& b : s.mesh.blocks) {
          if (!s.whole && s.mesh.part_names[b.part] != ps.group) continue;
          typename Mesh<D>::Block nb;
          nb.type = b.type;
          nb.part = static_cast<int>(pi);
          nb.connectivity.reserve(b.connectivity.size());
          for (int n : b.connectivity) nb.connectivity.push_back(n + off);
          found += nb.size();
          mesh.blocks.push_back(std::move(nb));
        }
        if (found == 0) {
          const Params& m = ps.table->table("mesh");
          m.fail(m.has("group") ? "group" : "type",
                 fmt::format("the {} has no elements in group \"{}\" (groups: {})", s.label, ps.group,
                             known_groups(s.mesh.part_names)));
        }
        for (const auto& [k, v] : s.mesh.node_sets) {
          std::vector<int> ids;
          for (int n : v) ids.push_back(n + off);
          mesh.node_sets[ps.name + "." + k] = ids;
          mesh.node_sets.emplace(k, ids);
        }
        for (const auto& [k, v] : s.mesh.face_sets) {
          std::vector<std::vector<int>> faces = v;
          for (auto& f : faces)
            for (int& n : f) n += off;
          mesh.face_sets[ps.name + "." + k] = faces;
          mesh.face_sets.emplace(k, faces);
        }
      }
    }

    // Rebar snapped onto host parts.
    double min_edge_all = kInf;
    for (size_t pi = 0; pi < specs.size(); ++pi) {
      const PartSpec& ps = specs[pi];
      if (!ps.rebar) continue;
      const Params& r = ps.table->table("rebar");
      const std::string host = r.string("host");
      auto it = part_of.find(host);
      if (it == part_of.end() || specs[it->second].rebar)
        r.fail("host", fmt::format("found \"{}\", expected a solid part defined under [[parts]]", host));
      const int hp = it->second;
      std::set<int> host_nodes;
      double min_edge = kInf;
      for (const auto& b : mesh.blocks) {
        if (b.part != hp || b.type == ElementType::Truss2) continue;
        const int npe = nodes_per_element(b.type);
        for (size_t e = 0; e < b.size(); ++e) {
          const int* c = &b.connectivity[e * npe];
          for (int k = 0; k < npe; ++k) host_nodes.insert(c[k]);
          min_edge = std::min(min_edge, norm(mesh.nodes[c[1]] - mesh.nodes[c[0]]));
        }
      }
      min_edge_all = std::min(min_edge_all, min_edge);
      const double tol = r.number_in("tolerance", 1e-3 * min_edge, 0.0, kInf);
      const std::vector<int> hn(host_nodes.begin(), host_nodes.end());
      auto nearest = [&](const Vec<D>& p) {
        int best = -1;
        double bd = kInf;
        for (int n : hn) {
          const double d = norm2(mesh.nodes[n] - p);
          if (d < bd) { bd = d; best = n; }
        }
        return best;
      };
      typename Mesh<D>::Block tb;
      tb.type = ElementType::Truss2;
      tb.part = static_cast<int>(pi);
      auto chain = [&](int a, int b, const Params& where, const std::string& key) {
        const Vec<D> xa = mesh.nodes[a], d = mesh.nodes[b] - xa;
        const double len = norm(d);
        if (!(len > 0.0)) where.fail(key, "the bar's end points snap to the same host node: expected a longer bar");
        std::vector<std::pair<double, int>> on;
        for (int n : hn) {
          const Vec<D> rel = mesh.nodes[n] - xa;
          const double s = dot(rel, d) / len;
          if (s < -tol || s > len + tol) continue;
          if (norm(rel - (s / len) * d) <= tol) on.emplace_back(s, n);
        }
        std::sort(on.begin(), on.end());
        for (size_t k = 0; k + 1 < on.size(); ++k) {
          tb.connectivity.push_back(on[k].second);
          tb.connectivity.push_back(on[k + 1].second);
        }
      };
      if (r.has("lines") == r.has("node_set"))
        r.fail("lines", "expected one of lines = [ { from = [...], to = [...] } ] or node_set = \"name\"");
      if (r.has("lines")) {
        for (const auto& lp : r.tables("lines")) {
          const int a = nearest(read_vec<D>(*lp, "from"));
          const int b = nearest(read_vec<D>(*lp, "to"));
          chain(a, b, *lp, "to");
        }
      } else {
        const std::string set = r.string("node_set");
        const std::vector<int>* ids = nullptr;
        if (auto s1 = mesh.node_sets.find(host + "." + set); s1 != mesh.node_sets.end()) ids = &s1->second;
        else if (auto s2 = mesh.node_sets.find(set); s2 != mesh.node_sets.end()) ids = &s2->second;
        if (!ids || ids->size() < 2) r.fail("node_set", fmt::format("found \"{}\", expected a node set of at least 2 host nodes", set));
        // Ends: the two farthest nodes of the set.
        int a = (*ids)[0], b = (*ids)[0];
        double far = -1.0;
        for (int n : *ids) {
          const double d = norm2(mesh.nodes[n] - mesh.nodes[a]);
          if (d > far) { far = d; b = n; }
        }
        far = -1.0;
        for (int n : *ids) {
          const double d = norm2(mesh.nodes[n] - mesh.nodes[b]);
          if (d > far) { far = d; a = n; }
        }
        std::vector<std::pair<double, int>> on;
        const Vec<D> d = mesh.nodes[b] - mesh.nodes[a];
        for (int n : *ids) on.emplace_back(dot(mesh.nodes[n] - mesh.nodes[a], d), n);
        std::sort(on.begin(), on.end());
        for (size_t k = 0; k + 1 < on.size(); ++k) {
          tb.connectivity.push_back(on[k].second);
          tb.connectivity.push_back(on[k + 1].second);
        }
      }
      if (tb.connectivity.empty()) r.fail("host", fmt::format("no truss element found on part {}", host));
      mesh.blocks.push_back(std::move(tb));
    }

    // Drop nodes no element uses (a Gmsh file's other groups); remap the sets.
    drop_unused_nodes<D>(mesh);

    // Part options.
    std::vector<FePart> parts;
    for (size_t pi = 0; pi < specs.size(); ++pi) {
      const PartSpec& ps = specs[pi];
      const Params& t = *ps.table;
      FePart p;
      p.name = ps.name;
      const std::string mname = t.string("material");
      auto mit = materials.find(mname);
      if (mit == materials.end()) {
        std::vector<std::string> names;
        for (const auto& [k, v] : materials) names.push_back(k);
        t.fail("material", fmt::format("found \"{}\", which is not defined under [materials] (defined: {})", mname,
                                       known_groups(names)));
      }
      p.material = mit->second;
      bool has_truss = false, has_solid = false;
      for (const auto& b : mesh.blocks)
        if (b.part == static_cast<int>(pi)) (b.type == ElementType::Truss2 ? has_truss : has_solid) = true;
      if (has_truss) {
        double area_default = 0.0;
        if (ps.source >= 0) {
          const auto& ta = sources[ps.source].truss_area;
          if (auto it = ta.find(ps.group); it != ta.end()) area_default = it->second;
        }
        const Params& at = ps.rebar ? t.table("rebar") : t;
        p.truss_area = area_default > 0.0 ? at.positive("area", area_default) : at.positive("area");
        if (has_solid) t.fail("mesh", "a part holds either solids or trusses: expected one element kind per part");
      }
      if (t.has("hourglass")) {
        const Params& h = t.table("hourglass");
        p.hourglass.type = h.choice("type", "viscous", {"viscous", "stiffness"}) == "viscous"
                               ? HourglassOptions::Type::Viscous
                               : HourglassOptions::Type::Stiffness;
        p.hourglass.coefficient = h.number_in("coefficient", 0.1, 0.0, 1.0);
      }
      if (t.has("bulk_viscosity")) {
        const Params& q = t.table("bulk_viscosity");
        p.bulk_viscosity.quadratic = q.number_in("quadratic", p.bulk_viscosity.quadratic, 0.0, 10.0);
        p.bulk_viscosity.linear = q.number_in("linear", p.bulk_viscosity.linear, 0.0, 10.0);
      }
      if (t.has("erosion")) {
        const Params& e = t.table("erosion");
        p.erode_plastic_strain = e.number_in("plastic_strain", 0.0, 0.0, kInf);
        p.erode_volumetric_strain = e.number_in("volumetric_strain", 0.0, 0.0, kInf);
        if (p.erode_plastic_strain == 0.0 && p.erode_volumetric_strain == 0.0)
          e.fail("plastic_strain", "expected at least one positive limit: plastic_strain or volumetric_strain");
      }
      parts.push_back(std::move(p));
    }

    FeBody<D>* body = nullptr;
    try {
      auto owned = std::make_unique<FeBody<D>>("fe", mesh, parts, opt);
      body = owned.get();
      sim.other_bodies.push_back(std::move(owned));
    } catch (const std::invalid_argument& e) {
      part_tables.front()->fail("mesh", e.what());
    }

    // Initial velocities, per part on its nodes.
    for (size_t pi = 0; pi < specs.size(); ++pi) {
      const Params& t = *specs[pi].table;
      std::vector<uint8_t> mine(body->nodes.size(), 0);
      for (const auto& b : body->blocks)
        if (b.part == static_cast<int>(pi))
          for (int n : b.conn) mine[n] = 1;
      if (t.has("velocity")) {
        const Vec<D> v = read_vec<D>(t, "velocity");
        for (size_t i = 0; i < mine.size(); ++i)
          if (mine[i]) body->nodes.v[i] = v;
      }
      if (t.has("initial_velocity_field")) {
        const Params& f = t.table("initial_velocity_field");
        const std::string type = f.choice("type", {"cantilever_mode", "linear", "region"});
        if (type == "cantilever_mode") {
          const int ax = read_axis(f, "axis", D), dir = read_axis(f, "direction", D);
          if (ax == dir) f.fail("direction", "expected a direction normal to the beam axis");
          const double root_x = f.number("root"), len = f.positive("length"), amp = f.number("amplitude");
          const double tip = cantilever_mode(1.0);
          for (size_t i = 0; i < mine.size(); ++i)
            if (mine[i]) {
              const double s = std::clamp((body->nodes.x[i][ax] - root_x) / len, 0.0, 1.0);
              body->nodes.v[i][dir] += amp * cantilever_mode(s) / tip;
            }
        } else if (type == "region") {
          const Vec<D> lo = read_vec<D>(f, "min"), hi = read_vec<D>(f, "max"), v = read_vec<D>(f, "velocity");
          size_t hit = 0;
          for (size_t i = 0; i < mine.size(); ++i) {
            if (!mine[i]) continue;
            bool in = true;
            for (int k = 0; k < D; ++k) in = in && body->nodes.x[i][k] >= lo[k] && body->nodes.x[i][k] <= hi[k];
            if (in) { body->nodes.v[i] += v; ++hit; }
          }
          if (hit == 0) f.fail("min", "no node of the part lies in the region: expected min/max around some nodes");
        } else {
          const Vec<D> v0 = f.has("velocity") ? read_vec<D>(f, "velocity") : Vec<D>{};
          const auto G = f.rows("gradient", D);
          if (G.size() != static_cast<size_t>(D))
            f.fail("gradient", fmt::format("found {} rows, expected {} rows of {} numbers (1/s)", G.size(), D, D));
          std::vector<double> g;
          for (const auto& row : G) g.insert(g.end(), row.begin(), row.end());
          for (size_t i = 0; i < mine.size(); ++i)
            if (mine[i]) {
              Vec<D> v = v0;
              for (int a = 0; a < D; ++a)
                for (int b = 0; b < D; ++b) v[a] += g[a * D + b] * body->nodes.x[i][b];
              body->nodes.v[i] += v;
            }
        }
      }
    }

    // Summaries.
    const double rf = body->ring_factor();
    for (size_t pi = 0; pi < specs.size(); ++pi) {
      FePartSummary s;
      s.name = specs[pi].name;
      s.material = parts[pi].material->name();
      std::set<int> nn;
      for (const auto& b : body->blocks) {
        if (b.part != static_cast<int>(pi)) continue;
        s.element = b.type == ElementType::Truss2 ? "truss2"
                    : b.type == ElementType::Hex8 ? "hex8"
                                                  : (opt.axisymmetric ? "quad4 (axisymmetric)" : "quad4");
        s.elements += b.size();
        for (int n : b.conn) nn.insert(n);
        for (size_t e = 0; e < b.size(); ++e) {
          s.mass += b.mass[e] * rf;
          s.volume += (b.type == ElementType::Truss2 ? parts[pi].truss_area : 1.0) * b.vol0[e] * rf;
        }
      }
      s.nodes = nn.size();
      summaries.push_back(s);
    }
    return body;
  }
  return nullptr;
}

template <int D>
FeGauge<D> read_fe_gauge(const Params& g, const FeBody<D>* body) {
  const std::string name = g.string("name");
  const std::string part = g.string("part");
  if constexpr (D == 1) {
    g.fail("part", "FE gauges need dimension = 2 or 3");
  } else {
    const int pi = body ? body->part_index(part) : -1;
    if (pi < 0) g.fail("part", fmt::format("found \"{}\", expected a part defined under [[parts]]", part));
    const int given = (g.has("node_near") ? 1 : 0) + (g.has("element_near") ? 1 : 0) + (g.has("node_set") ? 1 : 0) +
                      (g.has("position") ? 1 : 0);
    if (given != 1) g.fail("node_near", "expected exactly one of node_near, element_near, node_set or position");
    auto fmt_x = [](const Vec<D>& x) {
      std::string s;
      for (int k = 0; k < D; ++k) s += fmt::format("{}{:.6g}", k ? ", " : "", x[k]);
      return s;
    };
    // Size of an element: its largest corner-to-corner distance at the start, m.
    auto element_size = [&](const FeBlock& b, size_t e) {
      const int npe = b.nodes_per();
      double s = 0.0;
      for (int a = 0; a < npe; ++a)
        for (int c = a + 1; c < npe; ++c)
          s = std::max(s, norm(body->nodes.x0[b.conn[e * npe + a]] - body->nodes.x0[b.conn[e * npe + c]]));
      return s;
    };
    if (g.has("position")) {  // a point of the part: attached (follow) or fixed in space
      const Vec<D> p = read_vec<D>(g, "position");
      const bool follow = g.boolean("follow", true);
      const auto [who, xi] = locate_point<D>(*body, pi, p, false);
      if (who == static_cast<size_t>(-1))
        g.fail("position", fmt::format("[{}] lies in no quad or hex element of part {}: the gauge is outside the part",
                                       fmt_x(p), part));
      return FeGauge<D>(name, who, xi, p, pi, follow,
                        fmt::format("point [{}] m of part {} ({}; element {} at the start)", fmt_x(p), part,
                                    follow ? "follows the material" : "fixed in space", who + 1));
    }
    if (g.has("follow") && !g.boolean("follow", true))
      g.fail("follow", "node and element gauges follow their material; for a point fixed in space give `position`");
    if (g.has("element_near")) {
      const Vec<D> p = read_vec<D>(g, "element_near");
      double best = kInf, size = 0.0;
      size_t who = 0;
      Vec<D> at{};
      for (const auto& b : body->blocks) {
        if (b.part != pi) continue;
        const int npe = b.nodes_per();
        for (size_t e = 0; e < b.size(); ++e) {
          Vec<D> c{};
          for (int k = 0; k < npe; ++k) c += (1.0 / npe) * body->nodes.x0[b.conn[e * npe + k]];
          const double d = norm2(c - p);
          if (d < best) { best = d; who = b.global_offset + e; at = c; size = element_size(b, e); }
        }
      }
      if (std::sqrt(best) > size)
        g.fail("element_near", fmt::format("[{}] is {:.4g} m from the nearest element centre of part {}, farther than "
                                           "the element's size {:.4g} m: the gauge is outside the part",
                                           fmt_x(p), std::sqrt(best), part, size));
      return FeGauge<D>(name, FeGauge<D>::Kind::Element, who,
                        fmt::format("element {} of part {}, centre at [{}] m", who + 1, part, fmt_x(at)));
    }
    std::vector<double> node_size(body->nodes.size(), 0.0);  // largest size of the part's elements at a node
    for (const auto& b : body->blocks)
      if (b.part == pi)
        for (size_t e = 0; e < b.size(); ++e) {
          const double sz = element_size(b, e);
          for (int a = 0; a < b.nodes_per(); ++a) {
            double& ns = node_size[b.conn[e * b.nodes_per() + a]];
            ns = std::max(ns, sz);
          }
        }
    size_t who = body->nodes.size();
    if (g.has("node_set")) {
      const std::string set = g.string("node_set");
      const auto* ids = body->find_node_set(part, set);
      if (ids)
        for (int n : *ids)
          if (node_size[n] > 0.0) { who = n; break; }
      if (who == body->nodes.size()) g.fail("node_set", fmt::format("found \"{}\", expected a node set with a node of part {}", set, part));
    } else {
      const Vec<D> p = read_vec<D>(g, "node_near");
      double best = kInf;
      for (size_t i = 0; i < node_size.size(); ++i) {
        if (!(node_size[i] > 0.0)) continue;
        const double d = norm2(body->nodes.x0[i] - p);
        if (d < best) { best = d; who = i; }
      }
      if (who < node_size.size() && std::sqrt(best) > node_size[who])
        g.fail("node_near", fmt::format("[{}] is {:.4g} m from the nearest node of part {}, farther than its elements' "
                                        "size {:.4g} m: the gauge is outside the part",
                                        fmt_x(p), std::sqrt(best), part, node_size[who]));
    }
    return FeGauge<D>(name, FeGauge<D>::Kind::Node, who,
                      fmt::format("node {} of part {}, initially at [{}] m", who + 1, part, fmt_x(body->nodes.x0[who])),
                      pi);
  }
}

template FeGauge<1> read_fe_gauge<1>(const Params&, const FeBody<1>*);
template FeGauge<2> read_fe_gauge<2>(const Params&, const FeBody<2>*);
template FeGauge<3> read_fe_gauge<3>(const Params&, const FeBody<3>*);

template FeBody<1>* build_fe<1>(const Params&, Simulation<1>&, const std::map<std::string, std::shared_ptr<const Material>>&,
                                std::vector<FePartSummary>&);
template FeBody<2>* build_fe<2>(const Params&, Simulation<2>&, const std::map<std::string, std::shared_ptr<const Material>>&,
                                std::vector<FePartSummary>&);
template FeBody<3>* build_fe<3>(const Params&, Simulation<3>&, const std::map<std::string, std::shared_ptr<const Material>>&,
                                std::vector<FePartSummary>&);

}  // namespace bastion
