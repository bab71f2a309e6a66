#pragma once
// BadPoints: the particles or elements that failed a state check (NaN, negative volume or
// density) in one pass, so that the stop names the worst few and how many there were, not
// just the first one found. A run that blows up usually has a cluster of bad points; the five
// worst show where the cluster is. offer() may be called from inside an OpenMP loop.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace bastion {

class BadPoints {
 public:
  static constexpr std::size_t kShown = 5;
  struct Entry {
    std::size_t index;  // the body's own point number
    double severity;    // larger = worse; +inf for a non-finite value
    const char* what;   // static text: which check failed
  };

  /// Thread-safe; keeps the kShown worst (ties: lower index first) and counts all.
  void offer(std::size_t index, double severity, const char* what) {
#pragma omp critical(bastion_bad_points)
    {
      ++count_;
      const Entry e{index, severity, what};
      auto worse = [](const Entry& a, const Entry& b) {
        return a.severity > b.severity || (a.severity == b.severity && a.index < b.index);
      };
      const auto at = std::lower_bound(worst_.begin(), worst_.end(), e, worse);
      if (static_cast<std::size_t>(at - worst_.begin()) < kShown) {
        worst_.insert(at, e);
        if (worst_.size() > kShown) worst_.pop_back();
      }
    }
  }
  bool empty() const { return count_ == 0; }
  std::size_t count() const { return count_; }
  /// Worst first, at most kShown.
  const std::vector<Entry>& worst() const { return worst_; }

  /// "N <noun>s failed the check; the 5 worst: A; B; ..." with `detail(entry)` naming each.
  template <class F>
  std::string summary(const std::string& noun, F&& detail) const {
    std::string s = std::to_string(count_) + " " + noun + (count_ == 1 ? "" : "s") + " failed the state check";
    s += count_ > worst_.size() ? "; the " + std::to_string(worst_.size()) + " worst: " : ": ";
    for (std::size_t k = 0; k < worst_.size(); ++k) s += (k ? "; " : "") + detail(worst_[k]);
    return s;
  }

  /// Severity of a value that should be positive and finite: +inf when not finite, else how far
  /// it is below zero (0 for exactly zero).
  static double below_zero(double v) {
    return std::isfinite(v) ? -v : std::numeric_limits<double>::infinity();
  }

 private:
  std::size_t count_ = 0;
  std::vector<Entry> worst_;
};

}  // namespace bastion
