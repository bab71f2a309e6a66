#pragma once
// Test helpers: load an example scenario, change a few keys, build and run it in-process.
#include <sys/wait.h>

#include <cstdio>
#include <string>

#include "core/params.hpp"
#include "io/toml_params.hpp"
#include "model/build.hpp"

namespace bastion::test {

inline std::string source_path(const std::string& rel) { return std::string(BASTION_SOURCE_DIR) + "/" + rel; }

/// Run a shell command (the real `bastion` binary), return its stdout and stderr; *status gets
/// its exit code.
inline std::string run_capture(const std::string& cmd, int* status) {
  std::string out;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int rc = pclose(p);
  if (status) *status = WEXITSTATUS(rc);
  return out;
}

inline Params load_example(const std::string& name) { return read_toml_params(source_path("examples/" + name)); }

/// Mutable access to a sub-table (tests override scenario keys in place).
inline Params& sub(Params& p, const std::string& key) { return const_cast<Params&>(p.table(key)); }

inline void set_number(Params& table, const std::string& key, double v) { table.set(key, v, SourceLoc{"test override"}); }

/// Set `key` = v in every [[bodies]] table.
inline void set_all_bodies(Params& root, const std::string& key, double v) {
  for (auto& b : root.tables("bodies")) b->set(key, v, SourceLoc{"test override"});
}

}  // namespace bastion::test
