#include "io/toml_params.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>
#include <toml++/toml.h>

namespace bastion {

namespace {
SourceLoc loc_of(const toml::node& n, const std::string& file) {
  const auto& s = n.source();
  return SourceLoc{file, static_cast<int>(s.begin.line), static_cast<int>(s.begin.column)};
}

std::shared_ptr<Params> convert_table(const toml::table& t, const std::string& path, const std::string& file);

Params::Value convert_value(const toml::node& n, const std::string& path, const std::string& file) {
  if (auto v = n.as_floating_point()) return v->get();
  if (auto v = n.as_integer()) return static_cast<double>(v->get());
  if (auto v = n.as_string()) return v->get();
  if (auto v = n.as_boolean()) return v->get();
  if (auto t = n.as_table()) return convert_table(*t, path, file);
  if (auto a = n.as_array()) {
    if (a->empty()) return std::vector<double>{};
    if (a->is_array_of_tables()) {
      std::vector<std::shared_ptr<Params>> out;
      size_t k = 0;
      for (const auto& e : *a) out.push_back(convert_table(*e.as_table(), fmt::format("{}[{}]", path, k++), file));
      return out;
    }
    if (a->front().is_array()) {  // an array of arrays of numbers (a table: curve = [[t, v], ...])
      std::vector<std::vector<double>> rows;
      for (const auto& r : *a) {
        const auto* ra = r.as_array();
        if (!ra) throw InputError(loc_of(r, file), path, "found a mixed array, expected an array of number arrays");
        std::vector<double> row;
        for (const auto& e : *ra) {
          if (auto f = e.as_floating_point()) row.push_back(f->get());
          else if (auto i = e.as_integer()) row.push_back(static_cast<double>(i->get()));
          else throw InputError(loc_of(e, file), path, "found a non-number in a number array");
        }
        rows.push_back(std::move(row));
      }
      return rows;
    }
    if (a->front().is_string()) {  // an array of strings (face names, ...)
      std::vector<std::string> names;
      for (const auto& e : *a) {
        if (auto str = e.as_string()) names.push_back(str->get());
        else throw InputError(loc_of(e, file), path, "found a mixed array, expected an array of strings");
      }
      return names;
    }
    std::vector<double> out;
    for (const auto& e : *a) {
      if (auto f = e.as_floating_point()) out.push_back(f->get());
      else if (auto i = e.as_integer()) out.push_back(static_cast<double>(i->get()));
      else
        throw InputError(loc_of(e, file), path, "found a mixed array, expected an array of numbers or of tables");
    }
    return out;
  }
  throw InputError(loc_of(n, file), path, "found a date or time, expected a number, string, boolean, array or table");
}

std::shared_ptr<Params> convert_table(const toml::table& t, const std::string& path, const std::string& file) {
  auto p = std::make_shared<Params>(path, loc_of(t, file));
  for (const auto& [k, node] : t) {
    const std::string key(k.str());
    const std::string sub = path.empty() ? key : path + "." + key;
    p->set(key, convert_value(node, sub, file), loc_of(node, file));
  }
  return p;
}

Params convert_root(const toml::table& t, const std::string& file) {
  Params root = *convert_table(t, "", file);
  return root;
}
}  // namespace

Params parse_toml_params(const std::string& text, const std::string& name) {
  if (text.find('\0') != std::string::npos)
    throw InputError(SourceLoc{name}, "", "not a TOML scenario: the file contains binary (NUL) bytes");
  try {
    const toml::table t = toml::parse(text, name);
    Params root = convert_root(t, name);
    return root;
  } catch (const toml::parse_error& e) {
    const auto& s = e.source();
    throw InputError(SourceLoc{name, static_cast<int>(s.begin.line), static_cast<int>(s.begin.column)}, "",
                     fmt::format("TOML syntax error: {}", e.description()));
  }
}

Params::Value parse_toml_value(const std::string& text, const std::string& name) {
  try {
    const toml::table t = toml::parse("v = " + text, name);
    if (t.size() != 1 || !t.contains("v")) throw InputError(SourceLoc{name}, "", fmt::format("\"{}\" is not one TOML value", text));
    return convert_value(*t.get("v"), "v", name);
  } catch (const toml::parse_error& e) {
    throw InputError(SourceLoc{name}, "", fmt::format("\"{}\" is not a TOML value: {}", text, e.description()));
  }
}

Params read_toml_params(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLoc{path}, "", "cannot open the scenario file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_toml_params(ss.str(), path);
}

}  // namespace bastion
