// Unit tests of the spectral analysis (spectral/, probe/window_record) and
// its end-to-end output: spectrum.csv and the harmonics of summary.json.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <vector>

#include "fdem/core/error.hpp"
#include "fdem/probe/window_record.hpp"
#include "fdem/model/registry.hpp"
#include "fdem/spectral/amplitude_spectrum.hpp"
#include "fdem/spectral/nonlinearity_measures.hpp"
#include "fdem/spectral/sample_window.hpp"
#include "support/run_fdem.hpp"

namespace fdem {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double f0 = 100e3;      // the paper's drive [Hz]
constexpr double dt = 50 * 4e-9;  // the paper's sensor sampling, 50 steps of 4e-9 s
constexpr int per_period = 50;    // samples per period of f0

/// Sample times t_n = n dt, n < count, computed as the solver does (n dt,
/// not by accumulation).
std::vector<double> times(std::size_t count, double spacing) {
  std::vector<double> t(count);
  for (std::size_t n = 0; n < count; ++n) t[n] = double(n) * spacing;
  return t;
}

std::vector<double> sampled(const std::vector<double>& t, const std::function<double(double)>& x) {
  std::vector<double> v;
  for (double ti : t) v.push_back(x(ti));
  return v;
}

/// The test signal: three harmonics of f0 with known amplitudes, a cosine,
/// a phase-shifted cosine and a sine.
constexpr double a1 = 3e-4, a2 = 2e-5, a3 = 1e-6;
double three_harmonics(double t) {
  const double w = 2 * pi * f0;
  return a1 * std::cos(w * t) + a2 * std::cos(2 * w * t + 0.7) + a3 * std::sin(3 * w * t);
}

double relative_error(double got, double expected) { return std::abs(got - expected) / expected; }

// ---- harmonics ---------------------------------------------------------------

// Over whole periods every harmonic is a bin, and distinct bins of the DFT
// are exactly orthogonal: the rectangular window leaks nothing between
// them. What is left is the FFT's round-off, about eps log2(N) times the
// largest amplitude (3e-4), i.e. below 1e-10 relative even for A3 = 1e-6:
// 1e-6 leaves a wide margin that a wrong scale (factor 2, window mean) or a
// wrong bin would still break.
TEST(AmplitudeSpectrum, RectangularRecoversHarmonicsOverWholePeriods) {
  const std::vector<double> t = times(40 * per_period, dt);
  const AmplitudeSpectrum s(sampled(t, three_harmonics), dt, Taper::rectangular);
  EXPECT_EQ(s.size(), t.size() / 2 + 1);
  EXPECT_NEAR(s.frequency(40), f0, 1e-9 * f0);
  const std::vector<double> a = s.harmonics(f0, 5);
  ASSERT_EQ(a.size(), 5u);
  const double expected[] = {a1, a2, a3};
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT(relative_error(a[k], expected[k]), 1e-6) << "A" << k + 1 << " = " << a[k];
    std::printf("rectangular A%d relative error %.2e\n", k + 1, relative_error(a[k], expected[k]));
  }
  EXPECT_LT(a[3], 1e-12 * a1);  // no fourth or fifth harmonic in the signal
  EXPECT_LT(a[4], 1e-12 * a1);
  // The bins themselves: the peak of A3 is the bin 120 of spectrum.csv.
  EXPECT_EQ(s.amplitudes()[120], a[2]);
  const std::vector<double> r = harmonic_ratios(a);
  EXPECT_EQ(r[0], 1.0);
  EXPECT_NEAR(r[1], a2 / a1, 1e-6 * a2 / a1);
}

// The periodic Hann window is (1 - cos)/2: its DFT is nonzero only at
// bins 0 and +-1, so it spreads each bin's line into the two neighbours
// and nothing further; harmonics 40 bins apart still do not meet, and the
// division by the window's mean (1/2) restores A. Same round-off bound as
// above.
TEST(AmplitudeSpectrum, HannRecoversOnBinAmplitudes) {
  const std::vector<double> t = times(40 * per_period, dt);
  const AmplitudeSpectrum s(sampled(t, three_harmonics), dt, Taper::hann);
  const std::vector<double> a = s.harmonics(f0, 3);
  const double expected[] = {a1, a2, a3};
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT(relative_error(a[k], expected[k]), 1e-6) << "A" << k + 1 << " = " << a[k];
    std::printf("hann A%d relative error %.2e\n", k + 1, relative_error(a[k], expected[k]));
  }
  // The line's neighbours hold half of it, as the window's DFT says.
  EXPECT_NEAR(s.amplitudes()[39], a1 / 2, 1e-6 * a1);
}

// A window of 40.5 periods puts f0 and 3 f0 half way between bins (bins
// 40.5 and 121.5), where the nearest bin loses 15% with Hann. The DFT at
// the exact frequency has no such loss, and here it is exact: seen from
// either line, the other line and both images (-f0, -3 f0) are a whole
// number of bins away (81, 162 or 243), where the transform of the
// periodic Hann window is exactly zero. So only round-off remains, and
// 1e-6 applies again.
TEST(AmplitudeSpectrum, OffBinHarmonicsByTheDftAtTheExactFrequency) {
  const std::vector<double> t = times(81 * per_period / 2, dt);
  const auto x = [](double ti) {
    return a1 * std::cos(2 * pi * f0 * ti) + a3 * std::sin(2 * pi * 3 * f0 * ti);
  };
  const AmplitudeSpectrum s(sampled(t, x), dt, Taper::hann);
  const std::vector<double> a = s.harmonics(f0, 3);
  EXPECT_LT(relative_error(a[0], a1), 1e-6) << a[0];
  EXPECT_LT(relative_error(a[2], a3), 1e-6) << a[2];
  std::printf("off-bin hann A1 %.2e A3 %.2e\n", relative_error(a[0], a1), relative_error(a[2], a3));
  EXPECT_GT(relative_error(s.amplitudes()[40], a1), 0.1);  // the bin would lose 15%
}

// A general window, 2013 samples = 40.26 periods: f0 is 0.26 bin from bin
// 40, where the rectangular window loses 11%. At the exact frequency the
// cosine reads A up to the leakage of its image at -f0, 2 * 40.26 bins
// away, which the Dirichlet kernel bounds: |D(v)| / N <= 1 / (N sin(pi v /
// N)), about 4e-3 relative here.
TEST(AmplitudeSpectrum, OffBinRectangularLeaksOnlyItsImage) {
  const std::vector<double> t = times(2013, dt);
  const AmplitudeSpectrum r(sampled(t, [](double ti) { return a1 * std::cos(2 * pi * f0 * ti); }),
                            dt, Taper::rectangular);
  const double n = double(t.size()), image = 2 * f0 * n * dt;
  const double bound = 1.0 / (n * std::sin(pi * image / n));
  const double error = relative_error(r.amplitude_at(f0), a1);
  EXPECT_LE(error, bound);
  std::printf("off-bin rectangular A1 %.2e (bound %.2e)\n", error, bound);
  EXPECT_GT(relative_error(r.amplitudes()[40], a1), 0.1);
}

TEST(AmplitudeSpectrum, RefusesFrequenciesAboveNyquist) {
  const std::vector<double> t = times(100, dt);
  const AmplitudeSpectrum s(sampled(t, three_harmonics), dt, Taper::rectangular);
  EXPECT_NO_THROW(s.amplitude_at(0.5 / dt));
  EXPECT_THROW(s.amplitude_at(0.51 / dt), InputError);
  EXPECT_THROW(s.harmonics(f0, per_period), InputError);  // 50 f0 = 2 Nyquist
}

TEST(AmplitudeSpectrum, TaperNames) {
  EXPECT_EQ(tapers().at("rectangular"), Taper::rectangular);
  EXPECT_EQ(tapers().at("hann"), Taper::hann);
  EXPECT_EQ(tapers().find("hamming"), nullptr);
}

// ---- window edges and sample spacing -------------------------------------------

// The paper's window, 48-52 ms of a 52 ms run sampled every 2e-7 s: the
// times n * 2e-7 carry round-off, and the edges 48e-3 and 52e-3 are not
// exact multiples of 2e-7 in binary, yet the window holds exactly 4 ms /
// 2e-7 s = 20000 samples, from n = 240000.
TEST(SampleWindow, PaperWindowHoldsExactlyItsSamples) {
  const std::vector<double> t = times(260000, dt);
  const SampleRange r = select_window(t, {48e-3, 52e-3});
  EXPECT_EQ(r.begin, 240000u);
  EXPECT_EQ(r.count, 20000u);
  EXPECT_NEAR(r.dt, dt, 1e-12 * dt);
  std::size_t inside = 0;
  for (double ti : t) inside += in_window(ti, {48e-3, 52e-3}, dt);
  EXPECT_EQ(inside, r.count);  // in_window (the recorders) agrees with select_window
  // 400 whole periods: the harmonics are bins.
  const std::vector<double> x = sampled(t, three_harmonics);
  const AmplitudeSpectrum s{std::span(x).subspan(r.begin, r.count), r.dt, Taper::rectangular};
  EXPECT_NEAR(s.frequency(400), f0, 1e-9 * f0);
  EXPECT_LT(relative_error(s.harmonics(f0, 3)[2], a3), 1e-6);
}

TEST(SampleWindow, EdgesOnSamplesAndHalfASampleLater) {
  const std::vector<double> t = times(1000, dt);
  const SampleRange on = select_window(t, {100 * dt, 300 * dt});
  EXPECT_EQ(on.begin, 100u);  // t0 is in
  EXPECT_EQ(on.count, 200u);  // t1 is out: (t1 - t0) / dt samples
  const SampleRange half = select_window(t, {100.5 * dt, 300.5 * dt});
  EXPECT_EQ(half.begin, 101u);  // the next samples
  EXPECT_EQ(half.count, 200u);
  // Edges within round-off of a sample count as on it, either side.
  for (double off : {-1e-12, 1e-12}) {
    const SampleRange r = select_window(t, {(100 + off) * dt, (300 + off) * dt});
    EXPECT_EQ(r.begin, 100u) << off;
    EXPECT_EQ(r.count, 200u) << off;
  }
  // The whole record, up to the time after its last sample.
  const SampleRange all = select_window(t, {0.0, 1000 * dt});
  EXPECT_EQ(all.begin, 0u);
  EXPECT_EQ(all.count, 1000u);
}

TEST(SampleWindow, RejectsNonUniformSamples) {
  std::vector<double> t = times(1000, dt);
  t[500] += 1e-13 * dt;  // round-off: accepted
  EXPECT_NEAR(sample_spacing(t), dt, 1e-12 * dt);
  t[500] += 1e-6 * dt;  // a jitter of 1e-6 dt is not round-off
  EXPECT_THROW(select_window(t, {0.0, 100 * dt}), InputError);
  t = times(1000, dt);
  t.erase(t.begin() + 500);  // a missing sample
  EXPECT_THROW(sample_spacing(t), InputError);
  EXPECT_THROW(sample_spacing(std::vector<double>{1.0}), InputError);
}

TEST(SampleWindow, WindowNotCoveredIsAnError) {
  const std::vector<double> t = times(1000, dt);  // 0 .. 999 dt
  const auto message = [&](const std::array<double, 2>& w) {
    try {
      select_window(t, w);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({500 * dt, 1001 * dt}).find("not covered"), std::string::npos);
  EXPECT_NE(message({-dt, 100 * dt}).find("not covered"), std::string::npos);
  EXPECT_NE(message({10.2 * dt, 10.9 * dt}).find("holds 0 samples"), std::string::npos);
  EXPECT_EQ(message({500 * dt, 1000 * dt}), "");
}

// A probe's record keeps exactly the samples select_window would choose,
// and never grows past what it reserved.
TEST(WindowRecord, KeepsTheWindowSamples) {
  const std::array<double, 2> window = {100.5 * dt, 300 * dt};
  WindowRecord record(window, dt, 2);
  const double* storage = nullptr;
  for (double ti : times(1000, dt)) {
    record.add(ti, std::array{ti, -ti});
    if (!record.times().empty() && !storage) storage = record.times().data();
  }
  const SampleRange r = select_window(times(1000, dt), window);
  ASSERT_EQ(record.times().size(), r.count);
  EXPECT_EQ(record.times().front(), double(r.begin) * dt);
  EXPECT_EQ(record.channel(1).back(), -record.times().back());
  EXPECT_EQ(record.times().data(), storage);  // no reallocation
  EXPECT_EQ(select_window(record.times(), window).count, r.count);
}

// ---- end to end: fdem run --------------------------------------------------------

namespace fs = std::filesystem;
using test::read;

// The small plate over one period of the drive (dt = 4e-9 s, a sample
// every 10 steps: 250 samples, bins of 100 kHz), with 4 harmonics.
TEST(SpectrumOutput, RunWritesSpectrumAndHarmonics) {
  const fs::path out = test::scratch_dir("fdem_spectral_run");
  const test::Result r = test::fdem(std::string("run ") + FDEM_TEST_DATA +
                                    "/small_plate.toml --quiet -o " + out.string() +
                                    " --set time.dt=4e-9 --set time.duration=1e-5" +
                                    " --set analysis.harmonics=4");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string csv = read(out / "spectrum.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "f,s.vy_amp,s.vx_amp");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 250 / 2 + 1);  // header, k = 0..N/2
  const auto s = nlohmann::json::parse(read(out / "summary.json"));
  EXPECT_EQ(s["analysis"]["samples"], 250);
  EXPECT_EQ(s["analysis"]["fundamental"], f0);  // the excitation's frequency
  EXPECT_EQ(s["analysis"]["taper"], "hann");  // the default (docs/case-file.md)
  const auto& vy = s["sensors"]["s"]["vy"];
  ASSERT_EQ(vy["harmonics"].size(), 4u);
  ASSERT_EQ(vy["harmonic_ratios"].size(), 4u);
  EXPECT_GT(vy["harmonics"][0].get<double>(), 0.0);
  EXPECT_EQ(vy["harmonic_ratios"][0], 1.0);
  EXPECT_GT(vy["window_peak"].get<double>(), 0.0);
  EXPECT_LE(vy["window_peak"].get<double>(), vy["peak"].get<double>());
}

// A cracked run adds, per monitor pair, the harmonics of a_i and s_i.
TEST(SpectrumOutput, CrackedRunWritesMonitorHarmonics) {
  const fs::path out = test::scratch_dir("fdem_spectral_cracked");
  const test::Result r = test::fdem(std::string("run ") + FDEM_TEST_DATA + "/small_cracked.toml" +
                                    " --quiet -o " + out.string() + " --set output.fields_every=0");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto s = nlohmann::json::parse(read(out / "summary.json"));
  const int n = s["analysis"]["harmonics"].get<int>();
  EXPECT_GT(s["analysis"]["monitor_samples"].get<int>(), 2);
  const auto& crack = s["cracks"]["mid"];
  for (const char* key : {"aperture_harmonics", "slip_harmonics"}) {
    ASSERT_EQ(crack[key].size(), 5u) << key;  // monitors.crack_pairs
    for (const auto& pair : crack[key]) EXPECT_EQ(pair.size(), std::size_t(n)) << key;
  }
  EXPECT_GT(crack["aperture_harmonics"][2][0].get<double>(), 0.0);
}

}  // namespace
}  // namespace fdem

namespace fdem {
namespace {

/// x(t) = dc + sum of a cos(2 pi f t + phase) over the (f, a) lines,
/// sampled N times every dt.
std::vector<double> lines_signal(double dc, const std::vector<std::pair<double, double>>& lines,
                                 std::size_t n, double dt) {
  std::vector<double> x(n, dc);
  for (std::size_t k = 0; k < n; ++k)
    for (const auto& [f, a] : lines) x[k] += a * std::cos(2 * std::numbers::pi * f * double(k) * dt + 0.3);
  return x;
}

// The measures against a signal of known lines, all on bins (N dt = 10 ms:
// bins of 100 Hz; the lines 7 kHz apart, so the Hann window's neighbours
// do not overlap them): beta' = A2 / A1^2, the DC, the subharmonic at f/2,
// the sidebands at f -+ k f_m and M = (A(f - f_m) + A(f + f_m)) / A1, each
// to 1e-6 relative (the FFT's round-off is 1e-13), for both tapers.
TEST(NonlinearityMeasures, MatchASignalOfKnownLines) {
  const double f = 100e3, fm = 7e3, dt = 1e-7;
  const std::vector<std::pair<double, double>> lines = {
      {f, 2.0},       {2 * f, 0.08},  {0.5 * f, 0.01}, {f - fm, 0.05}, {f + fm, 0.03},
      {f - 2 * fm, 0.004}, {f + 2 * fm, 0.002}, {f + 3 * fm, 0.001}};
  const std::vector<double> x = lines_signal(-0.25, lines, 100000, dt);
  for (const Taper taper : {Taper::rectangular, Taper::hann}) {
    const AmplitudeSpectrum s(x, dt, taper);
    const std::vector<double> h = s.harmonics(f, 3);
    const NonlinearityMeasures m = nonlinearity_measures(s, f, h, fm);
    EXPECT_NEAR(m.beta_prime, 0.08 / (2.0 * 2.0), 1e-6 * 0.02);
    EXPECT_NEAR(m.dc, -0.25, 1e-6 * 0.25);
    EXPECT_NEAR(m.subharmonic, 0.01, 1e-6 * 0.01);
    EXPECT_NEAR(m.subharmonic_ratio, 0.005, 1e-6 * 0.005);
    ASSERT_EQ(m.sidebands_lower.size(), 3u);
    EXPECT_NEAR(m.sidebands_lower[0], 0.05, 1e-6 * 0.05);
    EXPECT_NEAR(m.sidebands_upper[0], 0.03, 1e-6 * 0.03);
    EXPECT_NEAR(m.sidebands_lower[1], 0.004, 1e-6 * 0.004);
    EXPECT_NEAR(m.sidebands_upper[1], 0.002, 1e-6 * 0.002);
    EXPECT_NEAR(m.sidebands_lower[2], 0.0, 1e-9);
    EXPECT_NEAR(m.sidebands_upper[2], 0.001, 1e-6 * 0.001);
    ASSERT_TRUE(m.modulation_index.has_value());
    EXPECT_NEAR(*m.modulation_index, (0.05 + 0.03) / 2.0, 1e-6 * 0.04);
  }
}

// Without a modulation frequency there are no sidebands; a sideband past
// the Nyquist frequency is NaN (null in summary.json), and so is beta'
// without A_1.
TEST(NonlinearityMeasures, AbsentOrOutOfRangeAreEmptyOrNaN) {
  const double dt = 1e-6;  // Nyquist 500 kHz
  const std::vector<double> x = lines_signal(0.0, {{100e3, 1.0}}, 1000, dt);
  const AmplitudeSpectrum s(x, dt, Taper::rectangular);
  const std::vector<double> h = s.harmonics(100e3, 2);
  EXPECT_TRUE(nonlinearity_measures(s, 100e3, h, std::nullopt).sidebands_upper.empty());
  const NonlinearityMeasures m = nonlinearity_measures(s, 100e3, h, 150e3);
  EXPECT_TRUE(std::isnan(m.sidebands_upper[2]));  // 550 kHz
  EXPECT_TRUE(std::isnan(m.sidebands_lower[0]));  // -50 kHz
  const std::vector<double> zero(1000, 0.0);
  const AmplitudeSpectrum z(zero, dt, Taper::rectangular);
  EXPECT_TRUE(std::isnan(nonlinearity_measures(z, 100e3, z.harmonics(100e3, 2), {}).beta_prime));
}

// beta from velocity amplitudes: a displacement field with the second
// harmonic of the 1D second-order solution, U_2 = beta k^2 x U_1^2 / 8
// (Jhang 2009), seen as velocities V_n = 2 pi n f U_n, gives back beta to
// round-off (1e-12). The acoustic values of a 2 km/s solid: k = 310 /m,
// x = 30 mm, U_1 = 1 nm, beta = 5.
TEST(NonlinearityMeasures, AcousticBetaInvertsTheSecondOrderSolution) {
  const double beta = 5.0, k = 310.0, x = 30e-3, u1 = 1e-9, f = 100e3;
  const double omega = 2 * std::numbers::pi * f;
  const double u2 = beta * k * k * x * u1 * u1 / 8.0;
  EXPECT_NEAR(acoustic_beta(omega * u1, 2 * omega * u2, f, k, x), beta, 1e-12 * beta);
  EXPECT_TRUE(std::isnan(acoustic_beta(0.0, 1.0, f, k, x)));
  EXPECT_TRUE(std::isnan(acoustic_beta(1.0, 1.0, f, k, 0.0)));
}

}  // namespace
}  // namespace fdem
