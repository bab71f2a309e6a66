#pragma once
// Time-series CSV files (glstat.csv, matsum.csv, gauge_<name>.csv):
//
//   # <title>; units: <units>; bastion <version>
//   time,dt,kinetic
//   0.0000000000e+00,1.0000000000e-07,0.0000000000e+00
//
// Values are printed with %.10e (11 significant digits). Each row is flushed as it is written,
// so the file can be read (plotted, tailed) while the run goes on. A row that cannot be written
// whole (disk full) is cut off again, so the file always ends with a complete row.
#include <cstdio>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

namespace bastion::io {

/// Appends `text` to `f` and flushes; if that fails the file is truncated back to where it was
/// and OutputError names `path` and the reason. For every file a run appends to.
void append_whole(std::FILE* f, const std::string& path, const std::string& text);

class CsvWriter {
 public:
  /// Creates (truncates) `path` and writes the comment line and the header row.
  /// Throws OutputError (a std::runtime_error) naming the path if it cannot be opened or written, and
  /// std::invalid_argument for no columns or a column name holding ',' or a newline.
  CsvWriter(const std::string& path, const std::string& title, const std::string& units,
            const std::vector<std::string>& columns);
  /// Continues an existing file (restart): cuts it to `bytes` (what a checkpoint recorded, so
  /// rows written after that checkpoint go) and appends from there. Throws std::runtime_error
  /// if the file is missing or shorter.
  CsvWriter(const std::string& path, std::size_t columns, long bytes, std::size_t rows);
  ~CsvWriter();
  CsvWriter(CsvWriter&& other) noexcept;
  CsvWriter& operator=(CsvWriter&& other) noexcept;
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  /// Writes one row (exactly one value per column) and flushes it.
  void row(std::span<const double> values);
  void row(std::initializer_list<double> values) { row(std::span<const double>(values)); }
  void row(const std::vector<double>& values) { row(std::span<const double>(values)); }

  const std::string& path() const { return path_; }
  std::size_t columns() const { return columns_; }
  std::size_t rows() const { return rows_; }
  /// Bytes written so far (the file's length).
  long bytes() const;

 private:
  void put(const std::string& text);

  std::string path_;
  std::FILE* file_ = nullptr;
  std::size_t columns_ = 0;
  std::size_t rows_ = 0;
};

}  // namespace bastion::io
