#pragma once
/// \file The snapshot schedule of a case's [output] once the time step is
/// known (output.fields_every, fields_times, fields_period).
#include <cstddef>
#include <optional>

#include "fdem/io/case.hpp"
#include "fdem/probe/snapshot_schedule.hpp"

namespace fdem {

/// The schedule of the validated case `c` in a run of `steps` steps of dt
/// [s]; nullopt when it writes no snapshots. Throws InputError naming
/// output.fields_times when two of its times fall on one step or one is
/// after the last step, (steps - 1) dt, and naming output.fields_period
/// when the period is shorter than dt.
std::optional<SnapshotSchedule> snapshot_schedule(const Case& c, double dt, std::size_t steps);

}  // namespace fdem
