#include "fdem/probe/sensor_recorder.hpp"

#include <array>
#include <cmath>

namespace fdem {

namespace {

std::vector<SensorPoint> locate_all(const Mesh& mesh, const std::vector<SensorPlacement>& specs) {
  std::vector<SensorPoint> s;
  for (const SensorPlacement& spec : specs) s.push_back(locate_sensor(mesh, spec));
  return s;
}

std::vector<std::string> columns(const std::vector<SensorPoint>& sensors) {
  std::vector<std::string> c{"t"};
  for (const auto& s : sensors)
    for (const char* q : {".ux", ".uy", ".vx", ".vy"}) c.push_back(s.name + q);
  return c;
}

}  // namespace

SensorRecorder::SensorRecorder(const Mesh& mesh, const std::vector<SensorPlacement>& sensors,
                               const std::array<double, 2>& window, double dt,
                               const std::string& path)
    : sensors_(locate_all(mesh, sensors)),
      peak_vy_(sensors_.size(), 0.0),
      peak_vx_(sensors_.size(), 0.0),
      csv_(path, columns(sensors_)) {
  for (const auto& s : sensors_)
    windows_.emplace_back(window, s.every * dt, 2);
  row_.reserve(1 + 4 * sensors_.size());
}

void SensorRecorder::observe(const StateView& sim) {
  const std::size_t n = sim.step_index();
  bool due = false;
  for (const auto& s : sensors_) due |= n % std::size_t(s.every) == 0;
  if (!due) return;
  row_.assign(1, sim.time());
  const double* u = sim.displacement().data();
  const double* vh = sim.velocity_half().data();
  const double* vp = sim.velocity_previous().data();
  for (std::size_t i = 0; i < sensors_.size(); ++i) {
    const auto disp = interpolate(sensors_[i], u);
    const auto a = interpolate(sensors_[i], vh), b = interpolate(sensors_[i], vp);
    const double vx = 0.5 * (a[0] + b[0]), vy = 0.5 * (a[1] + b[1]);
    row_.insert(row_.end(), {disp[0], disp[1], vx, vy});
    peak_vy_[i] = std::max(peak_vy_[i], std::abs(vy));
    peak_vx_[i] = std::max(peak_vx_[i], std::abs(vx));
    if (n % std::size_t(sensors_[i].every) == 0) windows_[i].add(row_[0], std::array{vx, vy});
  }
  csv_.row(row_);
}

void SensorRecorder::save(BinaryWriter& out) {
  out.put(peak_vy_);
  out.put(peak_vx_);
  for (const auto& w : windows_) w.save(out);
  csv_.save(out);
}

void SensorRecorder::load(BinaryReader& in) {
  in.get(peak_vy_, sensors_.size(), "sensor peaks");
  in.get(peak_vx_, sensors_.size(), "sensor peaks");
  for (auto& w : windows_) w.load(in);
  csv_.load(in);
}

}  // namespace fdem
