// --set KEY=VALUE overrides (io/overrides.hpp, Params::override_path): paths into tables and
// arrays of tables, kind checks against the scenario, and typos caught by finish().
#include <gtest/gtest.h>

#include "io/overrides.hpp"
#include "io/toml_params.hpp"

using namespace bastion;

namespace {
const char* kScenario = R"(
[run]
end_time = 1e-3
[[bodies]]
name = "soil"
spacing = 0.05
position = [0.0, -2.0]
[[bodies]]
name = "tnt"
spacing = 0.01
)";

std::string message(Params& root, const std::string& arg) {
  try {
    apply_overrides(root, std::vector<std::string>{arg});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Overrides, SetsNumbersArraysAndTablesInArraysByIndexAndName) {
  Params root = parse_toml_params(kScenario, "s.toml");
  apply_overrides(root, std::vector<std::string>{"run.end_time=2e-3", "bodies[1].spacing=0.02",
                                                 "bodies[soil].position=[0, -3.5]", "bodies[0].name=\"ground\""});
  EXPECT_DOUBLE_EQ(root.table("run").number("end_time"), 2e-3);
  const auto bodies = root.tables("bodies");
  EXPECT_DOUBLE_EQ(bodies[1]->number("spacing"), 0.02);
  EXPECT_DOUBLE_EQ(bodies[0]->number("spacing"), 0.05);  // untouched
  EXPECT_EQ(bodies[0]->numbers("position", 2), (std::vector<double>{0.0, -3.5}));
  EXPECT_EQ(bodies[0]->string("name"), "ground");
  // The overridden value says where it came from.
  EXPECT_EQ(root.table("run").loc("end_time").str(), "--set run.end_time=2e-3");
}

TEST(Overrides, NewKeysAndSubTablesAreCreatedAndBareWordsAreStrings) {
  Params root = parse_toml_params(kScenario, "s.toml");
  apply_overrides(root, std::vector<std::string>{"sph.alpha=0.2", "materials.soil.preset=SAND-DRY"});
  EXPECT_DOUBLE_EQ(root.table("sph").number("alpha"), 0.2);
  EXPECT_EQ(root.table("materials").table("soil").string("preset"), "SAND-DRY");
}

TEST(Overrides, WrongKindOrBadPathIsAnErrorNamingTheKey) {
  Params root = parse_toml_params(kScenario, "s.toml");
  std::string m = message(root, "run.end_time=soon");  // a string where the file has a number
  EXPECT_NE(m.find("run.end_time"), std::string::npos) << m;
  EXPECT_NE(m.find("a number"), std::string::npos) << m;
  m = message(root, "bodies[2].spacing=0.1");
  EXPECT_NE(m.find("bodies[2]"), std::string::npos) << m;
  EXPECT_NE(m.find("out of range"), std::string::npos) << m;
  m = message(root, "bodies[rock].spacing=0.1");
  EXPECT_NE(m.find("soil, tnt"), std::string::npos) << m;
  m = message(root, "run.end_time.x=1");  // through a number
  EXPECT_NE(m.find("run.end_time"), std::string::npos) << m;
  m = message(root, "gauges[0].name=\"a\"");  // no such array
  EXPECT_NE(m.find("gauges"), std::string::npos) << m;
  m = message(root, "spacing");  // no '='
  EXPECT_NE(m.find("KEY=VALUE"), std::string::npos) << m;
  m = message(root, "bodies[0].position=[0, ");  // broken TOML
  EXPECT_NE(m.find("not a TOML value"), std::string::npos) << m;
}

TEST(Overrides, ATypoIsRejectedByFinishNamingTheKeyAndTheSet) {
  Params root = parse_toml_params(kScenario, "s.toml");
  apply_overrides(root, std::vector<std::string>{"bodies[0].spacng=0.02"});
  for (const auto& b : root.tables("bodies")) {
    b->touch("name");
    b->touch("spacing");
    b->touch("position");
  }
  root.table("run").touch("end_time");
  try {
    root.finish();
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bodies[0].spacng"), std::string::npos) << m;
    EXPECT_NE(m.find("--set bodies[0].spacng=0.02"), std::string::npos) << m;
  }
}
