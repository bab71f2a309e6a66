// Checkpoint file format (io/checkpoint.hpp): round trip of named records, and the refusals of
// a truncated, corrupt, foreign, other-scenario or other-dimension file and of a record read
// under another name or element size, each an InputError naming the file.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "core/error.hpp"
#include "core/vec.hpp"
#include "io/checkpoint.hpp"

using namespace bastion;

namespace {
std::string tmp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("bastion_ckpt_" + std::to_string(::getpid()) + "_" + name)).string();
}
std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
void spit(const std::string& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }
void expect_refused(const std::string& path, int dim, uint64_t hash, const std::string& text) {
  try {
    read_checkpoint(path, dim, hash, "s.toml");
    ADD_FAILURE() << "accepted " << path;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}
}  // namespace

TEST(Checkpoint, RoundTripAndRefusals) {
  std::vector<Vec<3>> x{{{1.0, 2.0, 3.0}}, {{-4.0, 5.5, 1e-300}}};
  std::vector<uint8_t> st{1, 0, 7};
  double t = 1.25e-3;
  std::string name = "block";
  CheckpointWriter w;
  w.section("sph");
  w.array("x", x);
  w.array("status", st);
  w.value("time", t);
  w.text("name", name);
  const std::string path = tmp_path("a.bcp");
  write_checkpoint(path, 3, 0x1234, w.payload());
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));

  const CheckpointFile f = read_checkpoint(path, 3, 0x1234, "s.toml");
  CheckpointReader r(f);
  std::vector<Vec<3>> x2;
  std::vector<uint8_t> st2;
  double t2 = 0.0;
  std::string n2;
  r.section("sph");
  r.array("x", x2);
  r.array("status", st2);
  r.value("time", t2);
  r.text("name", n2);
  EXPECT_TRUE(r.at_end());
  ASSERT_EQ(x2.size(), 2u);
  EXPECT_EQ(x2[1][2], 1e-300);
  EXPECT_EQ(st2, st);
  EXPECT_EQ(t2, t);
  EXPECT_EQ(n2, "block");

  // By section and name, in any order (start_from).
  CheckpointSections secs(f);
  EXPECT_TRUE(secs.has("sph"));
  auto sr = secs.reader("sph");
  double t3 = 0.0;
  sr->value("time", t3);
  EXPECT_EQ(t3, t);

  // Read under another name or element size: refused, naming both.
  {
    CheckpointReader r2(f);
    r2.section("sph");
    std::vector<double> wrong;
    try {
      r2.array("x", wrong);
      ADD_FAILURE() << "element size not checked";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("24-byte elements, expected 8"), std::string::npos) << e.what();
    }
    CheckpointReader r3(f);
    try {
      r3.section("fe");
      ADD_FAILURE() << "section not checked";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("'fe'"), std::string::npos) << e.what();
    }
  }

  const std::string good = slurp(path);
  expect_refused(path, 3, 0x9999, "written by a different scenario");
  expect_refused(path, 2, 0x1234, "written by a 3D run, the scenario is 2D");
  const std::string bad = tmp_path("bad.bcp");
  for (size_t cut : {size_t(10), size_t(39), good.size() - 1}) {
    spit(bad, good.substr(0, cut));
    expect_refused(bad, 3, 0x1234, cut < 16 ? "not a Bastion checkpoint" : "truncated");
  }
  spit(bad, good + "x");
  expect_refused(bad, 3, 0x1234, "trailing bytes");
  for (size_t at : {size_t(50), good.size() / 2, good.size() - 3}) {
    std::string c = good;
    c[at] ^= 0x20;
    spit(bad, c);
    expect_refused(bad, 3, 0x1234, "corrupt");
  }
  spit(bad, "[run]\ndimension = 3\n");
  expect_refused(bad, 3, 0x1234, "not a Bastion checkpoint");
  std::filesystem::remove(path);
  std::filesystem::remove(bad);
}
