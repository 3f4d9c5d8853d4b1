#include "fdem/contact/broad_phase.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace fdem {

void element_boxes(const DiscreteElements& d, const double* reference, const double* u,
                   double margin, std::vector<Box>& boxes) {
  boxes.resize(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) boxes[i] = element_box(d, i, reference, u, margin);
}

std::vector<Couple> brute_force_couples(const std::vector<Box>& boxes,
                                        const std::vector<std::array<int32_t, 3>>& nodes) {
  std::vector<Couple> couples;
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t j = i + 1; j < boxes.size(); ++j)
      if (boxes_overlap(boxes[i], boxes[j]) && !share_node(nodes[i], nodes[j]))
        couples.push_back({int32_t(i), int32_t(j)});
  return couples;
}

namespace {

constexpr uint64_t kEmpty = ~uint64_t(0);

/// Cell coordinates stay below 2^30, so that (ix, iy) packs into 64 bits
/// and never equals kEmpty.
constexpr double kMaxCells = 1073741824.0;

/// A 64-bit mix (the finaliser of MurmurHash3): neighbouring cells land in
/// unrelated slots.
inline uint64_t mix(uint64_t k) {
  k ^= k >> 33;
  k *= 0xff51afd7ed558ccdULL;
  k ^= k >> 33;
  k *= 0xc4ceb9fe1a85ec53ULL;
  k ^= k >> 33;
  return k;
}

}  // namespace

int32_t CellSearch::cell_id(uint32_t ix, uint32_t iy) {
  if (dense_rows_ > 0) {
    int32_t& id = dense_[std::size_t(ix) * dense_rows_ + iy];
    if (id < 0) {
      id = int32_t(cell_start_.size());
      cell_start_.push_back(0);  // a count for now; prefix sums later
    }
    return id;
  }
  const uint64_t key = (uint64_t(ix) << 32) | iy;
  const uint64_t mask = table_key_.size() - 1;
  for (uint64_t slot = mix(key) & mask;; slot = (slot + 1) & mask) {
    if (table_key_[slot] == key) return table_cell_[slot];
    if (table_key_[slot] == kEmpty) {
      table_key_[slot] = key;
      table_cell_[slot] = int32_t(cell_start_.size());
      cell_start_.push_back(0);  // a count for now; prefix sums later
      return table_cell_[slot];
    }
  }
}

// Why the result is exactly the brute-force set. Every box is mapped to all
// the cells it overlaps, so two overlapping boxes share at least the cell
// that holds the lower-left corner (max x0, max y0) of their intersection.
// The pair is accepted only while visiting that one cell, so it is found
// once and needs no deduplication. Cell indices are floor((x - origin) /
// side), monotone in x, and max(x0_i, x0_j) is one of the two corners, so
// that cell is (max(ix0_i, ix0_j), max(iy0_i, iy0_j)) exactly, with no new
// rounding. The grid only decides which pairs are looked at; which pairs are
// accepted depends on the boxes alone, so any cell side is correct, and the
// side >= largest box (SPEC 1.4) keeps every box within 2 x 2 cells.
void CellSearch::find(const std::vector<Box>& boxes,
                      const std::vector<std::array<int32_t, 3>>& nodes,
                      std::vector<Couple>& couples) {
  couples.clear();
  const std::size_t n = boxes.size();
  cell_start_.clear();
  if (n == 0) return;
  double ox = boxes[0].x0, oy = boxes[0].y0, ex = boxes[0].x1, ey = boxes[0].y1, side = 0;
  for (const Box& b : boxes) {
    ox = std::min(ox, b.x0), oy = std::min(oy, b.y0);
    ex = std::max(ex, b.x1), ey = std::max(ey, b.y1);
    side = std::max({side, b.x1 - b.x0, b.y1 - b.y0});
  }
  // A coarser grid for an absurdly spread set keeps the packed keys valid;
  // a zero side (point boxes) falls back to the extent.
  side = std::max({side, (ex - ox) / kMaxCells, (ey - oy) / kMaxCells});
  if (!(side > 0)) side = 1.0;
  cell_size_ = side;
  const double inv = 1.0 / side;

  // The occupied cells are looked up in a dense array over the bounding
  // box when it holds few cells (a compact set: better locality), else in
  // a hash table with load factor <= 1/2 (a spread set): either way the
  // cost is linear in n.
  const double columns = std::floor((ex - ox) * inv) + 1, rows = std::floor((ey - oy) * inv) + 1;
  if (columns * rows <= double(4 * n + 64)) {
    dense_rows_ = uint32_t(rows);
    dense_.assign(std::size_t(columns * rows), -1);
  } else {
    dense_rows_ = 0;
    const std::size_t capacity = std::bit_ceil(std::max<std::size_t>(64, 8 * n));
    table_key_.assign(capacity, kEmpty);
    table_cell_.resize(capacity);
  }
  range_.resize(n);
  entry_begin_.resize(n + 1);
  entry_cell_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const Box& b = boxes[i];
    auto& r = range_[i];
    r = {uint32_t(std::floor((b.x0 - ox) * inv)), uint32_t(std::floor((b.y0 - oy) * inv)),
         uint32_t(std::floor((b.x1 - ox) * inv)), uint32_t(std::floor((b.y1 - oy) * inv))};
    entry_begin_[i] = int32_t(entry_cell_.size());
    for (uint32_t ix = r[0]; ix <= r[2]; ++ix)
      for (uint32_t iy = r[1]; iy <= r[3]; ++iy) entry_cell_.push_back(cell_id(ix, iy));
  }
  entry_begin_[n] = int32_t(entry_cell_.size());

  // Counting sort of the entries by cell; elements enter in ascending order,
  // so every cell's list is ascending.
  const std::size_t cells = cell_start_.size();
  for (int32_t c : entry_cell_) ++cell_start_[c];
  cell_start_.push_back(0);
  int32_t sum = 0;
  for (std::size_t c = 0; c <= cells; ++c) {
    const int32_t count = cell_start_[c];
    cell_start_[c] = sum;
    sum += count;
  }
  cell_fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
  cell_element_.resize(entry_cell_.size());
  for (std::size_t i = 0; i < n; ++i)
    for (int32_t e = entry_begin_[i]; e < entry_begin_[i + 1]; ++e)
      cell_element_[cell_fill_[entry_cell_[e]]++] = int32_t(i);

  for (std::size_t i = 0; i < n; ++i) {
    const auto& ri = range_[i];
    partners_.clear();
    int32_t e = entry_begin_[i];
    for (uint32_t ix = ri[0]; ix <= ri[2]; ++ix)
      for (uint32_t iy = ri[1]; iy <= ri[3]; ++iy, ++e) {
        const int32_t c = entry_cell_[e];
        for (int32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
          const int32_t j = cell_element_[k];
          if (j <= int32_t(i)) continue;
          const auto& rj = range_[j];
          if (std::max(ri[0], rj[0]) != ix || std::max(ri[1], rj[1]) != iy) continue;
          if (boxes_overlap(boxes[i], boxes[j]) && !share_node(nodes[i], nodes[j]))
            partners_.push_back(j);
        }
      }
    // A handful of partners: insertion sort.
    for (std::size_t a = 1; a < partners_.size(); ++a)
      for (std::size_t b = a; b > 0 && partners_[b] < partners_[b - 1]; --b)
        std::swap(partners_[b], partners_[b - 1]);
    for (int32_t j : partners_) couples.push_back({int32_t(i), j});
  }
}

BroadPhase::BroadPhase(const DiscreteElements& d, const double* reference, double skin)
    : d_(d), reference_(reference), skin_(skin), u_rebuild_(2 * d.surface_nodes.size(), 0.0) {}

// The Verlet factor 1/2. Until the next rebuild every node stays within
// skin/2 of where it was at the last one, so every element's current box
// lies inside its box at that rebuild grown by skin/2 on each side: the
// boxes the list was built from. A target point can only be inside a
// contactor if their current boxes overlap, so every couple that can touch
// before the next rebuild is in the list. Both elements of a couple may
// move towards each other, each by skin/2: together they close a gap of one
// skin.
namespace {

/// Whether the surface node at position k has moved more than skin/2 from
/// where it was at the last rebuild.
bool moved_past(const DiscreteElements& d, const double* u, const std::vector<double>& at_rebuild,
                std::size_t k, double limit) {
  const int32_t n = d.surface_nodes[k];
  const double dx = u[2 * n] - at_rebuild[2 * k], dy = u[2 * n + 1] - at_rebuild[2 * k + 1];
  return dx * dx + dy * dy > limit;
}

}  // namespace

bool BroadPhase::needs_rebuild(const double* u) const {
  if (!built_) return true;
  const double limit = 0.25 * skin_ * skin_;  // (skin/2)^2
  for (std::size_t k = 0; k < d_.surface_nodes.size(); ++k)
    if (moved_past(d_, u, u_rebuild_, k, limit)) return true;
  return false;
}

bool BroadPhase::needs_rebuild(const double* u, const std::vector<int32_t>& surface) const {
  if (!built_) return true;
  const double limit = 0.25 * skin_ * skin_;
  for (const int32_t k : surface)
    if (moved_past(d_, u, u_rebuild_, std::size_t(k), limit)) return true;
  return false;
}

void BroadPhase::rebuild(const double* u) {
  for (std::size_t k = 0; k < d_.surface_nodes.size(); ++k) {
    const int32_t n = d_.surface_nodes[k];
    u_rebuild_[2 * k] = u[2 * n];
    u_rebuild_[2 * k + 1] = u[2 * n + 1];
  }
  element_boxes(d_, reference_, u, 0.5 * skin_, boxes_);
  search_.find(boxes_, d_.nodes, couples_);
  built_ = true;
  ++rebuilds_;
}

void BroadPhase::save(BinaryWriter& out) const {
  out.put(built_);
  out.put(uint64_t(rebuilds_));
  out.put(u_rebuild_);
  out.put(boxes_);
  out.put(couples_);
}

void BroadPhase::load(BinaryReader& in) {
  built_ = in.get<bool>();
  rebuilds_ = std::size_t(in.get<uint64_t>());
  in.get(u_rebuild_, u_rebuild_.size(), "contact surface displacements");
  in.get(boxes_);
  if (built_ && boxes_.size() != d_.size()) in.fail("its contact boxes do not fit this mesh");
  in.get(couples_);
}

}  // namespace fdem
