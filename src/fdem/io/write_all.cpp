#include "fdem/io/write_all.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace fdem {

std::string write_all(int fd, std::string_view data) {
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return std::strerror(errno);
    done += std::size_t(n);
  }
  return {};
}

}  // namespace fdem
