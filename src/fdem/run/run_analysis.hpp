#pragma once
/// \file The spectral analysis of a run (SPEC 3.3): `[analysis]` checked
/// against the sampling before the first step, then, after a complete run,
/// spectrum.csv and the harmonic amplitudes of summary.json.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "fdem/io/case.hpp"
#include "fdem/probe/crack_monitor.hpp"
#include "fdem/probe/sensor_line_recorder.hpp"
#include "fdem/probe/sensor_recorder.hpp"
#include "fdem/spectral/nonlinearity_measures.hpp"

namespace fdem {

/// Checks `c.analysis` against the sampling of a run with time step dt [s]
/// (`monitored`: the mesh has crack monitors). Throws InputError naming
///  - analysis.harmonics when n * fundamental is not below the Nyquist
///    frequency 1 / (2 every dt) of a sensor or of the monitors;
///  - analysis.window when it holds fewer than 2 samples of one of them;
///  - sensors.i.every when the sensors' `every` differ (spectrum.csv has
///    one frequency column);
///  - likewise for each sensor line's sampling, sensor_lines.i.every.
void check_analysis(const Case& c, double dt, bool monitored);

/// What a run of time step dt [s] says of its analysis before the first
/// step, one line each (run_case prints them to stderr):
///  - "note: analysis.window not set: ..." with the window and the rule
///    of default_analysis_window, and a warning when that window holds the
///    start-up (a run shorter than two periods);
///  - "warning: analysis.window holds P periods ..." when the taper is
///    rectangular and the window's samples of the first sensor (or of the
///    monitors, without sensors) span P = f N dt_s periods, P not within
///    1e-6 of a whole number: the rectangular taper then leaks a line at f
///    into k f by about |sin(pi P)| / (pi P) of its amplitude (the
///    Dirichlet kernel at P bins from its centre, Harris 1978), which a
///    linear response would show as harmonics;
///  - "warning: ... the Hann taper ..." when the taper is Hann and the
///    window holds fewer than 3 periods: the taper's main lobe, 4 bins wide
///    (Harris 1978), then reaches 2 f.
std::vector<std::string> analysis_notes(const Case& c, double dt);

/// The harmonic amplitudes of a run; empty vectors without a fundamental.
struct RunAnalysis {
  /// One velocity component of a sensor over the window.
  struct Component {
    double window_peak = 0;         ///< max |v| inside the window [m/s]
    std::vector<double> harmonics;  ///< A_1..A_n [m/s]
    std::vector<double> ratios;     ///< A_k / A_1, k = 1..n
    NonlinearityMeasures measures;  ///< with a fundamental
  };
  struct Sensor {
    std::string name;
    Component vy, vx;
  };
  struct Crack {
    std::string name;
    /// Per monitor pair: A_1..A_n of a_i(t) - mean(a_i) and of
    /// s_i(t) - mean(s_i) [m].
    std::vector<std::vector<double>> aperture_harmonics, slip_harmonics;
    /// Per monitor pair, the measures of the same signals, with `dc` the
    /// mean of a_i or s_i itself (the signal's mean before it is removed).
    std::vector<NonlinearityMeasures> aperture_measures, slip_measures;
  };
  struct Line {
    std::string name;
    std::size_t samples = 0;  ///< samples of each point in the window
    /// Per point, in column order: A_1..A_n of the line's component [m/s].
    std::vector<std::vector<double>> harmonics;
  };
  std::size_t sensor_samples = 0;   ///< samples of each sensor in the window
  std::size_t monitor_samples = 0;  ///< samples of each monitor signal in the window
  std::vector<Sensor> sensors;
  std::vector<Crack> cracks;
  std::vector<Line> lines;
};

/// Analyses the window samples of a complete run: writes `spectrum_path`
/// (spectrum.csv: `f`, then `S.vy_amp` for each sensor S, then `S.vx_amp`
/// for each, single-sided amplitudes [m/s] at f_k = k / (N dt), k = 0..N/2)
/// and returns the harmonic amplitudes at k * analysis.fundamental
/// (AmplitudeSpectrum::harmonics). The mean of each monitor signal is
/// removed first: a_i carries the static aperture and s_i any locked-in
/// slip, neither of which is a harmonic, and with the Hann taper or an
/// off-bin fundamental a large mean would leak into A_1. Throws InputError
/// when a record does not cover the window (select_window).
RunAnalysis analyse_run(const AnalysisSpec& analysis, const SensorRecorder& sensors,
                        const std::vector<std::unique_ptr<CrackMonitor>>& monitors,
                        const std::string& spectrum_path);

/// The harmonic amplitudes along each sensor line of a complete run: per
/// point, A_1..A_n at k * analysis.fundamental of its window samples, taken
/// as a sensor's v_y is in analyse_run (no mean removed: the velocity of a
/// point has none in steady state), so that a line point and a point
/// sensor at its position give the same numbers. No harmonics without a
/// fundamental. Throws InputError when a record does not cover the window.
std::vector<RunAnalysis::Line> analyse_sensor_lines(
    const AnalysisSpec& analysis, const std::vector<std::unique_ptr<SensorLineRecorder>>& lines);

}  // namespace fdem
