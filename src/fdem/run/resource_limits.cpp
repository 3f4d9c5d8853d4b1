#include "fdem/run/resource_limits.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "fdem/core/error.hpp"
#include "fdem/model/snapshot_times.hpp"

namespace fdem {

namespace {

constexpr double kNumber = 24;  ///< bytes of one number in a CSV file

std::string bytes_text(double bytes) {
  std::ostringstream o;
  o.precision(3);
  if (bytes >= 1e9)
    o << bytes / 1e9 << " GB";
  else if (bytes >= 1e6)
    o << bytes / 1e6 << " MB";
  else
    o << bytes / 1e3 << " kB";
  return o.str();
}

/// Rows of a file written every `every` steps from step 0 in `steps` steps.
double rows(std::size_t steps, int every) {
  return std::ceil(double(steps) / double(std::max(every, 1)));
}

void refuse_elements(const Case& c, double elements, const std::string& how) {
  std::ostringstream msg;
  msg.precision(4);
  msg << how << " " << elements << " elements, above limits.max_elements = "
      << c.limits.max_elements << "; raise limits.max_elements";
  if (c.geometry.mesh.empty()) msg << " or use a coarser geometry.mesh_size";
  throw InputError(msg.str());
}

}  // namespace

void check_planned_mesh(const Case& c) {
  if (!c.geometry.mesh.empty()) return;
  const GeometrySpec& g = c.geometry;
  const double elements = g.width * g.height / (std::sqrt(3.0) / 4.0 * g.mesh_size * g.mesh_size);
  if (elements > double(c.limits.max_elements)) {
    std::ostringstream how;
    how.precision(4);
    how << "geometry.mesh_size = " << g.mesh_size << " m would mesh the plate into about";
    refuse_elements(c, std::round(elements), how.str());
  }
}

void check_mesh_size(const Case& c, const Mesh& mesh) {
  if (mesh.element_count() > std::size_t(c.limits.max_elements))
    refuse_elements(c, double(mesh.element_count()), "the mesh has");
}

OutputEstimate estimate_output(const Case& c, const Simulation& sim) {
  const std::size_t steps = sim.total_steps();
  OutputEstimate e;
  if (const auto schedule = snapshot_schedule(c, sim.dt(), steps)) {
    e.snapshots = schedule->count(steps, sim.dt());
    // The raw appended VTU (docs/vtu-fields.md): per node the points, the
    // displacement and the velocity (3 doubles each), with contact the
    // contact force (3) and in_contact (1 byte), and 3 tags (Int32); per
    // element 3 node indices (Int32), an offset (Int64), a type (1 byte),
    // the stress tensor (6 doubles), von Mises (1) and the region (Int32);
    // the XML and the names, a few kB.
    const std::size_t nodes = sim.mesh().node_count(), elements = sim.mesh().element_count();
    const double per_node = 9 * 8.0 + 3 * 4.0 + (sim.contact() ? 3 * 8.0 + 1 : 0);
    const double per_element = 3 * 4.0 + 8 + 1 + 7 * 8.0 + 4;
    if (e.snapshots > 0) e.snapshot = 4096 + per_node * double(nodes) + per_element * double(elements);
  }
  int sensor_every = 0;
  for (const SensorSpec& s : c.sensors)
    sensor_every = sensor_every ? std::min(sensor_every, s.every) : s.every;
  if (sensor_every)
    e.sensors = rows(steps, sensor_every) * kNumber * double(1 + 4 * c.sensors.size());
  e.energy = rows(steps, c.output.energy_every) * kNumber * 7;
  const double cracks = double(sim.mesh().cracks.size());
  e.cracks = cracks * rows(steps, c.monitors.every) * kNumber * (2.0 * c.monitors.crack_pairs + 3);
  double line_points = 0;
  for (const SensorLineSpec& l : c.sensor_lines) {
    e.lines += rows(steps, l.every) * kNumber * double(1 + l.points);
    line_points += l.points;
  }
  if (c.analysis.fundamental)
    e.harmonics =
        kNumber * c.analysis.harmonics *
        (2.0 * double(c.sensors.size()) + 2.0 * c.monitors.crack_pairs * cracks + line_points);
  return e;
}

void check_output_size(const Case& c, const Simulation& sim) {
  const OutputEstimate e = estimate_output(c, sim);
  const double limit = c.limits.max_output_bytes;
  if (e.total() <= limit) return;
  std::ostringstream msg;
  msg.precision(4);
  msg << "the run would write about " << bytes_text(e.total()) << " in " << sim.total_steps()
      << " steps of " << sim.dt() << " s (";
  if (e.snapshots > 0)
    msg << "fields/*.vtu: " << e.snapshots << " snapshots of about " << bytes_text(e.snapshot)
        << ", ";
  msg << "sensors.csv: " << bytes_text(e.sensors) << ", energy.csv: " << bytes_text(e.energy);
  if (e.cracks > 0) msg << ", crack_*.csv: " << bytes_text(e.cracks);
  if (e.lines > 0) msg << ", line_*.csv: " << bytes_text(e.lines);
  if (e.harmonics > 0) msg << ", harmonics in summary.json: " << bytes_text(e.harmonics);
  msg << "), above limits.max_output_bytes = " << limit << "; raise limits.max_output_bytes, or ";
  const double largest = std::max(
      {double(e.snapshots) * e.snapshot, e.sensors, e.energy, e.cracks, e.lines, e.harmonics});
  if (largest == e.harmonics)
    msg << "ask for fewer than analysis.harmonics = " << c.analysis.harmonics;
  else if (largest == e.cracks)
    msg << "monitor fewer than monitors.crack_pairs = " << c.monitors.crack_pairs
        << " pairs per crack, or less often with a larger monitors.every";
  else if (largest == e.lines)
    msg << "give the sensor lines fewer sensor_lines.<i>.points, or sample them less often "
           "with a larger sensor_lines.<i>.every";
  else if (largest == e.sensors)
    msg << "sample the sensors less often with a larger sensors.<i>.every";
  else if (largest == e.energy)
    msg << "write energy.csv less often with a larger output.energy_every";
  else
    msg << (c.output.fields_period ? "write fewer snapshots with a larger output.fields_period"
            : c.output.fields_times    ? "ask for fewer output.fields_times"
                                       : "write fewer snapshots with a larger output.fields_every");
  throw InputError(msg.str());
}

}  // namespace fdem
