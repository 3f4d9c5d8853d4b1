#pragma once
// What the two split tools (domain_split_stats, metis_split_stats) share:
// their command line and the model they build, as `fdem run` does (mesh
// from the cache), with its probes, so that the shared nodes are a run's.
//   TOOL CASE [--set key=value ...] -- R1 R2 ...
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "fdem/core/execution_context.hpp"
#include "fdem/model/case_input.hpp"
#include "fdem/model/mesh_builder.hpp"
#include "fdem/model/model_builder.hpp"
#include "fdem/solver/simulation.hpp"

namespace fdem::bench {

struct SplitToolArgs {
  std::string case_file;
  std::vector<std::string> overrides;
  std::vector<int> ranks;  ///< empty: the command line is wrong
};

inline SplitToolArgs split_tool_args(int argc, char** argv) {
  SplitToolArgs a;
  if (argc < 2) return a;
  a.case_file = argv[1];
  bool after_dash = false;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--")
      after_dash = true;
    else if (after_dash)
      a.ranks.push_back(std::atoi(arg.c_str()));
    else if (arg == "--set" && i + 1 < argc)
      a.overrides.push_back(argv[++i]);
  }
  return a;
}

/// The case's simulation on one thread, with its probes writing into a
/// scratch folder named after `tool`.
struct SplitToolModel {
  SplitToolModel(const SplitToolArgs& a, const std::string& tool)
      : c(read_case(a.case_file, a.overrides, &resolved)),
        sim(std::make_unique<Simulation>(build_simulation_parts(c, build_mesh(c)), exec)),
        probes(build_probes(
            c, *sim, (std::filesystem::temp_directory_path() / ("fdem_" + tool)).string())) {}

  std::string resolved;
  Case c;
  ExecutionContext exec{1};
  std::unique_ptr<Simulation> sim;
  Probes probes;
};

}  // namespace fdem::bench
