#include "fdem/io/toml_writer.hpp"

#include <charconv>
#include <sstream>

namespace fdem {
namespace {

bool is_array_of_tables(const toml::node& node) {
  const toml::array* array = node.as_array();
  return array && !array->empty() && array->is_array_of_tables();
}

void write_value(std::ostream& os, const toml::node& node) {
  if (const auto* number = node.as_floating_point()) {
    os << format_toml_number(number->get());
  } else if (const auto* array = node.as_array()) {
    os << '[';
    for (std::size_t i = 0; i < array->size(); ++i) {
      os << (i ? ", " : "");
      write_value(os, (*array)[i]);
    }
    os << ']';
  } else {
    // Strings in double quotes, escaped by toml++.
    os << toml::toml_formatter(node, toml::format_flags::allow_unicode_strings);
  }
}

void write_table(std::ostream& os, const toml::table& table, const std::string& path) {
  const std::string prefix = path.empty() ? "" : path + ".";
  for (const auto& [key, node] : table) {
    if (!node.is_table() && !is_array_of_tables(node)) {
      os << key.str() << " = ";
      write_value(os, node);
      os << '\n';
    }
  }
  for (const auto& [key, node] : table) {
    if (const auto* sub = node.as_table()) {
      os << "\n[" << prefix << key.str() << "]\n";
      write_table(os, *sub, prefix + std::string(key.str()));
    }
  }
  for (const auto& [key, node] : table) {
    if (is_array_of_tables(node)) {
      for (const auto& element : *node.as_array()) {
        os << "\n[[" << prefix << key.str() << "]]\n";
        write_table(os, *element.as_table(), prefix + std::string(key.str()));
      }
    }
  }
}

}  // namespace

std::string format_toml_number(double value) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof(buffer), value).ptr;
  std::string text(buffer, end);
  if (text.find_first_not_of("-0123456789") == std::string::npos) text += ".0";
  return text;
}

std::string format_toml_value(const toml::node& node) {
  std::ostringstream os;
  write_value(os, node);
  return os.str();
}

std::string write_toml(const toml::table& table) {
  std::ostringstream os;
  write_table(os, table, "");
  return os.str();
}

}  // namespace fdem
