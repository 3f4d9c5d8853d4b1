#pragma once
/// \file `fdem sweep`: runs every point of a sweep into its own output
/// folder and keeps sweep.csv up to date (SPEC 3.1).
#include <string>

#include "fdem/sweep/sweep_file.hpp"
#include "fdem/sweep/sweep_jobs.hpp"

namespace fdem {

/// Runs `sweep` into `output_dir` (created if missing):
/// - First reads every point's case (base + point_overrides), so that a
///   bad key or value stops the sweep before any run: throws InputError
///   naming the sweep file, the point and the key.
/// - Runs each point's case with run_case into `output_dir/<point id>`
///   (SPEC 3.3; its case.resolved.toml holds the overrides), in point
///   order, `options.jobs` at once, each in a child process of its own
///   (PointProcesses) on `options.threads` threads; with more than one job
///   the points print no progress line of their own, and the sweep says
///   each point's end. The points' folders hold what a serial sweep writes
///   (a run's outputs do not depend on its threads). A point is skipped, and said to be on stderr,
///   when its folder holds a summary.json with "complete": true and a case.resolved.toml equal to
///   the point's resolved case. A point whose folder holds a checkpoint of that resolved case
///   resumes from it (a refused checkpoint fails the point with exit status 2, naming the file);
///   any other point's folder is emptied first, then run.
/// - After SIGINT or SIGTERM no point starts, each running point gets the
///   signal once (and a point that a signal stopped stops the others so),
///   writes its checkpoint and stays pending; the table is written and the
///   sweep returns 130. Running the sweep again resumes there.
/// - Rewrites `output_dir/sweep.csv` (SweepTable) atomically as each
///   point ends, its rows in point order, so a killed sweep leaves a valid
///   table (its rest pending); with a drive amplitude among the swept keys
///   (drive_amplitude_key) also `growth.csv` and `sweep.json` (GrowthTable).
/// Returns 0 when every point completed, else the highest exit status of
/// its points (3 when one went unstable, SPEC 3.1); failed points do not
/// stop the sweep; a point whose process a signal ended has 128 + the
/// signal. Throws OutputError when sweep.csv cannot be written.
int run_sweep(const Sweep& sweep, const std::string& output_dir, const SweepJobs& jobs);

}  // namespace fdem
