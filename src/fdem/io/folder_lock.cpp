#include "fdem/io/folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "fdem/core/error.hpp"
#include "fdem/io/write_all.hpp"

namespace fdem {

namespace {

/// The pid the lock file names, as text ("" when it names none).
std::string holder(int fd) {
  char text[32] = {};
  const ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
  std::string pid(text, n > 0 ? std::size_t(n) : 0);
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  const bool digits = !pid.empty() && pid.find_first_not_of("0123456789") == std::string::npos;
  return digits ? pid : "";
}

InputError held(const std::string& dir, int fd) {
  const std::string pid = holder(fd);
  return InputError("output folder '" + dir + "' is being written by another fdem process" +
                    (pid.empty() ? "" : " (pid " + pid + ")") +
                    ": one folder takes one writer at a time; wait for it to finish, or give "
                    "another folder with -o");
}

}  // namespace

std::string lock_file_path(const std::string& dir) { return dir + "/fdem.lock"; }

/// Throws OutputError unless `fd`, opened at `path`, is a regular file of
/// one link: the pid written into it must not land in a file elsewhere.
void expect_own_file(int fd, const std::string& path) {
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_nlink == 1) return;
  ::close(fd);
  throw OutputError("the lock file '" + path +
                    "' is not a regular file of its own (a FIFO, a device, or a hard link to "
                    "a file elsewhere); remove it");
}

void check_folder_unlocked(const std::string& dir) {
  const std::string path = lock_file_path(dir);
  // O_NONBLOCK: a FIFO planted there is not waited on.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return;  // no lock file: nobody has locked the folder
  expect_own_file(fd, path);
  // A shared probe: probes side by side (the ranks of one MPI job resuming
  // a folder) do not see each other as the holder; a writer's exclusive
  // lock still refuses it.
  const bool free = ::flock(fd, LOCK_SH | LOCK_NB) == 0;
  if (!free && errno == EWOULDBLOCK) {
    const InputError error = held(dir, fd);
    ::close(fd);
    throw error;
  }
  ::close(fd);  // releases the probe's lock
}

FolderLock::FolderLock(const std::string& dir) {
  const std::string path = lock_file_path(dir);
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw OutputError("cannot create the lock file '" + path + "': " + std::strerror(errno) +
                      (errno == ELOOP ? " (it is a symbolic link; fdem follows none in its "
                                        "output folder)"
                                      : ""));
  expect_own_file(fd_, path);
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int why = errno;
    if (why == EWOULDBLOCK) {
      const InputError error = held(dir, fd_);
      ::close(fd_);
      throw error;
    }
    ::close(fd_);
    throw OutputError("cannot lock '" + path + "': " + std::strerror(why));
  }
  // The pid is for the message of a refused second writer; a failure to
  // write it loses only that.
  if (::ftruncate(fd_, 0) == 0) write_all(fd_, std::to_string(::getpid()) + "\n");
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);
}

void FolderLock::close_in_child() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

}  // namespace fdem
