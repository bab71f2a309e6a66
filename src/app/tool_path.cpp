#include "app/tool_path.hpp"

#include <filesystem>
#include <vector>

#include "bastion_version.hpp"

namespace bastion {

std::string find_tool(const std::string& name) {
  namespace fs = std::filesystem;
  std::vector<fs::path> candidates;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    candidates.push_back(exe.parent_path() / "tools" / name);
    candidates.push_back(exe.parent_path().parent_path() / "share" / "bastion" / "tools" / name);
  }
  candidates.push_back(fs::path(BASTION_SOURCE_TOOLS_DIR) / name);
  for (const auto& c : candidates)
    if (fs::exists(c, ec)) return c.string();
  return {};
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace bastion
