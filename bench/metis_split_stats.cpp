// What a METIS partition of a case's elements would give the MPI step,
// against fdem's bands, for a list of rank counts (issue 18: "METIS as an
// option if it helps the communication volume, measured";
// docs/performance.md, "METIS against the bands").
//   build/bench/metis_split_stats CASE [--set key=value ...] -- R1 R2 ...
//
// fdem's split cannot be any partition of the elements: a rank owns whole
// parts of the element set (bands across y: the parts' sums and the SIMD
// groups of 8 follow the element order that the serial bits fix,
// solver/domain_split.hpp). This tool therefore compares two partitions
// counted alike, element by element, with the same rules as split_domain
// but without its units (node blocks, ghost runs of whole groups of 8):
//  - "bands": each element's rank from fdem's own split (by count, or by
//    the parts' costs where the crack's nodes weigh: split_domain);
//  - "metis": METIS_PartMeshDual, the dual graph of shared edges (ncommon 2),
//    objective the total communication volume (METIS_OBJTYPE_VOL), with
//    contiguous parts and a fixed seed.
// A node belongs to the rank of its lowest-numbered element; a rank computes
// its own elements and every other element with a node it owns (so that it
// sums all of its nodes' corners), and receives the nodes of those elements
// that it does not own, plus the shared nodes (the nodal terms' and the
// observers', from the real split) of the other ranks. Each row has the
// columns of domain_split_stats, so that bench/mpi_scaling_model.py reads
// either partition's rows (grep them by their last column), then the edge
// cut and the communication volume (the nodes each rank receives, summed).
#include <metis.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "split_tool.hpp"

namespace {

struct Loads {
  double owned_over_mean = 0;
  double computed_over_mean = 0;
  std::size_t most_received_nodes = 0;  // the busiest receiver's: halo and others' shared nodes
  int most_peers = 0;
  std::size_t most_shared_owned = 0;  // the most shared nodes one rank owns
  std::size_t halo_nodes = 0;         // nodes received outside the shared ones, summed over ranks
  long edge_cut = 0;                  // element edges between two ranks
};

// The loads of `element_rank` (one rank per element, ranks 0 .. R-1).
Loads loads_of(const fdem::Mesh& mesh, const std::vector<int>& element_rank, int ranks,
               const std::vector<int32_t>& shared) {
  const std::size_t nodes = mesh.node_count(), elements = mesh.element_count();
  std::vector<int> node_rank(nodes, -1);
  for (std::size_t k = 0; k < elements; ++k)
    for (const int32_t n : mesh.triangles[k])
      if (node_rank[std::size_t(n)] < 0) node_rank[std::size_t(n)] = element_rank[k];
  std::vector<uint8_t> is_shared(nodes, 0);
  for (const int32_t n : shared) is_shared[std::size_t(n)] = 1;

  // (rank, element) for every element a rank computes, (rank, node) for
  // every node it receives: collected, then sorted and counted.
  std::vector<std::pair<int, std::size_t>> computed, received;
  std::vector<std::vector<uint8_t>> peer(std::size_t(ranks),
                                         std::vector<uint8_t>(std::size_t(ranks), 0));
  for (std::size_t k = 0; k < elements; ++k) {
    int who[4] = {element_rank[k], -1, -1, -1};
    int count = 1;
    for (const int32_t n : mesh.triangles[k]) {
      const int r = node_rank[std::size_t(n)];
      if (std::find(who, who + count, r) == who + count) who[count++] = r;
    }
    for (int i = 0; i < count; ++i) {
      computed.emplace_back(who[i], k);
      for (const int32_t n : mesh.triangles[k]) {
        const int owner = node_rank[std::size_t(n)];
        if (owner == who[i]) continue;
        received.emplace_back(who[i], std::size_t(n));
        peer[std::size_t(who[i])][std::size_t(owner)] =
            peer[std::size_t(owner)][std::size_t(who[i])] = 1;
      }
    }
  }
  for (const int32_t n : shared)
    for (int r = 0; r < ranks; ++r)
      if (r != node_rank[std::size_t(n)]) received.emplace_back(r, std::size_t(n));
  for (auto* v : {&computed, &received}) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end()), v->end());
  }
  Loads out;
  std::vector<std::size_t> owned(std::size_t(ranks), 0), computes(std::size_t(ranks), 0),
      receives(std::size_t(ranks), 0), shared_owned(std::size_t(ranks), 0);
  for (const int r : element_rank) ++owned[std::size_t(r)];
  for (const auto& [r, k] : computed) ++computes[std::size_t(r)];
  for (const auto& [r, n] : received) {
    ++receives[std::size_t(r)];
    if (!is_shared[n]) ++out.halo_nodes;
  }
  for (const int32_t n : shared) ++shared_owned[std::size_t(node_rank[std::size_t(n)])];
  const double mean = double(elements) / ranks;
  for (int r = 0; r < ranks; ++r) {
    const std::size_t i = std::size_t(r);
    out.owned_over_mean = std::max(out.owned_over_mean, owned[i] / mean);
    out.computed_over_mean = std::max(out.computed_over_mean, computes[i] / mean);
    out.most_received_nodes = std::max(out.most_received_nodes, receives[i]);
    out.most_shared_owned = std::max(out.most_shared_owned, shared_owned[i]);
    int peers = 0;
    for (int q = 0; q < ranks; ++q) peers += peer[i][std::size_t(q)];
    out.most_peers = std::max(out.most_peers, peers);
  }
  // Each interior edge is counted once, from its lower-numbered element.
  std::vector<std::pair<std::pair<int32_t, int32_t>, int>> edges;
  edges.reserve(3 * elements);
  for (std::size_t k = 0; k < elements; ++k)
    for (int a = 0; a < 3; ++a) {
      const int32_t p = mesh.triangles[k][std::size_t(a)],
                    q = mesh.triangles[k][std::size_t((a + 1) % 3)];
      edges.push_back({{std::min(p, q), std::max(p, q)}, element_rank[k]});
    }
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 1; i < edges.size(); ++i)
    if (edges[i].first == edges[i - 1].first && edges[i].second != edges[i - 1].second)
      ++out.edge_cut;
  return out;
}

// METIS's partition of the mesh's elements into `ranks` (its dual graph
// by shared edges; the communication volume minimised).
std::vector<int> metis_ranks(const fdem::Mesh& mesh, int ranks) {
  const std::size_t elements = mesh.element_count();
  std::vector<idx_t> eptr(elements + 1), eind(3 * elements);
  for (std::size_t k = 0; k < elements; ++k) {
    eptr[k] = idx_t(3 * k);
    for (int a = 0; a < 3; ++a)
      eind[3 * k + std::size_t(a)] = idx_t(mesh.triangles[k][std::size_t(a)]);
  }
  eptr[elements] = idx_t(3 * elements);
  idx_t ne = idx_t(elements), nn = idx_t(mesh.node_count()), ncommon = 2, nparts = ranks,
        objval = 0;
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_OBJTYPE] = METIS_OBJTYPE_VOL;
  options[METIS_OPTION_CONTIG] = 1;
  options[METIS_OPTION_SEED] = 1;
  options[METIS_OPTION_UFACTOR] = 1;  // 0.1% imbalance, where 3% is the default: the bands are even
  std::vector<idx_t> epart(elements), npart(mesh.node_count());
  const int status =
      METIS_PartMeshDual(&ne, &nn, eptr.data(), eind.data(), nullptr, nullptr, &ncommon, &nparts,
                         nullptr, options, &objval, epart.data(), npart.data());
  if (status != METIS_OK)
    throw std::runtime_error("METIS_PartMeshDual failed, status " + std::to_string(status));
  return {epart.begin(), epart.end()};
}

void print_row(int r, std::size_t elements, std::size_t parts, const Loads& l,
               std::size_t values_bytes, std::size_t shared, const char* name) {
  // The other ranks' values: what RankValues brings a rank (its own aside).
  const std::size_t received =
      32 * l.most_received_nodes + values_bytes * std::size_t(r - 1) / std::size_t(r);
  std::printf("%5d %9zu %6zu %10.4f %13.4f %15zu %6d %7zu %12zu %11zu %10zu %9ld %6s\n", r,
              elements, parts, l.owned_over_mean, l.computed_over_mean, received, l.most_peers,
              shared, l.most_shared_owned, l.halo_nodes, values_bytes, l.edge_cut, name);
}

}  // namespace

int main(int argc, char** argv) {
  const fdem::bench::SplitToolArgs args = fdem::bench::split_tool_args(argc, argv);
  if (args.ranks.empty() ||
      std::any_of(args.ranks.begin(), args.ranks.end(), [](int r) { return r < 2; })) {
    std::fprintf(stderr,
                 "usage: metis_split_stats CASE [--set key=value ...] -- R1 R2 ... (each >= 2)\n");
    return 2;
  }
  try {
    const fdem::bench::SplitToolModel model(args, "metis_split_stats");
    fdem::Simulation& sim = *model.sim;
    const fdem::Mesh& mesh = sim.mesh();
    const fdem::ElementSet set = fdem::make_element_set(mesh);  // the parts of the sim's own
    std::printf("%5s %9s %6s %10s %13s %15s %6s %7s %12s %11s %10s %9s %6s\n", "R", "elements",
                "parts", "owned/mean", "computed/mean", "received_B/step", "peers", "shared",
                "max_shared_1", "halo_nodes", "values_B", "edge_cut", "split");
    for (const int r : args.ranks) {
      sim.enable_domain(0, r);
      const fdem::DomainSplit& d = sim.domain();
      std::vector<int32_t> shared;
      for (const auto& nodes : d.shared_nodes)
        shared.insert(shared.end(), nodes.begin(), nodes.end());
      std::vector<int> bands(mesh.element_count());
      for (std::size_t p = 0; p < d.part_owner.size(); ++p)
        for (std::size_t k = set.part_begin[p]; k < set.part_begin[p + 1]; ++k)
          bands[k] = d.part_owner[p];
      const std::size_t values = sizeof(double) * sim.rank_values().values.size();
      print_row(r, mesh.element_count(), d.part_owner.size(), loads_of(mesh, bands, r, shared),
                values, shared.size(), "bands");
      print_row(r, mesh.element_count(), d.part_owner.size(),
                loads_of(mesh, metis_ranks(mesh, r), r, shared), values, shared.size(), "metis");
      std::fflush(stdout);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "metis_split_stats: %s\n", e.what());
    return 2;
  }
  return 0;
}
