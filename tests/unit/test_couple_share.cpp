// CoupleShare (contact/couple_share.hpp): how the candidate couples are
// divided among the ranks of a domain decomposition, checked against its
// definition. The exchanges need MPI and are checked end to end by
// Mpi.contact_divided (tests/mpi/mpi_checks.sh): byte-identical outputs on
// 1, 2 and 3 ranks and a resume across rank counts.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "fdem/contact/couple_share.hpp"

namespace fdem {
namespace {

/// An ascending candidate list over `elements` discrete elements in which
/// element i has a random number (0 to 6) of couples as `first`.
std::vector<Couple> random_couples(int elements, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<Couple> couples;
  for (int i = 0; i + 1 < elements; ++i) {
    const int partners = int(rng() % 7);
    std::set<int> seconds;
    for (int k = 0; k < partners; ++k) seconds.insert(i + 1 + int(rng() % unsigned(elements - i - 1)));
    for (int j : seconds) couples.push_back({i, j});
  }
  return couples;
}

TEST(CoupleShare, RanksTakeConsecutiveRunsOfNearlyEqualLength) {
  const int elements = 900;
  const std::vector<Couple> couples = random_couples(elements, 3);
  ASSERT_GE(couples.size(), kCouplesDividedMin);
  for (int ranks : {2, 3, 7, 32}) {
    std::size_t expected_first = 0;
    for (int r = 0; r < ranks; ++r) {
      CoupleShare share(r, ranks, elements);
      const auto [first, last] = share.own_couples(couples);
      ASSERT_TRUE(share.divided());
      // The runs tile the list in rank order...
      EXPECT_EQ(first, expected_first) << ranks << " ranks, rank " << r;
      expected_first = last;
      // ... never split the couples of one first element...
      if (first > 0 && first < couples.size()) {
        EXPECT_NE(couples[first - 1].first, couples[first].first);
      }
      // ... and hold about 1/R of them: off by at most the couples of one
      // first element (at most 6 here) at each end.
      const double share_of = double(couples.size()) / ranks;
      EXPECT_NEAR(double(last - first), share_of, 12.0) << ranks << " ranks, rank " << r;
    }
    EXPECT_EQ(expected_first, couples.size());
  }
}

TEST(CoupleShare, ACoupleKeepsItsRankThroughLaterRebuilds) {
  const int elements = 900;
  CoupleShare share(1, 3, elements);
  const std::vector<Couple> before = random_couples(elements, 3);
  const auto [b0, b1] = share.own_couples(before);
  ASSERT_LT(b1, before.size());
  // Rank 1's first elements, cut on the first list: [lo, hi).
  const int32_t lo = before[b0].first, hi = before[b1].first;
  // Another list (a rebuild): rank 1 takes the couples whose first element
  // is in [lo, hi), whatever their number, so that no couple changes rank.
  const std::vector<Couple> after = random_couples(elements, 11);
  const auto [a0, a1] = share.own_couples(after);
  for (std::size_t c = 0; c < after.size(); ++c)
    EXPECT_EQ(c >= a0 && c < a1, after[c].first >= lo && after[c].first < hi) << "couple " << c;
}

TEST(CoupleShare, ShortListsStayWholeUntilALongOne) {
  const std::vector<Couple> all = random_couples(900, 5);
  const std::vector<Couple> short_list(all.begin(), all.begin() + kCouplesDividedMin - 1);
  CoupleShare share(1, 2, 900);
  const auto [f0, l0] = share.own_couples(short_list);
  EXPECT_FALSE(share.divided());
  EXPECT_EQ(f0, 0u);
  EXPECT_EQ(l0, short_list.size());
  const auto [f1, l1] = share.own_couples(all);
  EXPECT_TRUE(share.divided());
  EXPECT_GT(f1, 0u);
  EXPECT_EQ(l1, all.size());
  // One rank never divides.
  CoupleShare alone(0, 1, 900);
  alone.own_couples(all);
  EXPECT_FALSE(alone.divided());
}

TEST(CoupleShare, BoundsCoverEveryElement) {
  const std::vector<Couple> couples = random_couples(600, 9);
  const std::vector<int32_t> b = balanced_first_bounds(couples, 5, 600);
  ASSERT_EQ(b.size(), 6u);
  EXPECT_EQ(b.front(), 0);
  EXPECT_EQ(b.back(), 600);
  for (std::size_t r = 1; r < b.size(); ++r) EXPECT_LE(b[r - 1], b[r]);
  // More ranks than first elements: the extra ranks get empty ranges.
  const std::vector<Couple> few = {{0, 1}, {0, 2}, {1, 2}};
  const std::vector<int32_t> many = balanced_first_bounds(few, 8, 3);
  for (std::size_t r = 1; r < many.size(); ++r) EXPECT_LE(many[r - 1], many[r]);
  EXPECT_EQ(many.back(), 3);
}

}  // namespace
}  // namespace fdem
