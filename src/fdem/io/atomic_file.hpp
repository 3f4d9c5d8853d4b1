#pragma once
/// \file Whole-file writes that never leave a half-written file.
#include <span>
#include <string>
#include <string_view>

namespace fdem {

/// Writes `content` to `path` through a temporary file in the same folder,
/// fsync and rename: a reader sees the old file or the new one, never a
/// mixture. A link at `path` or at the temporary file's path, symbolic or
/// hard, is replaced, never written through. Throws OutputError naming the
/// file.
void write_file_atomic(const std::string& path, const std::string& content);

/// The same for a file made of `pieces` one after the other, written in
/// turn: a large file need not be copied into one buffer first (the
/// checkpoint, io/checkpoint.hpp).
void write_file_atomic(const std::string& path, std::span<const std::string_view> pieces);

}  // namespace fdem
