#include "fdem/contact/friction_history.hpp"

#include <algorithm>
#include <utility>

namespace fdem {

FrictionHistory::FrictionHistory(std::vector<int32_t> points)
    : points_(std::move(points)), offset_(1, 0) {}

void FrictionHistory::remap(const std::vector<Couple>& couples) {
  const std::size_t n = couples.size();
  new_keys_.assign(couples.begin(), couples.end());
  new_offset_.resize(n + 1);
  new_offset_[0] = 0;
  for (std::size_t c = 0; c < n; ++c)
    new_offset_[c + 1] = new_offset_[c] + points_[couples[c].first] + points_[couples[c].second];
  new_d_.assign(std::size_t(new_offset_[n]), 0.0);
  new_live_.assign(n, 0);
  // Merge of two ascending lists: linear in their lengths.
  std::size_t old = 0;
  for (std::size_t c = 0; c < n; ++c) {
    while (old < keys_.size() && keys_[old] < couples[c]) ++old;
    if (old < keys_.size() && keys_[old] == couples[c]) {
      std::copy(d_.begin() + offset_[old], d_.begin() + offset_[old + 1],
                new_d_.begin() + new_offset_[c]);
      new_live_[c] = live_[old];
    }
  }
  std::swap(keys_, new_keys_);
  std::swap(offset_, new_offset_);
  std::swap(d_, new_d_);
  std::swap(live_, new_live_);
}

void FrictionHistory::save(BinaryWriter& out) const {
  out.put(keys_);
  out.put(d_);
  out.put(live_);
}

void FrictionHistory::load(BinaryReader& in) {
  std::vector<Couple> keys;
  in.get(keys);
  for (const Couple& k : keys)
    if (k.first < 0 || k.second <= k.first || std::size_t(k.second) >= points_.size())
      in.fail("a friction-history couple names no discrete element of this mesh");
  remap(keys);
  in.get(d_, d_.size(), "friction-history entries");
  in.get(live_, live_.size(), "friction-history couple flags");
}

std::size_t FrictionHistory::nonzero_count() const {
  return std::size_t(std::count_if(d_.begin(), d_.end(), [](double d) { return d != 0.0; }));
}

}  // namespace fdem
