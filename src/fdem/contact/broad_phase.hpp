#pragma once
/// \file Contact detection (SPEC 1.4, paper section 2.3): an MRCK-style
/// search in identical square cells, kept valid between rebuilds by a
/// Verlet skin, and the O(N^2) reference search that the tests compare with.
#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "fdem/contact/discrete_elements.hpp"
#include "fdem/io/binary_stream.hpp"

namespace fdem {

/// An axis-aligned box [m].
struct Box {
  double x0 = 0, y0 = 0;  ///< lower-left corner [m]
  double x1 = 0, y1 = 0;  ///< upper-right corner [m]
};

/// A candidate couple: two discrete elements (indices into DiscreteElements),
/// first < second. Each is target once and contactor once (SPEC 1.5).
struct Couple {
  int32_t first = 0;   ///< discrete element index, < second
  int32_t second = 0;  ///< discrete element index

  /// Same two elements.
  friend bool operator==(const Couple&, const Couple&) = default;
  /// Lexicographic (first, second): the order of the candidate list.
  friend bool operator<(const Couple& a, const Couple& b) {
    return a.first != b.first ? a.first < b.first : a.second < b.second;
  }
};

/// True when the closed boxes a and b have a common point.
inline bool boxes_overlap(const Box& a, const Box& b) {
  return a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1;
}

/// True when two triangles share a node: such a couple is never in contact
/// (SPEC 1.4).
inline bool share_node(const std::array<int32_t, 3>& a, const std::array<int32_t, 3>& b) {
  for (int32_t p : a)
    if (p == b[0] || p == b[1] || p == b[2]) return true;
  return false;
}

/// Box of discrete element i at x = X + u, grown by `margin` [m] on each
/// side. `reference` holds X (2 per node, interleaved) [m], `u` the
/// displacements (same layout) [m].
inline Box element_box(const DiscreteElements& d, std::size_t i, const double* reference,
                       const double* u, double margin) {
  const auto& n = d.nodes[i];
  double x0 = reference[2 * n[0]] + u[2 * n[0]], y0 = reference[2 * n[0] + 1] + u[2 * n[0] + 1];
  double x1 = x0, y1 = y0;
  for (int k = 1; k < 3; ++k) {
    const double x = reference[2 * n[k]] + u[2 * n[k]];
    const double y = reference[2 * n[k] + 1] + u[2 * n[k] + 1];
    x0 = std::min(x0, x), x1 = std::max(x1, x);
    y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
  return {x0 - margin, y0 - margin, x1 + margin, y1 + margin};
}
/// element_box() of every discrete element into `boxes` (resized to d.size()).
void element_boxes(const DiscreteElements& d, const double* reference, const double* u,
                   double margin, std::vector<Box>& boxes);

/// The candidate couples of a set of boxes: every pair i < j whose boxes
/// overlap and whose triangles share no node, in ascending (first, second)
/// order. O(N^2); the reference that the cell search must reproduce.
std::vector<Couple> brute_force_couples(const std::vector<Box>& boxes,
                                        const std::vector<std::array<int32_t, 3>>& nodes);

/// The MRCK-style cell search (SPEC 1.4). Space is cut into identical square
/// cells of side at least the largest box extent; each box is mapped to the
/// cells it overlaps (at most 2 x 2); two elements that share a cell are
/// candidates when, besides, their boxes overlap and they share no node.
/// The box test keeps out the pairs that share a cell while up to two cells
/// apart: they cannot touch before the next rebuild either (see
/// BroadPhase), and it makes the list independent of the grid, equal to
/// brute_force_couples() exactly. The occupied cells live in a dense array
/// when the bounding box holds at most ~4 cells per element, else in a hash
/// table, so the cost is linear in the number of elements whatever the
/// extent of space. The object keeps its buffers between calls: after the
/// first calls, a search allocates nothing.
class CellSearch {
 public:
  /// Replaces `couples` with the candidate couples of `boxes` (triangle
  /// `nodes[i]` for box i), ascending.
  void find(const std::vector<Box>& boxes, const std::vector<std::array<int32_t, 3>>& nodes,
            std::vector<Couple>& couples);
  /// Side of the cells of the last search [m].
  double cell_size() const { return cell_size_; }
  /// Whether the last search used the dense cell array (else the hash table).
  bool dense_grid() const { return dense_rows_ > 0; }
  /// Number of occupied cells in the last search.
  std::size_t cell_count() const { return cell_start_.empty() ? 0 : cell_start_.size() - 1; }

 private:
  /// Dense id of cell (ix, iy), inserting it when new.
  int32_t cell_id(uint32_t ix, uint32_t iy);

  double cell_size_ = 0;
  uint32_t dense_rows_ = 0;          ///< > 0: cells in dense_, column-major with this many rows
  std::vector<int32_t> dense_;       ///< cell id of each cell of the bounding box, -1 empty
  std::vector<uint64_t> table_key_;  ///< open-addressing hash table: packed (ix, iy)
  std::vector<int32_t> table_cell_;  ///< dense cell id of each table slot
  std::vector<std::array<uint32_t, 4>> range_;  ///< ix0, iy0, ix1, iy1 of each box
  std::vector<int32_t> entry_begin_;   ///< entries of box i: [entry_begin_[i], entry_begin_[i+1])
  std::vector<int32_t> entry_cell_;    ///< cell of each (box, cell) entry, (ix, iy) loop order
  std::vector<int32_t> cell_start_;    ///< elements of cell c: [cell_start_[c], cell_start_[c+1])
  std::vector<int32_t> cell_fill_;     ///< fill cursor per cell
  std::vector<int32_t> cell_element_;  ///< element lists of all cells, each ascending
  std::vector<int32_t> partners_;      ///< partners of one element, before sorting
};

/// The candidate list of a mesh's discrete elements with its Verlet skin
/// (SPEC 1.4). Boxes are grown by skin/2 on each side and the list is
/// rebuilt only when a node of a discrete element has moved more than
/// skin/2 since the last rebuild.
class BroadPhase {
 public:
  /// `d` and `reference` (X, 2 per node, interleaved [m]) must outlive the
  /// object. skin > 0 [m].
  BroadPhase(const DiscreteElements& d, const double* reference, double skin);

  /// True when no list exists yet, or when some node of a discrete element
  /// has moved more than skin/2 since the last rebuild (u: displacements,
  /// 2 per node [m]).
  bool needs_rebuild(const double* u) const;
  /// needs_rebuild() over some of the surface nodes only: those at
  /// positions `surface` of d.surface_nodes. Over a partition of them, the
  /// positions of every part, one of them is true exactly when
  /// needs_rebuild() is (a node's own test, or-ed).
  bool needs_rebuild(const double* u, const std::vector<int32_t>& surface) const;
  /// Rebuilds the candidate list at displacements u.
  void rebuild(const double* u);

  /// The candidate couples, ascending.
  const std::vector<Couple>& couples() const { return couples_; }
  /// The Verlet skin s [m].
  double skin() const { return skin_; }
  /// Boxes of the last rebuild, grown by skin/2 [m].
  const std::vector<Box>& boxes() const { return boxes_; }
  /// Number of rebuilds so far.
  std::size_t rebuild_count() const { return rebuilds_; }
  /// The cell search (its cell size and count after the last rebuild).
  const CellSearch& search() const { return search_; }

  /// Writes the candidate list and the displacements it was built at
  /// (checkpoints): a loaded object rebuilds exactly when this one would.
  void save(BinaryWriter& out) const;
  /// Reads what save() wrote; throws InputError when it does not fit.
  void load(BinaryReader& in);

 private:
  const DiscreteElements& d_;
  const double* reference_;
  double skin_;
  bool built_ = false;
  std::size_t rebuilds_ = 0;
  std::vector<double> u_rebuild_;  ///< u of each surface node at the last rebuild, 2 per node
  std::vector<Box> boxes_;
  CellSearch search_;
  std::vector<Couple> couples_;
};

}  // namespace fdem
