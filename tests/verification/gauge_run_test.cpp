// Gauges against elastic wave theory, through the real `bastion run`:
//  * SPH, 1D steel bar hit by a 50 mm striker of the same steel at 10 m/s: the pulse carries
//    V/2 = 5 m/s and rho c V / 2 = 229 MPa for 2 L / c, so every bar point ends displaced by
//    (V/2)(2 L / c) = 85.7 um (momentum: the striker's m V spread over rho c per unit area).
//    A fixed gauge and a material (follow = true) gauge at x = 0.7 m must both record it.
//  * FE, 2D plane-strain column (examples/fe-column-wave.toml): the nodes of the top 0.1 m start
//    at 10 m/s; with lumped masses they carry the momentum of 0.105 m (ten full nodes and the
//    half-mass top node, 0.01 m apart), so 5 m/s runs down for 2 (0.105 m) / c and every point
//    ends displaced by 180.2 um (momentum over rho c). Point gauges (fixed and following) at
//    y = 1.0 m and the node gauge there agree with it and with each other. Their peaks carry the
//    overshoot of the discrete wave front (lumped-mass quads ring behind a step: 5.39 m/s and
//    247 MPa measured against 5 m/s and 229 MPa), so peaks are checked to 10 % of the plateau.
// Also: a gauge outside the model is an input error at `bastion check`, naming the gauge.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/harness.hpp"

namespace fs = std::filesystem;

namespace {
using bastion::test::run_capture;

std::string read(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

/// The example with extra TOML appended, written to a temporary scenario.
fs::path scenario(const std::string& example, const std::string& extra, const std::string& tag) {
  const fs::path dir = fs::temp_directory_path() / ("bastion_gauges_" + tag);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "s.toml") << read(bastion::test::source_path("examples/" + example + ".toml")) << "\n" << extra;
  return dir;
}

nlohmann::json run(const fs::path& dir) {
  int rc = -1;
  const std::string log = run_capture(std::string(BASTION_BINARY) + " run " + (dir / "s.toml").string() + " --out " +
                                          (dir / "out").string() + " --quiet --threads 1",
                                      &rc);
  EXPECT_EQ(rc, 0) << log;
  return nlohmann::json::parse(read((dir / "out" / "summary.json").string()));
}
}  // namespace

TEST(Gauges, SphFixedAndMaterialGaugesRecordTheElasticPulse) {
  const double c = std::sqrt((1.6e11 + 4.0 / 3.0 * 8.0e10) / 7850.0);  // 5832 m/s
  const double v = 5.0, sigma = 7850.0 * c * v, u = v * 2.0 * 0.05 / c;
  const auto dir = scenario("elastic-bar", R"(
[[gauges]]
name = "fixed"
position = [0.7]

[[gauges]]
name = "material"
position = [0.7]
follow = true
)", "sph");
  const auto s = run(dir);
  for (const char* g : {"fixed", "material"}) {
    const auto& m = s["gauges"][g];
    EXPECT_EQ(m["kind"], std::string(g) == "fixed" ? "sph_fixed" : "sph_particle");
    // The arrival time (0.65 m at c) is a front position: within two particle spacings.
    const double t_arrive = 0.65 / c;
    EXPECT_GT(m["peak_velocity"]["time_s"].get<double>(), t_arrive);
    EXPECT_LT(m["peak_velocity"]["time_s"].get<double>(), t_arrive + 2.0 * 0.05 / c);
    EXPECT_NEAR(m["peak_velocity_x"]["value"].get<double>(), v, 0.05 * v) << g;
    EXPECT_NEAR(m["peak_stress_xx"]["value"].get<double>(), -sigma, 0.05 * sigma) << g;
    EXPECT_NEAR(m["residual_displacement_x"]["value"].get<double>(), u, 0.02 * u) << g;
    EXPECT_NEAR(m["peak_displacement"]["value"].get<double>(), u, 0.03 * u) << g;
  }
  // The CSV carries displacement, overpressure and impulse columns; the listing the peaks.
  const std::string csv = read((dir / "out" / "gauge_material.csv").string());
  EXPECT_NE(csv.find("follows particle"), std::string::npos);
  EXPECT_NE(csv.find(",ux,uy,uz,overpressure,impulse"), std::string::npos);
  EXPECT_NE(read((dir / "out" / "listing.txt").string()).find("gauge material: peak velocity"), std::string::npos);
}

TEST(Gauges, FePointGaugesFixedAndFollowingAgreeWithTheNodeGauge) {
  const double c = std::sqrt((1.6e11 + 4.0 / 3.0 * 8.0e10) / 7850.0);
  const double v = 5.0, sigma = 7850.0 * c * v, u = v * 2.0 * 0.105 / c;
  const auto dir = scenario("fe-column-wave", R"(
[[gauges]]
name = "point_fixed"
part = "column"
position = [0.025, 1.0]
follow = false

[[gauges]]
name = "point_material"
part = "column"
position = [0.025, 1.0]

[[gauges]]
name = "node"
part = "column"
node_near = [0.025, 1.0]
)", "fe");
  const auto s = run(dir);
  const auto& ref = s["gauges"]["node"];
  for (const char* g : {"point_fixed", "point_material", "node"}) {
    const auto& m = s["gauges"][g];
    EXPECT_NEAR(m["residual_displacement_y"]["value"].get<double>(), -u, 0.01 * u) << g;
    EXPECT_NEAR(m["residual_displacement_x"]["value"].get<double>(), 0.0, 1e-3 * u) << g;
    EXPECT_NEAR(m["peak_velocity_y"]["value"].get<double>(), -v, 0.1 * v) << g;
    // The node sits at the point: the three see the same wave (the point interpolates its element).
    EXPECT_NEAR(m["peak_velocity_y"]["value"].get<double>(), ref["peak_velocity_y"]["value"].get<double>(), 0.02 * v) << g;
    EXPECT_NEAR(m["peak_velocity_y"]["time_s"].get<double>(), ref["peak_velocity_y"]["time_s"].get<double>(), 0.02 / c) << g;
  }
  for (const char* g : {"point_fixed", "point_material"}) {
    const auto& m = s["gauges"][g];
    EXPECT_NEAR(m["peak_stress_yy"]["value"].get<double>(), -sigma, 0.1 * sigma) << g;
  }
  // The fixed point and the material point are 0.18 mm apart at the end: the same element.
  EXPECT_NEAR(s["gauges"]["point_fixed"]["peak_stress_yy"]["value"].get<double>(),
              s["gauges"]["point_material"]["peak_stress_yy"]["value"].get<double>(), 0.01 * sigma);
  EXPECT_EQ(s["gauges"]["point_fixed"]["kind"], "fe_point_fixed");
  EXPECT_EQ(s["gauges"]["point_material"]["kind"], "fe_point_material");
  // A node gauge's stress is the mean of its elements (the two rows either side of y = 1.0).
  EXPECT_NEAR(s["gauges"]["node"]["peak_stress_yy"]["value"].get<double>(),
              s["gauges"]["point_material"]["peak_stress_yy"]["value"].get<double>(), 0.03 * sigma);
}

TEST(Gauges, AGaugeOutsideTheModelIsAnErrorAtCheck) {
  struct Case { const char* example; const char* gauge; const char* key; };
  const Case cases[] = {
      {"elastic-bar", "[[gauges]]\nname = \"far\"\nposition = [1.5]\n", "gauges[2].position"},
      {"fe-column-wave", "[[gauges]]\nname = \"far\"\npart = \"column\"\nposition = [0.5, 1.0]\n", "gauges[2].position"},
      {"fe-column-wave", "[[gauges]]\nname = \"far\"\npart = \"column\"\nnode_near = [0.5, 1.0]\n", "gauges[2].node_near"},
      {"fe-column-wave", "[[gauges]]\nname = \"far\"\npart = \"column\"\nelement_near = [0.5, 1.0]\n",
       "gauges[2].element_near"},
  };
  int k = 0;
  for (const auto& c : cases) {
    const auto dir = scenario(c.example, c.gauge, "outside" + std::to_string(k++));
    int rc = -1;
    const std::string log = run_capture(std::string(BASTION_BINARY) + " check " + (dir / "s.toml").string(), &rc);
    EXPECT_EQ(rc, 2) << log;
    EXPECT_NE(log.find(c.key), std::string::npos) << log;
    EXPECT_NE(log.find("outside"), std::string::npos) << log;
  }
}
