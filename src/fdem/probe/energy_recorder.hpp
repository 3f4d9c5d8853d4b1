#pragma once
/// \file energy.csv: the energy balance over time (SPEC 3.3).
#include <string>

#include "fdem/io/csv_writer.hpp"
#include "fdem/io/binary_stream.hpp"
#include "fdem/probe/step_observer.hpp"

namespace fdem {

/// Writes `t,kinetic,strain,contact,damping_dissipated,friction_dissipated,
/// external_work` [J/m], and `absorbed` last where the model has absorbing
/// boundaries, every `output.energy_every` steps, and tracks the largest
/// balance error. contact and friction_dissipated are 0 for a mesh without
/// contact surfaces.
class EnergyRecorder : public StepObserver {
 public:
  /// Writes `path`, energy.csv, once csv() is opened; with the column
  /// `absorbed` when `absorbed_column`.
  EnergyRecorder(const std::string& path, bool absorbed_column);
  void observe(const StateView& sim) override;
  /// None: the balance is the simulation's.
  void watched_nodes(std::vector<int32_t>&, bool&) const override {}
  /// Its CSV file: run_case opens it (CsvWriter::open) before the first
  /// step, once the case is known to run, and flushes it.
  CsvWriter& csv() { return csv_; }
  /// The last row's balance.
  const EnergyBalance& last() const { return last_; }
  /// Largest balance error over the rows so far.
  double max_balance_error() const { return max_error_; }
  /// Writes the last row, the largest error and the length of energy.csv
  /// (checkpoints).
  void save(BinaryWriter& out);
  /// Reads what save() wrote (open(CsvOpen::resume) then cuts
  /// energy.csv back to its length).
  void load(BinaryReader& in);

 private:
  CsvWriter csv_;
  EnergyBalance last_;
  double max_error_ = 0;
  bool absorbed_column_;
};

}  // namespace fdem
