#pragma once
/// \file The analysis window a case gets when it sets none: whole periods of
/// the fundamental after the start-up transient (docs/case-file.md,
/// [analysis]).
#include <array>
#include <optional>

namespace fdem {

/// The default `analysis.window` of a run of `duration` D [s] driven at
/// `fundamental` f [Hz] (T = 1 / f): the last K whole periods, ending at D,
///   K = floor(D / (2 T))  periods: the second half of the run, rounded down
///                         to whole periods, so that the first half (the
///                         waves' start-up, before the plate rings steadily)
///                         is left out;
///   K = floor(D / T)      when the run is shorter than 2 T (the window then
///                         holds the start-up: analysis_notes warns);
///   [0, D]                when it is shorter than T, or without f.
/// A window of whole periods puts each harmonic k f on a bin of the
/// transform (up to the sampling), so a linear response shows no harmonics.
std::array<double, 2> default_analysis_window(double duration, std::optional<double> fundamental);

/// The whole periods K of the default window (0 for [0, D] without whole
/// periods), for messages.
long long default_window_periods(double duration, std::optional<double> fundamental);

}  // namespace fdem
