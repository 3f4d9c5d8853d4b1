#pragma once
/// \file sensors.csv: displacement and velocity at every sensor (SPEC 3.3).
#include <string>
#include <vector>

#include "fdem/io/csv_writer.hpp"
#include "fdem/probe/sensor.hpp"
#include "fdem/probe/window_record.hpp"
#include "fdem/probe/step_observer.hpp"

namespace fdem {

/// Writes `t` then `S.ux,S.uy,S.vx,S.vy` for each sensor S. A row is
/// written at every step where some sensor's `every` divides the step
/// index, and it holds every sensor; velocities are synchronised to t^n.
/// Each sensor's own samples (every `every` steps) inside `analysis.window`
/// are also kept in memory for the spectra.
class SensorRecorder : public StepObserver {
 public:
  /// Locates the sensors in `mesh` (InputError for one outside it); keeps
  /// the samples inside `window` [t0, t1] [s] of a run with time step dt
  /// [s]; writes `path`, sensors.csv, once csv() is opened.
  SensorRecorder(const Mesh& mesh, const std::vector<SensorPlacement>& sensors,
                 const std::array<double, 2>& window, double dt, const std::string& path);
  void observe(const StateView& sim) override;
  /// The nodes of the sensors' elements.
  void watched_nodes(std::vector<int32_t>& nodes, bool&) const override {
    for (const SensorPoint& s : sensors_) nodes.insert(nodes.end(), s.nodes.begin(), s.nodes.end());
  }
  /// Its CSV file: run_case opens it (CsvWriter::open) before the first
  /// step, once the case is known to run, and flushes it.
  CsvWriter& csv() { return csv_; }
  /// Largest |v_y| seen so far at sensor i [m/s].
  double peak_vy(std::size_t i) const { return peak_vy_[i]; }
  /// Largest |v_x| seen so far at sensor i [m/s].
  double peak_vx(std::size_t i) const { return peak_vx_[i]; }
  const std::vector<SensorPoint>& sensors() const { return sensors_; }
  /// Sensor i's samples inside the window: channel 0 is v_x, 1 is v_y [m/s].
  const WindowRecord& window(std::size_t i) const { return windows_[i]; }
  /// Writes the peaks, the window samples and the length of sensors.csv
  /// (checkpoints).
  void save(BinaryWriter& out);
  /// Reads what save() wrote (open(CsvOpen::resume) then cuts
  /// sensors.csv back to its length).
  void load(BinaryReader& in);

 private:
  std::vector<SensorPoint> sensors_;
  std::vector<double> peak_vy_, peak_vx_;
  std::vector<WindowRecord> windows_;
  CsvWriter csv_;
  std::vector<double> row_;
};

}  // namespace fdem
