#include "fdem/sweep/sweep_file.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>

#include "fdem/core/error.hpp"
#include "fdem/io/file_name.hpp"
#include "fdem/io/input_file.hpp"
#include "fdem/io/key_suggestion.hpp"
#include "fdem/io/toml_writer.hpp"

namespace fdem {
namespace {

const std::vector<std::string> kTopKeys = {"base", "name", "set", "grid", "points"};

/// The most points of a sweep: each is a run, so more are a mistyped axis.
constexpr std::size_t kMaxPoints = 100'000;

std::string too_many_points() {
  return "more than " + std::to_string(kMaxPoints) +
         " points (each one a run); split the sweep or sweep fewer values";
}

/// Reads one sweep file, naming it and the key in every error.
class SweepParser {
 public:
  explicit SweepParser(std::string source) : source_(std::move(source)) {}

  /// Throws InputError "SOURCE[:LINE:COL]: KEY: what"; `at` is empty
  /// when no place in the file is to blame.
  [[noreturn]] void fail(const toml::source_region& at, const std::string& key,
                         const std::string& what) const {
    std::string where = source_;
    if (at.begin.line != 0)
      where +=
          std::string(":") + std::to_string(at.begin.line) + ":" + std::to_string(at.begin.column);
    throw InputError(where + ": " + key + ": " + what);
  }

  Sweep parse(const std::string& text) {
    toml::table doc;
    try {
      doc = toml::parse(text, source_);
    } catch (const toml::parse_error& e) {
      const toml::source_position& at = e.source().begin;
      throw InputError(source_ + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) +
                       ": " + std::string(e.description()));
    }
    for (const auto& [key, node] : doc) {
      if (std::find(kTopKeys.begin(), kTopKeys.end(), key.str()) != kTopKeys.end()) continue;
      const auto near = nearest_key(key.str(), kTopKeys);
      fail(key.source(), std::string(key.str()),
           "unknown key (" +
               (near ? "did you mean '" + *near + "'?"
                     : "valid keys: base, name, set, grid, points") +
               ")");
    }

    Sweep s;
    s.source = source_;
    const std::filesystem::path file(source_);
    s.name = string(doc, "name").value_or(file.stem().string());
    if (const std::string problem = name_problem(s.name, NameChars::folder); !problem.empty())
      fail(doc.contains("name") ? doc.get("name")->source() : toml::source_region{}, "name",
           problem +
               " (it names the output folder out/<name>; the default name is the sweep file's "
               "name without .toml)");
    const std::optional<std::string> base = string(doc, "base");
    if (!base) fail({}, "base", "missing: the path of the base case file");
    s.base =
        std::filesystem::weakly_canonical(std::filesystem::absolute(file.parent_path() / *base))
            .string();
    if (const toml::node* set = doc.get("set")) {
      const toml::array* array = set->as_array();
      if (!array) fail(set->source(), "set", "expected an array of \"key.path=value\" strings");
      for (const toml::node& item : *array) {
        if (!item.is_string())
          fail(item.source(), "set", "expected an array of \"key.path=value\" strings");
        s.set.push_back(item.as_string()->get());
      }
    }

    const toml::node* grid = doc.get("grid");
    const toml::node* points = doc.get("points");
    if (!grid == !points) fail({}, "grid", "give exactly one of [grid] and [[points]]");
    if (grid) {
      read_grid(*grid, s);
    } else {
      read_points(*points, s);
    }
    return s;
  }

 private:
  /// A swept key and its value node, located in the file.
  struct Entry {
    std::string key;
    const toml::node* value;
  };

  std::optional<std::string> string(const toml::table& doc, const std::string& key) const {
    const toml::node* node = doc.get(key);
    if (!node) return std::nullopt;
    if (!node->is_string()) fail(node->source(), key, "expected a string");
    return node->as_string()->get();
  }

  /// The leaves of `table` as dotted key paths, in the order of the file
  /// (toml++ keeps a table's keys sorted).
  std::vector<Entry> leaves(const toml::table& table, const std::string& where) const {
    std::vector<Entry> out;
    collect(table, "", out);
    std::sort(out.begin(), out.end(), [](const Entry& a, const Entry& b) {
      return a.value->source().begin < b.value->source().begin;
    });
    for (std::size_t i = 1; i < out.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (out[i].key == out[j].key)
          fail(out[i].value->source(), where + "." + out[i].key, "given twice");
    return out;
  }

  static void collect(const toml::table& table, const std::string& prefix,
                      std::vector<Entry>& out) {
    for (const auto& [key, node] : table) {
      const std::string path =
          prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
      if (const toml::table* sub = node.as_table()) {
        collect(*sub, path, out);
      } else {
        out.push_back({path, &node});
      }
    }
  }

  /// The TOML text of one swept value, which may not hold tables.
  std::string value_text(const toml::node& value, const std::string& key) const {
    if (const toml::array* array = value.as_array())
      for (const toml::node& item : *array)
        if (item.is_table()) fail(item.source(), key, "a swept value cannot be a table");
    return format_toml_value(value);
  }

  void read_grid(const toml::node& node, Sweep& s) const {
    const toml::table* table = node.as_table();
    if (!table) fail(node.source(), "grid", "expected a table of key paths to arrays of values");
    std::vector<std::vector<std::string>> axes;
    for (const Entry& e : leaves(*table, "grid")) {
      const std::string key = "grid." + e.key;
      const toml::array* values = e.value->as_array();
      if (!values || values->empty())
        fail(e.value->source(), key, "expected a non-empty array of the values to sweep");
      s.keys.push_back(e.key);
      axes.emplace_back();
      for (const toml::node& v : *values) axes.back().push_back(value_text(v, key));
    }
    if (axes.empty()) fail(node.source(), "grid", "expected at least one key path");
    // Nested-loop order: the last axis varies fastest.
    std::size_t count = 1;
    for (const auto& axis : axes) {
      if (axis.size() > kMaxPoints / count) fail(node.source(), "grid", too_many_points());
      count *= axis.size();
    }
    for (std::size_t p = 0; p < count; ++p) {
      std::vector<std::string> values(axes.size());
      std::size_t rest = p;
      for (std::size_t a = axes.size(); a-- > 0;) {
        values[a] = axes[a][rest % axes[a].size()];
        rest /= axes[a].size();
      }
      s.points.push_back({"", values});
    }
    name_points(s, "grid");
  }

  void read_points(const toml::node& node, Sweep& s) const {
    const toml::array* array = node.as_array();
    if (!array || !array->is_array_of_tables() || array->empty())
      fail(node.source(), "points", "expected a non-empty array of tables ([[points]])");
    if (array->size() > kMaxPoints) fail(node.source(), "points", too_many_points());
    std::vector<std::vector<Entry>> points;
    for (std::size_t i = 0; i < array->size(); ++i) {
      points.push_back(leaves(*(*array)[i].as_table(), "points." + std::to_string(i)));
      for (const Entry& e : points.back())
        if (std::find(s.keys.begin(), s.keys.end(), e.key) == s.keys.end()) s.keys.push_back(e.key);
    }
    for (std::size_t i = 0; i < points.size(); ++i) {
      std::vector<std::string> values(s.keys.size());
      for (const Entry& e : points[i]) {
        const auto k = std::find(s.keys.begin(), s.keys.end(), e.key) - s.keys.begin();
        values[k] = value_text(*e.value, "points." + std::to_string(i) + "." + e.key);
      }
      s.points.push_back({"", values});
    }
    name_points(s, "points");
  }

  /// Sets each point's id, a folder name: "p" first, so never "." or "..",
  /// then characters of [A-Za-z0-9_.+=-] (the keys are those of the case
  /// file, which run_sweep reads before it makes a folder). Throws naming
  /// the point's longest value (`table` "grid" or "points") when the id
  /// is longer than a file name.
  void name_points(Sweep& s, const std::string& table) const {
    const std::size_t digits = std::max<std::size_t>(3, std::to_string(s.points.size() - 1).size());
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      char index[32];
      std::snprintf(index, sizeof index, "p%0*zu", int(digits), i);
      std::string id = index;
      for (std::size_t k = 0; k < s.keys.size(); ++k)
        if (!s.points[i].values[k].empty())
          id.append("_")
              .append(short_key(s.keys[k]))
              .append("=")
              .append(folder_word(s.points[i].values[k]));
      s.points[i].id = id;
      if (id.size() > kMaxFileName)
        fail({}, longest_value(s, i, table),
             "makes point " + std::string(index) + "'s folder name " + std::to_string(id.size()) +
                 " bytes long, more than " + std::to_string(kMaxFileName) +
                 "; sweep shorter values or fewer keys");
    }
  }

  /// The key path in the sweep file of point i's longest value.
  static std::string longest_value(const Sweep& s, std::size_t i, const std::string& table) {
    const std::vector<std::string>& values = s.points[i].values;
    const std::size_t k = std::max_element(values.begin(), values.end(),
                                           [](const std::string& a, const std::string& b) {
                                             return a.size() < b.size();
                                           }) -
                          values.begin();
    return (table == "grid" ? table : table + "." + std::to_string(i)) + "." + s.keys[k];
  }

  /// The last word of a key path: geometry.cracks.0.aperture -> aperture,
  /// sensors.0.position.1 -> position.1.
  static std::string short_key(const std::string& key) {
    const auto is_index = [](const std::string& part) {
      return std::all_of(part.begin(), part.end(), [](unsigned char c) { return std::isdigit(c); });
    };
    std::size_t dot = key.rfind('.');
    if (dot != std::string::npos && is_index(key.substr(dot + 1)) && dot > 0)
      dot = key.rfind('.', dot - 1);
    return dot == std::string::npos ? key : key.substr(dot + 1);
  }

  /// TOML text reduced to characters safe in a folder name.
  static std::string folder_word(const std::string& text) {
    std::string out;
    for (const unsigned char c : text) {
      if (std::isalnum(c) || c == '.' || c == '+' || c == '-') {
        out += char(c);
      } else if (!out.empty() && out.back() != '_') {
        out += '_';
      }
    }
    while (!out.empty() && out.back() == '_') out.pop_back();
    return out;
  }

  std::string source_;
};

}  // namespace

std::vector<std::string> point_overrides(const Sweep& sweep, const SweepPoint& point) {
  std::vector<std::string> overrides = sweep.set;
  for (std::size_t k = 0; k < sweep.keys.size(); ++k)
    if (!point.values[k].empty()) overrides.push_back(sweep.keys[k] + "=" + point.values[k]);
  return overrides;
}

Sweep parse_sweep(const std::string& text, const std::string& source) {
  return SweepParser(source).parse(text);
}

Sweep read_sweep(const std::string& path) {
  return parse_sweep(read_input_file(path, "sweep file", kMaxTomlBytes), path);
}

}  // namespace fdem
