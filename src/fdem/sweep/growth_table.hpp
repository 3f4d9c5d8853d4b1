#pragma once
/// \file The harmonic growth of a sweep over a drive amplitude: growth.csv
/// (A_1..A_n of every sensor at every point) and the log-log slopes of
/// A_k against A_1 and against the drive, for sweep.json
/// (docs/sweep-and-report.md).
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "fdem/sweep/sweep_file.hpp"

namespace fdem {

/// The index in sweep.keys of the sweep's drive amplitude: the first swept
/// key `excitation.<i>.<amplitude>`, with <amplitude> one of strain,
/// displacement_amplitude, velocity_amplitude and stress_amplitude (the
/// amplitude keys of [[excitation]], docs/case-file.md); nullopt when the
/// sweep sweeps none (it then writes neither growth.csv nor sweep.json).
std::optional<std::size_t> drive_amplitude_key(const Sweep& sweep);

/// growth.csv and the growth fits of a sweep that sweeps a drive amplitude.
class GrowthTable {
 public:
  /// All points without harmonics; `drive` is drive_amplitude_key(sweep).
  /// `sweep` must outlive the table.
  GrowthTable(const Sweep& sweep, std::size_t drive);

  /// Records point `index`'s summary.json: its `sensors.<S>.vy.harmonics`
  /// for a complete run; null (or a failed run's) leaves the row empty.
  void record(std::size_t index, bool complete, const nlohmann::ordered_json& summary);

  /// growth.csv: `point`, the swept keys' values, then `<S>.vy.A1` ..
  /// `<S>.vy.An` for each sensor S (in the order of the summaries), one row
  /// per point in point order; a point without harmonics has empty cells.
  std::string csv() const;

  /// The fits, sweep.json's `growth`: {"drive": key path, "groups": [...]},
  /// one group per combination of the other swept keys' values (the points
  /// that differ only in the drive), in the order of their first point:
  /// {"fixed": {key: value text}, "points": [ids], "sensors": {S: {"vy":
  /// {"A1": {slope_vs_drive, ci95_vs_drive, points}, "Ak" (k >= 2):
  /// {slope_vs_A1, ci95_vs_A1, slope_vs_drive, ci95_vs_drive, points}}}}}
  /// (fit_log_log_slope; null where it gives none).
  nlohmann::ordered_json fits() const;

 private:
  struct Row {
    /// Per sensor, in the order of its summary: name and A_1..A_n [m/s].
    std::vector<std::pair<std::string, std::vector<double>>> sensors;
  };

  std::vector<std::string> sensor_names() const;
  std::size_t harmonic_count() const;

  const Sweep& sweep_;
  std::size_t drive_;
  std::vector<Row> rows_;
};

}  // namespace fdem
