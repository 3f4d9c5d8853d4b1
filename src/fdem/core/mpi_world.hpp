#pragma once
/// \file MPI, when fdem was started by mpirun (or srun): the process's rank
/// among the ranks of the job, and small messages between ranks. Only a
/// process that an MPI launcher started initialises MPI (start_mpi_if_launched);
/// `fdem` started otherwise never calls MPI and is one rank of one. The MPI
/// headers stay inside mpi_world.cpp; a build without MPI (FDEM_MPI=OFF)
/// has the same functions, for one rank.
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace fdem {

/// True when an MPI launcher started this process: OpenMPI's mpirun sets
/// OMPI_COMM_WORLD_SIZE, Slurm's srun with PMIx PMIX_RANK.
bool launched_by_mpi();

/// Initialises MPI when launched_by_mpi() (MPI_Init_thread, MPI_THREAD_FUNNELED:
/// only the main thread calls MPI). Returns false, with the reason in `why`,
/// when it was launched so but this fdem was built without MPI. Call once, first in main.
bool start_mpi_if_launched(int& argc, char**& argv, const char** why);

/// MPI_Finalize when MPI was started; nothing otherwise.
void stop_mpi();

/// This process's rank (0 without MPI) and the job's ranks (1 without MPI).
int mpi_rank();
int mpi_ranks();

/// A message between ranks: a few doubles (point indices, exit statuses, times).
struct RankMessage {
  int source = 0;
  int tag = 0;
  std::vector<double> values;
};

/// Sends `values` to rank `dest` with `tag` (blocking until the buffer may
/// be reused; the messages are small, so MPI sends them eagerly).
void send_to_rank(int dest, int tag, std::span<const double> values);

/// The next message for this rank from any rank with any tag, or nullopt when none
/// has arrived (MPI_Iprobe: never waits).
std::optional<RankMessage> poll_rank_message();

/// Collectives over every rank (each rank must call them in the same order);
/// without MPI they act on this one rank.
/// Adds `values` element by element over the ranks, in place (MPI_Allreduce).
/// Exact where at most one rank holds a value other than 0 for each element
/// (x + 0 = x), which is how the domain decomposition uses it.
void sum_over_ranks(std::span<double> values);
/// The largest `value` of the ranks.
int max_over_ranks(int value);
/// Every rank's `mine`, rank by rank, into `all` (MPI_Allgatherv); `counts`
/// holds each rank's length.
void gather_from_ranks(std::span<const double> mine, std::span<double> all,
                       const std::vector<int>& counts);

/// Point to point, every rank with its peers at once: sends[i] to rank
/// peers[i] and recvs[i] from it (MPI_Isend, MPI_Irecv, then MPI_Waitall),
/// each pair of ranks listing each other, with the lengths both sides
/// agree on, in messages of at most kMessageDoubles. Without MPI there are
/// no peers and nothing moves.
void exchange_with_ranks(const std::vector<int>& peers,
                         const std::vector<std::span<const double>>& sends,
                         const std::vector<std::span<double>>& recvs);

/// The longest message exchange_with_ranks sends, 4 kB: OpenMPI sends
/// messages up to its transports' eager limit at once (4 kB for shared
/// memory, btl_vader_eager_limit; 8-12 kB for InfiniBand) and longer ones
/// by a rendezvous, a handshake more. On 2 ranks of this machine the paper
/// plate's 15 kB a step took 5.5-7 us in one message against 1.9-3 us with
/// the eager limit raised to 64 kB (docs/performance.md, "MPI").
constexpr std::size_t kMessageDoubles = 4096 / sizeof(double) - 8;

/// The most ranks among which fdem's all-to-all exchanges of short
/// messages go point to point (exchange_with_ranks, gather_probed_from_peers)
/// rather than by a collective: on 2 ranks of this machine OpenMPI's
/// Allgatherv of a few kB took 5.2-5.9 us against 1.0-1.2 us point to point
/// (docs/performance.md, "MPI"); with more ranks, each rank's R - 1
/// messages would outweigh the collective's log2 R rounds (the model of
/// bench/mpi_scaling_model.py).
constexpr int kDirectRanks = 8;

/// gather_from_ranks by point to point, for pieces of lengths the receivers
/// do not know, in one round: `mine` to every other rank, rank r's piece into `all` at the
/// sum of the rooms before r (it holds at most room[r] doubles: a longer
/// one is an internal error, which aborts every rank) and its length into
/// counts[r]. The receivers learn the lengths from the messages
/// themselves (MPI_Probe), in pieces of kMessageDoubles ended by a shorter
/// one, with no round of counts first. Collective; for short messages on
/// at most kDirectRanks ranks.
void gather_probed_from_peers(std::span<const double> mine, std::span<double> all,
                              const std::vector<int>& room, std::vector<int>& counts);

/// Ends every rank at once with `status` (MPI_Abort), for a rank that cannot
/// go on while others wait for it.
[[noreturn]] void abort_all_ranks(int status);

}  // namespace fdem
