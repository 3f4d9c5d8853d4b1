#pragma once
/// \file The sweep file (SPEC 3.1 `fdem sweep`): a base case and the values
/// of overridden keys, as a grid or as a list of points.
///
///     base = "../../tests/cases/small_plate.toml"  # relative to the sweep file
///     name = "aperture_strain"                     # optional: the file's stem
///     set = ["time.duration=1e-4"]                 # optional: --set for every point
///     [grid]                                       # the cartesian product of the axes
///     "geometry.cracks.0.aperture" = [0.0, 5e-8]
///     "excitation.0.strain" = [1e-8, 1e-6]
///
/// or, instead of `[grid]`, a list of points, each setting its own keys:
///
///     [[points]]
///     "geometry.cracks.0.aperture" = 0.0
///     [[points]]
///     "geometry.cracks.0.aperture" = 5e-8
///     "excitation.0.strain" = 1e-8
///
/// A key path is that of `--set` (case.hpp). It may be quoted, as above, or
/// written as nested tables (`[grid.excitation.0] strain = [...]`).
#include <string>
#include <vector>

namespace fdem {

/// One run of a sweep.
struct SweepPoint {
  /// The folder of the run inside the sweep's output folder and the row's
  /// name in sweep.csv: "p" and the point's index (3 digits or more), then
  /// "_KEY=VALUE" for each key it sets, with KEY the key path's last word
  /// (its last two parts when the last is an index: position.1) and VALUE
  /// the value's TOML text reduced to [A-Za-z0-9.+-], other runs of
  /// characters becoming '_': p003_aperture=5e-08_strain=1e-06.
  std::string id;
  /// Per Sweep::keys, the value's TOML text (5e-08, "auto", [0.002, 0.004]);
  /// empty where a point of a list does not set that key.
  std::vector<std::string> values;
};

/// A parsed sweep file.
struct Sweep {
  std::string source;             ///< path of the sweep file (for messages)
  std::string name;               ///< `name`; default: the sweep file's stem; a folder name
  std::string base;               ///< absolute, normalised path of the base case
  std::vector<std::string> set;   ///< `set`: "key.path=value" applied to every point
  std::vector<std::string> keys;  ///< swept key paths, in the order of the file
  /// The grid's points in nested-loop order (the first axis varies slowest),
  /// or the list's points in their order.
  std::vector<SweepPoint> points;
};

/// The overrides of one point, as `fdem run --set` takes them: the sweep's
/// `set` first, then the point's own "key=value", so the point's win.
std::vector<std::string> point_overrides(const Sweep& sweep, const SweepPoint& point);

/// Parses sweep file `text`; `source` names it in messages and locates
/// `base`. Throws InputError "SOURCE[:LINE:COL]: KEY: what" for an unknown
/// key (naming the nearest valid one), a wrong type, an empty axis,
/// neither or both of `grid` and `points`, a `name` that is not a safe
/// folder name (name_problem, the rule of a case's name), more than
/// 100,000 points, or a point whose id is longer than a file name
/// (kMaxFileName). The swept keys themselves are checked when the points'
/// cases are read.
Sweep parse_sweep(const std::string& text, const std::string& source);

/// As parse_sweep, from the file `path`; throws InputError when it cannot
/// be read or is no regular file of at most kMaxTomlBytes (input_file.hpp).
Sweep read_sweep(const std::string& path);

}  // namespace fdem
