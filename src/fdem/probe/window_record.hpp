#pragma once
/// \file The samples of a probe's signals inside the analysis window, kept
/// in memory for the spectra (SPEC 3.3).
#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "fdem/io/binary_stream.hpp"

namespace fdem {

/// The times and the values of C signals (channels) at the samples of one
/// probe that belong to `analysis.window`, as in_window (sample_window.hpp)
/// decides. The vectors are reserved for the whole window at construction,
/// so adding a sample never allocates.
class WindowRecord {
 public:
  /// A record of `channels` signals sampled every `sample_dt` [s] from t = 0,
  /// over window [t0, t1] [s].
  WindowRecord(const std::array<double, 2>& window, double sample_dt, std::size_t channels);

  /// Appends the sample at time t [s] (one value per channel, in the
  /// channel's units) when t belongs to the window; samples come in time
  /// order.
  void add(double t, std::span<const double> values);

  /// The sample times [s].
  const std::vector<double>& times() const { return times_; }
  /// The values of channel c, one per sample time.
  const std::vector<double>& channel(std::size_t c) const { return channels_[c]; }

  /// Writes the samples so far (checkpoints).
  void save(BinaryWriter& out) const;
  /// Reads what save() wrote; throws InputError when it does not fit.
  void load(BinaryReader& in);

 private:
  std::array<double, 2> window_;
  double sample_dt_;
  std::vector<double> times_;
  std::vector<std::vector<double>> channels_;
};

}  // namespace fdem
