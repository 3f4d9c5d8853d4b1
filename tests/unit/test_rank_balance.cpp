// RankBalance (solver/rank_balance.hpp): the ranks' split moved to follow
// their measured speeds, decided from timings alone, so that every rank,
// fed the same numbers, decides alike. That the moves leave the results
// bit for bit those of one process is checked end to end by
// Mpi.balance_follows_speed (tests/mpi/mpi_checks.sh).
#include <gtest/gtest.h>

#include "fdem/solver/domain_split.hpp"
#include "fdem/solver/element_set.hpp"
#include "fdem/solver/rank_balance.hpp"
#include "support/structured_mesh.hpp"

namespace fdem {
namespace {

constexpr long kNodeBlock = 64;

/// A 20 x 40 plate of 1600 triangles in 16 parts, in row order.
ElementSet plate() { return make_element_set(test::structured_rectangle(1.0, 2.0, 20, 40), 16); }

/// Each rank's seconds of one element pass under `split` at `per_element`
/// seconds per computed element.
std::vector<double> pass_seconds(const DomainSplit& split, const std::vector<double>& per_element) {
  std::vector<double> s;
  for (std::size_t r = 0; r < per_element.size(); ++r)
    s.push_back(per_element[r] * double(split.loads[r].computed_elements));
  return s;
}

// Rank 1 twice as slow: the move gives it about a third of the elements;
// measured again at the same speeds on the new split, no further move.
TEST(RankBalance, ASlowerRankGivesPartsAway) {
  const ElementSet set = plate();
  const DomainSplit even = split_domain(set, 0, 2, kNodeBlock);
  RankBalance balance(2, true);
  EXPECT_TRUE(balance.look(set, even, 0, 0, 1000).empty()) << "nothing measured yet";
  EXPECT_TRUE(balance.moves());
  EXPECT_FALSE(RankBalance().moves());
  const std::vector<double> cost = {1e-9, 2e-9};
  for (int i = 0; i < 10; ++i) balance.observe(pass_seconds(even, cost), even);
  const std::vector<int> owner = balance.look(set, even, 0, 0, 1000);
  ASSERT_FALSE(owner.empty());
  const std::vector<std::size_t> owned = owned_element_counts(set, owner, 2);
  EXPECT_NEAR(double(owned[1]) / double(set.size()), 1.0 / 3.0, 1.0 / 16.0);
  const DomainSplit moved = split_domain(set, 0, 2, kNodeBlock, {}, owner);
  for (int i = 0; i < 20; ++i) balance.observe(pass_seconds(moved, cost), moved);
  EXPECT_TRUE(balance.look(set, moved, 0, 0, 1000).empty());
}

// Ranks 1% apart: timing noise moves nothing. 20% apart: the speeds'
// split moves a part of the 16 (1/8 of a rank's share on 2 ranks), and
// the slowest rank's pass gets 6% shorter, past kBalanceMinGain.
TEST(RankBalance, NoiseMovesNothing) {
  const ElementSet set = plate();
  const DomainSplit even = split_domain(set, 0, 2, kNodeBlock);
  RankBalance balance(2, true);
  for (int i = 0; i < 10; ++i) balance.observe(pass_seconds(even, {1e-9, 1.01e-9}), even);
  EXPECT_TRUE(balance.look(set, even, 0, 0, 1000).empty());
  RankBalance slower(2, true);
  for (int i = 0; i < 10; ++i) slower.observe(pass_seconds(even, {1e-9, 1.2e-9}), even);
  EXPECT_FALSE(slower.look(set, even, 0, 0, 1000).empty());
}

// A move pays only if the time it saves on the slowest rank over the steps
// left is more than twice what the last move took.
TEST(RankBalance, AMoveMustPayForItself) {
  const ElementSet set = plate();
  const DomainSplit even = split_domain(set, 0, 2, kNodeBlock);
  RankBalance balance(2, true);
  const std::vector<double> cost = {1e-9, 2e-9};
  for (int i = 0; i < 10; ++i) balance.observe(pass_seconds(even, cost), even);
  // Slowest now: rank 1, 800 elements at 2 ns: 1.6 us a step; balanced
  // about 1.07 us: about 0.5 us a step saved.
  EXPECT_FALSE(balance.look(set, even, 1e-4, 0, 1000).empty());  // 0.5 ms saved > 0.2 ms
  EXPECT_TRUE(balance.look(set, even, 1e-3, 0, 1000).empty());   // not > 2 ms
  EXPECT_TRUE(balance.look(set, even, 1e-4, 0, 100).empty());    // 50 us saved
  EXPECT_TRUE(balance.look(set, even, 0, 0, 0).empty());         // no step left
}

// The cost at a look is the median since the last: one interrupted pass
// (30 times the usual) moves nothing, and a rank whose every pass since
// got slower is measured anew.
TEST(RankBalance, OneSlowPassMovesNothing) {
  const ElementSet set = plate();
  const DomainSplit even = split_domain(set, 0, 2, kNodeBlock);
  RankBalance balance(2, true);
  for (int i = 0; i < 10; ++i) balance.observe(pass_seconds(even, {1e-9, 1e-9}), even);
  balance.observe(pass_seconds(even, {1e-9, 30e-9}), even);
  EXPECT_TRUE(balance.look(set, even, 0, 0, 1000).empty());
  EXPECT_DOUBLE_EQ(balance.costs()[1], 1e-9);
  for (int i = 0; i < 10; ++i) balance.observe(pass_seconds(even, {1e-9, 3e-9}), even);
  EXPECT_FALSE(balance.look(set, even, 0, 0, 1000).empty());
  EXPECT_DOUBLE_EQ(balance.costs()[1], 3e-9);
}

// The wait between looks: kBalanceEvery steps, doubled after each look
// that moves the parts, halved after each that does not.
TEST(RankBalance, MovesBackAndForthGrowRare) {
  const ElementSet set = plate();
  const DomainSplit even = split_domain(set, 0, 2, kNodeBlock);
  const DomainSplit moved =
      split_domain(set, 0, 2, kNodeBlock, {},
                   part_owners_by_speed(split_domain(set, 0, 2, kNodeBlock).part_cost, {2.0, 1.0}));
  RankBalance balance(2, true);
  EXPECT_FALSE(balance.due(kBalanceEvery - 1));
  EXPECT_TRUE(balance.due(kBalanceEvery));
  // Costs that favour the other split at each look: a move each time.
  std::size_t steps = kBalanceEvery;
  std::vector<std::size_t> waits;
  for (int i = 0; i < 4; ++i) {
    const DomainSplit& now = i % 2 == 0 ? even : moved;
    const std::vector<double> cost =
        i % 2 == 0 ? std::vector<double>{1e-9, 2e-9} : std::vector<double>{1e-9, 0.5e-9};
    balance.observe(pass_seconds(now, cost), now);
    ASSERT_FALSE(balance.look(set, now, 0, steps, 1000000).empty()) << "look " << i;
    std::size_t next = steps;
    while (!balance.due(next)) ++next;
    waits.push_back(next - steps);
    steps = next;
  }
  EXPECT_EQ(waits, (std::vector<std::size_t>{2 * kBalanceEvery, 4 * kBalanceEvery,
                                             8 * kBalanceEvery, 16 * kBalanceEvery}));
  // A look without a move halves the wait.
  balance.observe(pass_seconds(even, {1e-9, 1e-9}), even);
  EXPECT_TRUE(balance.look(set, even, 0, steps, 1000000).empty());
  EXPECT_TRUE(balance.due(steps + 8 * kBalanceEvery));
  EXPECT_FALSE(balance.due(steps + 8 * kBalanceEvery - 1));
}

// --balance count: the costs measured alike, no move ever proposed.
TEST(RankBalance, WithoutMovesItOnlyMeasures) {
  const ElementSet set = plate();
  const DomainSplit even = split_domain(set, 0, 2, kNodeBlock);
  RankBalance balance(2, false);
  EXPECT_FALSE(balance.moves());
  for (int i = 0; i < 10; ++i) balance.observe(pass_seconds(even, {1e-9, 3e-9}), even);
  EXPECT_TRUE(balance.look(set, even, 0, kBalanceEvery, 1000000).empty());
  EXPECT_EQ(balance.costs(), (std::vector<double>{1e-9, 3e-9}));
}

// A move whose gain the ranks do not measure (the costs changed with the
// shares) is undone at the next look, and the move back is not judged.
TEST(RankBalance, AMoveThatDidNotPayIsUndone) {
  const ElementSet set = plate();
  const DomainSplit even = split_domain(set, 0, 2, kNodeBlock);
  RankBalance balance(2, true);
  balance.observe(pass_seconds(even, {1e-9, 2e-9}), even);
  const std::vector<int> owner = balance.look(set, even, 0, kBalanceEvery, 1000000);
  ASSERT_FALSE(owner.empty());
  const DomainSplit moved = split_domain(set, 0, 2, kNodeBlock, {}, owner);
  // Rank 0's share grew and its cost per element doubled: its pass now
  // takes longer than rank 1's did before the move.
  balance.observe(pass_seconds(moved, {2e-9, 2e-9}), moved);
  EXPECT_EQ(balance.look(set, moved, 0, 3 * kBalanceEvery, 1000000), even.part_owner);
  // Back on the even split with the first costs, the move pays again and
  // is proposed again, judged anew at the look after.
  balance.observe(pass_seconds(even, {1e-9, 2e-9}), even);
  EXPECT_EQ(balance.look(set, even, 0, 7 * kBalanceEvery, 1000000), owner);
  // A move that paid stands.
  balance.observe(pass_seconds(moved, {1e-9, 2e-9}), moved);
  EXPECT_TRUE(balance.look(set, moved, 0, 15 * kBalanceEvery, 1000000).empty());
}

}  // namespace
}  // namespace fdem
