#pragma once
/// \file Error types of fdem and the exit status each maps to (SPEC 3.1).
#include <stdexcept>
#include <string>

namespace fdem {

/// Exit statuses of the `fdem` program (SPEC 3.1).
enum ExitStatus : int {
  exit_ok = 0,
  exit_internal = 1,   ///< an unexpected failure inside fdem (a bug)
  exit_bad_input = 2,  ///< bad case file, mesh file or argument
  exit_unstable = 3,   ///< NaN, inverted element or runaway energy
  exit_io = 4,         ///< an output file could not be written
  exit_interrupted = 130,  ///< stopped by SIGINT or SIGTERM (128 + SIGINT, the shell's convention)
};

/// Bad input: a case-file key, a mesh file or a command-line argument.
/// The message names the offending key or file.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The run went unstable. The message names the step and the element and
/// suggests a stable dt.
class InstabilityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An output file could not be written; the message names the file.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// `message` prefixed by "source: " unless it starts with `source` already:
/// errors found past the case reader (mesh, boundary, sensor) name the key,
/// and the prefix names the case file too (SPEC 3.1).
inline std::string with_source(const std::string& source, const std::string& message) {
  if (source.empty() || message.rfind(source, 0) == 0) return message;
  return source + ": " + message;
}

}  // namespace fdem
