#pragma once
/// \file Domain decomposition of a run over the ranks of an MPI job
/// (mpirun -np R fdem run, docs/cluster.md): which element parts and which
/// nodes each rank computes, and the exchanges that keep every node a rank
/// reads the serial one, bit for bit.
///
/// The elements are in space order (order_spatially: by the y of their
/// centroids), and the element set's parts (element_set.hpp, at most
/// kMaxParts) are bands of the plate; rank r owns a run of consecutive
/// parts, balanced by element count or by the parts' costs (their
/// elements and the work of the contact's nodes: kWorkedNodeElements): a
/// coordinate bisection of the plate into R bands across y, on part
/// boundaries. Nodes are owned by blocks of
/// the kick (Leapfrog::kNodeBlock nodes, in space order too): a block
/// belongs to the rank that owns the part of its first node's
/// lowest-numbered element, so that each block's kinetic energy and mass
/// damping are summed by one rank. Each rank computes its own parts and its
/// ghost elements, the other ranks' elements of the nodes it owns (in runs
/// of whole groups of 8, the SIMD lanes' unit of the corner slots), so that
/// every node it owns sums all of its corner slots, in the serial order,
/// and it kicks its own blocks only. Its parts' sums (damping power, strain
/// energy) are whole; the ghost elements' sums are dropped.
///
/// Two exchanges after each kick carry u^{n+1} and v^{n+1/2} from the
/// nodes' owners (exchange_after_kick):
///  - the halo, point to point: each rank's ghost nodes (the other ranks'
///    nodes of its parts' elements and of its ghost elements), from their
///    owners;
///  - the shared nodes, to every rank: the nodes that the nodal terms
///    (contact, tractions, absorbing edges) and the observers read. Up to
///    kDirectRanks ranks they travel point to point, in the halo messages,
///    every rank being a peer of every other; beyond, in one Allgatherv
///    (on 2 ranks of this machine, OpenMPI's Allgatherv took 5 us a step
///    against 1 us for the point-to-point exchange: docs/performance.md).
///    Every rank runs those terms over the whole model, so contact couples
///    across a cut and cut cracks need no care of their own, and every rank
///    has the same candidate list, the same energy entries and the same
///    errors. A term may divide its own work among the ranks besides
///    (ForceTerm::set_domain): the contact's couples of a long candidate
///    list (contact/couple_share.hpp).
/// The same messages carry the step's RankValues, each rank's entries to
/// every rank (the sums of its element parts, the forces at the prescribed
/// dofs it owns): each entry has one owner, so bringing the owners' values
/// is exact, where an MPI_Allreduce would cost the step a collective of
/// its own, log2 R rounds of latency (docs/performance.md, "MPI").
/// Nodes a rank neither owns nor receives go stale there; the steps that
/// read every node (field snapshots, checkpoints, the message of an
/// instability) first gather them all (gather_every_node). A term or
/// observer that reads every node (gravity's work; an observer that does
/// not list its nodes) makes every node shared: the exchange is then the
/// whole state, every step.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fdem/core/mpi_world.hpp"
#include "fdem/solver/element_set.hpp"
#include "fdem/solver/nodal_state.hpp"

namespace fdem {

/// Beyond kDirectRanks, where the shared nodes travel in an Allgatherv, a
/// halo message of at most this many nodes goes in that Allgatherv instead:
/// a message costs about 1.5 us of latency on InfiniBand, 16 nodes' 512
/// bytes in every rank's gather 0.04 us (at 12 GB/s). It removes the peer
/// that the crack's nodes, appended after the spatial order, give a node
/// block that runs on from the plate's top row into them (3 nodes from
/// the crack's rank to the top rank at 32 ranks of the million-element
/// plate: docs/performance.md, "METIS against the bands").
constexpr std::size_t kSmallHaloNodes = 16;

/// The work a worked node (SharedNodes::worked) gives its owner each step,
/// in element-steps, which the split weighs as elements: the contact's
/// rebuild check and its forces on f at the node, 14.5 us a step for the
/// million-element plate's 1,227 surface nodes, and the sum in couple order
/// (5.7 us) that the ranks owning surface nodes do (and rank 0), together
/// 16.5 ns a node against an element's 5.6 ns (docs/performance.md,
/// "MPI"). The sum is a rank's whole, however few of the nodes it owns;
/// spread over the nodes it is right where a crack's nodes fall to few
/// ranks (a horizontal crack: 2 of 32), and where they fall to many
/// every one of those ranks sums, so that a rank's share of it matters
/// little. Without it the two ranks that own a horizontal crack's nodes
/// carry 13 us a step more than the others at 32 ranks.
constexpr double kWorkedNodeElements = 3.0;

/// The nodes whose u and v a rank's terms and observers read besides its
/// own elements': sorted, unique; `every` for all of them. `worked`: those
/// on which their owner works each step (ForceTerm::worked_nodes), which
/// the split by count weighs (kWorkedNodeElements).
struct SharedNodes {
  std::vector<int32_t> nodes;
  bool every = false;
  std::vector<int32_t> worked;
};

/// What one rank of a split computes and receives each step.
struct RankLoad {
  bool operator==(const RankLoad&) const = default;
  std::size_t owned_elements = 0;     ///< its parts' elements
  std::size_t computed_elements = 0;  ///< its parts' elements and its ghost runs'
  std::size_t received_nodes = 0;     ///< halo and others' shared nodes it receives (4 doubles each)
  int peers = 0;                      ///< ranks it exchanges halo messages with
  std::size_t worked_nodes = 0;       ///< the worked nodes it owns (SharedNodes::worked)
};

struct DomainSplit {
  int rank = 0;
  int ranks = 1;
  std::vector<int> part_owner;  ///< the rank that owns each element part
  /// Each part's cost in element-steps: its elements, and
  /// kWorkedNodeElements for each worked node of the rank that owns it.
  std::vector<double> part_cost;
  std::vector<long> parts;      ///< the parts this rank owns, ascending
  /// Its ghost elements: runs [ghost_bounds[2 i], ghost_bounds[2 i + 1]) of
  /// whole groups of 8 elements (the last may end with the set), ascending,
  /// in no part it owns, together holding every element of another rank's
  /// part that has a node this rank owns.
  std::vector<std::size_t> ghost_bounds;
  std::vector<RankLoad> loads;  ///< every rank's, the same on every rank
  std::vector<int> node_owner;  ///< the rank that owns each node (its block's)
  std::vector<long> blocks;     ///< node blocks this rank owns and kicks, ascending
  long node_block = 1;          ///< nodes per block
  /// The halo of this rank, point to point: for each peer (ascending rank),
  /// the nodes it sends there and those it receives from there, ascending;
  /// with shared_in_halo, then its own shared nodes and the peer's, every
  /// other rank being a peer (the step's RankValues ride in these messages).
  std::vector<int> peers;
  std::vector<std::vector<int32_t>> send_nodes, recv_nodes;
  /// The shared nodes by owner: shared_nodes[r], ascending, go from rank r
  /// to every rank (with SharedNodes::every, all of r's nodes).
  std::vector<std::vector<int32_t>> shared_nodes;
  /// Whether they travel in the halo messages (ranks <= kDirectRanks);
  /// otherwise in an Allgatherv of shared_counts[r] doubles from rank r.
  bool shared_in_halo = false;
  std::vector<int> shared_counts;  ///< 4 per shared node of rank r; 0 with shared_in_halo
  /// Every rank's nodes, ascending (gather_every_node).
  std::vector<std::vector<int32_t>> owned_nodes;
  double max_over_mean_elements = 1;  ///< the largest rank's owned elements over the mean
  /// Ghost nodes summed over the ranks: the other ranks' nodes of a rank's
  /// parts' elements and of its ghost elements (what the halo and the
  /// shared nodes bring it, each node once per rank that receives it).
  std::size_t halo_nodes = 0;

  bool active() const { return ranks > 1; }
  /// Ghost runs.
  std::size_t ghost_runs() const { return ghost_bounds.size() / 2; }
  /// Whether this rank owns node block `b`.
  bool owns_block(long b) const { return node_owner[std::size_t(b * node_block)] == rank; }
};

/// The split of `set` (nodes in blocks of `node_block`) among `ranks` ranks,
/// as rank `rank` sees it, with the nodes `shared` to every rank (and,
/// beyond kDirectRanks, those of the small halo messages: kSmallHaloNodes):
/// every rank computes the same split from the same arguments. `part_owner` gives
/// each part's rank (ascending with the part, as part_owners_by_speed
/// makes them); empty: balanced by element count, or by the parts' costs
/// (DomainSplit::part_cost: their elements, and their worked nodes) where
/// that gives the busiest rank less.
DomainSplit split_domain(const ElementSet& set, int rank, int ranks, long node_block,
                         const SharedNodes& shared = {}, std::vector<int> part_owner = {});

/// The elements of each rank's parts, given each part's rank.
std::vector<std::size_t> owned_element_counts(const ElementSet& set,
                                              const std::vector<int>& part_owner, int ranks);

/// Parts to ranks in proportion to `speeds` (one per rank, cost a second,
/// all > 0): R bands of costs (`part_cost`, one per part, as
/// DomainSplit::part_cost) proportional to the speeds, cut on part
/// boundaries, each rank at least one part while there are as many parts
/// as ranks (solver/rank_balance.hpp).
std::vector<int> part_owners_by_speed(const std::vector<double>& part_cost,
                                      const std::vector<double>& speeds);

/// Values of a step each entry of which one rank computes (the element
/// parts' sums, the forces at the prescribed dofs of its nodes, rank 0's
/// wish for every node): they ride in the exchange after the kick, from
/// each entry's owner to every rank, so that the step needs no reduction
/// of its own. Every rank holds the same layout.
struct RankValues {
  std::vector<double> values;               ///< every entry, this rank's own filled in
  std::vector<std::vector<int32_t>> owned;  ///< each rank's entries, ascending
  /// Beyond kDirectRanks: the doubles of each rank's Allgatherv piece, its
  /// shared nodes' then its entries.
  std::vector<int> gather_counts;
};

/// The layout of values whose entry i rank entry_owner[i] computes.
RankValues rank_values(const DomainSplit& split, const std::vector<int>& entry_owner);

/// The bytes rank r receives in each exchange after the kick: u_next and v
/// of the nodes of its load (RankLoad::received_nodes), then the other
/// ranks' entries of `values`.
std::size_t received_bytes_per_step(const DomainSplit& split, const RankValues& values, int r);

/// The two exchanges after the kick (see the file comment): u_next and v
/// of the halo and of the shared nodes from their owners into `state`,
/// and every rank's entries of `values` into every rank's. Collective.
/// `buffer` is reused.
void exchange_after_kick(const DomainSplit& split, NodalState& state, RankValues& values,
                         std::vector<double>& buffer);

/// u, v and v_prev of every node from its owner into every rank's `state`
/// (Allgatherv): for the steps that read every node. Collective.
void gather_every_node(const DomainSplit& split, NodalState& state,
                       std::vector<double>& buffer);

/// Between steps, from the split `before` to `after` of the same ranks
/// (the parts moved: rank_balance.hpp): u and v of each node that `after`
/// has this rank own or receive and `before` did not (the nodes it held
/// then: its own, those it received, the shared), from the node's owner in
/// `before`; v_prev needs nothing, the next kick making it v of the step
/// before (Leapfrog). Every rank's list of such nodes goes to every rank
/// (MPI_Allgatherv), then every listed node's values from its former
/// owner: near the moved parts' edges only, where gather_every_node would
/// bring every node. Collective.
void bring_nodes_for_split(const DomainSplit& before, const DomainSplit& after, NodalState& state,
                           std::vector<double>& buffer);

}  // namespace fdem
