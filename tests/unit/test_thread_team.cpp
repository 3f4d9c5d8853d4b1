// The step loop's thread team (core/thread_team.hpp): every member runs
// every pass once, with the team's size; the caller sees all of a pass's
// writes when run() returns; passes in quick succession are never lost,
// nor is one that comes after the workers have gone to sleep; a run from
// inside a pass runs on its caller alone.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "fdem/core/thread_team.hpp"

namespace fdem {
namespace {

TEST(ThreadTeam, EveryMemberRunsEachPassOnce) {
  for (int size : {1, 2, 3}) {
    ThreadTeam team(size);
    ASSERT_EQ(team.size(), size);
    std::vector<int> calls(size, 0);
    for (int pass = 0; pass < 5000; ++pass)
      team.run([&](int member, int members) {
        ASSERT_EQ(members, size);
        ++calls[member];  // each member its own counter
      });
    for (int member = 0; member < size; ++member) EXPECT_EQ(calls[member], 5000) << size;
  }
}

TEST(ThreadTeam, ThePassIsCompleteWhenRunReturns) {
  ThreadTeam team(2);
  std::vector<long> data(1 << 16, 0);
  for (long pass = 1; pass <= 200; ++pass) {
    team.run([&](long member, long members) {
      const long n = long(data.size());
      for (long i = member * n / members; i < (member + 1) * n / members; ++i) data[i] += i;
    });
    // Member 1's half, written on the other thread, is all there.
    for (long i : {0L, 1L << 15, (1L << 16) - 1}) ASSERT_EQ(data[i], pass * i) << pass;
  }
}

TEST(ThreadTeam, APassAfterTheWorkersSleptStillRuns) {
  ThreadTeam team(2);
  int ran = 0;
  for (int pass = 0; pass < 3; ++pass) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // workers give up spinning
    team.run([&](int member, int) {
      if (member == 1) ++ran;
    });
    EXPECT_EQ(ran, pass + 1);
  }
}

// A member whose body runs a loop on the same team (the contact's narrow
// phase inside the element pass) gets the whole inner loop on its own
// thread, at once: no deadlock, and each inner index once.
TEST(ThreadTeam, ARunInsideAPassRunsOnTheCallingThread) {
  ThreadTeam team(2);
  std::vector<int> inner_calls(2, 0), inner_size(2, 0);
  for (int pass = 0; pass < 100; ++pass)
    team.run([&](int member, int) {
      team.run([&](int inner_member, int size) {
        EXPECT_EQ(inner_member, 0);
        ++inner_calls[member];
        inner_size[member] = size;
      });
    });
  for (int member = 0; member < 2; ++member) {
    EXPECT_EQ(inner_calls[member], 100) << member;
    EXPECT_EQ(inner_size[member], 1) << member;
  }
  // Outside a pass, the team is whole again.
  int members = 0;
  team.run([&](int member, int size) {
    if (member == 0) members = size;
  });
  EXPECT_EQ(members, 2);
}

// An exception on the calling member leaves run() only once the workers
// have finished their part, and the team works as before afterwards.
TEST(ThreadTeam, AnExceptionOnTheCallerWaitsForTheWorkers) {
  ThreadTeam team(2);
  std::atomic<int> worker_done{0};
  EXPECT_THROW(team.run([&](int member, int) {
    if (member == 0) throw std::runtime_error("caller");
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    worker_done = 1;
  }),
               std::runtime_error);
  EXPECT_EQ(worker_done.load(), 1);
  int members = 0;
  team.run([&](int member, int size) {
    if (member == 0) members = size;
  });
  EXPECT_EQ(members, 2);
}

}  // namespace
}  // namespace fdem
