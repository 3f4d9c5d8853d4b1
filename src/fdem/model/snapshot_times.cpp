#include "fdem/model/snapshot_times.hpp"

#include "fdem/core/error.hpp"
#include "fdem/core/short_number.hpp"

namespace fdem {

namespace {

std::string seconds(double t) { return seconds_text(t, 10); }

}  // namespace

std::optional<SnapshotSchedule> snapshot_schedule(const Case& c, double dt, std::size_t steps) {
  const OutputSpec& o = c.output;
  if (o.fields_every > 0)
    return SnapshotSchedule::every_steps(std::size_t(o.fields_every), o.fields_window);
  if (o.fields_period) {
    if (*o.fields_period < dt)
      throw InputError("output.fields_period: " + seconds(*o.fields_period) +
                       " is shorter than the time step dt = " + seconds(dt) +
                       ": two snapshots would fall on one step; give a period >= dt");
    return SnapshotSchedule::periodic(*o.fields_period, o.fields_window);
  }
  if (!o.fields_times) return std::nullopt;
  const std::vector<double>& times = *o.fields_times;
  for (std::size_t k = 0; k < times.size(); ++k) {
    const std::size_t n = first_step_at(times[k], dt);
    if (n >= steps)
      throw InputError("output.fields_times: " + seconds(times[k]) +
                       " is after the run's last step, t = " +
                       seconds(double(steps - 1) * dt) + " (dt = " + seconds(dt) + ")");
    if (k > 0 && n == first_step_at(times[k - 1], dt))
      throw InputError("output.fields_times: " + seconds(times[k - 1]) + " and " +
                       seconds(times[k]) + " fall on the same step " + std::to_string(n) +
                       " (dt = " + seconds(dt) + "); give times at least dt apart");
  }
  return SnapshotSchedule::at_times(times);
}

}  // namespace fdem
