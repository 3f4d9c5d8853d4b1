#include "fdem/sweep/sweep.hpp"

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "fdem/core/error.hpp"
#include "fdem/core/interrupt.hpp"
#include "fdem/io/atomic_file.hpp"
#include "fdem/io/case.hpp"
#include "fdem/io/folder_lock.hpp"
#include "fdem/io/input_file.hpp"
#include "fdem/solver/run_case.hpp"
#include "fdem/sweep/sweep_table.hpp"

namespace fdem {
namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

/// The text of `path`, or nullopt when it is not a readable regular file
/// (InputFile: a FIFO planted in a point's folder is not waited on).
std::optional<std::string> read_text(const fs::path& path) {
  try {
    return read_input_file(path.string(), "file", kMaxTomlBytes);
  } catch (const InputError&) {
    return std::nullopt;
  }
}

/// The folder's summary.json, or null when it is absent or not JSON.
Json read_summary(const fs::path& dir) {
  const std::optional<std::string> text = read_text(dir / "summary.json");
  if (!text) return nullptr;
  Json j = Json::parse(*text, nullptr, false);
  return j.is_discarded() ? Json() : j;
}

/// A point is finished when its run completed from the same resolved case.
bool finished(const fs::path& dir, const Json& summary, const std::string& resolved) {
  return summary.is_object() && summary.value("complete", false) &&
         read_text(dir / "case.resolved.toml") == resolved;
}

/// A point can resume when its folder holds a checkpoint of the same
/// resolved case (run_case verifies the checkpoint itself).
bool resumable(const fs::path& dir, const std::string& resolved) {
  return fs::exists(checkpoint_path(dir.string())) &&
         read_text(dir / "case.resolved.toml") == resolved;
}

}  // namespace

int run_sweep(const Sweep& sweep, const std::string& output_dir) {
  std::vector<Case> cases;
  std::vector<std::string> resolved(sweep.points.size());
  for (std::size_t i = 0; i < sweep.points.size(); ++i) {
    const SweepPoint& p = sweep.points[i];
    try {
      cases.push_back(read_case(sweep.base, point_overrides(sweep, p), &resolved[i]));
    } catch (const InputError& e) {
      throw InputError(sweep.source + ": point " + p.id + ": " + e.what());
    }
  }

  std::error_code ec;
  check_folder_unlocked(output_dir);
  fs::create_directories(output_dir, ec);
  if (ec) throw OutputError("cannot create output folder '" + output_dir + "': " + ec.message());
  const FolderLock lock(output_dir);  // one sweep a folder; each point's run locks its own
  const std::string table_path = output_dir + "/sweep.csv";
  SweepTable table(sweep);
  write_file_atomic(table_path, table.csv());

  int worst = exit_ok;
  std::size_t skipped = 0, failed = 0;
  const std::size_t n = sweep.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (interrupt_signal() != 0) {
      std::fprintf(stderr, "fdem sweep: interrupted before point %s\n", sweep.points[i].id.c_str());
      return exit_interrupted;
    }
    const fs::path dir = fs::path(output_dir) / sweep.points[i].id;
    const std::string tag = "fdem sweep: [" + std::to_string(i + 1) + "/" + std::to_string(n) +
                            "] " + sweep.points[i].id;
    Json summary = read_summary(dir);
    int status = exit_ok;
    if (finished(dir, summary, resolved[i])) {
      std::fprintf(stderr, "%s: complete, skipped\n", tag.c_str());
      ++skipped;
    } else {
      RunOptions options;
      options.output_dir = dir.string();
      options.resolved_toml = resolved[i];
      options.resume = resumable(dir, resolved[i]);
      std::fprintf(stderr, "%s: %s\n", tag.c_str(),
                   options.resume ? "resuming from its checkpoint" : "running");
      status = run_case(cases[i], options);
      if (status == exit_interrupted) {
        write_file_atomic(table_path, table.csv());
        std::fprintf(stderr, "fdem sweep: interrupted at point %s; run the sweep again to resume\n",
                     sweep.points[i].id.c_str());
        return status;
      }
      // A point refused before it touched its folder leaves an earlier
      // run's summary there, which is not this point's.
      summary = read_text(dir / "case.resolved.toml") == resolved[i] ? read_summary(dir) : Json();
      if (status != exit_ok) {
        std::fprintf(stderr, "%s: failed with exit status %d\n", tag.c_str(), status);
        ++failed;
      }
    }
    worst = std::max(worst, status);
    table.record(i, status, summary);
    write_file_atomic(table_path, table.csv());
  }
  std::fprintf(stderr, "fdem sweep: %zu points: %zu complete (%zu skipped), %zu failed; table %s\n",
               n, n - failed, skipped, failed, table_path.c_str());
  return worst;
}

}  // namespace fdem
