#pragma once
/// \file `fdem run`: one case from set-up to summary.json, the public entry
/// point that every front end calls.
#include <string>

#include "fdem/io/case.hpp"

namespace fdem {

/// How to run a case.
struct RunOptions {
  std::string output_dir;     ///< created if missing
  std::string resolved_toml;  ///< the case as resolved, written as case.resolved.toml
  int threads = 0;            ///< threads of the step loop, 0 = default_thread_count()
  bool quiet = false;         ///< no progress line on stderr
  /// Continue from output_dir's checkpoint, which must have been written
  /// for `resolved_toml`, instead of starting at step 0.
  bool resume = false;
  /// Under mpirun -np R (R > 1): split the model over the R ranks
  /// (Simulation::enable_domain). Every rank calls run_case; rank 0 writes the
  /// output folder, the others compute their share and write nothing.
  bool split_over_ranks = false;
  /// With split_over_ranks: the parts move between the ranks to follow
  /// their measured speeds (fdem run --balance speed, the default;
  /// solver/rank_balance.hpp), or stay split by element count.
  bool follow_rank_speeds = true;
  /// With split_over_ranks: this rank's element pass made this many times
  /// as long (FDEM_RANK_SLOWDOWN, docs/cluster.md), 1 for none.
  double rank_slowdown = 1;
};

/// The checkpoint of an output folder: `output_dir`/checkpoint.bin.
std::string checkpoint_path(const std::string& output_dir);

/// The case of the run in `output_dir`, for `fdem run --resume`: reads its
/// case.resolved.toml (its text into `resolved`) and checks its checkpoint
/// against it. Relative paths in the case (geometry.mesh) resolve against
/// the original case file's folder, which the checkpoint records. Throws
/// InputError naming the file that is missing, corrupt or of another case,
/// or naming the folder when another process is writing it.
Case read_resume_case(const std::string& output_dir, std::string* resolved);

/// Runs `c` and writes its output folder (SPEC 3.3). summary.json is
/// written at the start marked "complete": false and rewritten at the end;
/// on an error it keeps "complete": false and gains "error". A checkpoint
/// of the whole state is written every `output.checkpoint_every` seconds of
/// wall time and at the end; with `options.resume` the run continues from
/// it, and its outputs are bit for bit those of a run never interrupted
/// (timings aside). After SIGINT or SIGTERM (install_interrupt_handlers)
/// the current step finishes, the checkpoint and every output are written,
/// and summary.json says "complete": false, "interrupted": true; a signal
/// that comes before the first step (while the case is checked and meshed)
/// leaves the folder untouched. Nothing is written to the folder before
/// every check of the case has passed and its lock (FolderLock) is held; a
/// fresh run then removes the earlier run's files (remove_earlier_run). Returns
/// the exit status of SPEC 3.1 (0, 2 bad input or a refused checkpoint, 3
/// unstable, 4 unwritable output, 130 interrupted) after printing the
/// message to stderr.
int run_case(const Case& c, const RunOptions& options);

}  // namespace fdem
