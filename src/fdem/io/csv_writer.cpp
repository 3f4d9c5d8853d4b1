#include "fdem/io/csv_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>

#include "fdem/core/error.hpp"
#include "fdem/io/write_all.hpp"

namespace fdem {

namespace {
constexpr std::size_t flush_bytes = 1 << 16;
}

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& columns)
    : path_(path), columns_(columns.size()) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw OutputError("cannot create '" + path + "': " + std::strerror(errno));
  for (std::size_t i = 0; i < columns.size(); ++i) buffer_ += (i ? "," : "") + columns[i];
  buffer_ += '\n';
  flush();
}

CsvWriter::~CsvWriter() {
  try {
    flush();
  } catch (const OutputError&) {
    // The destructor runs during error handling too; the rows already on
    // disk stay whole, and the first error has been reported.
  }
  if (fd_ >= 0) ::close(fd_);
}

void CsvWriter::row(const std::vector<double>& values) {
  char number[32];
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) buffer_ += ',';
    const auto r = std::to_chars(number, number + sizeof number, values[i],
                                 std::chars_format::general, 17);
    buffer_.append(number, r.ptr);
  }
  buffer_ += '\n';
  if (buffer_.size() >= flush_bytes) flush();
}

void CsvWriter::flush() {
  const std::string why = write_all(fd_, buffer_);
  buffer_.clear();
  if (!why.empty()) throw OutputError("cannot write '" + path_ + "': " + why);
}

}  // namespace fdem
