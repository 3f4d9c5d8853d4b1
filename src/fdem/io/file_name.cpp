#include "fdem/io/file_name.hpp"

#include <algorithm>
#include <cctype>

namespace fdem {

std::string name_problem(const std::string& name, NameChars chars, std::size_t affix) {
  const bool folder = chars == NameChars::folder;
  const bool valid_chars = !name.empty() && !(folder && name[0] == '.') &&
                           std::all_of(name.begin(), name.end(), [&](unsigned char c) {
                             return std::isalnum(c) || c == '_' || c == '-' || (folder && c == '.');
                           });
  if (!valid_chars)
    return "\"" + name + "\" must be " +
           (folder ? "letters, digits, '_', '-' and '.', not starting with '.'"
                   : "letters, digits, '_' and '-'");
  const std::size_t most = kMaxFileName - affix;
  if (name.size() > most)
    return "is " + std::to_string(name.size()) + " bytes long, more than " + std::to_string(most);
  return "";
}

}  // namespace fdem
