// Resource guards (issue 6): a mesh or an output too large stops the run
// before it starts, saying how large and which key raises the limit; the
// peak memory is reported.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "fdem/core/error.hpp"
#include "fdem/mesh/mesh_builder.hpp"
#include "fdem/solver/resource_limits.hpp"

#include "support/expect_input_error.hpp"
#include "support/run_fdem.hpp"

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
  const fdem::Simulation sim(c, fdem::build_mesh(c));
  const fdem::OutputEstimate e = fdem::estimate_output(sim);
  double vtu = 0, csv = 0;
  std::size_t snapshots = 0;
  for (const auto& f : fs::directory_iterator(dir / "fields")) {
    vtu += double(fs::file_size(f));
    ++snapshots;
  }
  for (const char* f : {"sensors.csv", "energy.csv", "crack_mid.csv"})
    csv += double(fs::file_size(dir / f));
  // Every number is counted at 24 bytes; zeros (the first snapshot, the
  // padding, contact forces away from the crack) and short coordinates
  // are shorter, so the estimate errs high, as a guard should, but by
  // less than half (measured: +23% for the snapshots, +11% for the CSV).
  EXPECT_EQ(snapshots, 5u);
  EXPECT_EQ(e.snapshots, snapshots);
  EXPECT_GT(e.snapshot * double(e.snapshots) / vtu, 0.95);
  EXPECT_LT(e.snapshot * double(e.snapshots) / vtu, 1.5);
  EXPECT_GT(e.csv / csv, 0.95);
  EXPECT_LT(e.csv / csv, 1.5);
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
