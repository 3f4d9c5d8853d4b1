#include "fdem/sweep/growth_table.hpp"

#include <algorithm>
#include <charconv>
#include <cstdlib>

#include "fdem/sweep/log_log_fit.hpp"
#include "fdem/sweep/sweep_table.hpp"

namespace fdem {
namespace {

using Json = nlohmann::ordered_json;

/// The amplitude keys of an [[excitation]] table (docs/case-file.md).
const char* const kAmplitudeKeys[] = {"strain", "displacement_amplitude", "velocity_amplitude",
                                      "stress_amplitude"};

/// `excitation.<digits>.<amplitude key>`.
bool is_drive_amplitude(const std::string& key) {
  const std::string prefix = "excitation.";
  if (key.rfind(prefix, 0) != 0) return false;
  const std::size_t dot = key.find('.', prefix.size());
  if (dot == std::string::npos || dot == prefix.size()) return false;
  for (std::size_t i = prefix.size(); i < dot; ++i)
    if (key[i] < '0' || key[i] > '9') return false;
  const std::string word = key.substr(dot + 1);
  return std::any_of(std::begin(kAmplitudeKeys), std::end(kAmplitudeKeys),
                     [&](const char* k) { return word == k; });
}

/// The number a swept value's TOML text holds; NaN when it holds none.
double number(const std::string& text) {
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size() ? value : std::nan("");
}

/// Writes `fit` into `into` as slope_vs_<against> and ci95_vs_<against>.
void fit_json(const SlopeFit& fit, const std::string& against, Json& into) {
  into["slope_vs_" + against] = fit.slope ? Json(*fit.slope) : Json();
  into["ci95_vs_" + against] = fit.ci95 ? Json(*fit.ci95) : Json();
}

}  // namespace

std::optional<std::size_t> drive_amplitude_key(const Sweep& sweep) {
  for (std::size_t k = 0; k < sweep.keys.size(); ++k)
    if (is_drive_amplitude(sweep.keys[k])) return k;
  return std::nullopt;
}

GrowthTable::GrowthTable(const Sweep& sweep, std::size_t drive)
    : sweep_(sweep), drive_(drive), rows_(sweep.points.size()) {}

void GrowthTable::record(std::size_t index, bool complete, const Json& summary) {
  Row& row = rows_.at(index);
  row.sensors.clear();
  if (!complete || !summary.is_object() || !summary.contains("sensors") ||
      !summary["sensors"].is_object())
    return;
  for (const auto& [name, sensor] : summary["sensors"].items()) {
    const Json* harmonics = nullptr;
    if (sensor.is_object() && sensor.contains("vy") && sensor["vy"].is_object() &&
        sensor["vy"].contains("harmonics"))
      harmonics = &sensor["vy"]["harmonics"];
    if (!harmonics || !harmonics->is_array()) continue;
    std::vector<double> a;
    for (const Json& value : *harmonics)
      a.push_back(value.is_number() ? value.get<double>() : std::nan(""));
    row.sensors.emplace_back(name, std::move(a));
  }
}

std::vector<std::string> GrowthTable::sensor_names() const {
  std::vector<std::string> names;
  for (const Row& row : rows_)
    for (const auto& [name, a] : row.sensors)
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  return names;
}

std::size_t GrowthTable::harmonic_count() const {
  std::size_t n = 0;
  for (const Row& row : rows_)
    for (const auto& [name, a] : row.sensors) n = std::max(n, a.size());
  return n;
}

std::string GrowthTable::csv() const {
  const std::vector<std::string> sensors = sensor_names();
  const std::size_t n = harmonic_count();
  std::vector<std::string> header = {"point"};
  header.insert(header.end(), sweep_.keys.begin(), sweep_.keys.end());
  for (const std::string& s : sensors)
    for (std::size_t k = 1; k <= n; ++k) header.push_back(s + ".vy.A" + std::to_string(k));
  std::string out = csv_line(header);
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    std::vector<std::string> fields = {sweep_.points[i].id};
    fields.insert(fields.end(), sweep_.points[i].values.begin(), sweep_.points[i].values.end());
    for (const std::string& s : sensors) {
      const auto found = std::find_if(rows_[i].sensors.begin(), rows_[i].sensors.end(),
                                      [&](const auto& r) { return r.first == s; });
      for (std::size_t k = 0; k < n; ++k) {
        const bool has = found != rows_[i].sensors.end() && k < found->second.size() &&
                         !std::isnan(found->second[k]);
        fields.push_back(has ? shortest_text(found->second[k]) : std::string());
      }
    }
    out += csv_line(fields);
  }
  return out;
}

Json GrowthTable::fits() const {
  // Groups: the points sharing the values of every swept key but the drive.
  std::vector<std::vector<std::size_t>> groups;
  const auto others = [&](std::size_t i) {
    std::vector<std::string> v = sweep_.points[i].values;
    v.erase(v.begin() + std::ptrdiff_t(drive_));
    return v;
  };
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    const auto same = std::find_if(groups.begin(), groups.end(),
                                   [&](const auto& g) { return others(g[0]) == others(i); });
    if (same == groups.end()) {
      groups.push_back({i});
    } else {
      same->push_back(i);
    }
  }
  const std::vector<std::string> sensors = sensor_names();
  const std::size_t n = harmonic_count();
  Json out = Json::object();
  out["drive"] = sweep_.keys[drive_];
  out["groups"] = Json::array();
  for (const auto& group : groups) {
    Json g = Json::object();
    g["fixed"] = Json::object();
    for (std::size_t k = 0; k < sweep_.keys.size(); ++k)
      if (k != drive_) g["fixed"][sweep_.keys[k]] = sweep_.points[group[0]].values[k];
    g["points"] = Json::array();
    for (const std::size_t i : group) g["points"].push_back(sweep_.points[i].id);
    g["sensors"] = Json::object();
    for (const std::string& s : sensors) {
      // A point enters the fits of A_k when its drive, A_1 and A_k are > 0
      // (fit_log_log_slope's rule), so both fits of A_k use the same points.
      const auto amplitude = [&](std::size_t i, std::size_t k) {
        for (const auto& [name, a] : rows_[i].sensors)
          if (name == s && k < a.size()) return a[k];
        return std::nan("");
      };
      Json vy = Json::object();
      for (std::size_t k = 0; k < n; ++k) {
        std::vector<double> drive, a1, ak;
        for (const std::size_t i : group) {
          const double d = number(sweep_.points[i].values[drive_]);
          const double x = amplitude(i, 0), y = amplitude(i, k);
          if (!(d > 0 && x > 0 && y > 0 && std::isfinite(d) && std::isfinite(x) &&
                std::isfinite(y)))
            continue;
          drive.push_back(d);
          a1.push_back(x);
          ak.push_back(y);
        }
        Json fit = Json::object();
        if (k > 0) fit_json(fit_log_log_slope(a1, ak), "A1", fit);
        fit_json(fit_log_log_slope(drive, ak), "drive", fit);
        fit["points"] = ak.size();
        vy["A" + std::to_string(k + 1)] = fit;
      }
      g["sensors"][s]["vy"] = vy;
    }
    out["groups"].push_back(g);
  }
  return out;
}

}  // namespace fdem
