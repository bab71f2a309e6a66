#pragma once
// StateVisitor: how a body or interaction hands its state to a checkpoint, without knowing any
// file format. Each Body and Interaction implements visit_state(StateVisitor&) by naming every
// array and value that changes during a run, in a fixed order; the same function serves saving
// and loading (the visitor either reads the arrays or resizes and fills them). The binary file
// format lives in io/checkpoint.* (physics knows no file formats).
//
// What to list: everything a step reads that an earlier step wrote (positions, velocities,
// material history, accumulated work, neighbour lists and their rebuild counters, ...).
// What may be left out: what the scenario rebuilds identically (meshes, materials, options)
// and scratch that every step recomputes before it reads it.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace bastion {

class StateVisitor {
 public:
  virtual ~StateVisitor() = default;
  /// True when the visitor fills the arrays (restart), false when it reads them (checkpoint).
  virtual bool loading() const = 0;
  /// One named record of `count` elements of `elem_size` bytes each. Saving: data(count) returns
  /// the bytes. Loading: the stored count n is checked against the name and element size, then
  /// data(n) must make room for n elements and return where they go.
  virtual void record(std::string_view name, size_t elem_size, size_t count,
                      const std::function<void*(size_t)>& data) = 0;

  template <class T>
  void array(std::string_view name, std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>, "checkpoint arrays hold plain values");
    record(name, sizeof(T), v.size(), [&v](size_t n) -> void* {
      v.resize(n);
      return v.data();
    });
  }
  /// A vector<bool> is not contiguous: stored as bytes.
  void array(std::string_view name, std::vector<bool>& v) {
    std::vector<uint8_t> b(v.begin(), v.end());
    array(name, b);
    if (loading()) v.assign(b.begin(), b.end());
  }
  template <class T>
  void value(std::string_view name, T& x) {
    static_assert(std::is_trivially_copyable_v<T>, "checkpoint values are plain values");
    record(name, sizeof(T), 1, [this, name, &x](size_t n) -> void* {
      if (n != 1) mismatch(name, "one value", n);
      return &x;
    });
  }
  void text(std::string_view name, std::string& s) {
    record(name, 1, s.size(), [&s](size_t n) -> void* {
      s.resize(n);
      return s.data();
    });
  }
  /// The state of a sequence of arrays of arrays (per block, per thread ...).
  template <class T>
  void arrays(std::string_view name, std::vector<std::vector<T>>& v) {
    size_t n = v.size();
    value(std::string(name) + ".count", n);
    // Each of the n arrays is a record of its own: a count past what the file can hold is a
    // corrupt one (fuzz_checkpoint: 2.5e18 outer arrays asked of the allocator).
    if (loading() && n > max_records()) mismatch(std::string(name) + ".count", "a count the file can hold", n);
    if (loading()) v.resize(n);
    for (size_t k = 0; k < n; ++k) array(std::string(name) + "." + std::to_string(k), v[k]);
  }
  /// Loading: an upper bound on the records still to come (a count read from the file is
  /// checked against it before anything is allocated for it).
  virtual size_t max_records() const { return std::numeric_limits<size_t>::max(); }
  /// Name prefix for the records that follow (a body or an interaction); the loader checks it.
  void section(const std::string& name) {
    std::string s = name;
    text("section", s);
    if (loading() && s != name) mismatch("section", "'" + name + "'", 0, s);
  }

 protected:
  /// Loading found something else than the code expects: throws (a clear message).
  [[noreturn]] virtual void mismatch(std::string_view name, const std::string& expected, size_t count,
                                     const std::string& found = "") = 0;
};

}  // namespace bastion
