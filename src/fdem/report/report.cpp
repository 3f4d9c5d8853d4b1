#include "fdem/report/report.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "fdem/core/cache_dir.hpp"
#include "fdem/core/error.hpp"
#include "fdem/io/folder_lock.hpp"
#include "fdem/io/run_folder.hpp"

extern char** environ;

namespace fdem {
namespace {

namespace fs = std::filesystem;

constexpr const char* script_name = "fdem_report.py";

/// The report script: in the source tree, else beside the executable.
fs::path find_script() {
  const fs::path source = FDEM_REPORT_SCRIPT;
  if (fs::exists(source)) return source;
  std::error_code ec;
  const fs::path beside = fs::read_symlink("/proc/self/exe", ec).parent_path() / script_name;
  if (!ec && fs::exists(beside)) return beside;
  throw InputError(std::string("cannot find the report script ") + script_name + " (looked for " +
                   source.string() + " and " + beside.string() + ")");
}

/// The locks of `dir` and of each run folder directly in it (the points of
/// a sweep), which the report writes into too; each throws InputError when
/// a run or a sweep is writing there.
std::vector<std::unique_ptr<FolderLock>> lock_report_folders(const fs::path& dir) {
  std::vector<std::unique_ptr<FolderLock>> locks;
  locks.push_back(std::make_unique<FolderLock>(dir.string()));
  refuse_unsafe_report_outputs(dir.string());
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    if (e.is_symlink(ec) && e.is_directory(ec))
      throw OutputError("'" + e.path().string() +
                        "' is a symbolic link to a folder: the report writes into the run "
                        "folders of a sweep and follows no link there; remove it");
    if (!e.is_directory(ec) || !fs::exists(lock_file_path(e.path().string()), ec)) continue;
    locks.push_back(std::make_unique<FolderLock>(e.path().string()));
    refuse_unsafe_report_outputs(e.path().string());
  }
  return locks;
}

/// The environment of the report's Python: fdem's own, with matplotlib's
/// configuration and font cache (MPLCONFIGDIR, unless it is set) in fdem's
/// cache folder instead of ~/.config/matplotlib and ~/.cache/matplotlib.
std::vector<std::string> report_environment() {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) env.emplace_back(*e);
  const std::string cache = fdem_cache_dir();
  if (!std::getenv("MPLCONFIGDIR") && !cache.empty())
    env.push_back("MPLCONFIGDIR=" + cache + "/matplotlib");
  return env;
}

}  // namespace

int write_report(const std::string& output_dir, int jobs) {
  std::error_code ec;
  if (!fs::is_directory(output_dir, ec))
    throw InputError("'" + output_dir + "' is not a folder: give a run or a sweep output folder");
  if (access(report_python, X_OK) != 0)
    throw InputError(std::string(report_python) +
                     " not found: install python3, python3-numpy and python3-matplotlib "
                     "(apt-get install python3-numpy python3-matplotlib)");
  const std::string script = find_script().string();
  const auto locks = lock_report_folders(output_dir);
  // -B: no __pycache__ of report_files.py beside the script (a write outside
  // the output folder).
  std::vector<std::string> args = {report_python, "-B", script};
  if (jobs > 0) args.insert(args.end(), {"--jobs", std::to_string(jobs)});
  args.push_back(output_dir);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env = report_environment();
  std::vector<char*> envp;
  for (std::string& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, report_python, nullptr, nullptr, argv.data(), envp.data()) != 0)
    throw InputError(std::string("cannot start ") + report_python);
  int wait_status = 0;
  if (waitpid(pid, &wait_status, 0) != pid) return exit_internal;
  if (WIFSIGNALED(wait_status))
    std::fprintf(stderr, "fdem report: %s was killed by signal %d\n", report_python,
                 WTERMSIG(wait_status));
  return WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : exit_internal;
}

}  // namespace fdem
