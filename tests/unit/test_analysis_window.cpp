// The analysis window a case gets when it sets none, and what a run says of
// its window before the first step (io/analysis_window.hpp, run_analysis).
#include <gtest/gtest.h>

#include <string>

#include "fdem/io/analysis_window.hpp"
#include "fdem/io/case.hpp"
#include "fdem/run/run_analysis.hpp"

namespace fdem {
namespace {

using Window = std::array<double, 2>;

// The rule of default_analysis_window, case by case at f = 100 kHz
// (T = 10 us): the second half rounded down to whole periods, ending at D.
TEST(DefaultAnalysisWindow, IsTheLastWholePeriodsOfTheSecondHalf) {
  const auto window = [](double d, std::optional<double> f) {
    return default_analysis_window(d, f);
  };
  // 60 periods: the last 30.
  EXPECT_NEAR(window(0.6e-3, 100e3)[0], 0.3e-3, 1e-18);
  EXPECT_EQ(window(0.6e-3, 100e3)[1], 0.6e-3);
  // 61.5 periods: half is 30.75, so the last 30 (from 0.315 ms).
  EXPECT_NEAR(window(0.615e-3, 100e3)[0], 0.315e-3, 1e-18);
  EXPECT_EQ(default_window_periods(0.615e-3, 100e3), 30);
  // 1.5 periods: no whole period in the second half, so the last one.
  EXPECT_NEAR(window(15e-6, 100e3)[0], 5e-6, 1e-18);
  // The start is written as its decimal: 3e-5 - 1e-5 is 2e-05, not the
  // binary difference 1.9999999999999998e-05 (sweep_small's window).
  EXPECT_EQ(window(30e-6, 100e3)[0], 2e-5);
  EXPECT_EQ(default_window_periods(15e-6, 100e3), 1);
  // Shorter than a period, or no fundamental: the whole run.
  EXPECT_EQ(window(6e-6, 100e3), (Window{0.0, 6e-6}));
  EXPECT_EQ(window(6e-6, std::nullopt), (Window{0.0, 6e-6}));
  EXPECT_EQ(default_window_periods(6e-6, std::nullopt), 0);
}

Case analysed_case(double duration, const std::string& taper, bool window_default) {
  Case c;
  c.time.duration = duration;
  c.sensors.push_back({"s", {0.0, 0.0}, 10});
  c.analysis.fundamental = 100e3;
  c.analysis.taper = taper;
  c.analysis.window_default = window_default;
  c.analysis.window = default_analysis_window(duration, c.analysis.fundamental);
  return c;
}

bool says(const std::vector<std::string>& notes, const std::string& text) {
  for (const auto& n : notes)
    if (n.find(text) != std::string::npos) return true;
  return false;
}

// The default window is announced with its rule; a run shorter than two
// periods is warned that its window holds the start-up.
TEST(AnalysisNotes, AnnounceTheDefaultWindowAndItsRule) {
  const auto notes = analysis_notes(analysed_case(0.6e-3, "hann", true), 1e-8);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_TRUE(says(notes, "analysis.window not set: [3e-04, 6e-04] s, the last 30 whole periods"))
      << notes[0];
  const auto short_run = analysis_notes(analysed_case(15e-6, "hann", true), 1e-8);
  EXPECT_TRUE(says(short_run, "start-up"));
  // Its one period is too few for the Hann taper: 2 f is in the main lobe.
  EXPECT_TRUE(says(short_run, "holds 1 periods of 1e+05 Hz, fewer than 3: the Hann taper")) << short_run.back();
  EXPECT_TRUE(analysis_notes(analysed_case(0.6e-3, "hann", false), 1e-8).empty());
}

// A rectangular window is warned when its samples do not span whole
// periods: at 1e-8 s x 10 the 30 periods are 3000 samples exactly (no
// warning); at 1.3e-8 s the window [0.3, 0.6) ms holds 2308 samples,
// 30.004 periods, whose Dirichlet leakage |sin(pi P)| / (pi P) is 1.3e-4
// (the warning says it).
TEST(AnalysisNotes, WarnARectangularWindowOfPartPeriods) {
  const Case c = analysed_case(0.6e-3, "rectangular", false);
  EXPECT_TRUE(analysis_notes(c, 1e-8).empty());
  const auto notes = analysis_notes(c, 1.3e-8);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_TRUE(says(notes, "holds 2308 samples, 30.0040 periods")) << notes[0];
  EXPECT_TRUE(says(notes, "leaks about 1.3e-04")) << notes[0];
  // Nothing is analysed without a sensor or a crack: nothing to warn.
  Case bare = c;
  bare.sensors.clear();
  EXPECT_TRUE(analysis_notes(bare, 1.3e-8).empty());
  // The Hann taper needs no whole periods.
  EXPECT_TRUE(analysis_notes(analysed_case(0.6e-3, "hann", false), 1.3e-8).empty());
}

}  // namespace
}  // namespace fdem
