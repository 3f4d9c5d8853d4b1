#include "fdem/io/csv_writer.hpp"

#include <fcntl.h>
#include <sys/stat.h>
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

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& columns,
                     CsvOpen open)
    : path_(path), columns_(columns.size()) {
  const bool create = open == CsvOpen::create;
  fd_ = ::open(path.c_str(), O_WRONLY | O_CLOEXEC | (create ? O_CREAT | O_TRUNC : 0), 0644);
  if (fd_ < 0 && !create && errno == ENOENT)
    throw InputError(path + ": missing; resuming needs the files the checkpoint was written with");
  if (fd_ < 0)
    throw OutputError("cannot " + std::string(create ? "create" : "reopen") + " '" + path +
                      "': " + std::strerror(errno));
  if (!create) return;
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
  const std::size_t size = buffer_.size();
  buffer_.clear();
  if (why.empty()) {
    bytes_ += size;
    return;
  }
  // A full disk may take part of the buffer: cut the file back to its
  // last whole row (shrinking needs no space).
  if (::ftruncate(fd_, off_t(bytes_)) == 0) ::lseek(fd_, off_t(bytes_), SEEK_SET);
  throw OutputError("cannot write '" + path_ + "': " + why);
}

void CsvWriter::save(BinaryWriter& out) {
  flush();
  if (::fsync(fd_) != 0)
    throw OutputError("cannot write '" + path_ + "': " + std::strerror(errno));
  out.put(bytes_);
}

void CsvWriter::load(BinaryReader& in) {
  const uint64_t keep = in.get<uint64_t>();
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || uint64_t(st.st_size) < keep)
    throw InputError(path_ + ": shorter than the checkpoint records (" +
                     std::to_string(st.st_size) + " of " + std::to_string(keep) +
                     " bytes): it is not the file the checkpoint was written with");
  if (::ftruncate(fd_, off_t(keep)) != 0 || ::lseek(fd_, 0, SEEK_END) < 0)
    throw OutputError("cannot write '" + path_ + "': " + std::strerror(errno));
  bytes_ = keep;
  buffer_.clear();
}

}  // namespace fdem
