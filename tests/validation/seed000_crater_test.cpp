// Seed 000 crater and camouflet (examples/seed000/crater-d1.toml, crater-d2.toml) at the
// test's coarse resolution: 100 mm soil particles, 45 mm charge particles (80.3 kg realised,
// +0.3 %), run to the examples' end time, 0.15 s. The solver's own measurements
// (analysis/crater.hpp) are judged against the seed's Henrych values:
//   d = 1 m: apparent crater diameter 3.67 m (seed's AUTODYN: about 3.8 m), within 10 %;
//   d = 2 m: cavity diameter 4.18 m (seed's run: about 4.2 m), within 10 %.
// Energy: the balance closes within 1 %. docs/validation.md has the numbers at both resolutions.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "io/toml_params.hpp"
#include "support/harness.hpp"

using namespace bastion;

static const int kOneThread = (omp_set_num_threads(1), 0);

namespace {

std::string coarse(const std::string& example) {
  std::ifstream in(test::source_path("examples/seed000/" + example));
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  auto replace = [&s](const std::string& from, const std::string& to) {
    const auto k = s.find(from);
    EXPECT_NE(k, std::string::npos) << from;
    if (k != std::string::npos) s.replace(k, from.size(), to);
  };
  replace("spacing = 0.05                 # m", "spacing = 0.1                  # m");
  replace("spacing = 0.025                # m", "spacing = 0.045                # m");
  replace("output_interval = 5.0e-3", "output_interval = 0.0");
  return s;
}

CraterResult run(const std::string& example, double* energy_error) {
  const Params root = parse_toml_params(coarse(example), example + " (coarse)");
  Model<2> model = build_model<2>(root);
  auto& sim = *model.sim;
  sim.initialize();
  sim.advance_to();
  *energy_error = sim.energy_error();
  const CraterResult c = model.crater->measure(sim.sph->p);
  std::printf("%s: %ld cycles to %.3f s, energy error %.2e\n  apparent crater %.3f m across, %.3f m deep; true crater "
              "%.3f m, %.3f m deep; %zu particles airborne\n  cavity: found %d, vented %d, width %.3f m, height %.3f m, "
              "equivalent diameter %.3f m\n",
              example.c_str(), sim.cycle, sim.time, *energy_error, c.apparent.diameter, c.apparent.depth,
              c.true_crater.diameter, c.true_crater.depth, c.airborne, c.cavity_found, c.vented, c.cavity_width,
              c.cavity_height, c.cavity_equivalent_diameter);
  return c;
}

}  // namespace

TEST(Seed000Crater, ApparentCraterAtOneMetre) {
  double err = 0.0;
  const CraterResult c = run("crater-d1.toml", &err);
  EXPECT_LT(std::abs(err), 0.01);
  EXPECT_NEAR(c.apparent.diameter / 3.67, 1.0, 0.10);
}

TEST(Seed000Crater, CamoufletAtTwoMetres) {
  double err = 0.0;
  const CraterResult c = run("crater-d2.toml", &err);
  EXPECT_LT(std::abs(err), 0.01);
  EXPECT_TRUE(c.cavity_found);
  EXPECT_NEAR(c.cavity_width / 4.18, 1.0, 0.10);
}
