#include "fdem/io/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "fdem/core/error.hpp"

namespace fdem {

namespace {

/// Why a file of status `s` is no input file of at most `max_bytes`, or "".
std::string refusal(const struct stat& s, std::uintmax_t max_bytes) {
  if (S_ISDIR(s.st_mode)) return "it is a directory";
  if (S_ISFIFO(s.st_mode)) return "it is a FIFO (named pipe), not a regular file";
  if (S_ISCHR(s.st_mode)) return "it is a character device, not a regular file";
  if (S_ISBLK(s.st_mode)) return "it is a block device, not a regular file";
  if (!S_ISREG(s.st_mode)) return "it is not a regular file";
  if (std::uintmax_t(s.st_size) > max_bytes)
    return "it holds " + std::to_string(s.st_size) + " bytes, more than the " +
           std::to_string(max_bytes) + " fdem reads from such a file";
  return "";
}

}  // namespace

InputFile::InputFile(const std::string& path, const std::string& context, std::uintmax_t max_bytes)
    : context_(context), max_bytes_(max_bytes) {
  struct stat s = {};
  if (::stat(path.c_str(), &s) != 0) throw InputError(context + std::strerror(errno));
  if (const std::string why = refusal(s, max_bytes); !why.empty()) throw InputError(context + why);
  fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd_ < 0) throw InputError(context + std::strerror(errno));
  const std::string why = ::fstat(fd_, &s) == 0 ? refusal(s, max_bytes) : std::strerror(errno);
  if (!why.empty()) {
    ::close(fd_);
    throw InputError(context + why);
  }
  size_ = std::uintmax_t(s.st_size);
}

InputFile::~InputFile() { ::close(fd_); }

std::string InputFile::read() const {
  std::string bytes;
  bytes.reserve(size_);
  char buffer[1 << 16];
  for (off_t at = 0;;) {
    const ssize_t n = ::pread(fd_, buffer, sizeof buffer, at);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(context_ + std::strerror(errno));
    if (n == 0) return bytes;
    bytes.append(buffer, std::size_t(n));
    at += n;
    if (bytes.size() > max_bytes_)
      throw InputError(context_ + "it grew beyond the " + std::to_string(max_bytes_) +
                       " bytes fdem reads from such a file while it was read");
  }
}

std::string read_input_file(const std::string& path, const std::string& what,
                            std::uintmax_t max_bytes) {
  return InputFile(path, path + ": cannot read the " + what + ": ", max_bytes).read();
}

}  // namespace fdem
