// FE examples through the real `bastion run` command: NORMAL TERMINATION, result.pvd lists the
// FE body's .vtu files (part 1), VTK's own XML reader (tests/data/read_vtk.py, the code ParaView
// uses) opens the last one and finds the documented arrays, matsum.csv and the FE gauge CSVs
// have rows, summary.json counts the elements. Also `bastion check` prints the FE counts.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/harness.hpp"

namespace {
using bastion::test::run_capture;

size_t data_rows(const std::string& path) {
  std::ifstream f(path);
  std::string line;
  size_t n = 0;
  while (std::getline(f, line))
    if (!line.empty() && line[0] != '#') ++n;
  return n > 0 ? n - 1 : 0;  // minus the header
}

void run_example(const std::string& name, size_t elements, const std::vector<std::string>& gauges) {
  namespace fs = std::filesystem;
  const fs::path out = fs::temp_directory_path() / ("bastion_fe_" + name);
  fs::remove_all(out);
  int rc = -1;
  const std::string log = run_capture(std::string(BASTION_BINARY) + " run " +
                                          bastion::test::source_path("examples/" + name + ".toml") + " --out " +
                                          out.string() + " --quiet --threads 1",
                                      &rc);
  ASSERT_EQ(rc, 0) << log;
  EXPECT_NE(log.find("NORMAL TERMINATION"), std::string::npos) << log;
  // The collection.
  int prc = -1;
  const auto pvd = nlohmann::json::parse(
      run_capture("/usr/bin/python3 -E -s " + bastion::test::source_path("tests/data/read_vtk.py") + " pvd " +
                      (out / "result.pvd").string(),
                  &prc));
  ASSERT_EQ(prc, 0);
  std::string last;
  size_t fe_files = 0;
  for (const auto& d : pvd["datasets"])
    if (d["part"] == 1) {
      ++fe_files;
      last = d["file"];
    }
  EXPECT_GE(fe_files, 2u);
  // The last .vtu through VTK's reader.
  const std::string js = run_capture("/usr/bin/python3 -E -s " + bastion::test::source_path("tests/data/read_vtk.py") +
                                         " vtk " + (out / last).string(),
                                     &prc);
  ASSERT_EQ(prc, 0) << js.substr(0, 500);
  const auto v = nlohmann::json::parse(js);
  EXPECT_EQ(v["cells"]["types"].size(), elements);
  for (const char* a : {"velocity", "displacement"}) {
    ASSERT_TRUE(v["point_data"].contains(a)) << a;
    EXPECT_EQ(v["point_data"][a]["shape"][1], 3);
  }
  for (const char* a : {"stress", "pressure", "plastic_strain", "damage", "status", "part_id", "density"}) {
    ASSERT_TRUE(v["cell_data"].contains(a)) << a;
    EXPECT_EQ(v["cell_data"][a]["shape"][0], elements) << a;
  }
  EXPECT_EQ(v["cell_data"]["stress"]["shape"][1], 6);
  for (double x : v["cell_data"]["stress"]["values"]) ASSERT_TRUE(std::isfinite(x));
  EXPECT_GT(data_rows((out / "matsum.csv").string()), 2u);
  for (const auto& g : gauges) EXPECT_GT(data_rows((out / ("gauge_" + g + ".csv")).string()), 2u) << g;
  std::ifstream sj(out / "summary.json");
  const auto summary = nlohmann::json::parse(sj);
  EXPECT_EQ(summary["termination"], "NORMAL");
  EXPECT_EQ(summary["elements"], elements);
  std::printf("%s: %zu .vtu files, last %s read by VTK (%zu cells), %.3g element-steps/s\n", name.c_str(), fe_files,
              last.c_str(), elements, summary.value("element_steps_per_second", 0.0));
  fs::remove_all(out);
}
}  // namespace

TEST(FeRunCommand, ColumnWave) { run_example("fe-column-wave", 1000, {"y1.5", "y0.5"}); }
TEST(FeRunCommand, ThickCylinder) { run_example("thick-cylinder-axisymmetric", 40, {"inner", "inner_element"}); }
TEST(FeRunCommand, RcBlockTension) { run_example("rc-block-tension", 340, {"concrete_mid", "bar_mid"}); }

TEST(FeRunCommand, CheckPrintsFeCounts) {
  int rc = -1;
  const std::string log = run_capture(
      std::string(BASTION_BINARY) + " check " + bastion::test::source_path("examples/rc-block-tension.toml"), &rc);
  ASSERT_EQ(rc, 0) << log;
  EXPECT_NE(log.find("FE nodes: 525, FE elements: 340"), std::string::npos) << log;
  EXPECT_NE(log.find("truss2"), std::string::npos) << log;
  EXPECT_NE(log.find("controlled by element"), std::string::npos) << log;
}
