#include "fdem/io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "fdem/core/error.hpp"
#include "fdem/io/write_all.hpp"

namespace fdem {

void write_file_atomic(const std::string& path, const std::string& content) {
  const std::string_view whole = content;
  write_file_atomic(path, std::span(&whole, 1));
}

void write_file_atomic(const std::string& path, std::span<const std::string_view> pieces) {
  const std::string tmp = path + ".tmp";
  // A new file, never one planted at the temporary name: a link there,
  // hard or symbolic, is removed rather than written through.
  ::unlink(tmp.c_str());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0)
    throw OutputError("cannot write '" + path + "': " + std::strerror(errno) + " (creating '" +
                      tmp + "')");
  std::string failure;
  for (const std::string_view piece : pieces)
    if (failure.empty()) failure = write_all(fd, piece);
  if (!failure.empty()) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw OutputError("cannot write '" + path + "': " + failure);
  }
  const bool synced = ::fsync(fd) == 0;
  const std::string why = std::strerror(errno);
  ::close(fd);
  if (!synced || std::rename(tmp.c_str(), path.c_str()) != 0) {
    ::unlink(tmp.c_str());
    throw OutputError("cannot write '" + path + "': " + (synced ? std::strerror(errno) : why));
  }
}

}  // namespace fdem
