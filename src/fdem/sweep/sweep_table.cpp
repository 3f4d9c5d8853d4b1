#include "fdem/sweep/sweep_table.hpp"

#include <algorithm>
#include <charconv>

namespace fdem {
namespace {

using Json = nlohmann::ordered_json;

/// The member of `j` at `path`, or null when any level is absent.
const Json* find(const Json& j, std::initializer_list<std::string> path) {
  const Json* node = &j;
  for (const std::string& key : path) {
    if (!node->is_object() || !node->contains(key)) return nullptr;
    node = &(*node)[key];
  }
  return node;
}

}  // namespace

std::string shortest_text(double value) {
  char buffer[32];
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr);
}

std::string csv_line(const std::vector<std::string>& fields) {
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) line += ',';
    if (fields[i].find_first_of(",\"\n") == std::string::npos) {
      line += fields[i];
      continue;
    }
    line += '"';
    for (const char c : fields[i]) {
      if (c == '"') line += '"';
      line += c;
    }
    line += '"';
  }
  line += '\n';
  return line;
}

SweepTable::SweepTable(const Sweep& sweep) : sweep_(sweep), rows_(sweep.points.size()) {}

void SweepTable::record(std::size_t index, int status, const Json& summary) {
  Row& row = rows_.at(index);
  row.status = status == 0 ? "complete" : "failed";
  row.exit = std::to_string(status);
  row.cells.clear();
  const auto add = [&](const std::string& column, const Json* value) {
    if (value && value->is_number())
      row.cells.emplace_back(column, shortest_text(value->get<double>()));
    if (value && value->is_string()) row.cells.emplace_back(column, value->get<std::string>());
  };
  const Json* sensors = find(summary, {"sensors"});
  if (sensors && sensors->is_object() && !sensors->empty()) {
    const std::string s = sensors->begin().key();
    const Json& vy = sensors->begin().value().value("vy", Json::object());
    add(s + ".vy.peak", find(vy, {"peak"}));
    add(s + ".vy.window_peak", find(vy, {"window_peak"}));
    const Json* harmonics = find(vy, {"harmonics"});
    if (harmonics && harmonics->is_array()) {
      for (std::size_t k = 0; k < harmonics->size(); ++k)
        add(s + ".vy.A" + std::to_string(k + 1), &(*harmonics)[k]);
      if (harmonics->size() >= 2 && (*harmonics)[0].is_number() && (*harmonics)[1].is_number() &&
          (*harmonics)[0].get<double>() != 0.0) {
        const Json ratio = (*harmonics)[1].get<double>() / (*harmonics)[0].get<double>();
        add(s + ".vy.A2/A1", &ratio);
      }
    }
  }
  const Json* cracks = find(summary, {"cracks"});
  if (cracks && cracks->is_object())
    for (const auto& [c, values] : cracks->items())
      for (const char* key : {"contact", "FN_max", "FT_max", "FT_over_FN_max"})
        add(c + "." + key, find(values, {key}));
  add("wall_s", find(summary, {"performance", "wall_s"}));
}

std::string SweepTable::csv() const {
  // The summary columns of all rows, each row's in its own order: a column
  // first seen in a later row goes after the column that precedes it there.
  std::vector<std::string> columns;
  for (const Row& row : rows_) {
    std::size_t at = 0;
    for (const auto& [column, text] : row.cells) {
      const auto found = std::find(columns.begin(), columns.end(), column);
      if (found != columns.end()) {
        at = std::size_t(found - columns.begin()) + 1;
      } else {
        columns.insert(columns.begin() + std::ptrdiff_t(at++), column);
      }
    }
  }

  std::vector<std::string> header = {"point"};
  header.insert(header.end(), sweep_.keys.begin(), sweep_.keys.end());
  header.insert(header.end(), {"status", "exit"});
  header.insert(header.end(), columns.begin(), columns.end());
  std::string out = csv_line(header);
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    const Row& row = rows_[i];
    std::vector<std::string> fields = {sweep_.points[i].id};
    fields.insert(fields.end(), sweep_.points[i].values.begin(), sweep_.points[i].values.end());
    fields.insert(fields.end(), {row.status, row.exit});
    for (const std::string& column : columns) {
      const auto cell = std::find_if(row.cells.begin(), row.cells.end(),
                                     [&](const auto& c) { return c.first == column; });
      fields.push_back(cell == row.cells.end() ? std::string() : cell->second);
    }
    out += csv_line(fields);
  }
  return out;
}

}  // namespace fdem
