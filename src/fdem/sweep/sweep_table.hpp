#pragma once
/// \file sweep.csv: one row per point of a sweep, rebuilt from each run's
/// summary.json.
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "fdem/sweep/sweep_file.hpp"

namespace fdem {

/// The shortest decimal text that reads back to `value` bit for bit.
std::string shortest_text(double value);

/// One CSV line, newline included; a field holding ',', '"' or a newline is
/// quoted (RFC 4180).
std::string csv_line(const std::vector<std::string>& fields);

/// The table of a sweep. Columns:
/// - `point`: the point's id (its folder);
/// - one per swept key path: the value's TOML text, empty where a point of
///   a list does not set it;
/// - `status`: pending, complete or failed; `exit`: the run's exit status
///   (SPEC 3.1), empty while pending;
/// - from summary.json, where any row has them, for the first sensor S:
///   `S.vy.peak`, `S.vy.window_peak` [m/s], `S.vy.A1`..`S.vy.An` (the
///   harmonics) [m/s] and `S.vy.A2/A1`; for each crack C: `C.FN_max`,
///   `C.FT_max` [N/m], `C.FT_over_FN_max`; and `wall_s` [s].
/// Numbers are written in the shortest form that reads back to the same
/// double, so a cell equals the summary's value bit for bit.
class SweepTable {
 public:
  /// A table of `sweep`'s points, all pending. `sweep` must outlive it.
  explicit SweepTable(const Sweep& sweep);

  /// Records the outcome of point `index`: its exit status and its
  /// summary.json (null when the run left none).
  void record(std::size_t index, int status, const nlohmann::ordered_json& summary);

  /// The table as CSV text, header first; a field holding ',' or '"' is
  /// quoted.
  std::string csv() const;

 private:
  struct Row {
    std::string status = "pending";
    std::string exit;
    std::vector<std::pair<std::string, std::string>> cells;  ///< summary column -> text
  };

  const Sweep& sweep_;
  std::vector<Row> rows_;
};

}  // namespace fdem
