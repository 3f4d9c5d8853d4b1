// What fdem writes outside its output folder: nothing but its cache folder
// (the mesh cache; matplotlib's for fdem report) (issue 13, item 7). Gmsh loads FLTK, which rewrote its preference files
// /etc/fltk/fltk.org/fltk.prefs and $HOME/.fltk/fltk.org/fltk.prefs on every
// run that meshed. Each test traces a real fdem, its reader child included,
// with strace, HOME at a scratch folder and the mesh cache off.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "support/run_fdem.hpp"

namespace {

namespace fs = std::filesystem;

/// Why strace cannot trace fdem here, or "" when it can.
std::string strace_unusable() {
  if (std::system("strace -V >/dev/null 2>&1") != 0)
    return "strace is not installed (Debian package strace, in the Makefile's DEB_PACKAGES)";
  if (std::system("strace -qq -o /dev/null true >/dev/null 2>&1") != 0)
    return "strace cannot trace a process here (ptrace not permitted)";
  return "";
}

/// The paths that `fdem <args>` (stdout and stderr to /dev/null) opened for
/// writing, created, renamed, removed or made, in every process and thread
/// it started: the calls that changed something (Gmsh's failed unlink of
/// the home folder itself, gmsh_session.cpp, changes nothing).
/// `dir` is a scratch folder: its home/ is fdem's HOME, trace/ strace's output.
std::vector<std::string> paths_written(const std::string& args, const fs::path& dir) {
  fs::create_directories(dir / "home");
  fs::create_directories(dir / "trace");
  // The scratch file of the user's own Gmsh, which Gmsh's finalize removed.
  std::ofstream(dir / "home" / ".gmsh-tmp") << "the user's\n";
  const std::string cmd =
      "HOME=" + (dir / "home").string() + " FDEM_MESH_CACHE=off strace -ff -qq -o " +
      (dir / "trace" / "fdem").string() + " -e trace=open,openat,creat,rename,unlink,mkdir " +
      FDEM_EXE + " " + args + " >/dev/null 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;

  const std::regex call(R"re(^(open|openat|creat|rename|unlink|mkdir)\((.*)\)\s+= (.*)$)re");
  const std::regex quoted(R"re("((?:[^"\\]|\\.)*)")re");
  std::vector<std::string> paths;
  for (const auto& file : fs::directory_iterator(dir / "trace")) {
    std::ifstream in(file.path());
    for (std::string line; std::getline(in, line);) {
      std::smatch m;
      if (!std::regex_match(line, m, call)) continue;
      const std::string name = m[1], arguments = m[2], result = m[3];
      const bool opens = name == "open" || name == "openat";
      if (opens && !std::regex_search(arguments, std::regex("O_WRONLY|O_RDWR|O_CREAT|O_TRUNC")))
        continue;
      if (result.rfind("-1", 0) == 0) continue;
      for (auto q = std::sregex_iterator(arguments.begin(), arguments.end(), quoted);
           q != std::sregex_iterator(); ++q)
        paths.push_back((*q)[1]);
    }
  }
  return paths;
}

/// Expects every path to lie in `out` or in `cache` (when given; its
/// parent may be made), or to be /dev/null.
void expect_inside(const std::vector<std::string>& paths, const fs::path& out,
                   const fs::path& cache = {}) {
  EXPECT_FALSE(paths.empty()) << "the trace shows no write at all: is it parsed right?";
  const auto in = [](const std::string& p, const fs::path& folder) {
    return !folder.empty() && (p == folder.string() || p.rfind(folder.string() + "/", 0) == 0);
  };
  for (const std::string& p : paths)
    EXPECT_TRUE(in(p, out) || in(p, cache) || (!cache.empty() && p == cache.parent_path()) ||
                p == "/dev/null")
        << "fdem wrote outside " << out << ": " << p;
}

TEST(WritesOutside, MeshingAPlateWritesOnlyTheMeshFile) {
  if (const std::string why = strace_unusable(); !why.empty()) GTEST_SKIP() << why;
  const fs::path dir = fdem::test::scratch_dir("fdem_writes_plate");
  const fs::path out = dir / "out";
  fs::create_directories(out);
  const std::string plate = std::string(FDEM_TEST_DATA) + "/small_plate.toml";
  expect_inside(paths_written("mesh " + plate + " -o " + (out / "plate.vtu").string(), dir), out);
}

TEST(WritesOutside, RunningAnImportedMeshWritesOnlyTheOutputFolder) {
  if (const std::string why = strace_unusable(); !why.empty()) GTEST_SKIP() << why;
  const fs::path dir = fdem::test::scratch_dir("fdem_writes_import");
  fs::create_directories(dir);
  // A .msh that fdem wrote, read back through its Gmsh reader child.
  const std::string cracked = std::string(FDEM_TEST_DATA) + "/small_cracked.toml";
  ASSERT_EQ(fdem::test::fdem("mesh " + cracked + " -o " + (dir / "cracked.msh").string()).status,
            0);
  std::ofstream(dir / "imported.toml") << "[geometry]\nmesh = \"cracked.msh\"\n"
                                          "[[excitation]]\nboundary = \"bottom\"\n"
                                          "waveform = \"cosine\"\nfrequency = 100e3\n"
                                          "strain = 1e-5\n"
                                          "[time]\nduration = 1e-6\n"
                                          "[[sensors]]\nname = \"s\"\nposition = [4e-3, 6e-3]\n"
                                          "[analysis]\nharmonics = 1\n";
  const fs::path out = dir / "out";
  expect_inside(
      paths_written("run " + (dir / "imported.toml").string() + " --quiet -o " + out.string(), dir),
      out);
}

// matplotlib kept its configuration and font cache in ~/.config/matplotlib
// and ~/.cache/matplotlib; fdem report gives it fdem's cache folder.
TEST(WritesOutside, AReportWritesOnlyItsFolderAndFdemsCache) {
  if (const std::string why = strace_unusable(); !why.empty()) GTEST_SKIP() << why;
  const fs::path dir = fdem::test::scratch_dir("fdem_writes_report");
  const fs::path out = dir / "out";
  const std::string plate = std::string(FDEM_TEST_DATA) + "/small_plate.toml";
  ASSERT_EQ(fdem::test::fdem("run " + plate + " --quiet -o " + out.string()).status, 0);
  unsetenv("XDG_CACHE_HOME");
  unsetenv("MPLCONFIGDIR");
  expect_inside(paths_written("report " + out.string(), dir), out, dir / "home/.cache/fdem");
}

}  // namespace
