#pragma once
/// \file The rule for the files fdem reads (case, sweep, .msh, the
/// checkpoint of --resume, mesh cache): a regular file of bounded size. A
/// device (/dev/zero), a FIFO or a folder is refused at once, before a byte
/// is read, instead of being read for ever, waited on, or read as an empty
/// file.
#include <cstdint>
#include <string>

namespace fdem {

/// Most bytes of a case or sweep file (TOML) [bytes].
constexpr std::uintmax_t kMaxTomlBytes = std::uintmax_t(16) << 20;
/// Most bytes of a .msh file: an ASCII mesh of some 50 million triangles,
/// ten times limits.max_elements' default [bytes].
constexpr std::uintmax_t kMaxMshBytes = std::uintmax_t(4) << 30;
/// Most bytes of a checkpoint, far above that of the largest mesh the
/// default [limits] allow [bytes].
constexpr std::uintmax_t kMaxCheckpointBytes = std::uintmax_t(16) << 30;

/// An input file, open for reading: `path` checked to be a regular file of
/// at most `max_bytes`, both before it is opened (so that no device is
/// opened) and on the open file (so that it cannot be swapped in between).
/// It is opened without blocking and closed on destruction.
class InputFile {
 public:
  /// Opens `path`, or throws InputError `context` + the reason: the
  /// system's ("No such file or directory"), "it is a directory", "it is a
  /// FIFO (named pipe), not a regular file", "it is a character device, not
  /// a regular file", or "it holds N bytes, more than the M fdem reads from
  /// such a file".
  InputFile(const std::string& path, const std::string& context, std::uintmax_t max_bytes);
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  /// The open file descriptor (valid while this object lives).
  int fd() const { return fd_; }

  /// The whole file, read from its start. Throws InputError `context` + the
  /// reason if reading fails or the file grew beyond `max_bytes`.
  std::string read() const;

 private:
  std::string context_;
  std::uintmax_t max_bytes_;
  std::uintmax_t size_ = 0;  ///< when opened [bytes]
  int fd_ = -1;
};

/// The bytes of the input file `path`, "the <what>" in messages:
/// InputFile(path, path + ": cannot read the <what>: ", max_bytes).read().
std::string read_input_file(const std::string& path, const std::string& what,
                            std::uintmax_t max_bytes);

}  // namespace fdem
