#pragma once
// Comparing two run folders as outputs: the kill-and-resume tests (issue 6)
// and the one-writer tests (issue 13).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "support/run_fdem.hpp"

namespace fdem::test {

/// summary.json of `dir` without what differs between equal runs: the
/// timings and the checkpoint log.
inline nlohmann::json summary_numbers(const std::filesystem::path& dir) {
  nlohmann::json j = nlohmann::json::parse(read(dir / "summary.json"));
  j.erase("performance");
  j.erase("checkpoint");
  return j;
}

/// Every file of a run's output in `a` is byte for byte the same in `b`:
/// `files` of them, the checkpoint, the lock file (a pid) and summary.json
/// aside, which must hold the same numbers but for timings.
inline void expect_same_outputs(const std::filesystem::path& a, const std::filesystem::path& b,
                                std::size_t files) {
  namespace fs = std::filesystem;
  std::size_t compared = 0;
  for (const auto& entry : fs::recursive_directory_iterator(a)) {
    if (!entry.is_regular_file()) continue;
    const fs::path rel = fs::relative(entry.path(), a);
    if (rel == "summary.json" || rel == "checkpoint.bin" || rel == "fdem.lock") continue;
    ASSERT_TRUE(fs::exists(b / rel)) << rel;
    EXPECT_TRUE(read(entry.path()) == read(b / rel)) << rel << " differs";
    ++compared;
  }
  EXPECT_EQ(compared, files);
  EXPECT_EQ(summary_numbers(a), summary_numbers(b));
  EXPECT_FALSE(fs::exists(b / "checkpoint.bin.tmp"));
}

}  // namespace fdem::test
