#pragma once
/// \file `--set key.path=value` overrides of a parsed TOML document (SPEC 3.1).
#include <toml++/toml.h>

#include <string_view>

namespace fdem {

/// Applies one override "key.path=value" to `doc`, replacing what was there.
///
/// - The value is TOML (1e-6, "auto", [1e-3, 2e-3], true). A value that is not
///   TOML but a bare word (a letter, then letters, digits, '_' or '-') is taken
///   as a string, since shells strip the quotes of `--set time.dt="auto"`.
/// - The path is dot-separated; a part that follows an array is an index
///   (excitation.0.strain, sensors.1.position). Index == size appends a new
///   element; a larger index is an error.
/// - Missing intermediate levels are created: an array when the next part is
///   an index, else a table.
///
/// Throws InputError "--set 'ASSIGNMENT': what" for a malformed override.
void apply_override(toml::table& doc, std::string_view assignment);

}  // namespace fdem
