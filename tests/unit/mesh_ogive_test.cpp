// Tangent-ogive mesh generator (geometry/ogive.hpp): the closed-form volume against numerical
// integration of the profile, mesh volume (rigid-body mass at density 1) converging to it with
// refinement in 2D and 3D, half and quarter models the right fraction, nose length, tip, axis
// and extents, surface node spacing, the dam-head projectile mass, and input errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/error.hpp"
#include "fem/rigid_body.hpp"
#include "geometry/mesh_input.hpp"
#include "geometry/ogive.hpp"
#include "io/toml_params.hpp"

namespace bastion {
namespace {

OgiveSpec forrestal(double size) {
  OgiveSpec g;
  g.diameter = 0.0762;
  g.crh = 3.0;
  g.shank_length = 0.53 - g.nose_length();
  g.tip = {0.1, 0.2, -0.3};
  g.size = size;
  return g;
}

template <int D>
double mesh_volume(const OgiveSpec& g) {
  const Mesh<D> m = ogive_mesh<D>(g);
  RigidBody<D> rb("p", m, std::vector<double>(m.part_names.size(), 1.0), RigidBodyOptions{});
  return rb.mass();
}

// Composite Simpson of f on [0, L] with n (even) intervals.
template <class F>
double simpson(F f, double L, int n) {
  double s = f(0.0) + f(L);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f(L * i / n);
  return s * L / (3.0 * n);
}

TEST(OgiveMesh, ClosedFormVolumeMatchesIntegratedProfile) {
  for (double crh : {0.5, 1.0, 3.0, 4.25}) {
    OgiveSpec g = forrestal(0.01);
    g.crh = crh;
    g.shank_length = 0.2;
    const double L = g.nose_length(), a = g.radius();
    EXPECT_NEAR(L, a * std::sqrt(4.0 * crh - 1.0), 1e-15);
    EXPECT_NEAR(g.profile_radius(0.0), 0.0, 1e-12);
    EXPECT_NEAR(g.profile_radius(L), a, 1e-12);
    const double v3 = std::numbers::pi * simpson([&](double s) { return std::pow(g.profile_radius(s), 2); }, L, 20000) +
                      std::numbers::pi * a * a * 0.2;
    const double v2 = 2.0 * simpson([&](double s) { return g.profile_radius(s); }, L, 20000) + 2.0 * a * 0.2;
    EXPECT_NEAR(g.volume(3) / v3, 1.0, 1e-9) << crh;
    EXPECT_NEAR(g.volume(2) / v2, 1.0, 1e-7) << crh;  // sqrt-like r near the tip for crh 0.5
  }
}

TEST(OgiveMesh, VolumeConvergesWithRefinement2D3D) {
  for (int D : {2, 3}) {
    for (bool partial : {false, true}) {
      double prev = 1.0;
      for (double h : {0.008, 0.004, 0.002}) {
        if (D == 3 && h < 0.004 && !partial) continue;  // keep the test fast
        OgiveSpec g = forrestal(h);
        g.partial = partial;
        const double v = D == 2 ? mesh_volume<2>(g) : mesh_volume<3>(g);
        const double err = std::abs(v / g.volume(D) - 1.0);
        std::printf("D %d %s size %.4f: volume %.6e (exact %.6e), relative error %.2e\n", D,
                    partial ? (D == 2 ? "half" : "quarter") : "full", h, v, g.volume(D), err);
        EXPECT_LT(err, 0.6 * prev);  // second order in h: ~1/4 per halving
        EXPECT_LT(err, D == 2 ? 2e-3 : 1.5e-2);
        prev = err;
      }
    }
  }
  // Half / quarter are the right fraction of the full mesh.
  OgiveSpec g = forrestal(0.004);
  const double v2 = mesh_volume<2>(g), v3 = mesh_volume<3>(g);
  g.partial = true;
  EXPECT_NEAR(mesh_volume<2>(g) / v2, 0.5, 1e-12);
  EXPECT_NEAR(mesh_volume<3>(g) / v3, 0.25, 1e-12);
}

TEST(OgiveMesh, TipAxisExtentsAndSurfaceSpacing) {
  OgiveSpec g = forrestal(0.002);
  g.axis = 0;
  g.sign = 1;  // nose along +x
  const Mesh<3> m = ogive_mesh<3>(g);
  EXPECT_EQ(m.node_sets.at("tip").size(), 1u);
  const Vec<3> tip = m.nodes[m.node_sets.at("tip")[0]];
  for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(tip[k], g.tip[k]);
  double xmin = 1e9, xmax = -1e9, rmax = 0.0;
  for (const auto& x : m.nodes) {
    xmin = std::min(xmin, x[0]);
    xmax = std::max(xmax, x[0]);
    const double r = std::hypot(x[1] - g.tip[1], x[2] - g.tip[2]);
    rmax = std::max(rmax, r);
    // Every node inside the body of revolution (surface nodes on it).
    EXPECT_LE(r, g.profile_radius(g.tip[0] - x[0]) + 1e-12);
  }
  EXPECT_NEAR(xmax, g.tip[0], 1e-15);
  EXPECT_NEAR(xmax - xmin, 0.53, 1e-12);
  EXPECT_NEAR(rmax, g.radius(), 1e-12);
  for (const auto& x : m.node_sets.count("base") ? m.node_sets.at("base") : std::vector<int>{})
    EXPECT_NEAR(m.nodes[x][0], g.tip[0] - 0.53, 1e-12);
  // Surface spacing: the 2D outline's consecutive nodes are within the size (nose arc, shank).
  OgiveSpec h = forrestal(0.002);
  const Mesh<2> m2 = ogive_mesh<2>(h);
  std::vector<std::pair<double, double>> side;  // (s, r) of the nodes with x - tip_x = +r(s)
  for (const auto& x : m2.nodes) {
    const double s = h.tip[1] - x[1], r = x[0] - h.tip[0];
    if (std::abs(r - h.profile_radius(s)) < 1e-12) side.push_back({s, r});
  }
  std::sort(side.begin(), side.end());
  double worst = 0.0;
  for (size_t i = 1; i < side.size(); ++i)
    worst = std::max(worst, std::hypot(side[i].first - side[i - 1].first, side[i].second - side[i - 1].second));
  std::printf("2D outline: %zu nodes on one side, largest spacing %.3e m (size %.3e)\n", side.size(), worst, h.size);
  EXPECT_LE(worst, h.size * 1.0001);
  EXPECT_GT(worst, 0.5 * h.size);
}

TEST(OgiveMesh, DamHeadProjectileMass) {
  // Seed 001 dam head: rigid ogive CRH 3, d 0.37 m, length 3.2 m, 7830 kg/m3, quoted 2130 kg.
  OgiveSpec g;
  g.diameter = 0.37;
  g.crh = 3.0;
  g.shank_length = 3.2 - g.nose_length();
  g.size = 0.03;
  const Mesh<3> m = ogive_mesh<3>(g);
  RigidBody<3> rb("dam", m, {7830.0}, RigidBodyOptions{});
  const double exact = 7830.0 * g.volume(3);
  std::printf("dam-head ogive: nose length %.4f m, solid mass %.1f kg (mesh %.1f kg), paper 2130 kg\n",
              g.nose_length(), exact, rb.mass());
  EXPECT_NEAR(exact, 2460.0, 1.0);  // a solid steel ogive of these dimensions: not 2130 kg
  EXPECT_NEAR(rb.mass() / exact, 1.0, 5e-3);
  // Centre on the axis, behind the nose.
  EXPECT_NEAR(rb.center()[0], 0.0, 1e-9);
  EXPECT_GT(rb.center()[1], 1.0);  // nose along -y from the origin: the body lies at y > 0
}

std::string key_of_error(const std::string& body, int D = 2) {
  const std::string text = "[m]\ntype = \"ogive\"\n" + body;
  try {
    Params p = parse_toml_params(text, "ogive.toml");
    if (D == 2) {
      mesh_from_params<2>(p.table("m"), "p");
    } else {
      mesh_from_params<3>(p.table("m"), "p");
    }
    p.table("m").finish();
  } catch (const InputError& e) {
    std::printf("InputError: %s\n", e.what());
    return e.key();
  }
  return "";
}

TEST(OgiveMesh, ScenarioTableAndErrors) {
  const std::string ok = "diameter = 0.0762\ncrh = 3.0\ntip = [0.0, 0.1]\n";
  EXPECT_EQ(key_of_error(ok + "length = 0.53\nsize = 0.005\n"), "");
  EXPECT_EQ(key_of_error(ok + "shank_length = 0.2\ncells = [10, 8, 3]\nhalf = true\naxis = \"x\"\n"), "");
  EXPECT_EQ(key_of_error(ok + "length = 0.1\nsize = 0.005\n"), "m.length");  // shorter than the nose
  EXPECT_EQ(key_of_error(ok + "size = 0.005\n"), "m.length");
  EXPECT_EQ(key_of_error(ok + "length = 0.53\nsize = 0.005\ncells = [1, 1, 1]\n"), "m.size");
  EXPECT_EQ(key_of_error(ok + "length = 0.53\ncells = [10, 0, 3]\n"), "m.cells");
  EXPECT_EQ(key_of_error(ok + "length = 0.53\nsize = 0.005\naxis = \"z\"\n"), "m.axis");
  EXPECT_EQ(key_of_error(ok + "length = 0.53\nsize = 0.005\nquarter = true\n"), "m.quarter");
  EXPECT_EQ(key_of_error("diameter = 0.0762\ncrh = 0.3\ntip = [0.0, 0.1]\nlength = 0.53\nsize = 0.005\n"), "m.crh");
  EXPECT_EQ(key_of_error(ok + "length = 0.53\nsize = 0.005\ncolour = 1\n"), "m.colour");
  EXPECT_EQ(key_of_error("diameter = 0.0762\ncrh = 3.0\ntip = [0.0, 0.1, 0.0]\nlength = 0.53\nsize = 0.01\nquarter = true\n", 3), "");
  EXPECT_EQ(key_of_error("diameter = 0.0762\ncrh = 3.0\ntip = [0.0, 0.1]\nlength = 0.53\nsize = 0.01\n", 3), "m.tip");
  // The cells form gives the counts asked for: 10 nose + 1 shank layers, 3 cells per radius at the base.
  Params p = parse_toml_params("[m]\ntype = \"ogive\"\n" + ok + "shank_length = 0.2\ncells = [10, 1, 3]\n", "o.toml");
  const Mesh<2> m = mesh_from_params<2>(p.table("m"), "p").mesh;
  EXPECT_EQ(m.node_sets.at("base").size(), 7u);
  EXPECT_EQ(m.part_names[0], "p");
}

}  // namespace
}  // namespace bastion
