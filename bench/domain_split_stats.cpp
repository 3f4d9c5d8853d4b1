// The domain split of a case for a list of rank counts, without MPI: what
// each rank would compute and receive per step (DomainSplit::loads), the
// inputs of the scaling model (bench/mpi_scaling_model.py, docs/performance.md
// "MPI"). Builds the model as `fdem run` does (mesh from the cache), with its
// probes, so that the shared nodes are a run's.
//   build/bench/domain_split_stats CASE [--set key=value ...] -- R1 R2 ...
// Prints one row per R: elements, parts, the largest rank's owned and
// computed elements over the mean, its received bytes per step (nodes and
// the other ranks' values), its peers, the shared nodes, the most of them
// one rank owns (their per-node work, such as the contact's rebuild check
// and its forces on f, falls to their owners), halo_nodes and the bytes of
// the step's values (RankValues: the part sums, the prescribed
// forces, the mass damping's blocks, the terms' own, one flag), which ride
// in the exchange after the kick; then the wall time of the split itself
// (Simulation::enable_domain: split_domain and the terms told), which a
// move of the ranks' balance repeats (solver/rank_balance.hpp). After the
// table, a line per rank of each R, "rank R r computed worked sums": its
// computed elements, the worked nodes it owns (SharedNodes::worked: the
// contact's surface nodes, its rebuild check and its forces on f) and
// whether it sums the contact's couples (rank 0 and the owners of surface
// nodes: Contact::divide_among_ranks), for the model to take the busiest
// rank's work rather than the sum of the maxima.
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "split_tool.hpp"

int main(int argc, char** argv) {
  const fdem::bench::SplitToolArgs args = fdem::bench::split_tool_args(argc, argv);
  if (args.ranks.empty()) {
    std::fprintf(stderr, "usage: domain_split_stats CASE [--set key=value ...] -- R1 R2 ...\n");
    return 2;
  }
  try {
    const fdem::bench::SplitToolModel model(args, "domain_split_stats");
    fdem::Simulation& sim = *model.sim;
    const std::size_t elements = sim.mesh().element_count();
    std::printf("%5s %9s %6s %10s %13s %15s %6s %7s %12s %11s %10s %9s\n", "R", "elements", "parts",
                "owned/mean", "computed/mean", "received_B/step", "peers", "shared", "max_shared_1",
                "halo_nodes", "values_B", "split_ms");
    std::string per_rank;
    for (const int r : args.ranks) {
      const auto start = std::chrono::steady_clock::now();
      sim.enable_domain(0, r);
      const double split_ms =
          1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const fdem::DomainSplit& d = sim.domain();
      std::size_t computed = 0, received = 0, shared = 0, most_shared = 0;
      int peers = 0;
      for (int q = 0; q < r; ++q) {
        const fdem::RankLoad& load = d.loads[std::size_t(q)];
        computed = std::max(computed, load.computed_elements);
        received = std::max(received, fdem::received_bytes_per_step(d, sim.rank_values(), q));
        peers = std::max(peers, load.peers);
        per_rank += "rank " + std::to_string(r) + " " + std::to_string(q) + " " +
                    std::to_string(load.computed_elements) + " " +
                    std::to_string(load.worked_nodes) + " " +
                    (q == 0 || load.worked_nodes > 0 ? "1" : "0") + "\n";
      }
      for (const auto& nodes : d.shared_nodes) {
        shared += nodes.size();
        most_shared = std::max(most_shared, nodes.size());
      }
      const double mean = double(elements) / r;
      const std::size_t values = sizeof(double) * sim.rank_values().values.size();
      std::printf("%5d %9zu %6zu %10.4f %13.4f %15zu %6d %7zu %12zu %11zu %10zu %9.1f\n", r,
                  elements, d.part_owner.size(), d.max_over_mean_elements, double(computed) / mean,
                  received, peers, shared, most_shared, d.halo_nodes, values, split_ms);
    }
    std::fputs(per_rank.c_str(), stdout);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "domain_split_stats: %s\n", e.what());
    return 2;
  }
  return 0;
}
