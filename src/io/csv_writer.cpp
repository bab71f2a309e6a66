#include "io/csv_writer.hpp"

#include <stdio_ext.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <utility>

#include <unistd.h>

#include "bastion_version.hpp"
#include "core/error.hpp"

namespace bastion::io {

CsvWriter::CsvWriter(const std::string& path, const std::string& title, const std::string& units,
                     const std::vector<std::string>& columns)
    : path_(path), columns_(columns.size()) {
  if (columns.empty()) throw std::invalid_argument("csv: " + path + ": no columns");
  for (const auto& c : columns)
    if (c.find_first_of(",\n\r") != std::string::npos)
      throw std::invalid_argument("csv: " + path + ": column name '" + c +
                                  "' holds a comma or a line break");
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw OutputError(path, std::strerror(errno), errno);
  std::string head = "# " + title + "; units: " + units + "; bastion " + BASTION_VERSION + "\n";
  for (std::size_t i = 0; i < columns.size(); ++i) head += (i ? "," : "") + columns[i];
  head += '\n';
  try {
    put(head);
  } catch (...) {
    std::fclose(file_);
    throw;
  }
}

CsvWriter::CsvWriter(const std::string& path, std::size_t columns, long bytes, std::size_t rows)
    : path_(path), columns_(columns), rows_(rows) {
  file_ = std::fopen(path.c_str(), "r+");
  if (!file_) throw std::runtime_error("cannot continue '" + path + "': " + std::strerror(errno));
  if (std::fseek(file_, 0, SEEK_END) != 0 || std::ftell(file_) < bytes) {
    std::fclose(file_);
    file_ = nullptr;
    throw std::runtime_error("cannot continue '" + path + "': shorter than the checkpoint recorded");
  }
  if (::ftruncate(::fileno(file_), bytes) != 0 || std::fseek(file_, bytes, SEEK_SET) != 0) {
    std::fclose(file_);
    file_ = nullptr;
    throw std::runtime_error("cannot continue '" + path + "': " + std::strerror(errno));
  }
}

long CsvWriter::bytes() const { return file_ ? std::ftell(file_) : 0; }

CsvWriter::~CsvWriter() {
  if (file_) std::fclose(file_);
}

CsvWriter::CsvWriter(CsvWriter&& other) noexcept
    : path_(std::move(other.path_)),
      file_(std::exchange(other.file_, nullptr)),
      columns_(other.columns_),
      rows_(other.rows_) {}

CsvWriter& CsvWriter::operator=(CsvWriter&& other) noexcept {
  if (this != &other) {
    if (file_) std::fclose(file_);
    path_ = std::move(other.path_);
    file_ = std::exchange(other.file_, nullptr);
    columns_ = other.columns_;
    rows_ = other.rows_;
  }
  return *this;
}

void CsvWriter::row(std::span<const double> values) {
  if (!file_) throw std::logic_error("csv: row() on a moved-from CsvWriter");
  if (values.size() != columns_)
    throw std::invalid_argument("csv: " + path_ + ": row " + std::to_string(rows_ + 1) + " has " +
                                std::to_string(values.size()) + " values, expected " +
                                std::to_string(columns_));
  std::string line;
  line.reserve(values.size() * 18);
  char buf[40];
  for (std::size_t i = 0; i < values.size(); ++i) {
    const int n = std::snprintf(buf, sizeof buf, "%.10e", values[i]);
    if (i) line += ',';
    line.append(buf, std::size_t(n));
  }
  line += '\n';
  put(line);
  ++rows_;
}

void CsvWriter::put(const std::string& text) { append_whole(file_, path_, text); }

void append_whole(std::FILE* f, const std::string& path, const std::string& text) {
  const long at = std::ftell(f);
  if (std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0) return;
  const int err = errno;
  // Drop the unwritten rest from stdio's buffer and cut the partial text off the file, so the
  // file ends where the last complete write ended.
  __fpurge(f);
  std::clearerr(f);
  if (at >= 0 && ::ftruncate(::fileno(f), at) == 0) std::fseek(f, at, SEEK_SET);
  throw OutputError(path, std::strerror(err), err);
}

}  // namespace bastion::io
