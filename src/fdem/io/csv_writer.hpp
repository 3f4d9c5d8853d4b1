#pragma once
/// \file A CSV file that only ever holds whole rows.
#include <cstdint>
#include <string>
#include <vector>

#include "fdem/io/binary_stream.hpp"

namespace fdem {

/// How a CsvWriter opens its file.
enum class CsvOpen {
  create,  ///< create or truncate the file and write the header row
  resume,  ///< keep the file, cut back to the rows of the checkpoint load() read
};

/// Rows are formatted into a private buffer and handed to the kernel with
/// write(2) only as whole rows, so a crash or an error leaves a file that
/// ends on a row boundary. Numbers are written with 17 significant digits
/// (they read back to the same double).
class CsvWriter {
 public:
  /// A writer of `path` with these columns; nothing is opened until open(),
  /// so that a run can be refused before it touches its folder.
  CsvWriter(const std::string& path, const std::vector<std::string>& columns);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  /// Opens the file, never through a link at its path: CsvOpen::create
  /// removes what is there and creates a new file with the header row;
  /// CsvOpen::resume, after load(), cuts the existing file back to the
  /// checkpoint's rows (check_resumable() first). Throws OutputError naming
  /// the file, or InputError when the file to resume is missing or short.
  void open(CsvOpen how);

  /// Appends one row (after open()); its size must match the header.
  void row(const std::vector<double>& values);
  /// Writes the buffered rows to the file.
  void flush();
  const std::string& path() const { return path_; }

  /// Flushes, fsyncs and writes the file's length in bytes (checkpoints):
  /// the rows up to there are on disk.
  void save(BinaryWriter& out);
  /// Reads the length save() wrote, before open(CsvOpen::resume) cuts the
  /// file back to it, so that the rows after it are written again, once.
  void load(BinaryReader& in);
  /// After load(): throws InputError naming the file when it is missing,
  /// not a regular file, or shorter than the checkpoint records (it is not
  /// the file the checkpoint was written with). Changes nothing.
  void check_resumable() const;

 private:
  std::string path_;
  std::string header_;  ///< the header row, with its newline
  int fd_ = -1;
  std::size_t columns_ = 0;
  std::string buffer_;
  uint64_t bytes_ = 0;  ///< bytes in the file, buffer excluded
};

}  // namespace fdem
