// Resource guards (issue 6): a mesh or an output too large stops the run
// before it starts, saying how large and which key raises the limit; the
// peak memory is reported.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "fdem/core/error.hpp"
#include "fdem/model/mesh_builder.hpp"
#include "fdem/probe/crack_monitor.hpp"
#include "fdem/probe/snapshot_schedule.hpp"
#include "fdem/run/resource_limits.hpp"

#include "support/expect_input_error.hpp"
#include "support/run_fdem.hpp"
#include "fdem/model/case_input.hpp"
#include "support/simulation.hpp"

namespace {

namespace fs = std::filesystem;
using fdem::test::fdem;
using fdem::test::read;

const std::string kCracked = (fs::path(FDEM_TEST_DATA) / "small_cracked.toml").string();

TEST(ResourceLimits, ATooFineMeshIsRefusedBeforeMeshing) {
  // 1 m x 1 m at 0.1 mm: about 2.3e8 triangles, which Gmsh would take
  // minutes and gigabytes to make; the refusal must come at once.
  const fs::path dir = fdem::test::scratch_dir("fdem_limits_mesh");
  const auto r = fdem("run " + kCracked + " -o " + dir.string() +
                      " --set geometry.width=1 --set geometry.height=1 "
                      "--set geometry.mesh_size=1e-4 --set geometry.cracks.0.center=[0.5,0.5]");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("about 2.309e+08 elements"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("limits.max_elements = 5000000"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "sensors.csv"));
}

TEST(ResourceLimits, TheElementLimitCountsTheBuiltMesh) {
  fdem::Case c = fdem::read_case(kCracked, {}, nullptr);
  const fdem::Mesh mesh = fdem::build_mesh(c);
  c.limits.max_elements = int(mesh.element_count());
  EXPECT_NO_THROW(fdem::check_planned_mesh(c));
  EXPECT_NO_THROW(fdem::check_mesh_size(c, mesh));
  c.limits.max_elements = int(mesh.element_count()) - 1;
  try {
    fdem::check_mesh_size(c, mesh);
    FAIL() << "a mesh one element above the limit";
  } catch (const fdem::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the mesh has " + std::to_string(mesh.element_count()) +
                                         " elements, above limits.max_elements"),
              std::string::npos)
        << e.what();
  }
}

TEST(ResourceLimits, TheOutputEstimateErrsHighByLessThanHalf) {
  const fs::path dir = fdem::test::scratch_dir("fdem_limits_estimate");
  // Snapshots every 50 steps inside [1, 4] us: steps 100 to 300 of dt = 12 ns.
  const std::vector<std::string> set = {"output.fields_every=50",
                                        "output.fields_window=[1e-6,4e-6]"};
  std::string sets;
  for (const auto& s : set) sets += " --set " + s;
  ASSERT_EQ(fdem("run " + kCracked + " -o " + dir.string() + " --quiet" + sets).status, 0);
  const fdem::Case c = fdem::read_case(kCracked, set, nullptr);
  const fdem::Simulation sim = fdem::test::simulation(c, fdem::build_mesh(c));
  const fdem::OutputEstimate e = fdem::estimate_output(c, sim);
  double vtu = 0, csv = 0;
  std::size_t snapshots = 0;
  for (const auto& f : fs::directory_iterator(dir / "fields")) {
    vtu += double(fs::file_size(f));
    ++snapshots;
  }
  for (const char* f : {"sensors.csv", "energy.csv", "crack_mid.csv"})
    csv += double(fs::file_size(dir / f));
  // A CSV number is counted at 24 bytes; zeros and short numbers are
  // shorter, so the estimate errs high, as a guard should, but by less than
  // half (measured: +11% for the CSV). A VTU snapshot is binary, its size
  // set by the node and element counts; 4 kB allowed for its XML make it
  // err high by 4% on this small mesh.
  EXPECT_EQ(snapshots, 5u);
  EXPECT_EQ(e.snapshots, snapshots);
  EXPECT_GT(e.snapshot * double(e.snapshots) / vtu, 0.95);
  EXPECT_LT(e.snapshot * double(e.snapshots) / vtu, 1.5);
  EXPECT_GT(e.csv() / csv, 0.95);
  EXPECT_LT(e.csv() / csv, 1.5);
}

TEST(ResourceLimits, TooMuchOutputIsRefusedBeforeTheRunNamingTheKeys) {
  const fs::path dir = fdem::test::scratch_dir("fdem_limits_output");
  const auto r = fdem("run " + kCracked + " -o " + dir.string() +
                      " --set output.fields_every=1 --set limits.max_output_bytes=1e6");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("500 snapshots of about"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("limits.max_output_bytes = 1e+06"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("output.fields_every"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "sensors.csv"));
  EXPECT_FALSE(fs::exists(dir / "fields"));
}

TEST(ResourceLimits, BadLimitsNameTheirKey) {
  const auto read_with = [](const std::string& set) {
    return [set] { fdem::read_case(kCracked, {set}, nullptr); };
  };
  using fdem::test::expect_input_error;
  expect_input_error(read_with("limits.max_elements=0"), "limits.max_elements: must be >= 1");
  expect_input_error(read_with("limits.max_output_bytes=-1"),
                     "limits.max_output_bytes: must be > 0");
  expect_input_error(read_with("output.checkpoint_every=-1"),
                     "output.checkpoint_every: must be >= 0");
  expect_input_error(read_with("limits.max_element=1"),
                     "unknown key 'limits.max_element' (did you mean 'limits.max_elements'?)");
}

// Counts that size the output are refused before anything is allocated,
// naming their key: 2^31 - 1 monitor pairs (2 * crack_pairs overflowed
// an int and the estimate passed; the run then grew for a minute and died
// of bad_alloc), a billion harmonics of a fundamental below the window's
// resolution (each one in summary.json), and a snapshot every step of a
// run of 5e13 steps, which the estimate once counted one step at a time.
TEST(ResourceLimits, CountsThatSizeTheOutputAreRefusedAtOnceNamingTheirKey) {
  const fs::path dir = fdem::test::scratch_dir("fdem_limits_counts");
  const auto run = [&](const std::string& sets) {
    return fdem("run " + kCracked + " -o " + dir.string() + " --quiet" + sets);
  };
  auto r = run(" --set monitors.crack_pairs=2147483647");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("crack_*.csv: 5.15e+03 GB"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("monitors.crack_pairs = 2147483647"), std::string::npos) << r.err;
  r = run(" --set analysis.fundamental=1e-3 --set analysis.harmonics=1000000000");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("harmonics in summary.json: 288 GB"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("analysis.harmonics = 1000000000"), std::string::npos) << r.err;
  r = run(" --set material.youngs_modulus=1e34 --set output.fields_every=1");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("in 54347575413179 steps of 1.104e-19 s (fields/*.vtu: 54347575413179 "
                       "snapshots"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "sensors.csv"));
}

// The closed form counts exactly what FieldWriter writes: every `every`
// steps, inside the half-open window, before the end.
TEST(ResourceLimits, SnapshotCountIsTheFieldWritersCount) {
  const double dt = 1.2e-8;
  for (std::size_t steps : {1u, 7u, 499u, 500u, 501u})
    for (std::size_t every : {1u, 3u, 50u, 600u})
      for (const std::array<double, 2> window : {std::array<double, 2>{0.0, 6e-6},
                                                 {1e-6, 4e-6},
                                                 {1.2e-7, 1.2e-7 * 251},
                                                 {5.9e-6, 6e-6}}) {
        std::size_t written = 0;
        for (std::size_t n = 0; n < steps; ++n) {
          const double t = double(n) * dt;
          written += n % every == 0 && t >= window[0] && t < window[1];
        }
        EXPECT_EQ(fdem::snapshot_count(steps, every, dt, window), written)
            << steps << " steps, every " << every << ", [" << window[0] << ", " << window[1] << ")";
      }
}

// A crack holds at most 16 monitor pairs per face edge along its uniform
// part (between two nodes a_i and s_i only interpolate); past that the
// monitor refuses before it opens its file.
TEST(ResourceLimits, MonitorPairsAreBoundedByTheCracksEdges) {
  const fdem::Case c = fdem::read_case(kCracked, {}, nullptr);
  const fdem::Simulation sim = fdem::test::simulation(c, fdem::build_mesh(c));
  const fdem::CrackFaces& crack = sim.mesh().cracks.at(0);
  int edges = 0;
  for (std::size_t k = 0; k + 1 < crack.position.size(); ++k)
    edges += crack.position[k + 1] > crack.uniform_begin && crack.position[k] < crack.uniform_end;
  ASSERT_GT(edges, 2);
  const fs::path dir = fdem::test::scratch_dir("fdem_limits_pairs");
  fs::create_directories(dir);
  const std::string csv = (dir / "crack_mid.csv").string();
  EXPECT_EQ(fdem::CrackMonitor(sim.mesh(), crack, 16 * edges, 10, c.analysis.window, sim.dt(), csv).pair_count(),
            std::size_t(16 * edges));
  fs::remove(csv);
  fdem::test::expect_input_error([&] { fdem::CrackMonitor(sim.mesh(), crack, 16 * edges + 1, 10, c.analysis.window,
                                                      sim.dt(), csv);
                                 },
                                 "monitors.crack_pairs: " + std::to_string(16 * edges + 1) +
                                     " pairs on crack 'mid' are more than " +
                                     std::to_string(16 * edges) + ", 16 for each of the " +
                                     std::to_string(edges) + " face edges");
  EXPECT_FALSE(fs::exists(csv));
}

// Sensor lines count in the estimate: 10000 points every step of a 1 s run
// (83 million rows of 10001 numbers) is refused before a byte is written,
// naming their keys; the rest of the run (no snapshots) would write 4 GB,
// within the limit, so without the lines it would start (and be killed).
TEST(ResourceLimits, SensorLinesCountInTheOutputEstimate) {
  const fs::path dir = fdem::test::scratch_dir("fdem_limits_lines");
  const auto r = fdem::test::fdem_bounded(
      "run " + kCracked + " -o " + dir.string() +
      " --quiet --set time.duration=1 --set output.fields_every=0 --set sensor_lines.0.name=scan"
      " --set sensor_lines.0.from=[1e-3,6e-3] --set sensor_lines.0.to=[7e-3,6e-3]"
      " --set sensor_lines.0.points=10000 --set sensor_lines.0.every=1");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("line_*.csv: 2e+04 GB"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("sensor_lines.<i>.points"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "line_scan.csv"));
}

TEST(ResourceLimits, SummaryReportsThePeakMemory) {
  const fs::path dir = fdem::test::scratch_dir("fdem_limits_rss");
  ASSERT_EQ(fdem("run " + kCracked + " -o " + dir.string() + " --quiet").status, 0);
  const auto s = nlohmann::json::parse(read(dir / "summary.json"));
  // The process maps Gmsh, OpenMP and the mesh: more than 1 MB, and a
  // 262-element case stays far below 1 GB.
  const double rss = s["performance"]["peak_rss_mb"].get<double>();
  EXPECT_GT(rss, 1.0);
  EXPECT_LT(rss, 1000.0);
}

}  // namespace
