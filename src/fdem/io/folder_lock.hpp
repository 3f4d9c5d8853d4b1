#pragma once
/// \file One writer per output folder: an exclusive flock(2) on the folder's
/// lock file, held for the whole run and released by the kernel when the
/// process ends, however it ends (a killed run leaves no stale lock).
#include <string>

namespace fdem {

/// The lock file of an output folder: `dir`/fdem.lock. It holds the pid of
/// the last process that locked the folder; it is never removed (removing
/// it would let two processes lock two different files of one name).
std::string lock_file_path(const std::string& dir);

/// Throws InputError, naming `dir` and the holder's pid, when another
/// process holds the lock of `dir`, OutputError when the lock file is not
/// a regular file of its own (a FIFO, a hard link). Probes by a shared
/// lock, so that several processes may check at once. Creates and writes
/// nothing: a run calls it before it checks its case, so that a second
/// writer is refused at once, and takes the lock itself (FolderLock) only
/// once the case is known to run.
void check_folder_unlocked(const std::string& dir);

/// The exclusive lock of an output folder, held while the object lives.
class FolderLock {
 public:
  /// Locks `dir` (which must exist), creating its lock file if needed and
  /// writing this process's pid into it. Throws InputError naming `dir`
  /// and the holder's pid when another process holds it, OutputError when
  /// the lock file cannot be created or is not a regular file of its own
  /// (a symbolic or hard link, a FIFO).
  explicit FolderLock(const std::string& dir);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  /// In a child process forked while the lock is held: closes the child's
  /// copy of the lock file, which would otherwise keep the folder locked
  /// (flock follows the open file) after the parent ends, and leaves the
  /// parent's lock as it is.
  void close_in_child();

 private:
  int fd_ = -1;
};

}  // namespace fdem
