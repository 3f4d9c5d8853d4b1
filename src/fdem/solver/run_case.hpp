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
  int threads = 0;            ///< OpenMP threads, 0 = OpenMP's default
  bool quiet = false;         ///< no progress line on stderr
};

/// Runs `c` and writes its output folder (SPEC 3.3). summary.json is
/// written at the start marked "complete": false and rewritten at the end;
/// on an error it keeps "complete": false and gains "error". Returns the
/// exit status of SPEC 3.1 (0, 2 bad input, 3 unstable, 4 unwritable
/// output) after printing the message to stderr.
int run_case(const Case& c, const RunOptions& options);

}  // namespace fdem
