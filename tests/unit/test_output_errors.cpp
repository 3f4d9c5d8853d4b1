// Outputs that survive (issue 6): an output that cannot be written stops
// the run with exit 4 and a message naming the file, and what was written
// before stays readable, CSV files ending on whole rows.
#include <gtest/gtest.h>
#include <sys/mount.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/run_fdem.hpp"

namespace {

namespace fs = std::filesystem;
using fdem::test::fdem;
using fdem::test::read;

const std::string kCracked = (fs::path(FDEM_TEST_DATA) / "small_cracked.toml").string();

/// A tmpfs of `options` mounted on a fresh folder for the test's life;
/// mounted() is false where mounting is not allowed (no CAP_SYS_ADMIN).
class Tmpfs {
 public:
  Tmpfs(const std::string& name, const std::string& options)
      : dir_(fdem::test::scratch_dir(name)) {
    fs::create_directories(dir_);
    mounted_ = mount("tmpfs", dir_.c_str(), "tmpfs", 0, options.c_str()) == 0;
  }
  ~Tmpfs() {
    if (mounted_) umount(dir_.c_str());
    fs::remove_all(dir_);
  }
  bool mounted() const { return mounted_; }
  const fs::path& dir() const { return dir_; }
  /// Remounts it read-only.
  bool make_read_only() {
    return mount("tmpfs", dir_.c_str(), "tmpfs", MS_REMOUNT | MS_RDONLY, nullptr) == 0;
  }

 private:
  fs::path dir_;
  bool mounted_ = false;
};

/// Every CSV file in `dir` ends on a whole row: each line has the header's
/// number of fields and the file ends with a newline.
void expect_whole_rows(const fs::path& dir) {
  for (const auto& entry : fs::directory_iterator(dir)) {
    // (Not through a link: /dev/full reads as endless zeros.)
    if (entry.path().extension() != ".csv" || entry.is_symlink()) continue;
    const std::string text = read(entry.path());
    if (text.empty()) continue;
    EXPECT_EQ(text.back(), '\n') << entry.path();
    std::istringstream lines(text);
    std::string line;
    std::getline(lines, line);
    const auto fields = std::count(line.begin(), line.end(), ',');
    while (std::getline(lines, line))
      ASSERT_EQ(std::count(line.begin(), line.end(), ','), fields) << entry.path() << ": " << line;
  }
}

TEST(OutputErrors, AnOutputFolderThatCannotBeCreatedExits4NamingIt) {
  const fs::path base = fdem::test::scratch_dir("fdem_out_not_a_folder");
  fs::create_directories(base);
  std::ofstream(base / "file") << "a file, not a folder\n";
  const std::string out = (base / "file" / "run").string();
  const auto r = fdem("run " + kCracked + " -o " + out + " --quiet");
  EXPECT_EQ(r.status, 4) << r.err;
  EXPECT_NE(r.err.find("'" + out + "'"), std::string::npos) << r.err;
}

TEST(OutputErrors, AReadOnlyOutputFolderExits4NamingTheFile) {
  Tmpfs fsys("fdem_out_read_only", "size=1m");
  if (!fsys.mounted()) GTEST_SKIP() << "mounting a tmpfs is not allowed here";
  ASSERT_TRUE(fsys.make_read_only());
  const auto r = fdem("run " + kCracked + " -o " + fsys.dir().string() + " --quiet");
  EXPECT_EQ(r.status, 4) << r.err;
  // The first file a run writes is its folder's lock (docs/output-folders.md).
  EXPECT_NE(r.err.find((fsys.dir() / "fdem.lock").string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Read-only file system"), std::string::npos) << r.err;
}

TEST(OutputErrors, ADiskFullAtTheFirstOutputExits4NamingTheFile) {
  // One free page of 4 KiB: the lock file takes it, case.resolved.toml finds
  // none. (A link to /dev/full, the old way to test this, is now refused as
  // a link: OutputFolder.OutputsAreNeverWrittenThroughASymbolicLink.)
  Tmpfs fsys("fdem_out_full_at_start", "size=64k");
  if (!fsys.mounted()) GTEST_SKIP() << "mounting a tmpfs is not allowed here";
  std::ofstream(fsys.dir() / "filler") << std::string(60 * 1024, 'x');
  const auto r = fdem("run " + kCracked + " -o " + fsys.dir().string() + " --quiet");
  EXPECT_EQ(r.status, 4) << r.err;
  EXPECT_NE(r.err.find((fsys.dir() / "case.resolved.toml").string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  expect_whole_rows(fsys.dir());
}

TEST(OutputErrors, ADiskFullMidRunExits4AndLeavesWholeRows) {
  // 192 KiB: the set-up files fit, the VTU snapshots (~60 kB each) do not.
  Tmpfs fsys("fdem_out_tiny_disk", "size=192k");
  if (!fsys.mounted()) GTEST_SKIP() << "mounting a tmpfs is not allowed here";
  const auto r = fdem("run " + kCracked + " -o " + fsys.dir().string() +
                      " --quiet --set time.duration=3e-5 --set output.fields_every=50");
  EXPECT_EQ(r.status, 4) << r.err;
  EXPECT_NE(r.err.find(fsys.dir().string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  const std::string summary = read(fsys.dir() / "summary.json");
  ASSERT_FALSE(summary.empty());
  EXPECT_FALSE(nlohmann::json::parse(summary)["complete"].get<bool>());
  expect_whole_rows(fsys.dir());
}

}  // namespace
