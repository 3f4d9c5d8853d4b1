// fdem report: the figures and index.html of a run folder and of a sweep
// folder, drawn by Debian's /usr/bin/python3 with matplotlib.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fdem/report/report.hpp"

#include "support/run_fdem.hpp"

namespace {

namespace fs = std::filesystem;

using fdem::test::Result;
using fdem::test::fdem;
using fdem::test::read;

fs::path scratch(const std::string& name) { return fdem::test::scratch_dir("fdem_report_" + name); }

/// The Makefile installs python3-numpy and python3-matplotlib; elsewhere
/// the figure tests are skipped.
bool have_matplotlib() {
  const std::string cmd =
      std::string(fdem::report_python) + " -c 'import numpy, matplotlib' >/dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}

const std::string kSmall = std::string(FDEM_TEST_DATA) + "/small_plate.toml";

/// The small plate with a crack that closes under the drive, with field
/// snapshots: every kind of figure has its data.
const std::string kCracked =
    " --set geometry.mesh_size=0.4e-3 --set geometry.cracks.0.center=[2e-3,3e-3]"
    " --set geometry.cracks.0.length=2e-3 --set geometry.cracks.0.tip_taper=0.4e-3"
    " --set excitation.0.strain=1e-4 --set time.duration=2e-5 --set output.fields_every=200";

TEST(Report, RunFolderGetsEveryFigureAndAnIndex) {
  if (!have_matplotlib()) GTEST_SKIP() << "/usr/bin/python3 lacks numpy or matplotlib";
  const fs::path out = scratch("run");
  Result r = fdem("run " + kSmall + " --quiet -o " + out.string() + kCracked);
  ASSERT_EQ(r.status, 0) << r.err;
  r = fdem("report " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string index = read(out / "index.html");
  for (const char* figure : {"traces.png", "spectrum.png", "crack_crack.png",
                             "crack_crack_forces.png", "crack_crack_harmonics.png", "fields.png"}) {
    EXPECT_GT(fs::file_size(out / "figures" / figure), 10000u) << figure;
    EXPECT_NE(index.find(std::string("figures/") + figure), std::string::npos) << figure;
  }
  EXPECT_NE(index.find("sensors.s.vy.window_peak"), std::string::npos);
}

// Without spectrum.csv the script computes the spectrum from sensors.csv.
TEST(Report, SpectrumWithoutSpectrumCsv) {
  if (!have_matplotlib()) GTEST_SKIP() << "/usr/bin/python3 lacks numpy or matplotlib";
  const fs::path out = scratch("nospectrum");
  Result r = fdem("run " + kSmall + " --quiet -o " + out.string() + " --set time.duration=2e-5");
  ASSERT_EQ(r.status, 0) << r.err;
  fs::remove(out / "spectrum.csv");
  r = fdem("report " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_GT(fs::file_size(out / "figures" / "spectrum.png"), 10000u);
  EXPECT_FALSE(fs::exists(out / "figures" / "fields.png"));
}

// A sweep gets all spectra, the table and (two points with snapshots) the
// Fig. 5 rows; a folder of sweeps (what make run writes) gets a page
// linking each.
TEST(Report, SweepFolderGetsAllSpectraAndTheTable) {
  if (!have_matplotlib()) GTEST_SKIP() << "/usr/bin/python3 lacks numpy or matplotlib";
  const fs::path dir = scratch("sweep");
  fs::create_directories(dir);
  std::ofstream(dir / "sweep.toml")
      << "base = \"" << fs::absolute(kSmall).string() << "\"\n"
      << "set = [\"time.duration=2e-5\", \"output.fields_every=1000\"]\n"
      << "[grid]\n\"excitation.0.strain\" = [1e-6, 1e-5]\n";
  const fs::path out = dir / "all" / "out";
  Result r = fdem("sweep " + (dir / "sweep.toml").string() + " -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  r = fdem("report " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_GT(fs::file_size(out / "figures" / "spectra.png"), 10000u);
  EXPECT_GT(fs::file_size(out / "figures" / "fields.png"), 10000u);
  const std::string index = read(out / "index.html");
  EXPECT_NE(index.find("figures/spectra.png"), std::string::npos);
  EXPECT_NE(index.find("figures/fields.png"), std::string::npos);
  EXPECT_NE(index.find("p001_strain=1e-05/index.html"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "p001_strain=1e-05" / "figures" / "spectrum.png"));

  r = fdem("report " + (dir / "all").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string top = read(dir / "all" / "index.html");
  EXPECT_NE(top.find("out/index.html"), std::string::npos);
  EXPECT_NE(top.find("out/figures/fields.png"), std::string::npos);
}

TEST(Report, NotAnOutputFolderExitsTwo) {
  const fs::path empty = scratch("empty");
  fs::create_directories(empty);
  Result r = fdem("report " + empty.string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(empty.string()), std::string::npos) << r.err;
  r = fdem("report /nonexistent/out");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("/nonexistent/out"), std::string::npos) << r.err;
}

}  // namespace
