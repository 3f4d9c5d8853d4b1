// fdem sweep: the sweep file, the points it makes, and the program's
// contract: one row per point, resume, the same numbers as single runs.
#include <gtest/gtest.h>

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <csignal>
#include <map>
#include <set>
#include <nlohmann/json.hpp>
#include <sstream>

#include "fdem/core/error.hpp"
#include "fdem/sweep/sweep_file.hpp"
#include "fdem/sweep/sweep_table.hpp"

#include "support/expect_input_error.hpp"
#include "support/run_fdem.hpp"
#include "support/spawn_fdem.hpp"

namespace {

namespace fs = std::filesystem;

using fdem::test::Result;
using fdem::test::fdem;
using fdem::test::read;

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

fs::path scratch(const std::string& name) {
  const fs::path d = fdem::test::scratch_dir("fdem_sweep_" + name);
  fs::create_directories(d);
  return d;
}

const fs::path kSmall = fs::path(FDEM_TEST_DATA) / "small_plate.toml";

/// A sweep file in `dir` on the small plate, its base given relative to it.
fs::path sweep_file(const fs::path& dir, const std::string& body) {
  const fs::path file = dir / "sweep.toml";
  write(file, "base = \"" + fs::relative(kSmall, dir).string() + "\"\n" + body);
  return file;
}

/// sweep.csv as rows of column -> cell (no cell holds a comma here).
std::vector<std::map<std::string, std::string>> read_table(const fs::path& p) {
  std::istringstream lines(read(p));
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  std::string line;
  while (std::getline(lines, line)) {
    std::vector<std::string> cells;
    std::istringstream fields(line + ",");
    for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
    if (header.empty()) {
      header = cells;
      continue;
    }
    EXPECT_EQ(cells.size(), header.size()) << line;
    rows.emplace_back();
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i)
      rows.back()[header[i]] = cells[i];
  }
  return rows;
}

std::string shortest(double value) {
  char buffer[32];
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr);
}

// ---- the sweep file -------------------------------------------------------

TEST(SweepFile, GridIsTheProductInFileOrderLastAxisFastest) {
  const fdem::Sweep s = fdem::parse_sweep(
      "base = \"case.toml\"\nset = [\"time.duration=1e-5\"]\n[grid]\n"
      "\"geometry.cracks.0.aperture\" = [0.0, 5e-8]\n"
      "\"excitation.0.strain\" = [1e-8, 1e-6, 1e-4]\n",
      "/tmp/sweeps/s.toml");
  EXPECT_EQ(s.name, "s");
  EXPECT_EQ(s.base, "/tmp/sweeps/case.toml");
  ASSERT_EQ(s.keys,
            (std::vector<std::string>{"geometry.cracks.0.aperture", "excitation.0.strain"}));
  ASSERT_EQ(s.points.size(), 6u);
  EXPECT_EQ(s.points[0].id, "p000_aperture=0.0_strain=1e-08");
  EXPECT_EQ(s.points[1].values, (std::vector<std::string>{"0.0", "1e-06"}));
  EXPECT_EQ(s.points[5].id, "p005_aperture=5e-08_strain=1e-04");
  EXPECT_EQ(fdem::point_overrides(s, s.points[5]),
            (std::vector<std::string>{"time.duration=1e-5", "geometry.cracks.0.aperture=5e-08",
                                      "excitation.0.strain=1e-04"}));
}

TEST(SweepFile, NestedTablesAreKeyPaths) {
  const fdem::Sweep s = fdem::parse_sweep(
      "base = \"c.toml\"\nname = \"n\"\n[grid.time]\ndt = [\"auto\", 1e-9]\n"
      "[grid.sensors.0]\nposition = [[1e-3, 2e-3]]\n",
      "s.toml");
  EXPECT_EQ(s.name, "n");
  ASSERT_EQ(s.keys, (std::vector<std::string>{"time.dt", "sensors.0.position"}));
  ASSERT_EQ(s.points.size(), 2u);
  EXPECT_EQ(s.points[0].values, (std::vector<std::string>{"\"auto\"", "[0.001, 0.002]"}));
  EXPECT_EQ(s.points[0].id, "p000_dt=auto_position=0.001_0.002");
  EXPECT_EQ(s.points[1].id, "p001_dt=1e-09_position=0.001_0.002");
}

TEST(SweepFile, PointsSetTheirOwnKeys) {
  const fdem::Sweep s = fdem::parse_sweep(
      "base = \"c.toml\"\n[[points]]\n\"time.duration\" = 1e-5\n"
      "[[points]]\n\"material.density\" = 2000\n\"time.duration\" = 2e-5\n[[points]]\n",
      "s.toml");
  ASSERT_EQ(s.keys, (std::vector<std::string>{"time.duration", "material.density"}));
  ASSERT_EQ(s.points.size(), 3u);
  EXPECT_EQ(s.points[0].values, (std::vector<std::string>{"1e-05", ""}));
  EXPECT_EQ(s.points[1].id, "p001_duration=2e-05_density=2000");
  EXPECT_EQ(s.points[2].id, "p002");
  EXPECT_EQ(fdem::point_overrides(s, s.points[2]), std::vector<std::string>{});
}

TEST(SweepFile, BadFilesNameTheKey) {
  const auto message = [](const std::string& text) {
    try {
      fdem::parse_sweep(text, "s.toml");
    } catch (const fdem::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string unknown = message("base = \"c.toml\"\n[gird]\n\"time.dt\" = [1e-9]\n");
  EXPECT_NE(unknown.find("gird"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("did you mean 'grid'"), std::string::npos) << unknown;
  EXPECT_NE(message("[grid]\n\"time.dt\" = [1e-9]\n").find("base"), std::string::npos);
  EXPECT_NE(message("base = \"c.toml\"\n").find("exactly one of"), std::string::npos);
  EXPECT_NE(message("base = \"c.toml\"\n[grid]\n\"time.dt\" = []\n").find("grid.time.dt"),
            std::string::npos);
  EXPECT_NE(message("base = \"c.toml\"\n[grid]\n\"time.dt\" = 1e-9\n").find("grid.time.dt"),
            std::string::npos);
  EXPECT_NE(message("base = \"c.toml\"\nset = [1]\n[grid]\na = [1]\n").find("set"),
            std::string::npos);
  EXPECT_NE(message("base = \"c.toml\"\n[grid]\n\"a.b\" = [1]\n[grid.a]\nb = [2]\n").find("twice"),
            std::string::npos);
}

// The sweep's name is a folder name (out/<name>) by the rule of a case's
// name: nothing that leaves out/, no "." or "..", nothing empty, and no more
// than a file name holds; the file's stem, its default, too.
TEST(SweepFile, NameIsASafeFolderName) {
  for (const std::string& name : std::vector<std::string>{
           "../../escape", "..", ".", "", "/tmp/abs", "x/y", ".hidden", std::string(256, 'a')}) {
    fdem::test::expect_input_error(
        [&] {
          fdem::parse_sweep("base = \"c.toml\"\nname = \"" + name + "\"\n[grid]\na = [1]\n",
                            "s.toml");
        },
        "s.toml:2:8: name: ");
  }
  fdem::test::expect_input_error(
      [] { fdem::parse_sweep("base = \"c.toml\"\n[grid]\na = [1]\n", "dir/my sweep.toml"); },
      "dir/my sweep.toml: name: \"my sweep\" must be letters");
  EXPECT_EQ(fdem::parse_sweep(
                "base = \"c.toml\"\nname = \"" + std::string(255, 'a') + "\"\n[grid]\na = [1]\n",
                "s.toml")
                .name.size(),
            255u);
}

// A point's folder is its id: one longer than a file name is refused when
// the sweep file is read, naming the longest value, and so is a grid whose
// product has more points than any sweep runs (before it is made).
TEST(SweepFile, PointFoldersFitAFileNameAndGridsStaySmall) {
  const std::string base = "base = \"c.toml\"\n";
  const std::string long_name = "\"" + std::string(246, 'n') + "\"";
  fdem::test::expect_input_error(
      [&] {
        fdem::parse_sweep(base + "[grid]\n\"sensors.0.name\" = [" + long_name + "]\n", "s.toml");
      },
      "grid.sensors.0.name: makes point p000's folder name 256 bytes long, more than 255");
  fdem::test::expect_input_error(
      [&] {
        fdem::parse_sweep(
            base + "[[points]]\n[[points]]\n\"time.dt\" = 1e-9\n\"sensors.0.name\" = " + long_name +
                "\n",
            "s.toml");
      },
      "points.1.sensors.0.name: makes point p001's folder name");
  EXPECT_EQ(
      fdem::parse_sweep(base + "[grid]\n\"sensors.0.name\" = [\"" + std::string(245, 'n') + "\"]\n",
                        "s.toml")
          .points[0]
          .id.size(),
      255u);
  std::string axes;
  for (const char* key : {"a", "b", "c", "d", "e", "f"})
    axes += std::string(key) + " = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]\n";
  fdem::test::expect_input_error([&] { fdem::parse_sweep(base + "[grid]\n" + axes, "s.toml"); },
                                 "grid: more than 100000 points");
}

// ---- the table --------------------------------------------------------------

// Points not yet run are pending rows; a column that only a later point has
// goes where its summary puts it; TOML strings are quoted for CSV.
TEST(SweepTable, PendingRowsMergedColumnsAndQuoting) {
  const fdem::Sweep s =
      fdem::parse_sweep("base = \"c.toml\"\n[grid]\n\"time.dt\" = [\"auto\", 1e-9]\n", "s.toml");
  fdem::SweepTable table(s);
  EXPECT_EQ(table.csv(),
            "point,time.dt,status,exit\n"
            "p000_dt=auto,\"\"\"auto\"\"\",pending,\n"
            "p001_dt=1e-09,1e-09,pending,\n");
  table.record(0, 3, nlohmann::ordered_json::parse(R"({"performance": {"wall_s": 0.5}})"));
  table.record(1, 0, nlohmann::ordered_json::parse(R"({
      "sensors": {"s": {"vy": {"harmonics": [0.25, 0.1]}}, "t": {"vy": {"peak": 9}}},
      "cracks": {"k": {"contact": "partial", "FN_max": 2.0, "FT_max": 0.5,
                       "contact_fraction": [1, 0]}},
      "performance": {"wall_s": 0.25}})"));
  EXPECT_EQ(table.csv(),
            "point,time.dt,status,exit,s.vy.A1,s.vy.A2,s.vy.A2/A1,k.contact,k.FN_max,k.FT_max,wall_s\n"
            "p000_dt=auto,\"\"\"auto\"\"\",failed,3,,,,,,,0.5\n"
            "p001_dt=1e-09,1e-09,complete,0,0.25,0.1,0.4,partial,2,0.5,0.25\n");
}

// ---- the program -----------------------------------------------------------

// The sweep's rows are the single runs: each point's sensors.csv is the one
// `fdem run --set` writes, and the table's numbers are its summary's, bit for
// bit. Run again, the sweep skips both points and rebuilds the same table;
// a point whose resolved case changed runs again.
TEST(Sweep, TableMatchesSingleRunsAndResumeSkipsFinishedPoints) {
  const fs::path dir = scratch("grid");
  const fs::path file = sweep_file(dir,
                                   "set = [\"time.duration=1e-5\"]\n"
                                   "[grid]\n\"excitation.0.strain\" = [1e-6, 2e-6]\n");
  const fs::path out = dir / "out";
  const Result first = fdem("sweep " + file.string() + " -o " + out.string());
  ASSERT_EQ(first.status, 0) << first.err;
  const std::string table = read(out / "sweep.csv");
  EXPECT_EQ(table.rfind("point,excitation.0.strain,status,exit,", 0), 0u) << table;
  const auto rows = read_table(out / "sweep.csv");
  ASSERT_EQ(rows.size(), 2u);

  const char* strains[] = {"1e-06", "2e-06"};
  std::size_t compared = 0;
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& row = rows[i];
    EXPECT_EQ(row.at("point"), std::string("p00") + char('0' + i) + "_strain=" + strains[i]);
    EXPECT_EQ(row.at("excitation.0.strain"), strains[i]);
    EXPECT_EQ(row.at("status"), "complete");
    EXPECT_EQ(row.at("exit"), "0");
    const fs::path single = dir / ("single" + std::to_string(i));
    const Result r = fdem("run " + kSmall.string() + " --quiet -o " + single.string() +
                          " --set time.duration=1e-5 --set excitation.0.strain=" + strains[i]);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(read(out / row.at("point") / "sensors.csv"), read(single / "sensors.csv"));
    const auto vy = nlohmann::json::parse(read(single / "summary.json"))["sensors"]["s"]["vy"];
    for (const auto& [column, cell] : row) {
      if (column == "s.vy.peak" || column == "s.vy.window_peak") {
        EXPECT_EQ(cell, shortest(vy[column.substr(5)].get<double>())) << column;
        ++compared;
      } else if (column.rfind("s.vy.A", 0) == 0 && column.find('/') == std::string::npos) {
        const std::size_t k = std::stoul(column.substr(6));
        EXPECT_EQ(cell, shortest(vy["harmonics"][k - 1].get<double>())) << column;
        ++compared;
      }
    }
  }
  EXPECT_GE(compared, 2u) << "the table holds no peak or harmonic column:\n" << table;

  const auto mtime = [&](std::size_t i) {
    return fs::last_write_time(out / rows[i].at("point") / "summary.json");
  };
  const auto before0 = mtime(0), before1 = mtime(1);
  const Result again = fdem("sweep " + file.string() + " -o " + out.string());
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.err.find("[1/2] p000_strain=1e-06: complete, skipped"), std::string::npos)
      << again.err;
  EXPECT_NE(again.err.find("[2/2] p001_strain=2e-06: complete, skipped"), std::string::npos)
      << again.err;
  EXPECT_EQ(mtime(0), before0);
  EXPECT_EQ(mtime(1), before1);
  EXPECT_EQ(read(out / "sweep.csv"), table);

  sweep_file(dir,
             "set = [\"time.duration=1e-5\"]\n"
             "[grid]\n\"excitation.0.strain\" = [1e-6, 3e-6]\n");
  const Result changed = fdem("sweep " + file.string() + " -o " + out.string());
  ASSERT_EQ(changed.status, 0) << changed.err;
  EXPECT_NE(changed.err.find("p000_strain=1e-06: complete, skipped"), std::string::npos);
  EXPECT_NE(changed.err.find("p001_strain=3e-06: running"), std::string::npos) << changed.err;
  EXPECT_EQ(mtime(0), before0);
}

// A run that goes unstable is a failed row with its exit status; the other
// points still run, and the sweep exits 3 (SPEC 3.1).
TEST(Sweep, UnstablePointFailsItsRowAndTheSweepExitsThree) {
  const fs::path dir = scratch("unstable");
  const fs::path file = sweep_file(
      dir,
      "set = [\"time.allow_unstable=true\", \"time.duration=1e-3\", \"sensors.0.every=1\"]\n"
      "[[points]]\n\"time.dt\" = 1e-6\n[[points]]\n\"time.duration\" = 1e-5\n");
  const Result r = fdem("sweep " + file.string() + " -o " + (dir / "out").string());
  EXPECT_EQ(r.status, 3) << r.err;
  const auto rows = read_table(dir / "out" / "sweep.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].at("point"), "p000_dt=1e-06");
  EXPECT_EQ(rows[0].at("time.duration"), "");
  EXPECT_EQ(rows[0].at("status"), "failed");
  EXPECT_EQ(rows[0].at("exit"), "3");
  EXPECT_EQ(rows[1].at("status"), "complete");
}

// A bad key, in the sweep file or among the swept case keys, exits 2 naming
// it before any point runs.
TEST(Sweep, BadKeysExitTwoNamingThem) {
  const fs::path dir = scratch("bad");
  const fs::path out = dir / "out";
  sweep_file(dir, "[gird]\n\"excitation.0.strain\" = [1e-6]\n");
  Result r = fdem("sweep " + (dir / "sweep.toml").string() + " -o " + out.string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("gird"), std::string::npos) << r.err;

  sweep_file(dir,
             "[grid]\n\"excitation.0.strain\" = [1e-6]\n\"geometry.craks.0.aperture\" = [0.0]\n");
  r = fdem("sweep " + (dir / "sweep.toml").string() + " -o " + out.string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("geometry.craks"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("sweep.toml"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "sweep.csv"));

  EXPECT_EQ(fdem("sweep /nonexistent/sweep.toml").status, 2);
}

// A sweep named to escape its output folder exits 2 and writes nothing
// (before, "../escape" made the folder escape/ beside out/ and ran the
// points in it).
TEST(Sweep, AnEscapingNameExitsTwoAndWritesNothing) {
  const fs::path dir = scratch("escape");
  sweep_file(dir, "name = \"../escape\"\n[grid]\n\"time.duration\" = [1e-6]\n");
  const std::string cmd =
      "cd " + (dir / "run").string() + " && " + FDEM_EXE + " sweep ../sweep.toml";
  fs::create_directories(dir / "run");
  const int w = std::system((cmd + " 2>" + (dir / "err.txt").string()).c_str());
  ASSERT_TRUE(WIFEXITED(w));
  EXPECT_EQ(WEXITSTATUS(w), 2) << read(dir / "err.txt");
  EXPECT_NE(read(dir / "err.txt").find("../sweep.toml:2:8: name: \"../escape\" must be"),
            std::string::npos)
      << read(dir / "err.txt");
  EXPECT_TRUE(fs::is_empty(dir / "run"));  // no out/, no escape/
}

// A sweep stopped by SIGTERM exits 130 with its point pending; run again it
// resumes that point, and killed by SIGKILL in the next one it leaves that
// point's checkpoint; run a third time, it skips the finished point and
// resumes the checkpointed one: every point once in sweep.csv, and every
// row of every point's CSV once.
TEST(Sweep, InterruptedOrKilledSweepsResumeEveryPointOnce) {
  const fs::path dir = scratch("killed");
  const fs::path out = dir / "out";
  const fs::path file = dir / "sweep.toml";
  const fs::path cracked = fs::path(FDEM_TEST_DATA) / "small_cracked.toml";
  write(file, "base = \"" + cracked.string() +
                  "\"\nset = [\"time.duration=8e-4\", \"output.fields_every=0\", "
                  "\"output.checkpoint_every=0.02\"]\n"
                  "[grid]\n\"excitation.0.strain\" = [1e-5, 2e-5]\n");
  const std::string args = "sweep " + file.string() + " -o " + out.string();
  const std::string p0 = "p000_strain=1e-05", p1 = "p001_strain=2e-05";
  {
    fdem::test::Spawned sweep(args);
    ASSERT_TRUE(sweep.wait_for_file(out / p0 / "checkpoint.bin"));
    sweep.signal(SIGTERM);
    EXPECT_EQ(sweep.wait(), 130);
    const auto rows = read_table(out / "sweep.csv");
    ASSERT_EQ(rows.size(), 2u);
    for (const auto& row : rows) EXPECT_EQ(row.at("status"), "pending");
  }
  {
    fdem::test::Spawned sweep(args);
    ASSERT_TRUE(sweep.wait_for_file(out / p1 / "checkpoint.bin"));
    sweep.signal(SIGKILL);
    EXPECT_EQ(sweep.wait(), 128 + SIGKILL);
  }
  const Result r = fdem(args);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find(p0 + ": complete, skipped"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(p1 + ": resuming from its checkpoint"), std::string::npos) << r.err;
  const auto rows = read_table(out / "sweep.csv");
  ASSERT_EQ(rows.size(), 2u);
  std::set<std::string> points;
  for (const auto& row : rows) {
    EXPECT_EQ(row.at("status"), "complete") << row.at("point");
    points.insert(row.at("point"));
    // sensors.csv: a row every 10 steps, times strictly increasing.
    const auto s = nlohmann::json::parse(read(out / row.at("point") / "summary.json"));
    std::istringstream lines(read(out / row.at("point") / "sensors.csv"));
    std::string line;
    std::getline(lines, line);
    std::size_t count = 0;
    double last = -1;
    while (std::getline(lines, line)) {
      const double t = std::stod(line.substr(0, line.find(',')));
      ASSERT_GT(t, last) << row.at("point") << ": " << line;
      last = t;
      ++count;
    }
    EXPECT_EQ(count, (s["time"]["steps"].get<std::size_t>() + 9) / 10) << row.at("point");
  }
  EXPECT_EQ(points.size(), 2u);
}

TEST(Sweep, ExampleRuns) {
  const fs::path example = fs::path(FDEM_TEST_DATA) / "../../cases/examples/sweep_small.toml";
  const fs::path out = scratch("example");
  const Result r = fdem("sweep " + example.string() + " -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = read_table(out / "sweep.csv");
  ASSERT_EQ(rows.size(), 4u);
  for (const auto& row : rows) EXPECT_EQ(row.at("status"), "complete") << row.at("point");
  EXPECT_GT(std::stod(rows[3].at("crack.FN_max")), 0.0) << "the example's crack closes";
}

}  // namespace
