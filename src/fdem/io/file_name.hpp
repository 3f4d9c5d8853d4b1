#pragma once
/// \file Names that become file or folder names (a case's, a sweep's, a
/// crack's): the characters they may hold and the length of one path
/// component, checked before anything is written.
#include <cstddef>
#include <string>

namespace fdem {

/// The most bytes of one file or folder name (NAME_MAX of Linux file
/// systems).
inline constexpr std::size_t kMaxFileName = 255;

/// The characters a name may hold.
enum class NameChars {
  word,    ///< letters, digits, '_' and '-'
  folder,  ///< letters, digits, '_', '-' and '.', not first: never "." or ".."
};

/// Why `name` cannot stand in one file name that is `affix` bytes longer
/// than it (crack_<name>.csv: affix 10), or "" when it can: it must be
/// non-empty, of `chars` only, and at most kMaxFileName - affix bytes. The
/// reason quotes the name, except when it is too long.
std::string name_problem(const std::string& name, NameChars chars, std::size_t affix = 0);

}  // namespace fdem
