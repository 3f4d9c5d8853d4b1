#include "fdem/contact/couple_share.hpp"

#include <algorithm>
#include <numeric>
#include <span>

#include "fdem/core/mpi_world.hpp"

namespace fdem {

namespace {

/// One couple's record: its index, the 12 forces, potential, dissipated,
/// active, capped and touched (integers below 2^53 travel exactly as doubles).
constexpr std::size_t kRecord = 18;

void pack(std::size_t c, const CoupleForces& r, std::vector<double>& out) {
  out.push_back(double(c));
  for (const auto& node : r.first) out.insert(out.end(), {node[0], node[1]});
  for (const auto& node : r.second) out.insert(out.end(), {node[0], node[1]});
  out.insert(out.end(), {r.potential, r.dissipated, double(r.active), double(r.capped),
                         double(r.touched)});
}

void unpack(const double* in, std::vector<CoupleForces>& results) {
  CoupleForces& r = results[std::size_t(in[0])];
  const double* f = in + 1;
  for (auto& node : r.first) node[0] = *f++, node[1] = *f++;
  for (auto& node : r.second) node[0] = *f++, node[1] = *f++;
  r.potential = f[0];
  r.dissipated = f[1];
  r.active = uint32_t(f[2]);
  r.capped = uint32_t(f[3]);
  r.touched = uint8_t(f[4]);
}

}  // namespace

int expected_records(std::size_t last) { return int(last + last / 8 + 2); }

std::vector<int32_t> balanced_first_bounds(const std::vector<Couple>& couples, int ranks,
                                           std::size_t elements) {
  std::vector<int32_t> bounds(std::size_t(ranks) + 1, 0);
  bounds.back() = int32_t(elements);
  const std::size_t m = couples.size();
  for (int r = 1; r < ranks; ++r) {
    const std::size_t k = std::size_t(r) * m / std::size_t(ranks);
    const int32_t at = k < m ? couples[k].first : int32_t(elements);
    bounds[std::size_t(r)] = std::max(at, bounds[std::size_t(r) - 1]);
  }
  return bounds;
}

CoupleShare::CoupleShare(int rank, int ranks, std::size_t elements)
    : rank_(rank), ranks_(ranks), elements_(elements), lengths_(std::size_t(ranks)) {}

std::pair<std::size_t, std::size_t> CoupleShare::range_of(const std::vector<Couple>& couples,
                                                          int r) const {
  const auto before = [&](int32_t bound) {
    return std::size_t(std::partition_point(couples.begin(), couples.end(),
                                            [&](const Couple& c) { return c.first < bound; }) -
                       couples.begin());
  };
  return {before(bounds_[std::size_t(r)]), before(bounds_[std::size_t(r) + 1])};
}

std::pair<std::size_t, std::size_t> CoupleShare::own_couples(const std::vector<Couple>& couples) {
  if (ranks_ > 1 && !divided() && couples.size() >= kCouplesDividedMin)
    bounds_ = balanced_first_bounds(couples, ranks_, elements_);
  if (!divided()) return {0, couples.size()};
  // The most each rank can send: a record for each of its couples.
  room_.resize(std::size_t(ranks_));
  for (int r = 0; r < ranks_; ++r) {
    const auto [first, last] = range_of(couples, r);
    room_[std::size_t(r)] = int((last - first) * kRecord);
  }
  return range_of(couples, rank_);
}

void CoupleShare::exchange(std::size_t first, std::size_t last,
                           std::vector<CoupleForces>& results) {
  if (!divided()) return;
  mine_.clear();
  for (std::size_t c = first; c < last; ++c)
    if (results[c].touched) pack(c, results[c], mine_);
  for (std::size_t c = 0; c < results.size(); ++c)
    if (c < first || c >= last) results[c].touched = 0;
  const auto unpack_all = [&](const double* from, std::size_t records) {
    for (std::size_t k = 0; k < records; ++k) unpack(from + k * kRecord, results);
  };
  if (ranks_ <= kDirectRanks) {
    // Point to point in one round, the lengths read off the messages: the
    // collective costs several times more for such short messages
    // (core/mpi_world.hpp), and a round of counts first as much again.
    all_.resize(std::size_t(std::accumulate(room_.begin(), room_.end(), 0)));
    gather_probed_from_peers(mine_, all_, room_, lengths_);
    const double* piece = all_.data();
    for (int r = 0; r < ranks_; ++r) {
      if (r != rank_) unpack_all(piece, std::size_t(lengths_[std::size_t(r)]) / kRecord);
      piece += room_[std::size_t(r)];
    }
    return;
  }
  // By MPI_Allgatherv, in one round when no rank has more records than the
  // last step let the others expect of it: each rank's count, then up to
  // its expected records, padded to them; the rest, if any, in a second.
  const std::size_t count = mine_.size() / kRecord;
  expected_.resize(std::size_t(ranks_), 0);
  const auto first_records = [&](int r, std::size_t n) {
    return std::min(n, std::size_t(expected_[std::size_t(r)]));
  };
  std::size_t total = 0;
  for (int r = 0; r < ranks_; ++r) {
    lengths_[std::size_t(r)] = 1 + expected_[std::size_t(r)] * int(kRecord);
    total += std::size_t(lengths_[std::size_t(r)]);
  }
  piece_.assign(std::size_t(lengths_[std::size_t(rank_)]), 0.0);
  piece_[0] = double(count);
  std::copy_n(mine_.begin(), first_records(rank_, count) * kRecord, piece_.begin() + 1);
  all_.resize(total);
  gather_from_ranks(piece_, all_, lengths_);
  counts_.resize(std::size_t(ranks_));
  const double* piece = all_.data();
  bool more = false;
  for (int r = 0; r < ranks_; ++r) {
    const auto n = std::size_t(piece[0]);
    counts_[std::size_t(r)] = double(n);
    if (r != rank_) unpack_all(piece + 1, first_records(r, n));
    more |= n > first_records(r, n);
    piece += lengths_[std::size_t(r)];
  }
  if (more) {
    total = 0;
    for (int r = 0; r < ranks_; ++r) {
      const auto n = std::size_t(counts_[std::size_t(r)]);
      lengths_[std::size_t(r)] = int((n - first_records(r, n)) * kRecord);
      total += std::size_t(lengths_[std::size_t(r)]);
    }
    all_.resize(total);
    const std::size_t sent = first_records(rank_, count) * kRecord;
    gather_from_ranks(std::span(mine_).subspan(sent), all_, lengths_);
    piece = all_.data();
    for (int r = 0; r < ranks_; ++r) {
      if (r != rank_) unpack_all(piece, std::size_t(lengths_[std::size_t(r)]) / kRecord);
      piece += lengths_[std::size_t(r)];
    }
  }
  for (int r = 0; r < ranks_; ++r)
    expected_[std::size_t(r)] = expected_records(std::size_t(counts_[std::size_t(r)]));
}

void CoupleShare::gather_history(const std::vector<Couple>& couples, FrictionHistory& history) {
  if (!divided()) return;
  std::size_t total = 0;
  for (int r = 0; r < ranks_; ++r) {
    const auto [first, last] = range_of(couples, r);
    std::size_t length = 0;
    for (std::size_t c = first; c < last; ++c) length += 1 + history.entry_count(c);
    lengths_[std::size_t(r)] = int(length);
    total += length;
  }
  mine_.clear();
  const auto [first, last] = range_of(couples, rank_);
  for (std::size_t c = first; c < last; ++c) {
    mine_.push_back(double(history.live(c)));
    mine_.insert(mine_.end(), history.entries(c), history.entries(c) + history.entry_count(c));
  }
  all_.resize(total);
  gather_from_ranks(mine_, all_, lengths_);
  const double* in = all_.data();
  for (int r = 0; r < ranks_; ++r) {
    const auto [from, to] = range_of(couples, r);
    if (r == rank_) {
      in += lengths_[std::size_t(r)];
      continue;
    }
    for (std::size_t c = from; c < to; ++c) {
      history.live(c) = uint8_t(*in++);
      std::copy(in, in + history.entry_count(c), history.entries(c));
      in += history.entry_count(c);
    }
  }
}

}  // namespace fdem
