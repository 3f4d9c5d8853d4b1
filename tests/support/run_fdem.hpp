#pragma once
// Running the fdem program from a test, as outside tools do (SPEC 3.1).
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fdem::test {

namespace fs = std::filesystem;

/// Exit status and standard error of one fdem command.
struct Result {
  int status = -1;
  std::string err;  ///< stderr
};

/// Runs `fdem <args>` (the binary under test, FDEM_EXE) and captures its exit
/// status and stderr.
inline Result fdem(const std::string& args) {
  const std::string cmd = std::string(FDEM_EXE) + " " + args + " 2>&1 >/dev/null";
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) r.err.append(buf, n);
  const int w = pclose(p);
  r.status = WIFEXITED(w) ? WEXITSTATUS(w) : -1;
  return r;
}

/// The whole text of a file ("" if it cannot be read).
inline std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// An empty scratch folder path in the temporary directory (not created),
/// unique to this test process, so that test runs of two checkouts at once
/// never share one.
inline fs::path scratch_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

}  // namespace fdem::test
