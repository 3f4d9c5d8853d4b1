#pragma once
/// \file `fdem sweep`: runs every point of a sweep into its own output
/// folder and keeps sweep.csv up to date (SPEC 3.1).
#include <string>

#include "fdem/sweep/sweep_file.hpp"

namespace fdem {

/// Runs `sweep` into `output_dir` (created if missing):
/// - First reads every point's case (base + point_overrides), so that a
///   bad key or value stops the sweep before any run: throws InputError
///   naming the sweep file, the point and the key.
/// - Point by point, in order, runs the case with run_case into
///   `output_dir/<point id>` (SPEC 3.3; its case.resolved.toml holds the
///   overrides). A point is skipped, and said to be on stderr, when its
///   folder holds a summary.json with "complete": true and a
///   case.resolved.toml equal to the point's resolved case. A point whose
///   folder holds a checkpoint of that resolved case resumes from it (a
///   refused checkpoint fails the point with exit status 2, naming the
///   file); any other point's folder is emptied first, then run.
/// - After SIGINT or SIGTERM the running point writes its checkpoint, the
///   table is written with it pending, and the sweep returns 130; running
///   the sweep again resumes there.
/// - Rewrites `output_dir/sweep.csv` (SweepTable) atomically after each
///   point, so a killed sweep leaves a valid table (its rest pending).
/// Returns 0 when every point completed, else the highest exit status of
/// its points (3 when one went unstable, SPEC 3.1); failed points do not
/// stop the sweep. Throws OutputError when sweep.csv cannot be written.
int run_sweep(const Sweep& sweep, const std::string& output_dir);

}  // namespace fdem
