#pragma once
/// \file line_<name>.csv: one velocity component at receivers evenly spaced
/// along a segment, what a laser-vibrometer line scan gives
/// (docs/case-file.md, `[[sensor_lines]]`).
#include <array>
#include <string>
#include <vector>

#include "fdem/io/csv_writer.hpp"
#include "fdem/mesh/mesh.hpp"
#include "fdem/probe/sensor.hpp"
#include "fdem/probe/step_observer.hpp"
#include "fdem/probe/window_record.hpp"

namespace fdem {

/// The most points of one sensor line: a scan of a few hundred points is
/// usual, and past a few per element the points only interpolate linearly
/// between the same nodes, while each costs a column of every row and a
/// search of the mesh.
inline constexpr int kMaxSensorLinePoints = 10000;

/// The velocity component a sensor line records.
enum class LineComponent {
  x,       ///< v_x
  y,       ///< v_y
  normal,  ///< v . n, n the unit normal to the line, (to - from) turned +90 degrees
};

/// Where a sensor line sits, as the case places it.
struct SensorLinePlacement {
  std::string name;
  std::array<double, 2> from = {0.0, 0.0};  ///< first point, reference position [m]
  std::array<double, 2> to = {0.0, 0.0};    ///< last point, reference position [m], != from
  int points = 11;                          ///< receivers, >= 2
  int every = 50;                           ///< steps between rows, >= 1
  LineComponent component = LineComponent::y;
  std::string key;  ///< the case key that names it ("sensor_lines.i")
};

/// The reference positions of the line's points [m]:
/// X_i = (1 - s_i) from + s_i to, s_i = i / (points - 1), i = 0..points-1,
/// so that the first is `from` and the last `to` exactly.
std::vector<std::array<double, 2>> line_points(const SensorLinePlacement& line);

/// The CSV column of point i of a line of `points`: p000, p001, ... (at
/// least 3 digits, more when points - 1 has more).
std::string line_column(std::size_t i, std::size_t points);

/// One sensor line. Every `every` steps it writes a row t, p000..pNNN: the
/// chosen component of the velocity synchronised to t^n,
/// (v^{n-1/2} + v^{n+1/2}) / 2, interpolated barycentrically at each point
/// exactly as a point sensor (sensor.hpp, SensorRecorder) is. The samples
/// inside `analysis.window` are also kept in memory for the harmonics.
class SensorLineRecorder : public StepObserver {
 public:
  /// Locates the points in `mesh`: a point outside every element is an
  /// InputError naming line.key, the point and its position. Keeps the
  /// samples inside `window` [t0, t1] [s] of a run with time step dt [s];
  /// writes `path` once csv() is opened.
  SensorLineRecorder(const Mesh& mesh, const SensorLinePlacement& line,
                     const std::array<double, 2>& window, double dt, const std::string& path);
  void observe(const StateView& sim) override;
  /// The nodes of the points' elements.
  void watched_nodes(std::vector<int32_t>& nodes, bool&) const override {
    for (const SensorPoint& p : points_) nodes.insert(nodes.end(), p.nodes.begin(), p.nodes.end());
  }
  /// Its CSV file: run_case opens it (CsvWriter::open) before the first
  /// step, once the case is known to run, and flushes it.
  CsvWriter& csv() { return csv_; }
  const std::string& name() const { return name_; }
  /// The path of its CSV file, line_<name>.csv in the output folder.
  const std::string& path() const { return csv_.path(); }
  /// The points' reference positions [m], in column order.
  const std::vector<std::array<double, 2>>& positions() const { return positions_; }
  /// The samples inside the window: channel i is point i [m/s].
  const WindowRecord& window() const { return window_; }
  /// Writes the window samples and the length of the CSV file (checkpoints).
  void save(BinaryWriter& out);
  /// Reads what save() wrote (open(CsvOpen::resume) then cuts the CSV file
  /// back to its length).
  void load(BinaryReader& in);

 private:
  std::string name_;
  std::vector<std::array<double, 2>> positions_;
  std::vector<SensorPoint> points_;
  std::array<double, 2> normal_;  ///< unit normal n (LineComponent::normal)
  LineComponent component_;
  int every_;
  CsvWriter csv_;
  WindowRecord window_;
  std::vector<double> row_;
};

}  // namespace fdem
