#pragma once
// Where the python helpers (tools/*.py) are: beside the binary (build/tools/, copied at
// configure time), the installed share/bastion/tools, then the source tree this binary was
// configured from. Found the same from any working folder.
#include <string>

namespace bastion {

/// Full path of tools/<name>, or "" if none of the places holds it.
std::string find_tool(const std::string& name);
/// The argument quoted for /bin/sh.
std::string shell_quote(const std::string& s);

}  // namespace bastion
