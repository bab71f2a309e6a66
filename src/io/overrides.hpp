#pragma once
// Command-line overrides of scenario (or preset) keys: `--set KEY=VALUE`, as used by
// `bastion run/check/estimate`, `bastion material` and the cases of `bastion study`.
//   KEY    a dotted path; a part may pick one table of an array of tables by index or by its
//          `name`: run.end_time, materials.soil.strength.A, bodies[0].spacing, charges[main].position
//   VALUE  a TOML value (1e-3, true, "text", [0, -2], [[0, 1], [1, 2]], {type = "..."}); text
//          that is not TOML is taken as a bare string (preset = CONC-35MPA).
// Errors name the key and say "--set KEY=VALUE" as the place.
#include <string>
#include <vector>

#include "core/params.hpp"

namespace bastion {

struct Override {
  std::string key;
  std::string value;  // the text after '='
  std::string text() const { return key + "=" + value; }
};

/// Split "KEY=VALUE"; throws InputError when there is no '=' or no key.
Override parse_override(const std::string& arg);
/// The value as TOML, or a bare string.
Params::Value parse_override_value(const std::string& text);
/// Apply each override to `root` in order (Params::override_path).
void apply_overrides(Params& root, const std::vector<Override>& overrides);
void apply_overrides(Params& root, const std::vector<std::string>& args);

}  // namespace bastion
