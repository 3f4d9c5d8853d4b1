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

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& columns)
    : path_(path), columns_(columns.size()) {
  for (std::size_t i = 0; i < columns.size(); ++i) header_ += (i ? "," : "") + columns[i];
  header_ += '\n';
}

void CsvWriter::open(CsvOpen how) {
  const bool create = how == CsvOpen::create;
  // A created file is a new one: a hard link planted at its name (to a
  // file outside the folder) is removed, not truncated and written through.
  if (create) ::unlink(path_.c_str());
  fd_ = ::open(path_.c_str(),
               O_WRONLY | O_CLOEXEC | O_NOFOLLOW | (create ? O_CREAT | O_EXCL : 0), 0644);
  if (fd_ < 0 && !create && errno == ENOENT)
    throw InputError(path_ + ": missing; resuming needs the files the checkpoint was written with");
  if (fd_ < 0)
    throw OutputError("cannot " + std::string(create ? "create" : "reopen") + " '" + path_ +
                      "': " + std::strerror(errno) +
                      (errno == ELOOP ? " (a symbolic link: fdem follows none in its output folder)"
                                      : ""));
  if (create) {
    buffer_ = header_;
    flush();
    return;
  }
  check_resumable();
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || st.st_nlink != 1)
    throw OutputError("cannot reopen '" + path_ + "': it has " + std::to_string(st.st_nlink) +
                      " hard links, and fdem appends to no file that lives elsewhere too");
  if (::ftruncate(fd_, off_t(bytes_)) != 0 || ::lseek(fd_, 0, SEEK_END) < 0)
    throw OutputError("cannot write '" + path_ + "': " + std::strerror(errno));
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
  bytes_ = in.get<uint64_t>();
  buffer_.clear();
}

void CsvWriter::check_resumable() const {
  struct stat st {};
  if (::lstat(path_.c_str(), &st) != 0)
    throw InputError(path_ + ": missing; resuming needs the files the checkpoint was written with");
  if (!S_ISREG(st.st_mode))
    throw InputError(path_ + ": not a regular file; resuming needs the files the checkpoint was "
                     "written with");
  if (uint64_t(st.st_size) < bytes_)
    throw InputError(path_ + ": shorter than the checkpoint records (" +
                     std::to_string(st.st_size) + " of " + std::to_string(bytes_) +
                     " bytes): it is not the file the checkpoint was written with");
}

}  // namespace fdem
