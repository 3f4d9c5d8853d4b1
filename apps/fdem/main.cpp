// fdem: the command-line front end (SPEC 3.1).
//
// Sample runs:
//   fdem run cases/examples/intact_plate.toml
//   fdem run cases/examples/intact_plate.toml -o out/x --set time.duration=1e-5 --threads 2
//   fdem run --resume out/x
//   fdem mesh cases/examples/intact_plate.toml -o plate.vtu
//   fdem sweep cases/examples/sweep_small.toml -o out/sweep_small
//   fdem sweep cases/examples/sweep_small.toml -o out/sweep_small --jobs 2 --threads 1
//   fdem report out/sweep_small
//   fdem --version
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "fdem/core/error.hpp"
#include "fdem/core/interrupt.hpp"
#include "fdem/core/mpi_world.hpp"
#include "fdem/core/standard_streams.hpp"
#include "fdem/io/vtu_writer.hpp"
#include "fdem/model/case_input.hpp"
#include "fdem/model/mesh_builder.hpp"
#include "fdem/report/report.hpp"
#include "fdem/run/resource_limits.hpp"
#include "fdem/run/run_case.hpp"
#include "fdem/sweep/sweep.hpp"

namespace {

int mesh_command(const std::string& case_path, const std::vector<std::string>& overrides,
                 const std::string& output) {
  const fdem::Case c = fdem::read_case(case_path, overrides, nullptr);
  fdem::Mesh mesh;
  try {
    fdem::check_planned_mesh(c);  // as fdem run does: no plate above limits.max_elements
    mesh = fdem::build_mesh(c);
  } catch (const fdem::InputError& e) {
    throw fdem::InputError(fdem::with_source(c.source, e.what()));
  }
  const fdem::MeshStats s = fdem::mesh_stats(mesh);
  std::printf("nodes          %zu\nelements       %zu\nmin altitude   %.6g m\n", s.nodes,
              s.elements, s.min_altitude);
  std::printf("quality        min %.4f, mean %.4f (1 = equilateral)\n", s.min_quality,
              s.mean_quality);
  std::printf("area           %.6g m^2\nboundaries    ", s.area);
  for (const auto& [name, b] : mesh.boundaries) std::printf(" %s(%zu)", name.c_str(), b.edges.size());
  std::printf("\nregions       ");
  for (const auto& [name, e] : mesh.regions) std::printf(" %s(%zu)", name.c_str(), e.size());
  std::printf("\n");
  if (output.empty()) return fdem::exit_ok;
  if (output.ends_with(".msh"))
    fdem::write_msh(mesh, output);
  else if (output.ends_with(".vtu"))
    fdem::write_vtu(output, mesh, fdem::mesh_tags(mesh), {});
  else
    throw fdem::InputError("-o '" + output + "': the mesh file must end in .vtu or .msh");
  std::printf("wrote %s\n", output.c_str());
  return fdem::exit_ok;
}

/// Throws InputError when `option` was given with an empty value (`-o ""`).
void refuse_empty(const CLI::Option* option, const std::string& value) {
  if (option->count() > 0 && value.empty())
    throw fdem::InputError("-o/" + option->get_name() + ": an empty path; give a folder or a file name");
}

/// Accepts a whole number from 1 to 9999 for `what` ("a thread count").
CLI::Validator count_from_one(const std::string& what) {
  return CLI::Validator(
      [what](const std::string& text) -> std::string {
        const bool digits =
            !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
        if (digits && text.size() <= 4 && std::stoi(text) >= 1) return "";
        return "'" + text + "' is not " + what + ": a whole number from 1 to 9999";
      },
      "1..9999");
}

/// This rank's factor in FDEM_RANK_SLOWDOWN, "RANK:FACTOR[,RANK:FACTOR...]"
/// (docs/cluster.md): its element pass made FACTOR times as long, a slower
/// processor emulated for the tests and benchmarks of the ranks' balance;
/// 1 when the variable is unset or names another rank. Throws InputError
/// naming the variable for any other text.
double rank_slowdown(int rank) {
  const char* text = std::getenv("FDEM_RANK_SLOWDOWN");
  if (!text || !*text) return 1;
  const std::string all = text;
  const auto refuse = [&] {
    return fdem::InputError("FDEM_RANK_SLOWDOWN='" + all +
                            "': expected RANK:FACTOR[,RANK:FACTOR...], each RANK a whole "
                            "number from 0, each FACTOR a number from 1 to 100");
  };
  double mine = 1;
  for (std::size_t at = 0; at <= all.size();) {
    const std::size_t end = std::min(all.find(',', at), all.size());
    const std::string item = all.substr(at, end - at);
    const std::size_t colon = item.find(':');
    if (colon == 0 || colon == std::string::npos || colon > 6 ||
        item.find_first_not_of("0123456789") != colon)
      throw refuse();
    char* stop = nullptr;
    const std::string factor_text = item.substr(colon + 1);
    const double factor = std::strtod(factor_text.c_str(), &stop);
    if (factor_text.empty() || *stop != '\0' || !(factor >= 1 && factor <= 100)) throw refuse();
    if (std::stoi(item.substr(0, colon)) == rank) mine = factor;
    at = end + 1;
  }
  return mine;
}

/// The exit status once standard output has been flushed: a full disk or
/// a closed pipe there (`fdem mesh ... > /dev/full`) fails the command.
int with_flushed_stdout(int status) {
  if (std::fflush(stdout) == 0 && !std::ferror(stdout)) return status;
  std::fprintf(stderr, "fdem: cannot write standard output: %s\n", std::strerror(errno));
  return status == fdem::exit_ok ? fdem::exit_io : status;
}

/// The command of `argv`, run; its exit status (SPEC 3.1).
int run_command(int argc, char** argv) {
  CLI::App app{"fdem: combined finite-discrete element simulation of cracked solids"};
  app.set_version_flag("--version", std::string("fdem ") + FDEM_VERSION);
  app.require_subcommand(1);

  std::string case_path, sweep_path, report_dir, output, resume_dir;
  std::vector<std::string> overrides;
  int threads = 0, jobs = 0;
  bool quiet = false;
  std::string balance = "speed";

  CLI::App* run = app.add_subcommand("run", "run a case and write its output folder");
  CLI::Option* run_case_option = run->add_option("case", case_path, "case file (TOML)");
  CLI::Option* run_output = run->add_option("-o,--output", output,
                                            "output folder (default: out/<case name>)");
  CLI::Option* run_set =
      run->add_option("--set", overrides, "override a key: key.path=value (TOML syntax)");
  run->add_option("--resume", resume_dir,
                  "continue the interrupted run in this output folder from its checkpoint")
      ->excludes(run_case_option)
      ->excludes(run_output)
      ->excludes(run_set);
  run->add_option("--threads", threads,
                  "threads of the step loop (default: all processors; more than the "
                  "processors slows the run, with a warning)")
      ->check(CLI::Validator(
          [](const std::string& text) -> std::string {
            const bool digits =
                !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
            if (digits && text.size() <= 4) return "";
            return "'" + text + "' is not a thread count: 0 (all processors) or 1 to 9999";
          },
          "0..9999"));
  run->add_flag("--quiet", quiet, "no progress line");
  run->add_option("--balance", balance,
                  "under mpirun: 'speed' (default) moves element parts between the ranks to "
                  "follow their measured speeds; 'count' keeps the split by element count. "
                  "The results are the same")
      ->check(CLI::IsMember({"speed", "count"}));

  CLI::App* mesh = app.add_subcommand("mesh", "build the mesh of a case, print its statistics");
  mesh->add_option("case", case_path, "case file (TOML)")->required();
  CLI::Option* mesh_output =
      mesh->add_option("-o,--output", output, "write the mesh: MESH.vtu or MESH.msh");
  mesh->add_option("--set", overrides, "override a key: key.path=value (TOML syntax)");

  CLI::App* sweep = app.add_subcommand("sweep", "run a grid or a list of overridden cases");
  sweep->add_option("sweep", sweep_path, "sweep file (TOML)")->required();
  CLI::Option* sweep_output =
      sweep->add_option("-o,--output", output, "output folder (default: out/<sweep name>)");
  sweep->add_option("--set", overrides,
                    "override a key of every point: key.path=value (after the file's set)");
  sweep->add_option("--jobs", jobs,
                    "points run side by side, each in its own process (default: as many as "
                    "fill the machine, below)")
      ->check(count_from_one("a number of jobs"));
  sweep->add_option("--threads", threads,
                    "threads of each point's step loop. Default: with T = OMP_NUM_THREADS when "
                    "set, else the processors, and P the points to run: J = min(T, P) jobs of "
                    "T / J threads; with --jobs J only, T / J threads; with --threads N only, "
                    "min(T / N, P) jobs; J x N never exceeds T unless both are given")
      ->check(count_from_one("a thread count"));

  CLI::App* report = app.add_subcommand("report", "figures (PNG) and index.html of a run or sweep");
  report->add_option("outdir", report_dir, "output folder of fdem run or fdem sweep")->required();
  int report_jobs = 0;
  report->add_option("--jobs", report_jobs,
                     "figures drawn side by side, one process each (default: the machine's cores)")
      ->check(CLI::Range(1, 1024));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? fdem::exit_ok : fdem::exit_bad_input;
  }

  if (*run && case_path.empty() && resume_dir.empty()) {
    std::fprintf(stderr, "fdem run: give a case file, or --resume OUTDIR\n");
    return fdem::exit_bad_input;
  }

  // Under mpirun -np R > 1 every rank reads the case before run_case, whose
  // first collective is the agreement on the set-up (max_over_ranks of the
  // ranks' statuses): a rank that fails to read it (a file it alone cannot
  // read) joins that agreement with its status, so that no rank waits for
  // it; rank 0 then names the status.
  bool reading_case = false;
  const auto agreed = [&](int status) {
    if (reading_case && fdem::mpi_ranks() > 1) fdem::max_over_ranks(status);
    return status;
  };
  try {
    for (const CLI::Option* o : {run_output, mesh_output, sweep_output}) refuse_empty(o, output);
    if (*mesh || *report) {
      // No run loop polls the flag: a signal ends these at once, as by default.
      fdem::restore_default_interrupt_handlers();
      if (fdem::interrupt_signal() != 0) return fdem::exit_interrupted;
      return *mesh ? mesh_command(case_path, overrides, output) : fdem::write_report(report_dir, report_jobs);
    }
    if (*sweep) {
      fdem::Sweep s = fdem::read_sweep(sweep_path);
      s.set.insert(s.set.end(), overrides.begin(), overrides.end());
      return fdem::run_sweep(s, output.empty() ? "out/" + s.name : output, {jobs, threads});
    }
    fdem::RunOptions options;
    options.resume = !resume_dir.empty();
    reading_case = true;
    const fdem::Case c = options.resume
                             ? fdem::read_resume_case(resume_dir, &options.resolved_toml)
                             : fdem::read_case(case_path, overrides, &options.resolved_toml);
    options.output_dir = options.resume ? resume_dir : output.empty() ? "out/" + c.name : output;
    options.threads = threads;
    // Under mpirun -np R > 1: the model split over the ranks; rank 0 reports.
    options.split_over_ranks = fdem::mpi_ranks() > 1;
    options.quiet = quiet || fdem::mpi_rank() > 0;
    options.follow_rank_speeds = balance == "speed";
    options.rank_slowdown = rank_slowdown(fdem::mpi_rank());
    reading_case = false;
    return fdem::run_case(c, options);
  } catch (const fdem::InputError& e) {
    // Every rank of an MPI job reads the same input: rank 0 says it once.
    if (fdem::mpi_rank() == 0) std::fprintf(stderr, "fdem: %s\n", e.what());
    return agreed(fdem::exit_bad_input);
  } catch (const fdem::OutputError& e) {
    std::fprintf(stderr, "fdem: %s\n", e.what());
    return agreed(fdem::exit_io);
  } catch (const std::filesystem::filesystem_error& e) {
    // A path the file system refuses (File name too long), met outside a run.
    std::fprintf(stderr, "fdem: %s\n", e.what());
    return agreed(fdem::exit_io);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fdem: internal error (a bug in fdem): %s\n", e.what());
    return agreed(fdem::exit_internal);
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Before anything opens a file, and before the first signal can come.
  fdem::reopen_closed_standard_streams();
  // MPI only under mpirun or srun (core/mpi_world.hpp): fdem alone never calls it.
  if (const char* why = nullptr; !fdem::start_mpi_if_launched(argc, argv, &why)) {
    std::fprintf(stderr, "fdem: %s\n", why);
    return fdem::exit_bad_input;
  }
  fdem::install_interrupt_handlers();
  const int status = with_flushed_stdout(run_command(argc, argv));
  fdem::stop_mpi();
  return status;
}
