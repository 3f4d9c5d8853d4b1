#pragma once
/// \file Per-element data precomputed once: connectivity, the reference edge
/// matrix F0 and its inverse, the reference area, in flat arrays, and the
/// corner force slots that make the threaded assembly deterministic.
#include <cstdint>
#include <vector>

#include "fdem/mesh/mesh.hpp"

namespace fdem {

/// Elements in mesh order (which order_spatially made space order: element k
/// of the set is triangle k of the mesh). The assembly writes each
/// element's three corner forces to slots of its own, in an array that the
/// element forces own (ElementForces), and the kick then sums each node's slots in a
/// fixed order (its corners by element, then corner). No two elements write
/// to the same place and every node adds its terms in the same order
/// whatever the thread count: results are bit-identical for 1 or N threads.
///
/// The slots of corner a of the 8 elements of group g = k / 8 are 16
/// doubles at 16 (3 g + a): the (x, y) pairs of lanes 0, 2, 4, 6, then
/// those of lanes 1, 3, 5, 7. That is the order in which one unpack of the
/// lanes' x and y vectors leaves them, so a group stores its corner forces
/// as two whole vectors per corner, and the node pass reads each (x, y) as
/// one pair. A node's corners are listed in rows of kRowSlots, the last row
/// padded with the offset of a pair that stays zero: nearly every node has
/// one row, so the node pass runs a loop of fixed length with no branch to
/// mispredict (a loop over each node's own count of corners cost twice as
/// much, measured). A node with no corner in the set has no row.
///
/// A set may also hold some of the mesh's elements only (element_subset:
/// a rank's own and ghost elements under a domain split, domain_split.hpp),
/// in mesh order, each run of them a part of its own; part_first then says
/// which triangle each element is. A set of the connectivity alone
/// (element_topology) is what the domain split reads.
struct ElementSet {
  /// Dof indices 2 n of the nodes n0, n1, n2 (CCW): where their x sits in
  /// the interleaved nodal arrays, for the gathers of u and v.
  std::vector<uint32_t> d0, d1, d2;
  /// Inverse F0^{-1} of the reference edge matrix F0 = [X1 - X0, X2 - X0],
  /// row-major [1/m]. Its rows times -2 A0 are the reference edge normals.
  std::vector<double> g00, g01, g10, g11;
  std::vector<double> area0;  ///< reference area A0 [m^2]
  /// Fixed chunks of elements, each a multiple of 8 long but the last: the
  /// threads take whole parts, and the damping power and strain energy are
  /// summed per part and then in part order, so they too do not depend on
  /// the thread count or on which thread took which part.
  std::vector<std::size_t> part_begin;  ///< part p spans [part_begin[p], part_begin[p+1])
  /// The mesh's index of each part's first element: element k of part p is
  /// triangle part_first[p] + k - part_begin[p] (part_begin itself for a
  /// set of the whole mesh).
  std::vector<std::size_t> part_first;
  std::size_t nodes = 0;  ///< node count of the mesh
  std::vector<uint32_t>
      node_row_begin;  ///< node n's rows are [b[n], b[n+1]); none without a corner
  std::vector<uint32_t> node_slots;      ///< kRowSlots offsets of corner (x, y) pairs per row

  std::size_t size() const { return d0.size(); }
  std::size_t part_count() const { return part_begin.size() - 1; }
  /// The mesh's index of element k of the set.
  std::size_t mesh_element(std::size_t k) const;
  /// Offset in the slots of the pair that pads the rows: it stays zero.
  std::size_t zero_slot() const { return 48 * ((size() + 7) / 8); }
  /// Length of the slot array the assembly writes: 48 slots for each group
  /// of 8 elements, then the zero pair.
  std::size_t slot_size() const { return zero_slot() + 2; }
};

/// Corners per row of a node's list.
constexpr std::size_t kRowSlots = 8;

/// Offset in the slots of the (x, y) force of corner a of element k.
inline uint32_t corner_slot(std::size_t k, std::size_t a) {
  const std::size_t lane = k % 8;
  return uint32_t(16 * (3 * (k / 8) + a) + 8 * (lane % 2) + 2 * (lane / 2));
}

/// The parts of an element set. The threads take whole parts, split by
/// their measured speeds (WorkSplit), and so do the ranks of a domain
/// split (domain_split.hpp): a part is the step in which either split can
/// move. A mesh has elements / kPartMin parts (256 elements, about a
/// microsecond of one core's work), from 1 to kSmallMeshParts; from
/// kLargeMesh elements on, kMaxParts. The ranks' split of a large mesh
/// then moves in steps of at most a quarter of its 256-part steps: 6 us a
/// step for the million-element plate where 21 us could not follow the
/// per-rank work of the contact's nodes (docs/performance.md, "MPI"). Both
/// counts are powers of two, so that 2^k ranks split them evenly. A mesh
/// of fewer than kLargeMesh elements keeps its parts, and with them the
/// bits of its part sums.
constexpr std::size_t kPartMin = 256;
constexpr std::size_t kSmallMeshParts = 256;
constexpr std::size_t kLargeMesh = kSmallMeshParts * 1024;
constexpr std::size_t kMaxParts = 1024;

/// The number of parts of a mesh of `elements` triangles: elements /
/// kPartMin, from 1 to kSmallMeshParts, or kMaxParts from kLargeMesh
/// elements on (50 for the paper's plate, 1,024 for the million-element
/// plate).
std::size_t part_count_for(std::size_t elements);

/// Builds the element set of an oriented mesh in `parts` parts (0: as
/// part_count_for chooses; at most kMaxParts): element_topology, then
/// add_element_geometry and add_node_rows.
ElementSet make_element_set(const Mesh& mesh, std::size_t parts = 0);

/// The connectivity and the parts of the mesh's element set, without its
/// geometry and rows: what split_domain reads (12 bytes an element).
ElementSet element_topology(const Mesh& mesh, std::size_t parts = 0);

/// The elements of `runs` (ascending, disjoint [b, e) pairs of element
/// indices of `whole`, each starting on a multiple of 8, as parts and ghost
/// runs do) as a set of their own in `out` (its buffers reused), each run
/// one part, with their geometry from the reference coordinates `x`, `y`
/// (one per node) and no rows. Each element's data are those of the whole
/// set, bit for bit, and its lane in a group of 8 the same, so the element
/// pass gives each element the same forces.
void element_subset(const ElementSet& whole, const std::vector<double>& x,
                    const std::vector<double>& y, const std::vector<std::size_t>& runs,
                    ElementSet& out);

/// F0^{-1} and A0 of every element of `set` from the reference coordinates.
void add_element_geometry(ElementSet& set, const std::vector<double>& x,
                          const std::vector<double>& y);

/// Each node's rows of corner slots (what the kick sums), for the elements
/// of `set`.
void add_node_rows(ElementSet& set);

}  // namespace fdem
