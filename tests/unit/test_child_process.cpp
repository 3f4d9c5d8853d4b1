// The reader child (src/fdem/core/child_process.hpp, issue 13 item 10): it
// reports a crash, dies with fdem, and an interrupt while fdem waits for it
// kills it and ends fdem with exit 130. Before, SIGTERM during a .msh import
// was ignored until the import ended (fdem waited on the child, its wait
// restarted after the handler), and a SIGKILL of fdem left the child reading.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "fdem/core/child_process.hpp"
#include "fdem/core/interrupt.hpp"
#include "support/run_fdem.hpp"
#include "support/spawn_fdem.hpp"

namespace {

namespace fs = std::filesystem;
using fdem::crash_in_child;

/// Whether process `pid` has ended: gone, or a zombie that nobody reaped.
bool ended(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return true;
  const std::size_t close = line.rfind(')');  // the state follows the name "(comm)"
  return close == std::string::npos || line.substr(close + 2, 1) == "Z";
}

/// Polls for up to `timeout_s` until `pid` has ended; whether it did.
bool ends_within(pid_t pid, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    if (ended(pid)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return ended(pid);
}

/// The id of a child process of `parent`, or 0 when it has none.
pid_t child_of(pid_t parent) {
  for (const auto& entry : fs::directory_iterator("/proc")) {
    std::ifstream stat(entry.path() / "stat");
    std::string line;
    if (!std::getline(stat, line)) continue;
    const std::size_t close = line.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 2));
    char state;
    pid_t ppid = 0;
    rest >> state >> ppid;
    if (ppid == parent) return std::stoi(entry.path().filename().string());
  }
  return 0;
}

TEST(CrashInChild, ReportsHowTheChildEnded) {
  EXPECT_EQ(crash_in_child([] {}), "");
  EXPECT_EQ(crash_in_child([] { throw 1; }), "");  // the reader's refusals are not crashes
  const std::string crash = crash_in_child([] { std::abort(); });
  EXPECT_FALSE(crash.empty());
}

TEST(CrashInChild, TheChildDiesWithItsParent) {
  int pipe_fds[2];
  ASSERT_EQ(::pipe(pipe_fds), 0);
  const pid_t parent = ::fork();
  if (parent == 0) {  // a stand-in for fdem, whose reader child never ends
    crash_in_child([&] {
      const pid_t self = ::getpid();
      [[maybe_unused]] const ssize_t n = ::write(pipe_fds[1], &self, sizeof self);
      ::pause();
    });
    _exit(0);
  }
  pid_t reader = 0;
  ASSERT_EQ(::read(pipe_fds[0], &reader, sizeof reader), ssize_t(sizeof reader));
  ::close(pipe_fds[0]);
  ::close(pipe_fds[1]);
  ::kill(parent, SIGKILL);
  ::waitpid(parent, nullptr, 0);
  const bool died = ends_within(reader, 10);
  if (!died) ::kill(reader, SIGKILL);
  EXPECT_TRUE(died) << "the reader child outlived its parent";
}

TEST(CrashInChildDeathTest, AnInterruptKillsTheChildAndExits130) {
  // The "fast" death-test style forks this process, so the file is the same.
  const fs::path pid_file = fdem::test::scratch_dir("fdem_child_interrupt");
  EXPECT_EXIT(
      {
        fdem::install_interrupt_handlers();
        crash_in_child([&] {
          std::ofstream(pid_file) << ::getpid();
          ::kill(::getppid(), SIGTERM);
          ::pause();
        });
        std::exit(0);
      },
      ::testing::ExitedWithCode(130), "interrupted while reading an input file");
  pid_t reader = 0;
  std::ifstream(pid_file) >> reader;
  ASSERT_GT(reader, 0);
  const bool died = ends_within(reader, 10);
  if (!died) ::kill(reader, SIGKILL);
  EXPECT_TRUE(died) << "the interrupt left the reader child running";
}

/// A .msh of an n x n grid of squares on [0, 1e-2]^2, two triangles each,
/// whose boundary "bottom" is the edge y = 0.
void write_grid_msh(const fs::path& path, int n) {
  std::ofstream f(path);
  f << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n1\n1 1 \"bottom\"\n"
       "$EndPhysicalNames\n$Nodes\n"
    << (n + 1) * (n + 1) << "\n";
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      f << j * (n + 1) + i + 1 << ' ' << 1e-2 * i / n << ' ' << 1e-2 * j / n << " 0\n";
  f << "$EndNodes\n$Elements\n" << n + 2 * n * n << "\n";
  int e = 1;
  for (int i = 0; i < n; ++i) f << e++ << " 1 2 1 1 " << i + 1 << ' ' << i + 2 << "\n";
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i + 1, b = a + 1, c = a + n + 2, d = a + n + 1;
      f << e++ << " 2 2 0 1 " << a << ' ' << b << ' ' << c << "\n";
      f << e++ << " 2 2 0 1 " << a << ' ' << c << ' ' << d << "\n";
    }
  f << "$EndElements\n";
}

// fdem run on a mesh that takes Gmsh's reader child a while, interrupted
// by SIGTERM while that child reads: fdem exits 130 at once, before it ran
// a step (no checkpoint), and the child is gone. The old fdem finished the
// import, ran a step and saved a checkpoint.
TEST(CrashInChild, SigtermDuringAnImportEndsTheRunAt130) {
  const fs::path dir = fdem::test::scratch_dir("fdem_child_sigterm");
  fs::create_directories(dir);
  write_grid_msh(dir / "grid.msh", 300);
  std::ofstream(dir / "grid.toml") << "[geometry]\nmesh = \"grid.msh\"\n"
                                      "[[excitation]]\nboundary = \"bottom\"\n"
                                      "waveform = \"cosine\"\nfrequency = 100e3\nstrain = 1e-5\n"
                                      "[time]\nduration = 1e-6\n"
                                      "[[sensors]]\nname = \"s\"\nposition = [5e-3, 5e-3]\n"
                                      "[analysis]\nharmonics = 1\n";
  const fs::path out = dir / "out";
  fdem::test::Spawned run("run " + (dir / "grid.toml").string() + " --quiet -o " + out.string());
  pid_t reader = 0;
  const pid_t self = run.pid();
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (run.running() && std::chrono::steady_clock::now() < end && (reader = child_of(self)) == 0)
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  ASSERT_GT(reader, 0) << "fdem ended, or started no reader child, within 60 s";
  run.signal(SIGTERM);
  EXPECT_EQ(run.wait(), 130);
  EXPECT_FALSE(fs::exists(out / "checkpoint.bin")) << "the run went on past the import";
  const bool died = ends_within(reader, 10);
  if (!died) ::kill(reader, SIGKILL);
  EXPECT_TRUE(died) << "the reader child outlived the interrupted run";
}

}  // namespace
