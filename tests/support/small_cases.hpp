#pragma once
// The small test cases of tests/cases, and the long variant of the cracked
// one that the kill, resume and one-writer tests run.
#include <filesystem>
#include <string>

namespace fdem::test {

inline const std::string kCracked =
    (std::filesystem::path(FDEM_TEST_DATA) / "small_cracked.toml").string();
inline const std::string kPlate =
    (std::filesystem::path(FDEM_TEST_DATA) / "small_plate.toml").string();

/// The cracked plate for 0.5-5 s: 49,934 steps with clapping and rubbing
/// faces (friction history), 5 VTU snapshots (the first at step 0), and a
/// checkpoint every 0.02 s of wall time, so the first one comes long before
/// the end. A crack-monitor row every step fills the 64 KiB buffer of
/// crack_mid.csv every 160 steps (1-5 ms), so a run killed between two
/// checkpoints has rows on disk past the last one, which a resume must cut.
inline const std::string kLong =
    "--quiet --threads 1 --set time.duration=6e-4 --set output.fields_every=10000 "
    "--set output.checkpoint_every=0.02 --set monitors.every=1";
/// The outputs of kCracked with kLong: case.resolved.toml, sensors.csv,
/// energy.csv, crack_mid.csv, spectrum.csv, fields.pvd and 5 snapshots.
constexpr std::size_t kLongFiles = 11;

}  // namespace fdem::test
