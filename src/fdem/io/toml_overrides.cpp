#include "fdem/io/toml_overrides.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <optional>
#include <string>
#include <vector>

#include "fdem/core/error.hpp"

namespace fdem {
namespace {

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

bool is_index(std::string_view part) {
  return !part.empty() &&
         std::all_of(part.begin(), part.end(), [](unsigned char c) { return std::isdigit(c); });
}

bool is_bare_word(std::string_view text) {
  return !text.empty() && std::isalpha(static_cast<unsigned char>(text[0])) &&
         std::all_of(text.begin(), text.end(),
                     [](unsigned char c) { return std::isalnum(c) || c == '_' || c == '-'; });
}

/// The index that `part` names in an array, or nullopt when it is not an index.
std::optional<std::size_t> index_of(std::string_view part) {
  std::size_t index = 0;
  const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), index);
  if (!is_index(part) || error != std::errc{}) return std::nullopt;
  return index;
}

/// Edits the document for one override, naming it in errors.
class Override {
 public:
  explicit Override(std::string_view assignment) : assignment_(assignment) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError("--set '" + std::string(assignment_) + "': " + what);
  }

  /// The element `part` of `container`, whose path is `path`: null when it
  /// is absent or one past the end of an array. Throws for a bad index.
  toml::node* child(toml::node& container, std::string_view part, const std::string& path) const {
    if (auto* table = container.as_table()) return table->get(part);
    toml::array& array = *container.as_array();
    const std::optional<std::size_t> index = index_of(part);
    if (!index)
      fail("'" + path + "' is an array: expected an index, got '" + std::string(part) + "'");
    if (*index > array.size())
      fail("index " + std::string(part) + " is beyond the end of '" + path + "', which has " +
           std::to_string(array.size()) + " (index " + std::to_string(array.size()) +
           " appends one)");
    return *index < array.size() ? &array[*index] : nullptr;
  }

  /// Sets element `part` of `container` to a copy of `node`; `part` must have
  /// passed child().
  static toml::node& put(toml::node& container, std::string_view part, const toml::node& node) {
    if (auto* table = container.as_table())
      return table->insert_or_assign(part, node).first->second;
    toml::array& array = *container.as_array();
    const std::size_t index = *index_of(part);
    if (index == array.size()) {
      array.push_back(node);
    } else {
      array.replace(array.cbegin() + static_cast<std::ptrdiff_t>(index), node);
    }
    return array[index];
  }

 private:
  std::string_view assignment_;
};

}  // namespace

void apply_override(toml::table& doc, std::string_view assignment) {
  const Override override_(assignment);
  const std::size_t equals = assignment.find('=');
  if (equals == std::string_view::npos) override_.fail("expected key.path=value");
  const std::string_view key = trim(assignment.substr(0, equals));
  const std::string_view text = trim(assignment.substr(equals + 1));
  if (key.empty()) override_.fail("empty key");

  std::vector<std::string_view> parts;
  for (std::size_t begin = 0;;) {
    const std::size_t dot = key.find('.', begin);
    parts.push_back(key.substr(begin, dot - begin));
    if (parts.back().empty()) override_.fail("empty part in key '" + std::string(key) + "'");
    if (dot == std::string_view::npos) break;
    begin = dot + 1;
  }

  toml::table parsed;
  try {
    parsed = toml::parse("value = " + std::string(text));
  } catch (const toml::parse_error& error) {
    if (!is_bare_word(text))
      override_.fail("bad TOML value '" + std::string(text) +
                     "': " + std::string(error.description()));
    parsed.insert("value", std::string(text));
  }
  if (parsed.size() != 1) override_.fail("bad TOML value '" + std::string(text) + "'");

  const toml::table new_table;
  const toml::array new_array;
  toml::node* here = &doc;
  std::string path;  // of `here`
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    toml::node* next = override_.child(*here, parts[i], path);
    if (!next) {
      const bool array_next = index_of(parts[i + 1]).has_value();
      next = &Override::put(*here, parts[i],
                            array_next ? static_cast<const toml::node&>(new_array) : new_table);
    }
    if (i) path += '.';
    path += parts[i];
    if (!next->is_table() && !next->is_array())
      override_.fail("'" + path + "' is a value, not a table or an array");
    here = next;
  }
  override_.child(*here, parts.back(), path);
  Override::put(*here, parts.back(), *parsed.get("value"));
}

}  // namespace fdem
