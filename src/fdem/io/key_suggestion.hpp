#pragma once
/// \file Nearest-key suggestion for unknown case-file keys ("did you mean ...?").
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fdem {

/// Levenshtein distance: the fewest single-character insertions, deletions
/// and substitutions that turn `a` into `b`.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate nearest to `key` by edit_distance, if it is near enough to be
/// a plausible typo (at most max(2, key.size() / 3) edits). Ties go to the
/// earliest candidate.
std::optional<std::string> nearest_key(std::string_view key,
                                       const std::vector<std::string>& candidates);

}  // namespace fdem
