#pragma once
// Reading vectors and axis names from a Params table (shared by shapes, SPH and FE builders).
#include <algorithm>
#include <string>
#include <vector>

#include "core/params.hpp"
#include "core/vec.hpp"

namespace bastion {

/// `key` as exactly D numbers (a point or a direction in the run's dimension).
template <int D>
Vec<D> read_vec(const Params& t, const std::string& key) {
  const auto v = t.numbers(key, D);
  Vec<D> out;
  for (int k = 0; k < D; ++k) out[k] = v[k];
  return out;
}

/// `key` as an axis name "x", "y" or "z" among the first `dim`; returns 0, 1 or 2.
inline int read_axis(const Params& t, const std::string& key, int dim) {
  static const std::vector<std::string> all{"x", "y", "z"};
  const std::vector<std::string> allowed(all.begin(), all.begin() + dim);
  const std::string a = t.choice(key, allowed);
  return static_cast<int>(std::find(all.begin(), all.end(), a) - all.begin());
}

/// `key` as a list of axis names ("x", "y", "z" among the first `dim`); returns their indices.
inline std::vector<int> read_axes(const Params& t, const std::string& key, int dim) {
  static const std::string all = "xyz";
  std::vector<int> out;
  for (const auto& a : t.strings(key)) {
    const auto k = all.find(a);
    if (a.size() != 1 || k == std::string::npos || static_cast<int>(k) >= dim)
      t.fail(key, "\"" + a + "\" is not an axis of this " + std::to_string(dim) + "D model (x, y" +
                      (dim == 3 ? ", z)" : ")"));
    out.push_back(static_cast<int>(k));
  }
  return out;
}

}  // namespace bastion
