// fdem report: the figures and index.html of a run folder and of a sweep
// folder, drawn by Debian's /usr/bin/python3 with matplotlib.
#include <gtest/gtest.h>

#include <algorithm>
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
  for (const char* figure : {"geometry.png", "traces.png", "spectrum.png", "crack_crack.png",
                             "crack_crack_forces.png", "crack_crack_harmonics.png", "fields.png"}) {
    EXPECT_GT(fs::file_size(out / "figures" / figure), 10000u) << figure;
    EXPECT_NE(index.find(std::string("figures/") + figure), std::string::npos) << figure;
  }
  EXPECT_NE(index.find("sensors.s.vy.window_peak [m/s]"), std::string::npos);
  EXPECT_NE(index.find("Fig. 3."), std::string::npos);  // the geometry beside the paper's caption
  for (const char* python : {">True<", ">False<", ">None<"})
    EXPECT_EQ(index.find(python), std::string::npos) << python;
}

// Without spectrum.csv the script computes the spectrum from sensors.csv.
TEST(Report, SpectrumWithoutSpectrumCsv) {
  if (!have_matplotlib()) GTEST_SKIP() << "/usr/bin/python3 lacks numpy or matplotlib";
  const fs::path out = scratch("nospectrum");
  Result r = fdem("run " + kSmall + " --quiet -o " + out.string() + " --set time.duration=2e-5");
  ASSERT_EQ(r.status, 0) << r.err;
  fs::remove(out / "spectrum.csv");
  r = fdem("report --jobs 1 " + out.string());  // in one process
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
  // A point's page: titled with its swept value, linked up to the sweep and across.
  const std::string point = read(out / "p001_strain=1e-05" / "index.html");
  EXPECT_NE(point.find("\u03b5 = 1e-05"), std::string::npos);
  EXPECT_NE(point.find("href='../index.html'"), std::string::npos);
  EXPECT_NE(point.find("href='../p000_strain=1e-06/index.html'"), std::string::npos);

  r = fdem("report " + (dir / "all").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string top = read(dir / "all" / "index.html");
  EXPECT_NE(top.find("out/index.html"), std::string::npos);
  EXPECT_NE(top.find("out/figures/fields.png"), std::string::npos);
}

/// A run of the cracked plate in a scratch folder: every file a report reads.
fs::path cracked_run(const std::string& name) {
  const fs::path out = scratch(name);
  const Result r = fdem("run " + kSmall + " --quiet -o " + out.string() + kCracked);
  EXPECT_EQ(r.status, 0) << r.err;
  return out;
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

/// `text` in place of field `column` (from 1) of line `line` (from 1) of a CSV file.
void replace_cell(const fs::path& p, int line, int column, const std::string& text) {
  std::istringstream in(read(p));
  std::string out, row;
  for (int n = 1; std::getline(in, row); ++n) {
    if (n == line) {
      std::size_t begin = 0;
      for (int c = 1; c < column; ++c) begin = row.find(',', begin) + 1;
      row.replace(begin, row.find(',', begin) - begin, text);
    }
    out += row + "\n";
  }
  write(p, out);
}

/// fdem report on `out` exits 2 with one line that names `where` (a file
/// of out, then :LINE: where the file has lines), not a Python traceback.
void expect_bad_file(const fs::path& out, const std::string& where) {
  const Result r = fdem("report " + out.string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find((out / where).string()), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(Report, RandomBytesInSensorsCsvExitTwo) {
  if (!have_matplotlib()) GTEST_SKIP() << "/usr/bin/python3 lacks numpy or matplotlib";
  const fs::path out = cracked_run("random_bytes");
  std::string bytes;
  for (int i = 0; i < 3000; ++i) bytes += char(0x80 + (i * 37) % 128);  // never UTF-8
  write(out / "sensors.csv", bytes);
  expect_bad_file(out, "sensors.csv:1:1:");
}

// fdem writes whole rows only: a last row without its newline was cut short,
// even when what is left of it still parses.
TEST(Report, RowCutShortExitsTwoNamingTheLine) {
  if (!have_matplotlib()) GTEST_SKIP() << "/usr/bin/python3 lacks numpy or matplotlib";
  const fs::path out = cracked_run("cut_row");
  const std::string text = read(out / "sensors.csv");
  write(out / "sensors.csv", text.substr(0, text.size() - 3));
  const auto lines = std::count(text.begin(), text.end(), '\n');
  expect_bad_file(out, "sensors.csv:" + std::to_string(lines) + ":");
}

TEST(Report, TextInACellExitsTwoNamingTheLine) {
  if (!have_matplotlib()) GTEST_SKIP() << "/usr/bin/python3 lacks numpy or matplotlib";
  const fs::path out = cracked_run("abc_cell");
  replace_cell(out / "crack_crack.csv", 5, 3, "abc");
  expect_bad_file(out, "crack_crack.csv:5: column 3 (a02): 'abc' is not a number");
}

// nan is what a diverging quantity reads as and is drawn; inf is refused.
TEST(Report, InfiniteCellExitsTwoNanIsDrawn) {
  if (!have_matplotlib()) GTEST_SKIP() << "/usr/bin/python3 lacks numpy or matplotlib";
  const fs::path out = cracked_run("inf_cell");
  replace_cell(out / "sensors.csv", 7, 5, "nan");
  const Result r = fdem("report " + out.string());
  EXPECT_EQ(r.status, 0) << r.err;
  replace_cell(out / "sensors.csv", 8, 5, "inf");
  expect_bad_file(out, "sensors.csv:8: column 5 (s.vy): inf is not finite");
}

TEST(Report, MissingColumnExitsTwo) {
  if (!have_matplotlib()) GTEST_SKIP() << "/usr/bin/python3 lacks numpy or matplotlib";
  const fs::path out = cracked_run("missing_column");
  replace_cell(out / "crack_crack.csv", 1, 32, "FX");
  expect_bad_file(out, "crack_crack.csv:1: column 32 is 'FX', expected 'FN'");
}

TEST(Report, EmptyCrackCsvExitsTwo) {
  if (!have_matplotlib()) GTEST_SKIP() << "/usr/bin/python3 lacks numpy or matplotlib";
  const fs::path out = cracked_run("empty_crack");
  write(out / "crack_crack.csv", "");
  expect_bad_file(out, "crack_crack.csv: the file is empty");
}

TEST(Report, CsvThatIsAFolderExitsTwo) {
  if (!have_matplotlib()) GTEST_SKIP() << "/usr/bin/python3 lacks numpy or matplotlib";
  const fs::path out = cracked_run("csv_folder");
  fs::remove(out / "sensors.csv");
  fs::create_directory(out / "sensors.csv");
  expect_bad_file(out, "sensors.csv: ");
}

TEST(Report, TruncatedSummaryJsonExitsTwoNamingTheLine) {
  if (!have_matplotlib()) GTEST_SKIP() << "/usr/bin/python3 lacks numpy or matplotlib";
  const fs::path out = cracked_run("cut_summary");
  const std::string text = read(out / "summary.json");
  const std::string half = text.substr(0, text.size() / 2);
  write(out / "summary.json", half);
  const auto lines = std::count(half.begin(), half.end(), '\n');
  expect_bad_file(out, "summary.json:" + std::to_string(lines + 1) + ":");
}

// A row short of a field, and a point that would lead the report out of
// the sweep's folder.
TEST(Report, MalformedSweepCsvExitsTwoNamingTheLine) {
  if (!have_matplotlib()) GTEST_SKIP() << "/usr/bin/python3 lacks numpy or matplotlib";
  const fs::path out = scratch("bad_sweep");
  fs::create_directories(out);
  const std::string header = "point,excitation.0.strain,status,exit\n";
  write(out / "sweep.csv", header + "p000,1e-06,complete,0\np001,1e-05,complete\n");
  expect_bad_file(out, "sweep.csv:3: 3 fields, the header has 4");
  write(out / "sweep.csv", header + "../..,1e-06,complete,0\n");
  expect_bad_file(out, "sweep.csv:2: point '../..' is not a folder name");
}

// Without an optional file the report draws the rest and says, on stderr
// and in index.html, what it left out.
TEST(Report, MissingOptionalFilesAreSkippedAndSaid) {
  if (!have_matplotlib()) GTEST_SKIP() << "/usr/bin/python3 lacks numpy or matplotlib";
  const fs::path out = cracked_run("missing_crack");
  fs::remove(out / "crack_crack.csv");
  fs::remove(out / "energy.csv");  // not read
  const Result r = fdem("report " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string said = "crack_crack.csv is missing: no crack_crack*.png";
  EXPECT_NE(r.err.find(said), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("energy.csv"), std::string::npos) << r.err;
  const std::string index = read(out / "index.html");
  EXPECT_NE(index.find(said), std::string::npos);
  EXPECT_NE(index.find("figures/traces.png"), std::string::npos);
  EXPECT_FALSE(fs::exists(out / "figures" / "crack_crack.png"));
}

// A run with sensor lines gets each line's B-scan and harmonics along the
// line; without its CSV file the report says so and draws the rest.
TEST(Report, SensorLinesGetABscanAndTheirHarmonics) {
  if (!have_matplotlib()) GTEST_SKIP() << "/usr/bin/python3 lacks numpy or matplotlib";
  const fs::path out = scratch("lines");
  const std::string line =
      " --set sensor_lines.0.name=scan --set 'sensor_lines.0.from=[0.5e-3,6e-3]'"
      " --set 'sensor_lines.0.to=[3.5e-3,6e-3]' --set sensor_lines.0.points=13"
      " --set sensor_lines.0.every=10 --set sensor_lines.1.name=up"
      " --set 'sensor_lines.1.from=[2e-3,0.5e-3]' --set 'sensor_lines.1.to=[2e-3,7.5e-3]'"
      " --set sensor_lines.1.every=10 --set sensor_lines.1.component=normal";
  Result r = fdem("run " + kSmall + " --quiet -o " + out.string() + kCracked + line);
  ASSERT_EQ(r.status, 0) << r.err;
  r = fdem("report " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string index = read(out / "index.html");
  for (const char* figure : {"line_scan_bscan.png", "line_scan_harmonics.png", "line_up_bscan.png",
                             "line_up_harmonics.png"}) {
    EXPECT_GT(fs::file_size(out / "figures" / figure), 10000u) << figure;
    EXPECT_NE(index.find(std::string("figures/") + figure), std::string::npos) << figure;
  }
  fs::remove(out / "line_up.csv");
  fs::remove(out / "figures" / "line_up_bscan.png");
  r = fdem("report " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string said = "line_up.csv is missing: no line_up_*.png";
  EXPECT_NE(r.err.find(said), std::string::npos) << r.err;
  EXPECT_NE(read(out / "index.html").find(said), std::string::npos);
  EXPECT_FALSE(fs::exists(out / "figures" / "line_up_bscan.png"));
  EXPECT_TRUE(fs::exists(out / "figures" / "line_scan_bscan.png"));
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
