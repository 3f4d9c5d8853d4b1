#include "fdem/core/mpi_world.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "fdem/core/error.hpp"

#ifdef FDEM_HAVE_MPI
#define OMPI_SKIP_MPICXX 1  // the C API only
#include <mpi.h>
#endif

namespace fdem {
namespace {

bool g_started = false;
int g_rank = 0;
int g_ranks = 1;

}  // namespace

bool launched_by_mpi() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMIX_RANK") != nullptr;
}

#ifdef FDEM_HAVE_MPI

bool start_mpi_if_launched(int& argc, char**& argv, const char** /*why*/) {
  if (!launched_by_mpi()) return true;
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  // An error on one rank ends the job with a status (abort_all_ranks), not
  // with MPI's default message per rank.
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_ARE_FATAL);
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_ranks);
  g_started = true;
  return true;
}

void stop_mpi() {
  if (g_started) MPI_Finalize();
  g_started = false;
}

void send_to_rank(int dest, int tag, std::span<const double> values) {
  MPI_Send(values.data(), int(values.size()), MPI_DOUBLE, dest, tag, MPI_COMM_WORLD);
}

std::optional<RankMessage> poll_rank_message() {
  if (!g_started) return std::nullopt;
  int arrived = 0;
  MPI_Status status;
  MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &arrived, &status);
  if (!arrived) return std::nullopt;
  int count = 0;
  MPI_Get_count(&status, MPI_DOUBLE, &count);
  RankMessage m{.source = status.MPI_SOURCE, .tag = status.MPI_TAG,
                .values = std::vector<double>(std::size_t(count))};
  MPI_Recv(m.values.data(), count, MPI_DOUBLE, m.source, m.tag, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return m;
}

void sum_over_ranks(std::span<double> values) {
  if (!g_started) return;
  MPI_Allreduce(MPI_IN_PLACE, values.data(), int(values.size()), MPI_DOUBLE, MPI_SUM,
                MPI_COMM_WORLD);
}

int max_over_ranks(int value) {
  if (!g_started) return value;
  int max = value;
  MPI_Allreduce(&value, &max, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return max;
}

void gather_from_ranks(std::span<const double> mine, std::span<double> all,
                       const std::vector<int>& counts) {
  if (!g_started) {
    std::copy(mine.begin(), mine.end(), all.begin());
    return;
  }
  std::vector<int> offsets(counts.size(), 0);
  for (std::size_t r = 1; r < counts.size(); ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
  MPI_Allgatherv(mine.data(), int(mine.size()), MPI_DOUBLE, all.data(), counts.data(),
                 offsets.data(), MPI_DOUBLE, MPI_COMM_WORLD);
}

void exchange_with_ranks(const std::vector<int>& peers,
                         const std::vector<std::span<const double>>& sends,
                         const std::vector<std::span<double>>& recvs) {
  if (!g_started || peers.empty()) return;
  constexpr int kHaloTag = 18;
  // Messages between two ranks with one tag arrive in the order sent, so
  // the pieces of each span match up.
  std::vector<MPI_Request> requests;
  const auto post = [&](auto* data, std::size_t size, auto&& start) {
    for (std::size_t at = 0; at < size; at += kMessageDoubles)
      start(data + at, int(std::min(kMessageDoubles, size - at)), &requests.emplace_back());
  };
  for (std::size_t i = 0; i < peers.size(); ++i)
    post(recvs[i].data(), recvs[i].size(), [&](double* p, int n, MPI_Request* q) {
      MPI_Irecv(p, n, MPI_DOUBLE, peers[i], kHaloTag, MPI_COMM_WORLD, q);
    });
  for (std::size_t i = 0; i < peers.size(); ++i)
    post(sends[i].data(), sends[i].size(), [&](const double* p, int n, MPI_Request* q) {
      MPI_Isend(p, n, MPI_DOUBLE, peers[i], kHaloTag, MPI_COMM_WORLD, q);
    });
  MPI_Waitall(int(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
}

void abort_all_ranks(int status) {
  if (g_started) MPI_Abort(MPI_COMM_WORLD, status);
  std::_Exit(status);
}

#else  // a build without MPI: one rank

bool start_mpi_if_launched(int&, char**&, const char** why) {
  if (!launched_by_mpi()) return true;
  *why = "this fdem was built without MPI (FDEM_MPI=OFF, or no libopenmpi-dev when it was "
         "configured); rebuild it with MPI to run it under mpirun";
  return false;
}

void stop_mpi() {}

void send_to_rank(int, int, std::span<const double>) {}

std::optional<RankMessage> poll_rank_message() { return std::nullopt; }

void sum_over_ranks(std::span<double>) {}

int max_over_ranks(int value) { return value; }

void gather_from_ranks(std::span<const double> mine, std::span<double> all,
                       const std::vector<int>&) {
  std::copy(mine.begin(), mine.end(), all.begin());
}

void exchange_with_ranks(const std::vector<int>&, const std::vector<std::span<const double>>&,
                         const std::vector<std::span<double>>&) {}

void abort_all_ranks(int status) { std::_Exit(status); }

#endif

void gather_probed_from_peers(std::span<const double> mine, std::span<double> all,
                              const std::vector<int>& room, std::vector<int>& counts) {
  std::vector<std::size_t> offset(room.size() + 1, 0);
  for (std::size_t r = 0; r < room.size(); ++r) offset[r + 1] = offset[r] + std::size_t(room[r]);
  const auto self = std::size_t(g_rank);
  if (mine.size() > std::size_t(room[self])) {
    std::fprintf(stderr, "fdem: internal error: a piece of %zu doubles for a room of %d\n",
                 mine.size(), room[self]);
    abort_all_ranks(exit_internal);
  }
  std::copy(mine.begin(), mine.end(), all.begin() + std::ptrdiff_t(offset[self]));
  counts[self] = int(mine.size());
#ifdef FDEM_HAVE_MPI
  if (!g_started) return;
  constexpr int kProbedTag = 19;
  // Each piece but the last is kMessageDoubles long; the last, shorter
  // (empty when the length is a multiple), tells the receiver it is done.
  std::vector<MPI_Request> requests;
  for (int r = 0; r < g_ranks; ++r) {
    if (r == g_rank) continue;
    for (std::size_t at = 0;; at += kMessageDoubles) {
      const std::size_t n = std::min(kMessageDoubles, mine.size() - at);
      MPI_Isend(mine.data() + at, int(n), MPI_DOUBLE, r, kProbedTag, MPI_COMM_WORLD,
                &requests.emplace_back());
      if (n < kMessageDoubles) break;
    }
  }
  for (int r = 0; r < g_ranks; ++r) {
    if (r == g_rank) continue;
    std::size_t at = 0;
    for (int n = int(kMessageDoubles); n == int(kMessageDoubles);) {
      MPI_Status status;
      MPI_Probe(r, kProbedTag, MPI_COMM_WORLD, &status);
      MPI_Get_count(&status, MPI_DOUBLE, &n);
      if (at + std::size_t(n) > std::size_t(room[std::size_t(r)])) {
        std::fprintf(stderr, "fdem: internal error: rank %d sent more than its room of %d\n", r,
                     room[std::size_t(r)]);
        abort_all_ranks(exit_internal);
      }
      MPI_Recv(all.data() + offset[std::size_t(r)] + at, n, MPI_DOUBLE, r, kProbedTag,
               MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      at += std::size_t(n);
    }
    counts[std::size_t(r)] = int(at);
  }
  MPI_Waitall(int(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
#endif
}

int mpi_rank() { return g_rank; }
int mpi_ranks() { return g_ranks; }

}  // namespace fdem
