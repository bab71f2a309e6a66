#pragma once
// Errors carry context: input errors name file, line and key; numerical failures name the
// body, particle or element, the time and the quantity. The CLI prints what() and exits non-zero.
#include <stdexcept>
#include <string>
#include <vector>

namespace bastion {

/// Where a value came from: a file position, or a preset name when it came from the library.
struct SourceLoc {
  std::string file;  // scenario path, or "preset CONC-35MPA"
  int line = 0;      // 1-based, 0 when unknown
  int column = 0;
  bool command_line = false;  // a --set override: relative paths in it are the shell's (the cwd)
  std::string str() const;
};

/// Bad input: scenario, mesh, preset, parameter out of range.
class InputError : public std::runtime_error {
 public:
  InputError(const SourceLoc& where, const std::string& key, const std::string& message);
  /// Several mistakes of one file reported together: what() holds one per line, the later ones
  /// prefixed "error: " as the CLI prefixes the first; where() and key() are the first's.
  explicit InputError(const std::vector<InputError>& all);
  const SourceLoc& where() const { return where_; }
  const std::string& key() const { return key_; }
  size_t count() const { return count_; }  // mistakes reported in this one

 private:
  SourceLoc where_;
  std::string key_;
  size_t count_ = 1;
};

/// A run that went unstable (NaN, negative volume, time step collapse, h collapse).
class NumericalError : public std::runtime_error {
 public:
  NumericalError(const std::string& what_failed, double time_s, const std::string& message);
  /// The whole message as another NumericalError's what() (a stop one MPI rank found, raised
  /// on every rank with that rank's words).
  struct Verbatim {};
  NumericalError(Verbatim, const std::string& whole, double time_s) : std::runtime_error(whole), time_(time_s) {}
  double time() const { return time_; }

 private:
  double time_;
};

/// An output file could not be written (disk full, file size limit, permissions). The message
/// names the file and the system's reason; the files written before stay complete, because
/// every output is written to a temporary name and renamed, or appended and cut back.
class OutputError : public std::runtime_error {
 public:
  /// `error_number`: errno of the failed call (ENOSPC, EFBIG and EDQUOT add a hint), 0 if none.
  OutputError(const std::string& path, const std::string& message, int error_number = 0);
  /// Another OutputError's whole message (one MPI rank's failed write, raised on every rank).
  OutputError(NumericalError::Verbatim, const std::string& whole, int error_number)
      : std::runtime_error(whole), errno_(error_number) {}
  int error_number() const { return errno_; }

 private:
  int errno_;
};

}  // namespace bastion
