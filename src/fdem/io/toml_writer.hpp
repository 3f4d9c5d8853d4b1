#pragma once
/// \file Writes TOML documents whose floats read back bit-exactly in their
/// shortest form (toml++ itself prints 17 digits: 1e-6 as 9.9999999999999995e-07).
#include <toml++/toml.h>

#include <string>

namespace fdem {

/// `value` as a TOML float: the shortest decimal that reads back to the same
/// double, with ".0" added where it would otherwise read as an integer
/// (2600.0, 0.00048, 1e-06, 1e+10).
std::string format_toml_number(double value);

/// A TOML value (not a table) as TOML text: floats as format_toml_number,
/// arrays as `[a, b]`, strings in double quotes ("auto").
std::string format_toml_value(const toml::node& node);

/// `table` as a TOML document: at each level its plain keys first, then its
/// sub-tables as `[a.b]`, then its arrays of tables as `[[a.c]]`; an empty
/// array is written `key = []`. Keys are written bare, so they must be bare
/// keys (letters, digits, '_' and '-'); tables may appear only as sub-tables
/// or as elements of arrays of tables.
std::string write_toml(const toml::table& table);

}  // namespace fdem
