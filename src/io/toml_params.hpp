#pragma once
// Reads a TOML scenario into a Params tree, keeping the file, line and column of every key.
#include <string>

#include "core/params.hpp"

namespace bastion {

/// Parse `path`; throws InputError (with the parser's line/column) on unreadable or malformed files.
Params read_toml_params(const std::string& path);
/// Parse TOML text (tests); `name` stands for the file name in messages.
Params parse_toml_params(const std::string& text, const std::string& name);

/// One TOML value ("1e-3", "[0, -2]", "{type = \"x\"}"); `name` stands for the source in messages.
/// Throws InputError when the text is not a TOML value.
Params::Value parse_toml_value(const std::string& text, const std::string& name);

}  // namespace bastion
