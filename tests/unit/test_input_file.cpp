// The input-file rule (src/fdem/io/input_file.hpp, issue 13 item 10): every
// file fdem reads is a regular file of bounded size. The case file /dev/zero
// grew fdem's memory until it was killed, a FIFO as geometry.mesh or as the
// checkpoint of --resume hung it, and a folder as the case file read as an
// empty case ("missing key 'time.duration'"). A .msh is also refused unless
// it begins as a mesh, and Gmsh reads no "<mesh>.opt" beside it: Gmsh ran
// either as a script, which may run any command. The commands run bounded
// (fdem_bounded), since the old fdem read /dev/zero until the memory ran
// out and waited on a FIFO for ever.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "fdem/io/input_file.hpp"
#include "support/expect_input_error.hpp"
#include "support/run_fdem.hpp"

namespace {

namespace fs = std::filesystem;
using fdem::InputFile;
using fdem::read_input_file;
using fdem::test::expect_input_error;
using fdem::test::fdem_bounded;
using fdem::test::Result;

const std::string kPlate = std::string(FDEM_TEST_DATA) + "/small_plate.toml";

/// A case on the imported mesh `mesh` (relative to the case's folder).
std::string case_on_mesh(const std::string& mesh) {
  return "[geometry]\nmesh = \"" + mesh +
         "\"\n[[excitation]]\nboundary = \"bottom\"\nwaveform = \"cosine\"\n"
         "frequency = 100e3\nstrain = 1e-5\n[time]\nduration = 1e-6\n"
         "[[sensors]]\nname = \"s\"\nposition = [4e-3, 6e-3]\n[analysis]\nharmonics = 1\n";
}

TEST(InputFile, ReadsARegularFileWhole) {
  const fs::path dir = fdem::test::scratch_dir("fdem_input_read");
  fs::create_directories(dir);
  std::string bytes(200000, 'x');
  bytes[7] = '\0';  // binary content comes back as it is
  std::ofstream(dir / "f", std::ios::binary) << bytes;
  EXPECT_EQ(read_input_file((dir / "f").string(), "case file", 200000), bytes);
}

TEST(InputFile, RefusesWhatIsNoRegularFileNamingIt) {
  const fs::path dir = fdem::test::scratch_dir("fdem_input_kinds");
  fs::create_directories(dir);
  const std::string fifo = (dir / "fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_input_error([&] { read_input_file(dir.string(), "case file", 1000); },
                     dir.string() + ": cannot read the case file: it is a directory");
  expect_input_error([] { read_input_file("/dev/zero", "case file", 1000); },
                     "/dev/zero: cannot read the case file: it is a character device");
  // Neither opening nor reading may wait for a writer.
  expect_input_error([&] { read_input_file(fifo, "sweep file", 1000); },
                     fifo + ": cannot read the sweep file: it is a FIFO");
  expect_input_error([&] { read_input_file((dir / "none").string(), "checkpoint", 1000); },
                     "none: cannot read the checkpoint: No such file or directory");
}

TEST(InputFile, RefusesAFileAboveItsBound) {
  const fs::path dir = fdem::test::scratch_dir("fdem_input_bound");
  fs::create_directories(dir);
  std::ofstream(dir / "f") << "0123456789!";
  expect_input_error([&] { InputFile((dir / "f").string(), "f: ", 10); },
                     "f: it holds 11 bytes, more than the 10");
  EXPECT_EQ(InputFile((dir / "f").string(), "f: ", 11).read(), "0123456789!");
}

TEST(InputFileCli, DevZeroIsRefusedAtOnceAsCaseOrSweepFile) {
  for (const char* command : {"run", "mesh", "sweep"}) {
    const Result r = fdem_bounded(std::string(command) + " /dev/zero");
    EXPECT_EQ(r.status, 2) << command << ": " << r.err;
    EXPECT_NE(r.err.find("/dev/zero"), std::string::npos) << command << ": " << r.err;
    EXPECT_NE(r.err.find("not a regular file"), std::string::npos) << command << ": " << r.err;
  }
}

TEST(InputFileCli, AFolderAsCaseFileSaysItIsAFolder) {
  const fs::path dir = fdem::test::scratch_dir("fdem_input_folder");
  fs::create_directories(dir);
  for (const char* command : {"run", "mesh"}) {
    const Result r = fdem_bounded(std::string(command) + " " + dir.string());
    EXPECT_EQ(r.status, 2) << command << ": " << r.err;
    EXPECT_NE(r.err.find(dir.string() + ": cannot read the case file: it is a directory"),
              std::string::npos)
        << command << ": " << r.err;
  }
}

TEST(InputFileCli, AFifoOrDeviceAsMeshIsRefusedNamingIt) {
  const fs::path dir = fdem::test::scratch_dir("fdem_input_fifo_mesh");
  fs::create_directories(dir);
  ASSERT_EQ(::mkfifo((dir / "part.msh").c_str(), 0600), 0);
  std::ofstream(dir / "fifo.toml") << case_on_mesh("part.msh");
  std::ofstream(dir / "zero.toml") << case_on_mesh("/dev/zero");
  for (const char* command : {"mesh", "run"})
    for (const char* file : {"fifo.toml", "zero.toml"}) {
      const std::string args =
          std::string(command) + " " + (dir / file).string() +
          (command == std::string("run") ? " --quiet -o " + (dir / "out").string() : "");
      const Result r = fdem_bounded(args);
      EXPECT_EQ(r.status, 2) << args << ": " << r.err;
      EXPECT_NE(r.err.find("geometry.mesh: cannot read '"), std::string::npos) << r.err;
      EXPECT_NE(r.err.find("not a regular file"), std::string::npos) << r.err;
    }
}

TEST(InputFileCli, AFifoAsCheckpointIsRefusedOnResume) {
  const fs::path dir = fdem::test::scratch_dir("fdem_input_fifo_checkpoint");
  ASSERT_EQ(fdem::test::fdem("run " + kPlate + " --quiet -o " + dir.string()).status, 0);
  fs::remove(dir / "checkpoint.bin");
  ASSERT_EQ(::mkfifo((dir / "checkpoint.bin").c_str(), 0600), 0);
  const Result r = fdem_bounded("run --resume " + dir.string() + " --quiet");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("checkpoint.bin: cannot read the checkpoint: it is a FIFO"),
            std::string::npos)
      << r.err;
}

TEST(InputFileCli, AFifoAsTheResolvedCaseIsRefusedOnResume) {
  const fs::path dir = fdem::test::scratch_dir("fdem_input_fifo_resolved");
  ASSERT_EQ(fdem::test::fdem("run " + kPlate + " --quiet -o " + dir.string()).status, 0);
  fs::remove(dir / "case.resolved.toml");
  ASSERT_EQ(::mkfifo((dir / "case.resolved.toml").c_str(), 0600), 0);
  const Result r = fdem_bounded("run --resume " + dir.string() + " --quiet");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("case.resolved.toml: cannot read it (--resume needs the output folder of a "
                       "run): it is a FIFO"),
            std::string::npos)
      << r.err;
}

// Gmsh reads a file whose first line is no mesh header as a .geo script,
// whatever its name, and after a mesh it runs the script "<mesh>.opt"; a
// script may run any command (SystemCall) and write any file.
TEST(InputFileCli, GmshRunsNoScriptOfTheMeshOrBesideIt) {
  const fs::path dir = fdem::test::scratch_dir("fdem_input_msh_script");
  fs::create_directories(dir);
  const auto script = [&](const std::string& name) {
    return "SystemCall \"touch " + (dir / name).string() + "\";\n";
  };
  std::ofstream(dir / "script.msh") << script("script.msh.ran") << "Point(1) = {0, 0, 0};\n";
  std::ofstream(dir / "script.toml") << case_on_mesh("script.msh");
  const Result r = fdem_bounded("mesh " + (dir / "script.toml").string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("geometry.mesh: cannot read '"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("it is not a Gmsh mesh"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "script.msh.ran")) << "Gmsh ran script.msh";

  const std::string cracked = std::string(FDEM_TEST_DATA) + "/small_cracked.toml";
  ASSERT_EQ(fdem::test::fdem("mesh " + cracked + " -o " + (dir / "part.msh").string()).status, 0);
  std::ofstream(dir / "part.msh.opt") << script("part.msh.opt.ran");
  std::ofstream(dir / "part.toml") << case_on_mesh("part.msh");
  const Result ok = fdem_bounded("mesh " + (dir / "part.toml").string());
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_FALSE(fs::exists(dir / "part.msh.opt.ran")) << "Gmsh ran part.msh.opt";
}

}  // namespace
