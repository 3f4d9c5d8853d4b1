#include "fdem/solver/domain_split.hpp"

#include <algorithm>
#include <array>
#include <initializer_list>
#include <span>

#include "fdem/core/mpi_world.hpp"

namespace fdem {

namespace {

/// Parts to ranks by the element count before each part's middle: R
/// bands of nearly equal element counts (`elements`, one per part), cut on
/// part boundaries.
std::vector<int> part_owners(const std::vector<double>& elements, int ranks) {
  double total = 0;
  for (const double c : elements) total += c;
  total = std::max(total, 1.0);
  std::vector<int> owner(elements.size());
  double before = 0;
  for (std::size_t p = 0; p < owner.size(); ++p) {
    const double middle = before + 0.5 * elements[p];
    owner[p] = std::min(ranks - 1, int(middle * ranks / total));
    before += elements[p];
  }
  return owner;
}

/// The largest of the ranks' costs under `owner`.
double busiest_cost(const std::vector<double>& part_cost, const std::vector<int>& owner,
                    int ranks) {
  std::vector<double> cost(std::size_t(ranks), 0.0);
  for (std::size_t p = 0; p < owner.size(); ++p) cost[std::size_t(owner[p])] += part_cost[p];
  return *std::max_element(cost.begin(), cost.end());
}

/// Each part's element count.
std::vector<double> part_sizes(const ElementSet& set) {
  std::vector<double> elements(set.part_count());
  for (std::size_t p = 0; p < elements.size(); ++p)
    elements[p] = double(set.part_begin[p + 1] - set.part_begin[p]);
  return elements;
}

/// The split by element count, or by the parts' costs where that makes the
/// busiest rank's cost smaller. A part is the unit of either: weighing the
/// worked nodes moves whole parts off their owners, which pays where their
/// work is more than a part's (a horizontal crack in one band) and not
/// where it is spread thin (an inclined crack across the bands). The split
/// by cost is the balance's at equal speeds, which leaves no rank without
/// a part while there are as many parts as ranks.
std::vector<int> balanced_part_owners(const ElementSet& set, const std::vector<double>& part_cost,
                                      int ranks) {
  const std::vector<double> elements = part_sizes(set);
  std::vector<int> by_count = part_owners(elements, ranks);
  if (elements == part_cost) return by_count;
  std::vector<int> by_cost =
      part_owners_by_speed(part_cost, std::vector<double>(std::size_t(ranks), 1.0));
  return busiest_cost(part_cost, by_cost, ranks) < busiest_cost(part_cost, by_count, ranks)
             ? by_cost
             : by_count;
}

/// Each node's part: the part of the lowest-numbered element of its
/// block's first node (-1 for a node of no element), whose owner owns the
/// node.
std::vector<long> node_parts(const ElementSet& set, const std::vector<long>& part_of,
                             long node_block) {
  std::vector<long> first(set.nodes, -1);
  for (std::size_t k = 0; k < set.size(); ++k)
    for (const uint32_t d : {set.d0[k], set.d1[k], set.d2[k]})
      if (long& o = first[d / 2]; o < 0) o = part_of[k];
  std::vector<long> part(set.nodes);
  for (std::size_t n = 0; n < set.nodes; ++n) part[n] = first[n - n % std::size_t(node_block)];
  return part;
}

/// Each part's elements, and kWorkedNodeElements for each worked node its
/// owner will own.
std::vector<double> part_costs(const ElementSet& set, const std::vector<long>& node_part,
                               const std::vector<int32_t>& worked) {
  std::vector<double> cost = part_sizes(set);
  for (const int32_t n : worked)
    cost[std::size_t(std::max(node_part[std::size_t(n)], 0L))] += kWorkedNodeElements;
  return cost;
}

/// 4 doubles per node of `nodes`: u_next and v, or the reverse.
void pack(const std::vector<int32_t>& nodes, const NodalState& s, double* out) {
  for (const int32_t n : nodes) {
    const std::size_t d = 2 * std::size_t(n);
    *out++ = s.u_next[d];
    *out++ = s.u_next[d + 1];
    *out++ = s.v[d];
    *out++ = s.v[d + 1];
  }
}
void unpack(const std::vector<int32_t>& nodes, const double* in, NodalState& s) {
  for (const int32_t n : nodes) {
    const std::size_t d = 2 * std::size_t(n);
    s.u_next[d] = *in++;
    s.u_next[d + 1] = *in++;
    s.v[d] = *in++;
    s.v[d + 1] = *in++;
  }
}

}  // namespace

std::vector<std::size_t> owned_element_counts(const ElementSet& set,
                                              const std::vector<int>& part_owner, int ranks) {
  std::vector<std::size_t> owned(std::size_t(ranks), 0);
  for (std::size_t p = 0; p < part_owner.size(); ++p)
    owned[std::size_t(part_owner[p])] += set.part_begin[p + 1] - set.part_begin[p];
  return owned;
}

std::vector<int> part_owners_by_speed(const std::vector<double>& part_cost,
                                      const std::vector<double>& speeds) {
  const int ranks = int(speeds.size());
  const std::size_t parts = part_cost.size();
  double total = 0, cost = 0;
  for (const double s : speeds) total += s;
  for (const double c : part_cost) cost += c;
  // Rank r's band ends where the speeds of ranks 0..r reach their share of
  // the cost; a part goes to the band that holds its middle.
  std::vector<double> band_end(speeds.size());
  double before = 0;
  for (std::size_t r = 0; r < speeds.size(); ++r) {
    before += speeds[r];
    band_end[r] = cost * before / total;
  }
  std::vector<int> owner(parts);
  int r = 0;
  double below = 0;
  for (std::size_t p = 0; p < parts; ++p) {
    const double middle = below + 0.5 * part_cost[p];
    below += part_cost[p];
    while (r < ranks - 1 && middle >= band_end[std::size_t(r)]) ++r;
    owner[p] = r;
  }
  if (long(parts) < ranks) return owner;
  // At least one part each: no rank skipped, and enough parts left after
  // each for the ranks above it.
  for (std::size_t p = 0; p < parts; ++p) {
    const int lowest = std::max(0, ranks - int(parts - p));
    if (p == 0) {
      owner[p] = 0;
      continue;
    }
    owner[p] = std::clamp(std::max(owner[p], lowest), owner[p - 1], owner[p - 1] + 1);
  }
  return owner;
}

DomainSplit split_domain(const ElementSet& set, int rank, int ranks, long node_block,
                         const SharedNodes& shared, std::vector<int> part_owner) {
  DomainSplit d;
  d.rank = rank;
  d.ranks = ranks;
  d.node_block = node_block;
  const long parts = long(set.part_count());
  const std::size_t elements = set.size();
  std::vector<long> part_of(elements);
  for (long p = 0; p < parts; ++p)
    for (std::size_t k = set.part_begin[std::size_t(p)]; k < set.part_begin[std::size_t(p) + 1];
         ++k)
      part_of[k] = p;
  const std::vector<long> node_part = node_parts(set, part_of, node_block);
  d.part_cost = part_costs(set, node_part, shared.worked);
  d.part_owner =
      part_owner.empty() ? balanced_part_owners(set, d.part_cost, ranks) : std::move(part_owner);
  const std::vector<std::size_t> owned_elements = owned_element_counts(set, d.part_owner, ranks);
  d.node_owner.resize(set.nodes);
  for (std::size_t n = 0; n < set.nodes; ++n)
    d.node_owner[n] = node_part[n] < 0 ? 0 : d.part_owner[std::size_t(node_part[n])];
  d.owned_nodes.assign(std::size_t(ranks), {});
  for (std::size_t n = 0; n < set.nodes; ++n)
    d.owned_nodes[std::size_t(d.node_owner[n])].push_back(int32_t(n));
  std::vector<char> is_shared(set.nodes, shared.every ? 1 : 0);
  for (const int32_t n : shared.nodes) is_shared[std::size_t(n)] = 1;
  d.shared_in_halo = ranks <= kDirectRanks;
  // Each rank's ghost elements: the other ranks' elements of a node it
  // owns, by group of 8 (part boundaries fall on groups, so a group is in
  // one part); its ghost nodes: the other ranks' nodes of its parts'
  // elements and of its ghost elements. The halo carries the ghost nodes
  // that are not shared anyway. One pass over the elements finds them for
  // every rank at once: the ranks that compute element k are its part's
  // owner and its nodes' owners, and inside a rank's band those are one.
  const auto rank_count = static_cast<std::size_t>(ranks);
  const auto key = [](int r, std::size_t i) { return uint64_t(r) << 32 | uint64_t(i); };
  std::vector<uint64_t> ghost_groups, ghost_nodes;  ///< key(rank, group or node)
  for (std::size_t k = 0; k < elements; ++k) {
    const std::array<uint32_t, 3> nodes = {set.d0[k] / 2, set.d1[k] / 2, set.d2[k] / 2};
    const int owner = d.part_owner[std::size_t(part_of[k])];
    const std::array<int, 4> computers = {owner, d.node_owner[nodes[0]], d.node_owner[nodes[1]],
                                          d.node_owner[nodes[2]]};
    for (std::size_t i = 0; i < computers.size(); ++i) {
      const int r = computers[i];
      if (std::find(computers.begin(), computers.begin() + std::ptrdiff_t(i), r) !=
          computers.begin() + std::ptrdiff_t(i))
        continue;  // met already
      if (r != owner) ghost_groups.push_back(key(r, k / 8));
      for (const uint32_t n : nodes)
        if (d.node_owner[n] != r) ghost_nodes.push_back(key(r, n));
    }
  }
  for (std::vector<uint64_t>* v : {&ghost_groups, &ghost_nodes}) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end()), v->end());
  }
  // Beyond kDirectRanks, the ghost nodes of a halo message of at most
  // kSmallHaloNodes go with the shared nodes instead (see the header).
  if (!d.shared_in_halo) {
    std::vector<std::size_t> halo_of(rank_count * rank_count, 0);  ///< [r][q]: r's from q
    const auto pair_of = [&](uint64_t k) {
      const auto n = std::size_t(k & 0xffffffffu);
      return std::size_t(k >> 32) * rank_count + std::size_t(d.node_owner[n]);
    };
    for (const uint64_t k : ghost_nodes)
      if (!is_shared[std::size_t(k & 0xffffffffu)]) ++halo_of[pair_of(k)];
    for (const uint64_t k : ghost_nodes)  // the counts are taken: marking as we go is safe
      if (halo_of[pair_of(k)] <= kSmallHaloNodes) is_shared[std::size_t(k & 0xffffffffu)] = 1;
  }
  d.shared_nodes.assign(rank_count, {});
  for (std::size_t n = 0; n < set.nodes; ++n)
    if (is_shared[n]) d.shared_nodes[std::size_t(d.node_owner[n])].push_back(int32_t(n));
  for (const auto& nodes : d.shared_nodes)
    d.shared_counts.push_back(d.shared_in_halo ? 0 : int(4 * nodes.size()));
  std::vector<std::vector<int32_t>> send(rank_count), recv(rank_count);
  std::vector<char> receives_from(rank_count * rank_count, 0);  ///< [r][q]: r receives from q
  auto group_at = ghost_groups.begin();
  auto node_at = ghost_nodes.begin();
  for (int r = 0; r < ranks; ++r) {
    RankLoad& load = d.loads.emplace_back();
    load.owned_elements = owned_elements[std::size_t(r)];
    load.computed_elements = load.owned_elements;
    for (; group_at != ghost_groups.end() && int(*group_at >> 32) == r; ++group_at) {
      const std::size_t g = std::size_t(*group_at & 0xffffffffu);
      load.computed_elements += std::min(8 * g + 8, elements) - 8 * g;
      if (r != rank) continue;
      if (d.ghost_bounds.empty() || d.ghost_bounds.back() != 8 * g) {
        d.ghost_bounds.push_back(8 * g);
        d.ghost_bounds.push_back(0);
      }
      d.ghost_bounds.back() = std::min(8 * g + 8, elements);
    }
    if (r == rank)
      for (long p = 0; p < parts; ++p)
        if (d.part_owner[std::size_t(p)] == r) d.parts.push_back(p);
    // What it receives: its halo from their owners, and every other
    // rank's shared nodes (up to kDirectRanks in the halo messages).
    char* const from = &receives_from[std::size_t(r) * rank_count];
    for (int q = 0; q < ranks; ++q) {
      if (q == r) continue;
      load.received_nodes += d.shared_nodes[std::size_t(q)].size();
      from[q] = d.shared_in_halo && !d.shared_nodes[std::size_t(q)].empty();
    }
    for (; node_at != ghost_nodes.end() && int(*node_at >> 32) == r; ++node_at) {
      const auto n = std::size_t(*node_at & 0xffffffffu);
      ++d.halo_nodes;
      if (is_shared[n]) continue;
      ++load.received_nodes;
      from[d.node_owner[n]] = 1;
      if (r == rank)
        recv[std::size_t(d.node_owner[n])].push_back(int32_t(n));
      else if (d.node_owner[n] == rank)
        send[std::size_t(r)].push_back(int32_t(n));
    }
  }
  for (const int32_t n : shared.worked)
    ++d.loads[std::size_t(d.node_owner[std::size_t(n)])].worked_nodes;
  for (std::size_t r = 0; r < rank_count; ++r)
    for (std::size_t q = 0; q < rank_count; ++q)
      d.loads[r].peers += receives_from[r * rank_count + q] || receives_from[q * rank_count + r];
  // Up to kDirectRanks every other rank is a peer: the step's RankValues
  // travel in these messages, whatever the nodes.
  for (std::size_t r = 0; r < rank_count; ++r)
    if (d.shared_in_halo) d.loads[r].peers = ranks - 1;
  for (int q = 0; q < ranks; ++q) {
    if (q == rank) continue;
    if (d.shared_in_halo) {
      const auto& mine = d.shared_nodes[std::size_t(rank)];
      const auto& theirs = d.shared_nodes[std::size_t(q)];
      send[std::size_t(q)].insert(send[std::size_t(q)].end(), mine.begin(), mine.end());
      recv[std::size_t(q)].insert(recv[std::size_t(q)].end(), theirs.begin(), theirs.end());
    } else if (send[std::size_t(q)].empty() && recv[std::size_t(q)].empty()) {
      continue;
    }
    d.peers.push_back(q);
    d.send_nodes.push_back(std::move(send[std::size_t(q)]));
    d.recv_nodes.push_back(std::move(recv[std::size_t(q)]));
  }
  const long blocks = (long(set.nodes) + node_block - 1) / node_block;
  for (long b = 0; b < blocks; ++b)
    if (d.owns_block(b)) d.blocks.push_back(b);
  const std::size_t largest = *std::max_element(owned_elements.begin(), owned_elements.end());
  d.max_over_mean_elements = double(largest) * ranks / double(std::max<std::size_t>(elements, 1));
  return d;
}

RankValues rank_values(const DomainSplit& split, const std::vector<int>& entry_owner) {
  RankValues v;
  v.values.assign(entry_owner.size(), 0.0);
  v.owned.assign(std::size_t(split.ranks), {});
  for (std::size_t i = 0; i < entry_owner.size(); ++i)
    v.owned[std::size_t(entry_owner[i])].push_back(int32_t(i));
  if (!split.shared_in_halo)
    for (int r = 0; r < split.ranks; ++r)
      v.gather_counts.push_back(split.shared_counts[std::size_t(r)] +
                                int(v.owned[std::size_t(r)].size()));
  return v;
}

std::size_t received_bytes_per_step(const DomainSplit& split, const RankValues& values, int r) {
  return sizeof(double) * (4 * split.loads[std::size_t(r)].received_nodes + values.values.size() -
                           values.owned[std::size_t(r)].size());
}

void exchange_after_kick(const DomainSplit& split, NodalState& state, RankValues& values,
                         std::vector<double>& buffer) {
  const std::size_t peers = split.peers.size();
  const std::vector<int32_t>& entries = values.owned[std::size_t(split.rank)];
  const auto entries_of = [&](int r) -> const std::vector<int32_t>& {
    return values.owned[std::size_t(r)];
  };
  const auto pack_values = [&](double* out) {
    for (const int32_t i : entries) *out++ = values.values[std::size_t(i)];
  };
  const auto unpack_values = [&](int r, const double* in) {
    for (const int32_t i : entries_of(r)) values.values[std::size_t(i)] = *in++;
  };
  // Up to kDirectRanks the entries go in the halo messages, beyond in the
  // shared nodes' Allgatherv.
  const std::size_t in_halo = split.shared_in_halo ? 1 : 0;
  std::size_t halo = 0, shared = 0;
  for (std::size_t i = 0; i < peers; ++i)
    halo += 4 * (split.send_nodes[i].size() + split.recv_nodes[i].size()) +
            in_halo * (entries.size() + entries_of(split.peers[i]).size());
  for (const int c : values.gather_counts) shared += std::size_t(c);
  static const std::vector<int32_t> kNone;
  const std::vector<int32_t>& mine =
      split.shared_in_halo ? kNone : split.shared_nodes[std::size_t(split.rank)];
  const std::size_t own_size = split.shared_in_halo ? 0 : 4 * mine.size() + entries.size();
  buffer.resize(halo + shared + own_size);
  std::vector<std::span<const double>> sends(peers);
  std::vector<std::span<double>> recvs(peers);
  double* at = buffer.data();
  for (std::size_t i = 0; i < peers; ++i) {
    pack(split.send_nodes[i], state, at);
    if (in_halo) pack_values(at + 4 * split.send_nodes[i].size());
    sends[i] = {at, 4 * split.send_nodes[i].size() + in_halo * entries.size()};
    at += sends[i].size();
    recvs[i] = {at, 4 * split.recv_nodes[i].size() + in_halo * entries_of(split.peers[i]).size()};
    at += recvs[i].size();
  }
  double* const all = at;
  double* const own = all + shared;
  pack(mine, state, own);
  exchange_with_ranks(split.peers, sends, recvs);
  for (std::size_t i = 0; i < peers; ++i) {
    unpack(split.recv_nodes[i], recvs[i].data(), state);
    if (in_halo) unpack_values(split.peers[i], recvs[i].data() + 4 * split.recv_nodes[i].size());
  }
  if (split.shared_in_halo) return;
  pack_values(own + 4 * mine.size());
  gather_from_ranks({own, own_size}, {all, shared}, values.gather_counts);
  const double* in = all;
  for (int r = 0; r < split.ranks; ++r) {
    const std::vector<int32_t>& theirs = split.shared_nodes[std::size_t(r)];
    if (r != split.rank) {
      unpack(theirs, in, state);
      unpack_values(r, in + 4 * theirs.size());
    }
    in += std::size_t(values.gather_counts[std::size_t(r)]);
  }
}

namespace {

/// `fields` of the nodes by_owner[r] from each rank r to every rank
/// (MPI_Allgatherv), rank `rank`'s own from its `state`: the nodes of each
/// list ascending, each field's 2 values per node.
void gather_from_owners(const std::vector<std::vector<int32_t>>& by_owner, int rank,
                        std::initializer_list<std::vector<double>*> fields,
                        std::vector<double>& buffer) {
  const std::size_t per_node = 2 * fields.size();
  std::vector<int> counts;
  std::size_t total = 0;
  for (const auto& nodes : by_owner) {
    counts.push_back(int(per_node * nodes.size()));
    total += per_node * nodes.size();
  }
  const std::vector<int32_t>& mine = by_owner[std::size_t(rank)];
  buffer.resize(total + per_node * mine.size());
  double* const own = buffer.data() + total;
  double* out = own;
  for (const int32_t n : mine)
    for (const std::vector<double>* field : fields) {
      *out++ = (*field)[2 * std::size_t(n)];
      *out++ = (*field)[2 * std::size_t(n) + 1];
    }
  gather_from_ranks({own, per_node * mine.size()}, {buffer.data(), total}, counts);
  const double* in = buffer.data();
  for (const auto& nodes : by_owner)
    for (const int32_t n : nodes)
      for (std::vector<double>* field : fields) {
        (*field)[2 * std::size_t(n)] = *in++;
        (*field)[2 * std::size_t(n) + 1] = *in++;
      }
}

}  // namespace

void gather_every_node(const DomainSplit& split, NodalState& state, std::vector<double>& buffer) {
  gather_from_owners(split.owned_nodes, split.rank, {&state.u, &state.v, &state.v_prev}, buffer);
}

namespace {

/// The nodes rank `split.rank` holds the serial values of after a step:
/// its own, those it receives (the halo, the others' shared), its shared.
std::vector<char> held_nodes(const DomainSplit& split) {
  std::vector<char> held(split.node_owner.size(), 0);
  for (const int32_t n : split.owned_nodes[std::size_t(split.rank)]) held[std::size_t(n)] = 1;
  for (const auto& nodes : split.recv_nodes)
    for (const int32_t n : nodes) held[std::size_t(n)] = 1;
  for (const auto& nodes : split.shared_nodes)
    for (const int32_t n : nodes) held[std::size_t(n)] = 1;
  return held;
}

}  // namespace

void bring_nodes_for_split(const DomainSplit& before, const DomainSplit& after, NodalState& state,
                           std::vector<double>& buffer) {
  const std::vector<char> had = held_nodes(before), needs = held_nodes(after);
  std::vector<double> missing;  // node indices, exact as doubles
  for (std::size_t n = 0; n < needs.size(); ++n)
    if (needs[n] && !had[n]) missing.push_back(double(n));
  // Every rank's count, then every rank's list.
  const auto ranks = std::size_t(after.ranks);
  std::vector<double> counts(ranks);
  const double count = double(missing.size());
  gather_from_ranks({&count, 1}, counts, std::vector<int>(ranks, 1));
  std::vector<int> lengths;
  std::size_t total = 0;
  for (const double c : counts) {
    lengths.push_back(int(c));
    total += std::size_t(c);
  }
  std::vector<double> asked(total);
  gather_from_ranks(missing, asked, lengths);
  // Each asked node once, grouped by its former owner (ascending within),
  // its u and v from there.
  std::vector<char> listed(needs.size(), 0);
  for (const double n : asked) listed[std::size_t(n)] = 1;
  std::vector<std::vector<int32_t>> by_owner(ranks);
  for (std::size_t n = 0; n < listed.size(); ++n)
    if (listed[n]) by_owner[std::size_t(before.node_owner[n])].push_back(int32_t(n));
  gather_from_owners(by_owner, before.rank, {&state.u, &state.v}, buffer);
}

}  // namespace fdem
