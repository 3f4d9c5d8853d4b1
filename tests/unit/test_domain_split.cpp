// split_domain (solver/domain_split.hpp): the split of the element parts and
// nodes among MPI ranks, checked by brute force against its own definition.
// The bit-identity of a run over ranks rests on one property above all:
// every element of a node a rank owns is in a part that rank owns or in one
// of its ghost runs, so each owned node sums all its corners in the serial
// order. The end-to-end
// byte identity is checked by the Mpi.* tests (tests/mpi/mpi_checks.sh);
// these tests need no MPI.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <random>
#include <set>

#include "fdem/solver/domain_split.hpp"
#include "fdem/solver/element_set.hpp"
#include "support/structured_mesh.hpp"

namespace fdem {
namespace {

constexpr long kNodeBlock = 64;

uint32_t node_of(const ElementSet& s, std::size_t k, int a) {
  return (a == 0 ? s.d0[k] : a == 1 ? s.d1[k] : s.d2[k]) / 2;
}

std::vector<long> part_of(const ElementSet& s) {
  std::vector<long> p(s.size());
  for (std::size_t q = 0; q < s.part_count(); ++q)
    for (std::size_t k = s.part_begin[q]; k < s.part_begin[q + 1]; ++k) p[k] = long(q);
  return p;
}

/// A 20 x 40 plate of 1600 triangles in 16 parts, in row order (the space
/// order the simulation gives its elements) or shuffled.
ElementSet plate(bool shuffled) {
  Mesh m = test::structured_rectangle(1.0, 2.0, 20, 40);
  if (shuffled) std::shuffle(m.triangles.begin(), m.triangles.end(), std::mt19937(7));
  return make_element_set(m, 16);
}

// Every rank's view, against the definition in domain_split.hpp, with the
// nodes `shared` to every rank.
// `owners`: each part's rank (split_domain's argument), empty: by count.
void check_split(const ElementSet& set, int ranks, const SharedNodes& shared = {},
                 const std::vector<int>& owners = {}) {
  const std::vector<long> part = part_of(set);
  std::vector<DomainSplit> all;
  for (int r = 0; r < ranks; ++r)
    all.push_back(split_domain(set, r, ranks, kNodeBlock, shared, owners));
  if (!owners.empty()) {
    EXPECT_EQ(all.front().part_owner, owners);
  }
  const DomainSplit& first = all.front();
  std::set<int32_t> shared_set(shared.nodes.begin(), shared.nodes.end());
  // Beyond kDirectRanks the nodes of a halo message of at most
  // kSmallHaloNodes are shared too: found here from each rank's ghost
  // nodes by brute force (the other ranks' nodes of the elements it
  // computes: its parts' and those of a node it owns).
  if (ranks > kDirectRanks && !shared.every) {
    const std::vector<int>& owner = first.node_owner;
    std::vector<std::map<int, std::vector<int32_t>>> from(static_cast<std::size_t>(ranks));
    for (int r = 0; r < ranks; ++r) {
      std::set<int32_t> ghosts;
      for (std::size_t k = 0; k < set.size(); ++k) {
        bool computed = first.part_owner[std::size_t(part[k])] == r;
        for (int a = 0; a < 3; ++a) computed |= owner[node_of(set, k, a)] == r;
        if (computed)
          for (int a = 0; a < 3; ++a)
            if (const auto n = int32_t(node_of(set, k, a)); owner[std::size_t(n)] != r)
              ghosts.insert(n);
      }
      for (const int32_t n : ghosts)
        if (!shared_set.count(n)) from[std::size_t(r)][owner[std::size_t(n)]].push_back(n);
    }
    for (const auto& by_owner : from)
      for (const auto& [q, nodes] : by_owner)
        if (nodes.size() <= kSmallHaloNodes) shared_set.insert(nodes.begin(), nodes.end());
  }
  const auto is_shared = [&](int32_t n) { return shared.every || shared_set.count(n) > 0; };
  std::size_t halo = 0;
  for (int r = 0; r < ranks; ++r) {
    const DomainSplit& d = all[std::size_t(r)];
    SCOPED_TRACE("rank " + std::to_string(r) + " of " + std::to_string(ranks));
    // Every rank computes the same split.
    EXPECT_EQ(d.part_owner, first.part_owner);
    EXPECT_EQ(d.node_owner, first.node_owner);
    EXPECT_EQ(d.owned_nodes, first.owned_nodes);
    EXPECT_EQ(d.shared_nodes, first.shared_nodes);
    // A node's owner is its block's: the owner of the part of the
    // lowest-numbered element of the block's first node.
    std::vector<int> lowest(set.nodes, -1);
    for (std::size_t k = 0; k < set.size(); ++k)
      for (int a = 0; a < 3; ++a)
        if (int& o = lowest[node_of(set, k, a)]; o < 0) o = d.part_owner[std::size_t(part[k])];
    for (std::size_t n = 0; n < set.nodes; ++n)
      EXPECT_EQ(d.node_owner[n], lowest[n - n % kNodeBlock]) << "node " << n;
    // The owned lists partition the nodes, each ascending; the shared
    // lists are the shared nodes by owner.
    std::size_t listed = 0, shared_listed = 0;
    for (int q = 0; q < ranks; ++q) {
      const auto& nodes = d.owned_nodes[std::size_t(q)];
      EXPECT_TRUE(std::is_sorted(nodes.begin(), nodes.end()));
      for (int32_t n : nodes) EXPECT_EQ(d.node_owner[std::size_t(n)], q);
      listed += nodes.size();
      const auto& mine = d.shared_nodes[std::size_t(q)];
      EXPECT_TRUE(std::is_sorted(mine.begin(), mine.end()));
      for (int32_t n : mine) {
        EXPECT_EQ(d.node_owner[std::size_t(n)], q);
        EXPECT_TRUE(is_shared(n));
      }
      shared_listed += mine.size();
      EXPECT_EQ(d.shared_counts[std::size_t(q)], d.shared_in_halo ? 0 : int(4 * mine.size()));
    }
    EXPECT_EQ(listed, set.nodes);
    EXPECT_EQ(shared_listed, shared.every ? set.nodes : shared_set.size());
    // Its parts: those it owns.
    std::vector<long> owned_parts;
    for (long p = 0; p < long(set.part_count()); ++p)
      if (d.part_owner[std::size_t(p)] == r) owned_parts.push_back(p);
    EXPECT_EQ(d.parts, owned_parts);
    // The ghost runs: ascending, apart, whole groups of 8 (the last may end
    // with the set), outside its parts.
    std::vector<char> in_run(set.size(), 0);
    std::size_t computed = 0;
    for (std::size_t i = 0; i < d.ghost_runs(); ++i) {
      const std::size_t b = d.ghost_bounds[2 * i], e = d.ghost_bounds[2 * i + 1];
      EXPECT_LT(b, e);
      EXPECT_EQ(b % 8, 0u);
      EXPECT_TRUE(e % 8 == 0 || e == set.size());
      if (i > 0) {
        EXPECT_GT(b, d.ghost_bounds[2 * i - 1]);
      }
      for (std::size_t k = b; k < e; ++k) {
        EXPECT_NE(d.part_owner[std::size_t(part[k])], r) << "element " << k;
        in_run[k] = 1;
      }
      computed += e - b;
    }
    // The property the bit-identity rests on: every element of a node it
    // owns is in one of its parts or in a ghost run; and no run without a
    // reason: each group of a run holds such an element.
    std::set<uint32_t> ghosts;
    std::set<std::size_t> needed_groups;
    for (std::size_t k = 0; k < set.size(); ++k) {
      const bool mine = d.part_owner[std::size_t(part[k])] == r;
      bool touches = false;
      for (int a = 0; a < 3; ++a) touches |= d.node_owner[node_of(set, k, a)] == r;
      if (mine) ++computed;
      if (!mine && touches) {
        EXPECT_TRUE(in_run[k]) << "element " << k << " of an owned node is not computed";
        needed_groups.insert(k / 8);
      }
      if (mine || touches)
        for (int a = 0; a < 3; ++a)
          if (const uint32_t n = node_of(set, k, a); d.node_owner[n] != r) ghosts.insert(n);
    }
    for (std::size_t k = 0; k < set.size(); ++k)
      if (in_run[k]) {
        EXPECT_TRUE(needed_groups.count(k / 8)) << "element " << k;
      }
    EXPECT_EQ(d.loads, first.loads);
    EXPECT_EQ(d.loads[std::size_t(r)].computed_elements, computed);
    EXPECT_EQ(d.loads[std::size_t(r)].peers, int(d.peers.size()));
    halo += ghosts.size();
    // The halo: every ghost node that is not shared comes from its owner,
    // and up to kDirectRanks ranks every other rank's shared nodes; nothing
    // else comes, and each peer sends what this rank receives.
    EXPECT_EQ(d.shared_in_halo, ranks <= kDirectRanks);
    std::set<uint32_t> received;
    ASSERT_EQ(d.send_nodes.size(), d.peers.size());
    ASSERT_EQ(d.recv_nodes.size(), d.peers.size());
    for (std::size_t i = 0; i < d.peers.size(); ++i) {
      const int q = d.peers[i];
      EXPECT_NE(q, r);
      for (int32_t n : d.recv_nodes[i]) {
        EXPECT_EQ(d.node_owner[std::size_t(n)], q);
        received.insert(uint32_t(n));
      }
      for (int32_t n : d.send_nodes[i]) EXPECT_EQ(d.node_owner[std::size_t(n)], r);
      const DomainSplit& peer = all[std::size_t(q)];
      const auto at = std::find(peer.peers.begin(), peer.peers.end(), r);
      ASSERT_NE(at, peer.peers.end());
      EXPECT_EQ(peer.send_nodes[std::size_t(at - peer.peers.begin())], d.recv_nodes[i]);
      EXPECT_EQ(peer.recv_nodes[std::size_t(at - peer.peers.begin())], d.send_nodes[i]);
    }
    std::set<uint32_t> expected_received;
    std::size_t expected_count = 0;
    for (uint32_t n : ghosts)
      if (!is_shared(int32_t(n))) expected_received.insert(n), ++expected_count;
    for (int q = 0; q < ranks; ++q)
      if (q != r && d.shared_in_halo)
        for (int32_t n : d.shared_nodes[std::size_t(q)]) expected_received.insert(uint32_t(n)), ++expected_count;
    EXPECT_EQ(received, expected_received);
    std::size_t count = 0;  // and each node once
    for (const auto& nodes : d.recv_nodes) count += nodes.size();
    EXPECT_EQ(count, expected_count);
    std::size_t others_shared = 0;
    for (int q = 0; q < ranks; ++q)
      if (q != r) others_shared += d.shared_nodes[std::size_t(q)].size();
    EXPECT_EQ(d.loads[std::size_t(r)].received_nodes,
              d.shared_in_halo ? count : count + others_shared);
    // Up to kDirectRanks every other rank is a peer (the step's RankValues
    // ride in the halo messages); beyond, no empty message.
    if (d.shared_in_halo) {
      std::vector<int> others;
      for (int q = 0; q < ranks; ++q)
        if (q != r) others.push_back(q);
      EXPECT_EQ(d.peers, others);
    } else {
      for (std::size_t i = 0; i < d.peers.size(); ++i)
        EXPECT_FALSE(d.send_nodes[i].empty() && d.recv_nodes[i].empty());
    }
    // The node blocks kicked: exactly those it owns, whole.
    std::set<long> blocks;
    for (int32_t n : d.owned_nodes[std::size_t(r)]) blocks.insert(n / kNodeBlock);
    EXPECT_EQ(std::vector<long>(blocks.begin(), blocks.end()), d.blocks);
    for (long b : d.blocks) EXPECT_TRUE(d.owns_block(b));
  }
  EXPECT_EQ(first.halo_nodes, halo);
}

TEST(DomainSplit, OneRankComputesEverythingWithoutAHalo) {
  const ElementSet set = plate(false);
  const DomainSplit d = split_domain(set, 0, 1, kNodeBlock);
  EXPECT_FALSE(d.active());
  EXPECT_EQ(d.parts.size(), set.part_count());
  EXPECT_EQ(d.ghost_runs(), 0u);
  EXPECT_EQ(d.loads.at(0).computed_elements, set.size());
  EXPECT_EQ(d.halo_nodes, 0u);
  EXPECT_DOUBLE_EQ(d.max_over_mean_elements, 1.0);
  check_split(set, 1);
}

// In space order the ranks get bands: the owners rise with the part index,
// every rank owns a part, and the balance is within one part of even. Each
// part holds at most ceil(E / P) elements and the cut falls on part
// boundaries, so the largest rank holds at most E / R + E / P elements:
// max_over_mean <= 1 + R / P (P = 16 parts here).
TEST(DomainSplit, SpaceOrderedPartsGoToTheRanksInBalancedBands) {
  const ElementSet set = plate(false);
  for (int ranks : {2, 3, 5}) {
    SCOPED_TRACE(ranks);
    const DomainSplit d = split_domain(set, 0, ranks, kNodeBlock);
    EXPECT_TRUE(std::is_sorted(d.part_owner.begin(), d.part_owner.end()));
    EXPECT_EQ(std::set<int>(d.part_owner.begin(), d.part_owner.end()).size(), std::size_t(ranks));
    EXPECT_GE(d.max_over_mean_elements, 1.0);
    EXPECT_LE(d.max_over_mean_elements, 1.0 + double(ranks) / double(set.part_count()));
    // Bands of a row-ordered plate touch only their neighbours: a rank's
    // ghost elements are few, at most a part on each side here (a part is
    // 2.5 rows of the 40, the ghost elements of a cut a row or two).
    const std::size_t part = (set.size() + set.part_count() - 1) / set.part_count();
    for (int r = 0; r < ranks; ++r) {
      const DomainSplit mine = split_domain(set, r, ranks, kNodeBlock);
      std::size_t own = 0;
      for (long p : mine.parts) own += set.part_begin[std::size_t(p) + 1] - set.part_begin[std::size_t(p)];
      EXPECT_GE(mine.loads[std::size_t(r)].computed_elements, own);
      EXPECT_LE(mine.loads[std::size_t(r)].computed_elements, own + 2 * part);
    }
    check_split(set, ranks);
  }
}

// Shared nodes (those the nodal terms and observers read) go from their
// owners to every rank, in the halo messages up to kDirectRanks ranks and
// by Allgatherv beyond (9 ranks here); with every node shared, no node
// travels as halo.
TEST(DomainSplit, SharedNodesLeaveTheHaloAndComeFromTheirOwners) {
  const ElementSet set = plate(false);
  SharedNodes some;
  for (int32_t n = 0; n < int32_t(set.nodes); n += 7) some.nodes.push_back(n);
  SharedNodes every;
  every.every = true;
  for (int ranks : {2, 3, kDirectRanks + 1}) {
    SCOPED_TRACE(ranks);
    check_split(set, ranks, some);
    check_split(set, ranks, every);
    for (int r = 0; r < ranks; ++r) {
      const DomainSplit d = split_domain(set, r, ranks, kNodeBlock, every);
      for (std::size_t i = 0; i < d.peers.size(); ++i) {
        EXPECT_EQ(d.recv_nodes[i], d.shared_nodes[std::size_t(d.peers[i])]);
        EXPECT_EQ(d.send_nodes[i], d.shared_nodes[std::size_t(r)]);
      }
      if (ranks > kDirectRanks) {
        EXPECT_TRUE(d.peers.empty());
      }
    }
  }
}

// A node appended after the spatial order (as a crack's split appends its
// upper face's) and used by an element in the middle of the plate lands in
// the last node block, the top band's: the top rank computes that element
// and the middle rank needs the node, each a halo of a node or two from a
// rank far off. Beyond kDirectRanks such small messages go with the shared
// nodes (kSmallHaloNodes), so every rank's peers are its band neighbours;
// up to kDirectRanks every rank is a peer anyway.
TEST(DomainSplit, AFewNodesFromAFarRankComeWithTheSharedNodes) {
  // 40 x 80 squares: a part (400 elements, 5 rows) is taller than a node
  // block and the ghost layer, so that band neighbours are the only peers.
  Mesh m = test::structured_rectangle(1.0, 2.0, 40, 80);
  const std::size_t middle = m.triangles.size() / 2;
  m.x.push_back(m.x[std::size_t(m.triangles[middle][0])]);
  m.y.push_back(m.y[std::size_t(m.triangles[middle][0])]);
  m.triangles[middle][0] = int32_t(m.node_count() - 1);
  const ElementSet set = make_element_set(m, 16);
  for (int ranks : {kDirectRanks, kDirectRanks + 4, 16}) {
    SCOPED_TRACE(ranks);
    check_split(set, ranks);
    bool far_halo = false;  // without the rule: a rank receives from a far one
    for (int r = 0; r < ranks; ++r) {
      const DomainSplit d = split_domain(set, r, ranks, kNodeBlock);
      if (ranks <= kDirectRanks) continue;
      for (const int q : d.peers) EXPECT_LE(std::abs(q - r), 1) << "rank " << r << " peer " << q;
      const int top = d.node_owner.back(), mid = d.part_owner[8];
      far_halo |= std::abs(top - mid) > 1;
      if (r == 0) {
        EXPECT_TRUE(std::binary_search(d.shared_nodes[std::size_t(top)].begin(),
                                       d.shared_nodes[std::size_t(top)].end(),
                                       int32_t(m.node_count() - 1)));
      }
    }
    if (ranks > kDirectRanks) {
      EXPECT_TRUE(far_halo) << "the plate no longer makes the case";
    }
  }
}

// The nodes on which their owner works each step (the contact's surface
// nodes: SharedNodes::worked) weigh kWorkedNodeElements elements each in
// the split: the rank that owns a band of them gets fewer elements, every
// rank's cost (its elements and its worked nodes) is the mean's within a
// part, and the balance at equal speeds keeps that split.
TEST(DomainSplit, WorkedNodesWeighTheSplit) {
  const Mesh m = test::structured_rectangle(1.0, 2.0, 40, 80);  // 6,400 triangles
  const ElementSet set = make_element_set(m, 64);               // 100 each
  SharedNodes worked;
  for (std::size_t n = 0; n < m.node_count(); ++n)
    if (std::abs(m.y[n] - 1.0) < 0.06) worked.worked.push_back(int32_t(n));  // 5 rows of 41
  worked.nodes = worked.worked;
  ASSERT_EQ(worked.worked.size(), 205u);
  constexpr int kRanks = 3;
  check_split(set, kRanks, worked);
  const DomainSplit by_count = split_domain(set, 0, kRanks, kNodeBlock);
  const DomainSplit weighed = split_domain(set, 0, kRanks, kNodeBlock, worked);
  const double total = double(set.size()) + kWorkedNodeElements * double(worked.worked.size());
  double largest_part = 0;
  for (const double c : weighed.part_cost) largest_part = std::max(largest_part, c);
  for (int r = 0; r < kRanks; ++r) {
    SCOPED_TRACE(r);
    const RankLoad& load = weighed.loads[std::size_t(r)];
    double cost = 0;
    for (std::size_t p = 0; p < set.part_count(); ++p)
      if (weighed.part_owner[p] == r) cost += weighed.part_cost[p];
    // The parts' costs are what their owner then owns and works on.
    EXPECT_EQ(cost, double(load.owned_elements) + kWorkedNodeElements * double(load.worked_nodes));
    EXPECT_NEAR(cost, total / kRanks, largest_part);
    if (load.worked_nodes > 0) {
      EXPECT_LT(load.owned_elements, by_count.loads[std::size_t(r)].owned_elements);
    }
  }
  EXPECT_EQ(weighed.loads[1].worked_nodes, 205u);  // the middle band holds them all
  EXPECT_EQ(part_owners_by_speed(weighed.part_cost, std::vector<double>(kRanks, 1.0)),
            weighed.part_owner);
  // A part heavy with worked nodes among light ones leaves no rank without
  // a part, whatever R up to the part count.
  SharedNodes thin;
  for (std::size_t n = 0; n < m.node_count(); ++n)
    if (std::abs(m.y[n] - 1.0) < 0.03) thin.worked.push_back(int32_t(n));  // 3 rows
  thin.nodes = thin.worked;
  for (int ranks = 2; ranks <= int(set.part_count()); ++ranks) {
    const DomainSplit d = split_domain(set, 0, ranks, kNodeBlock, thin);
    for (int r = 0; r < ranks; ++r)
      ASSERT_GT(d.loads[std::size_t(r)].owned_elements, 0u) << ranks << " ranks, rank " << r;
  }
}

// The definition holds whatever the element order: a shuffled mesh gives
// worse bands (rank 0 computes many more ghost elements: the nodes' lowest
// elements fall in early parts) but the same guarantees.
TEST(DomainSplit, AnyElementOrderKeepsEveryOwnedNodesElementsComputed) {
  const ElementSet set = plate(true);
  for (int ranks : {2, 3}) {
    SCOPED_TRACE(ranks);
    check_split(set, ranks);
    EXPECT_GT(split_domain(set, 0, ranks, kNodeBlock).loads[0].computed_elements,
              split_domain(plate(false), 0, ranks, kNodeBlock).loads[0].computed_elements);
  }
}

// The step's values ride in the exchange after the kick (RankValues): each
// entry listed once, under its owner, ascending; beyond kDirectRanks each
// rank's Allgatherv piece is its shared nodes' 4 doubles each, then its
// entries. exchange_after_kick itself is checked end to end by the Mpi.*
// tests (the part sums and prescribed forces reach energy.csv).
TEST(DomainSplit, RankValuesListEachEntryUnderItsOwner) {
  const ElementSet set = plate(false);
  SharedNodes some;
  for (int32_t n = 0; n < int32_t(set.nodes); n += 5) some.nodes.push_back(n);
  for (int ranks : {2, 3, kDirectRanks + 1}) {
    SCOPED_TRACE(ranks);
    const DomainSplit d = split_domain(set, 1, ranks, kNodeBlock, some);
    std::vector<int> owner;
    for (int i = 0; i < 40; ++i) owner.push_back((7 * i) % ranks);
    const RankValues v = rank_values(d, owner);
    EXPECT_EQ(v.values, std::vector<double>(owner.size(), 0.0));
    ASSERT_EQ(v.owned.size(), std::size_t(ranks));
    std::vector<int> seen(owner.size(), 0);
    for (int r = 0; r < ranks; ++r) {
      const auto& entries = v.owned[std::size_t(r)];
      EXPECT_TRUE(std::is_sorted(entries.begin(), entries.end()));
      for (int32_t i : entries) {
        EXPECT_EQ(owner[std::size_t(i)], r);
        ++seen[std::size_t(i)];
      }
    }
    EXPECT_EQ(seen, std::vector<int>(owner.size(), 1));
    if (d.shared_in_halo) {
      EXPECT_TRUE(v.gather_counts.empty());
    } else {
      ASSERT_EQ(v.gather_counts.size(), std::size_t(ranks));
      for (int r = 0; r < ranks; ++r)
        EXPECT_EQ(v.gather_counts[std::size_t(r)],
                  int(4 * d.shared_nodes[std::size_t(r)].size() + v.owned[std::size_t(r)].size()));
    }
  }
}

// The ranks' balance (solver/rank_balance.hpp) cuts the bands in
// proportion to their speeds: with equal speeds the split by count, with
// others each rank's elements within a part of its share E s_r / sum(s),
// every rank a part at least, and every split it makes keeps the
// guarantees of check_split.
TEST(DomainSplit, PartsFollowTheRanksSpeeds) {
  const ElementSet set = plate(false);
  for (int ranks = 2; ranks <= 16; ++ranks) {
    SCOPED_TRACE(ranks);
    EXPECT_EQ(part_owners_by_speed(split_domain(set, 0, 2, kNodeBlock).part_cost,
                                   std::vector<double>(std::size_t(ranks), 2.5)),
              split_domain(set, 0, ranks, kNodeBlock).part_owner);
  }
  const std::size_t part = (set.size() + set.part_count() - 1) / set.part_count();
  const std::vector<std::vector<double>> cases = {{1, 3},       {3, 1},       {1, 2, 1},
                                                  {5, 1, 1, 5}, {1, 1000, 1}, {1000, 1, 1, 1, 1}};
  for (const std::vector<double>& speeds : cases) {
    const int ranks = int(speeds.size());
    SCOPED_TRACE(::testing::PrintToString(speeds));
    const std::vector<int> owner =
        part_owners_by_speed(split_domain(set, 0, 2, kNodeBlock).part_cost, speeds);
    ASSERT_EQ(owner.size(), set.part_count());
    EXPECT_TRUE(std::is_sorted(owner.begin(), owner.end()));
    EXPECT_EQ(std::set<int>(owner.begin(), owner.end()).size(), std::size_t(ranks));
    const std::vector<std::size_t> owned = owned_element_counts(set, owner, ranks);
    double total = 0;
    for (double v : speeds) total += v;
    bool squeezed = false;  // some rank holds the one part it must keep
    for (int r = 0; r < ranks; ++r) squeezed |= owned[std::size_t(r)] <= part;
    for (int r = 0; r < ranks && !squeezed; ++r) {
      const double share = double(set.size()) * speeds[std::size_t(r)] / total;
      EXPECT_NEAR(double(owned[std::size_t(r)]), share, double(part)) << "rank " << r;
    }
    check_split(set, ranks, {}, owner);
  }
}

}  // namespace
}  // namespace fdem
