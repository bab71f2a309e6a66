#include "io/overrides.hpp"

#include <fmt/format.h>

#include <toml++/toml.h>

#include "io/toml_params.hpp"

namespace bastion {

Override parse_override(const std::string& arg) {
  const auto eq = arg.find('=');
  auto trim = [](const std::string& s) {
    const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  };
  if (eq == std::string::npos || trim(arg.substr(0, eq)).empty())
    throw InputError(SourceLoc{"command line"}, "--set",
                     fmt::format("\"{}\": expected KEY=VALUE, e.g. run.end_time=1e-3 or bodies[0].spacing=0.02", arg));
  return Override{trim(arg.substr(0, eq)), trim(arg.substr(eq + 1))};
}

Params::Value parse_override_value(const std::string& text) {
  if (text.empty()) return std::string();
  // Parse as a scenario file would, so arrays of arrays and inline tables work too.
  try {
    return parse_toml_value(text, "--set");
  } catch (const InputError& e) {
    // A bare word (a preset or material name) is a string; anything that looks like an array,
    // a table or a quoted string but does not parse is reported.
    const char c = text.front();
    if (c == '[' || c == '{' || c == '"' || c == '\'') throw;
    return text;
  }
}

void apply_overrides(Params& root, const std::vector<Override>& overrides) {
  for (const auto& o : overrides)
    root.override_path(o.key, parse_override_value(o.value), SourceLoc{"--set " + o.text(), 0, 0, true});
}

void apply_overrides(Params& root, const std::vector<std::string>& args) {
  std::vector<Override> o;
  for (const auto& a : args) o.push_back(parse_override(a));
  apply_overrides(root, o);
}

}  // namespace bastion
