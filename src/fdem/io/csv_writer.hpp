#pragma once
/// \file A CSV file that only ever holds whole rows.
#include <string>
#include <vector>

namespace fdem {

/// Rows are formatted into a private buffer and handed to the kernel with
/// write(2) only as whole rows, so a crash or an error leaves a file that
/// ends on a row boundary. Numbers are written with 17 significant digits
/// (they read back to the same double).
class CsvWriter {
 public:
  /// Creates (truncates) `path` and writes the header row. Throws
  /// OutputError naming the file.
  CsvWriter(const std::string& path, const std::vector<std::string>& columns);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  /// Appends one row; its size must match the header.
  void row(const std::vector<double>& values);
  /// Writes the buffered rows to the file.
  void flush();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
  std::size_t columns_ = 0;
  std::string buffer_;
};

}  // namespace fdem
