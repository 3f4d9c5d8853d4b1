// The snapshot schedule (probe/snapshot_schedule.hpp): snapshots asked for in
// seconds are written at the first step at or after each time, whatever the
// time step, so that runs of different dt (the automatic dt of the intact
// and the cracked plate of Fig. 5) show the same instants.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <vector>

#include "fdem/probe/snapshot_schedule.hpp"
#include "support/run_fdem.hpp"

namespace {

namespace fs = std::filesystem;

/// The steps at which `s` writes in a run of `steps` steps of dt, stepping
/// as FieldWriter does.
std::vector<std::size_t> written_steps(const fdem::SnapshotSchedule& s, std::size_t steps,
                                       double dt) {
  std::vector<std::size_t> out;
  for (std::size_t n = 0; n < steps; ++n)
    if (s.due(n, dt, out.size())) out.push_back(n);
  return out;
}

// Each requested time t_k is written at the first step n with n dt >= t_k:
// t_k - 2e-9 dt <= n dt < t_k + dt. The slack below t_k is the round-off
// allowance (time_tolerance: 1e-9 dt, and 4 ulps of t, far less here), so
// that a time on a step (0.59 ms at dt = 4 ns, step 147500) is written at
// that step, not one later; the bound above is "the first such step".
TEST(SnapshotSchedule, RequestedTimesAreHonouredWhateverTheTimeStep) {
  const std::vector<double> times = {0.0, 1.3e-6, 2.5e-6, 2.6e-6, 5.9e-6};
  for (const double dt : {4e-9, 1e-8, 1.3e-8, 6.6e-8, 9.97e-8}) {
    const auto s = fdem::SnapshotSchedule::at_times(times);
    const std::size_t steps = std::size_t(std::ceil(6e-6 / dt));
    const std::vector<std::size_t> n = written_steps(s, steps, dt);
    ASSERT_EQ(n.size(), times.size()) << "dt " << dt;
    EXPECT_EQ(s.count(steps, dt), n.size());
    for (std::size_t k = 0; k < times.size(); ++k) {
      EXPECT_GE(double(n[k]) * dt, times[k] - 2e-9 * dt) << "dt " << dt << ", t " << times[k];
      EXPECT_LT(double(n[k]) * dt, times[k] + dt) << "dt " << dt << ", t " << times[k];
    }
  }
}

// The quarter periods of Fig. 5's last cycle, fields_period = T/4 over
// fields_window = [0.59, 0.6] ms: exactly 4 snapshots (0.6 ms, the window's
// end, is not one) at 0, T/4, T/2, 3T/4, and at the paper's dt of 4 ns each
// on its step exactly, though 0.59e-3 / 4e-9 is not 147500 in floating point.
TEST(SnapshotSchedule, QuarterPeriodsOfTheLastCycle) {
  const std::array<double, 2> window = {0.59e-3, 0.6e-3};
  const auto s = fdem::SnapshotSchedule::periodic(2.5e-6, window);
  EXPECT_EQ(written_steps(s, 150000, 4e-9),
            (std::vector<std::size_t>{147500, 148125, 148750, 149375}));
  EXPECT_EQ(s.count(150000, 4e-9), 4u);
  for (const double dt : {6.62e-8, 5.07e-8}) {  // two automatic time steps
    const std::size_t steps = std::size_t(std::ceil(0.6e-3 / dt));
    const std::vector<std::size_t> n = written_steps(s, steps, dt);
    ASSERT_EQ(n.size(), 4u) << dt;
    EXPECT_EQ(s.count(steps, dt), 4u);
    for (std::size_t k = 0; k < 4; ++k) {
      const double asked = 0.59e-3 + double(k) * 2.5e-6;
      EXPECT_GE(double(n[k]) * dt, asked - 2e-9 * dt);
      EXPECT_LT(double(n[k]) * dt, asked + dt);
    }
  }
  // A requested time after the last step is not written, nor counted.
  EXPECT_EQ(s.count(148751, 4e-9), 3u);
  EXPECT_EQ(written_steps(s, 148751, 4e-9).size(), 3u);
}

// A requested time on a step, but for round-off, is written at that step:
// 0.59e-3 + 2 * 1e-6 is 0.5920000000000001e-3 in doubles, above
// 59200 * 1e-8, and without the allowance its snapshot would be one step late.
TEST(SnapshotSchedule, ATimeOnAStepWithinRoundOffIsWrittenAtThatStep) {
  const auto s = fdem::SnapshotSchedule::periodic(1e-6, {0.59e-3, 0.6e-3});
  std::vector<std::size_t> expected;
  for (std::size_t k = 0; k < 10; ++k) expected.push_back(59000 + 100 * k);
  EXPECT_EQ(written_steps(s, 60000, 1e-8), expected);
}

// A resumed run goes on from its checkpoint's count: the snapshots after it
// are those of an uninterrupted run.
TEST(SnapshotSchedule, AResumedRunWritesTheRemainingSnapshots) {
  const auto s = fdem::SnapshotSchedule::at_times({1e-6, 2e-6, 3e-6});
  const double dt = 7e-8;
  const std::vector<std::size_t> all = written_steps(s, 100, dt);
  std::vector<std::size_t> resumed = {all[0]};
  for (std::size_t n = all[0] + 1; n < 100; ++n)
    if (s.due(n, dt, resumed.size())) resumed.push_back(n);
  EXPECT_EQ(resumed, all);
}

// End to end: two runs of one case at different dt write their snapshots
// at the first step at or after each requested time, as fields.pvd and the
// VTU's TimeValue record.
TEST(SnapshotSchedule, RunsOfDifferentTimeStepsShowTheSameInstants) {
  const std::string plate = std::string(FDEM_TEST_DATA) + "/small_plate.toml";
  const std::vector<double> asked = {1.05e-6, 2.5e-6, 3.33e-6};
  for (const char* dt : {"4e-9", "1.1e-8"}) {
    const fs::path out = fdem::test::scratch_dir(std::string("fdem_schedule_") + dt);
    const auto r = fdem::test::fdem("run " + plate + " --quiet -o " + out.string() +
                                    " --set time.duration=4e-6 --set time.dt=" + dt +
                                    " --set output.fields_every=0" +
                                    " --set output.fields_times=[1.05e-6,2.5e-6,3.33e-6]");
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string pvd = fdem::test::read(out / "fields.pvd");
    const std::regex entry("timestep=\"([^\"]+)\" part=\"0\" file=\"([^\"]+)\"");
    std::vector<double> times;
    for (auto m = std::sregex_iterator(pvd.begin(), pvd.end(), entry); m != std::sregex_iterator();
         ++m) {
      times.push_back(std::stod((*m)[1]));
      EXPECT_NE(fdem::test::read(out / (*m)[2].str()).find("Name=\"TimeValue\""),
                std::string::npos);
    }
    ASSERT_EQ(times.size(), asked.size()) << pvd;
    const double step = std::stod(dt);
    for (std::size_t k = 0; k < asked.size(); ++k) {
      EXPECT_GE(times[k], asked[k] - 2e-9 * step) << dt;
      EXPECT_LT(times[k], asked[k] + step) << dt;
    }
  }
}

}  // namespace
