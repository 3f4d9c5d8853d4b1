#include "fdem/run/run_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <numeric>
#include <span>

#include "fdem/core/error.hpp"
#include "fdem/io/analysis_window.hpp"
#include "fdem/io/csv_writer.hpp"
#include "fdem/io/toml_writer.hpp"
#include "fdem/spectral/amplitude_spectrum.hpp"
#include "fdem/model/registry.hpp"
#include "fdem/spectral/sample_window.hpp"

namespace fdem {

namespace {

/// Checks the analysis against one sampling, every `every` steps of dt [s];
/// `key` names its `every` key in messages (sensors.0.every).
void check_sampling(const AnalysisSpec& a, int every, double dt, const std::string& key) {
  const double sample_dt = every * dt;
  const auto [i0, i1] = grid_window(0.0, sample_dt, a.window);
  if (i1 - i0 < 2)
    throw InputError("analysis.window: [" + format_toml_number(a.window[0]) + ", " +
                     format_toml_number(a.window[1]) + "] s holds " + std::to_string(i1 - i0) +
                     " samples of " + key + " = " + std::to_string(every) + " (every " +
                     format_toml_number(sample_dt) + " s); at least 2 are needed");
  if (!a.fundamental) return;
  const double highest = a.harmonics * *a.fundamental, nyquist = 0.5 / sample_dt;
  if (!(highest < nyquist))
    throw InputError("analysis.harmonics: " + std::to_string(a.harmonics) + " harmonics of " +
                     format_toml_number(*a.fundamental) + " Hz reach " +
                     format_toml_number(highest) + " Hz, not below the Nyquist frequency " +
                     format_toml_number(nyquist) + " Hz of " + key + " = " + std::to_string(every) +
                     " at dt = " + format_toml_number(dt) + " s; lower analysis.harmonics or " +
                     key);
}

/// The samples of channel c of `w` that lie in range s.
std::span<const double> in_range(const WindowRecord& w, std::size_t c, const SampleRange& s) {
  return std::span(w.channel(c)).subspan(s.begin, s.count);
}

void write_spectrum(const std::string& path, const std::vector<SensorPoint>& sensors,
                    const std::vector<AmplitudeSpectrum>& vy,
                    const std::vector<AmplitudeSpectrum>& vx) {
  std::vector<std::string> columns{"f"};
  for (const auto& s : sensors) columns.push_back(s.name + ".vy_amp");
  for (const auto& s : sensors) columns.push_back(s.name + ".vx_amp");
  CsvWriter csv(path, columns);
  csv.open(CsvOpen::create);
  std::vector<double> row;
  for (std::size_t k = 0; k < vy[0].size(); ++k) {
    row.assign(1, vy[0].frequency(k));
    for (const auto& s : vy) row.push_back(s.amplitudes()[k]);
    for (const auto& s : vx) row.push_back(s.amplitudes()[k]);
    csv.row(row);
  }
  csv.flush();
}

/// The window peak, harmonics and measures of one component's samples.
RunAnalysis::Component analyse_component(const AnalysisSpec& a, std::span<const double> samples,
                                         const AmplitudeSpectrum& spectrum) {
  RunAnalysis::Component out;
  for (double v : samples) out.window_peak = std::max(out.window_peak, std::abs(v));
  if (!a.fundamental) return out;
  out.harmonics = spectrum.harmonics(*a.fundamental, a.harmonics);
  out.ratios = harmonic_ratios(out.harmonics);
  out.measures =
      nonlinearity_measures(spectrum, *a.fundamental, out.harmonics, a.modulation_frequency);
  return out;
}

}  // namespace

void check_analysis(const Case& c, double dt, bool monitored) {
  for (std::size_t i = 0; i < c.sensors.size(); ++i) {
    const std::string key = "sensors." + std::to_string(i) + ".every";
    if (c.sensors[i].every != c.sensors[0].every)
      throw InputError(key + ": " + std::to_string(c.sensors[i].every) +
                       " differs from sensors.0.every = " + std::to_string(c.sensors[0].every) +
                       "; spectrum.csv has one frequency column, so every sensor samples alike");
    check_sampling(c.analysis, c.sensors[i].every, dt, key);
  }
  if (monitored) check_sampling(c.analysis, c.monitors.every, dt, "monitors.every");
  for (std::size_t i = 0; i < c.sensor_lines.size(); ++i)
    check_sampling(c.analysis, c.sensor_lines[i].every, dt,
                   "sensor_lines." + std::to_string(i) + ".every");
}

/// The fewest periods a Hann window should hold: its main lobe spans
/// k -+ 2 bins (Harris 1978), and the harmonics of f are P bins apart, so a
/// window of P >= 3 periods keeps 2 f out of the fundamental's main lobe
/// even when the window is not whole periods.
namespace {
constexpr int kHannPeriods = 3;
}  // namespace

std::vector<std::string> analysis_notes(const Case& c, double dt) {
  std::vector<std::string> notes;
  const AnalysisSpec& a = c.analysis;
  const std::string window =
      "[" + format_toml_number(a.window[0]) + ", " + format_toml_number(a.window[1]) + "] s";
  if (a.window_default) {
    const long long k = default_window_periods(c.time.duration, a.fundamental);
    if (k < 1)
      notes.push_back("note: analysis.window not set: " + window + ", the whole run (" +
                      (a.fundamental ? "shorter than one period" : "no fundamental") + ")");
    else
      notes.push_back("note: analysis.window not set: " + window + ", the last " +
                      std::to_string(k) + " whole periods of " +
                      format_toml_number(*a.fundamental) +
                      " Hz (the second half of the run, rounded down to whole periods, leaves "
                      "out the start-up)");
    if (a.fundamental && (k < 1 || double(k) > 0.5 * c.time.duration * *a.fundamental + 1e-9))
      notes.push_back("warning: the run is shorter than two periods: the analysis window holds "
                      "the start-up, whose spectrum is not the steady response's");
  }
  // The taper warnings need a sampling that is analysed: a sensor or a crack.
  if (!a.fundamental || (c.sensors.empty() && c.geometry.cracks.empty())) return notes;
  const int every = !c.sensors.empty() ? c.sensors[0].every : c.monitors.every;
  const auto [i0, i1] = grid_window(0.0, every * dt, a.window);
  const double periods = *a.fundamental * double(i1 - i0) * every * dt;
  if (a.taper == "hann" && periods < kHannPeriods) {
    char text[400];
    std::snprintf(text, sizeof text,
                  "warning: analysis.window %s holds %.3g periods of %s Hz, fewer than %d: "
                  "the Hann taper widens each line to -+2 bins (-+2 f / %.3g), so the "
                  "fundamental leaks into 2 f; lengthen the run or the window",
                  window.c_str(), periods, format_toml_number(*a.fundamental).c_str(),
                  kHannPeriods, periods);
    notes.push_back(text);
  }
  if (a.taper == "rectangular") {
    if (std::abs(periods - std::round(periods)) > 1e-6) {
      const double leak = std::abs(std::sin(std::numbers::pi * periods)) /
                          (std::numbers::pi * periods);
      char text[400];
      std::snprintf(text, sizeof text,
                    "warning: analysis.window %s holds %lld samples, %.4f periods of %s Hz, not "
                    "a whole number: with analysis.taper = \"rectangular\" a line at f leaks "
                    "about %.1e of its amplitude into the harmonics; use a window of whole "
                    "periods on the sample grid, or analysis.taper = \"hann\"",
                    window.c_str(), i1 - i0, periods, format_toml_number(*a.fundamental).c_str(),
                    leak);
      notes.push_back(text);
    }
  }
  return notes;
}

RunAnalysis analyse_run(const AnalysisSpec& a, const SensorRecorder& sensors,
                        const std::vector<std::unique_ptr<CrackMonitor>>& monitors,
                        const std::string& spectrum_path) {
  const Taper taper = tapers().at(a.taper);
  RunAnalysis r;
  std::vector<AmplitudeSpectrum> vy, vx;
  for (std::size_t i = 0; i < sensors.sensors().size(); ++i) {
    const WindowRecord& w = sensors.window(i);
    const SampleRange s = select_window(w.times(), a.window);
    vx.emplace_back(in_range(w, 0, s), s.dt, taper);
    vy.emplace_back(in_range(w, 1, s), s.dt, taper);
    RunAnalysis::Sensor& out = r.sensors.emplace_back();
    out.name = sensors.sensors()[i].name;
    out.vy = analyse_component(a, in_range(w, 1, s), vy.back());
    out.vx = analyse_component(a, in_range(w, 0, s), vx.back());
    r.sensor_samples = s.count;
  }
  if (!vy.empty()) write_spectrum(spectrum_path, sensors.sensors(), vy, vx);

  std::vector<double> signal;
  for (const auto& m : monitors) {
    const WindowRecord& w = m->window();
    const SampleRange s = select_window(w.times(), a.window);
    r.monitor_samples = s.count;
    RunAnalysis::Crack& out = r.cracks.emplace_back();
    out.name = m->name();
    if (!a.fundamental) continue;
    const std::size_t pairs = m->pair_count();
    for (std::size_t c = 0; c < 2 * pairs; ++c) {
      const auto x = in_range(w, c, s);
      const double mean = std::accumulate(x.begin(), x.end(), 0.0) / double(x.size());
      signal.assign(x.begin(), x.end());
      for (double& v : signal) v -= mean;
      const AmplitudeSpectrum spectrum(signal, s.dt, taper);
      const auto& h = (c < pairs ? out.aperture_harmonics : out.slip_harmonics)
                          .emplace_back(spectrum.harmonics(*a.fundamental, a.harmonics));
      NonlinearityMeasures& m = (c < pairs ? out.aperture_measures : out.slip_measures)
                                    .emplace_back(nonlinearity_measures(
                                        spectrum, *a.fundamental, h, a.modulation_frequency));
      m.dc = mean;
    }
  }
  return r;
}

std::vector<RunAnalysis::Line> analyse_sensor_lines(
    const AnalysisSpec& a, const std::vector<std::unique_ptr<SensorLineRecorder>>& lines) {
  const Taper taper = tapers().at(a.taper);
  std::vector<RunAnalysis::Line> result;
  for (const auto& line : lines) {
    const WindowRecord& w = line->window();
    const SampleRange s = select_window(w.times(), a.window);
    RunAnalysis::Line& out = result.emplace_back();
    out.name = line->name();
    out.samples = s.count;
    if (!a.fundamental) continue;
    for (std::size_t i = 0; i < line->positions().size(); ++i)
      out.harmonics.push_back(
          AmplitudeSpectrum(in_range(w, i, s), s.dt, taper).harmonics(*a.fundamental, a.harmonics));
  }
  return result;
}

}  // namespace fdem
