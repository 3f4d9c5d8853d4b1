#include "fdem/probe/window_record.hpp"

#include <algorithm>

#include "fdem/spectral/sample_window.hpp"

namespace fdem {

WindowRecord::WindowRecord(const std::array<double, 2>& window, double sample_dt,
                           std::size_t channels)
    : window_(window), sample_dt_(sample_dt), channels_(channels) {
  const auto [i0, i1] = grid_window(0.0, sample_dt, window);
  const std::size_t count = std::size_t(std::max(i1 - i0, 0LL));
  times_.reserve(count);
  for (auto& c : channels_) c.reserve(count);
}

void WindowRecord::add(double t, std::span<const double> values) {
  if (!in_window(t, window_, sample_dt_)) return;
  times_.push_back(t);
  for (std::size_t c = 0; c < channels_.size(); ++c) channels_[c].push_back(values[c]);
}

void WindowRecord::save(BinaryWriter& out) const {
  out.put(uint64_t(channels_.size()));
  out.put(times_);
  for (const auto& c : channels_) out.put(c);
}

void WindowRecord::load(BinaryReader& in) {
  in.expect(channels_.size(), "window channels");
  in.get(times_);
  for (auto& c : channels_) in.get(c, times_.size(), "window samples");
}

}  // namespace fdem
