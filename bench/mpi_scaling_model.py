#!/usr/bin/python3
"""The model of docs/performance.md ("MPI"): time per step of a plate on R
ranks of one thread, compute against exchange, on a typical InfiniBand
cluster (100 Gb/s EDR/HDR100: MPI latency ALPHA = 1.5 us per message,
bandwidth BETA = 12 GB/s; the figures of the Ohio State micro-benchmarks on
such fabrics), from the loads that fdem's own split gives each rank:

    build/bench/domain_split_stats CASE [--set ...] -- 2 4 8 ... > STATS
    /usr/bin/python3 bench/mpi_scaling_model.py STATS REPLICATED_US [DIVIDED_US RECORDS [OWNED_US]]

STATS is the tool's table, with its lines per rank (or the rows of one partition of
bench/metis_split_stats, which prints the same columns and more for
fdem's bands and for METIS, counted element by element: `grep ' metis$'`):
per R the busiest rank's computed elements over the mean, the bytes it
receives per step, its peers, the shared nodes, the most of them one rank
owns. REPLICATED_US is the work every rank repeats
each step (the contact and the nodal terms, measured on one rank: the
contact phases of summary.json per step); DIVIDED_US is the part of the
contact that the ranks divide evenly (the couples of a list of at least
512 and their boxes, contact/couple_share.hpp), RECORDS the couples with
an active point a step, whose 144-byte records every rank receives (0
without); OWNED_US the per-node work on the shared nodes that falls to
their owners (the contact's rebuild check and its forces on f), of which
the busiest owner does the share max_shared_1 / shared. One step of the
rank with the most work:

    compute    = T_E * computed elements + REPLICATED_US + DIVIDED_US / R
                 + OWNED_US * max_shared_1 / shared

Where STATS has domain_split_stats's lines per rank ("rank R r computed
worked sums"), the compute is instead the largest of the ranks' own:

    compute_r  = T_E * computed_r + DIVIDED_US / R + OWNED_US * worked_r / worked
                 + REPLICATED_US if rank r sums the couples (rank 0 and the
                 owners of surface nodes: Contact::divide_among_ranks)

REPLICATED_US then being the sum in couple order, which the other ranks
leave out. The exchange below is the busiest receiver's either way.
    halo       = peers * ALPHA + halo bytes / BETA (point to point)
    shared     = in the halo messages up to 8 ranks; beyond, an Allgatherv:
                 ceil(log2 R) * ALPHA + shared bytes * (R - 1) / R / BETA
                 (the received bytes less the shared nodes' are the halo's)
    values     = the part sums, prescribed forces and the like, each from
                 its owner to every rank, in the same messages (their bytes
                 are in the received bytes: solver/domain_split.hpp,
                 RankValues), no latency of their own; until they rode
                 there, one MPI_Allreduce a step cost ceil(log2 R) *
                 (ALPHA + values bytes / BETA), 11.6 us at 32 ranks
    (the signals and the checkpoint clock, once an MPI_Allreduce every 16
    steps, ride in the values too)
    couples    = with DIVIDED_US, the records: up to 8 ranks point to
                 point in one round, the lengths read off the messages,
                 (R - 1) * ALPHA + 144 * RECORDS * (R - 1) / R / BETA;
                 beyond, one Allgatherv of each rank's count and its
                 expected records (the last step's count, an eighth more
                 and 2: contact/couple_share.hpp), padded, and a second
                 round for the rest on a fraction SECOND of the steps,
                 ceil(log2 R) * ALPHA * (1 + SECOND)
                 + 144 * (1.125 * RECORDS + 2 R) * (R - 1) / R / BETA

and the serial step is T_E * E + REPLICATED_US + DIVIDED_US + OWNED_US. T_E = 5.6 ns is fdem's
element-step at one thread on the paper plate (docs/performance.md, Status),
for every rank size: a rank's smaller share fits its caches better, which
the model does not credit. Weak scaling keeps the busiest rank's load of
R = 32 (bands across y: a taller plate of the same width gives each rank
the same band) and grows only the log2 R terms; its reference is a rank's share of the
serial work at R = 32, so that it starts from the strong scaling's
efficiency there.
"""
import math
import sys

ALPHA = 1.5e-6   # s, MPI latency of one message
BETA = 12e9      # bytes/s
T_E = 5.6e-9     # s per element-step, one thread
DIRECT_RANKS = 8  # kDirectRanks (core/mpi_world.hpp)
SECOND = 0.022   # steps with a second round: 103 of 4727 on 9 ranks of tests/cases/many_couples.toml


def read_stats(path):
    rows, ranks = {}, {}
    for line in open(path):
        f = line.split()
        if len(f) >= 11 and f[0].isdigit():
            r = int(f[0])
            rows[r] = dict(elements=int(f[1]), computed=float(f[4]), received=int(f[5]),
                           peers=int(f[6]), shared=int(f[7]), most_shared=int(f[8]))
        elif len(f) == 6 and f[0] == "rank":
            ranks.setdefault(int(f[1]), []).append((int(f[3]), int(f[4]), f[5] == "1"))
    for r, per_rank in ranks.items():
        if r in rows:
            rows[r]["ranks"] = per_rank
    return rows


def own_work(row, owned):
    """The share of the owners' per-node work on the busiest owner."""
    return owned * row["most_shared"] / max(row["shared"], 1)


def compute(row, r, replicated, per_rank, divided, owned):
    """The busiest rank's work a step on R = r; with per_rank, the row's
    loads scaled to per_rank elements a rank (weak scaling)."""
    e = row["elements"]
    if "ranks" not in row:
        return (T_E * row["computed"] * (per_rank if per_rank else e / r) + replicated
                + divided / r + own_work(row, owned))
    scale = per_rank / (e / len(row["ranks"])) if per_rank else 1.0
    worked = max(sum(w for _, w, _ in row["ranks"]), 1)
    return max(T_E * computed * scale + divided / r + owned * w / worked
               + (replicated if sums else 0.0)
               for computed, w, sums in row["ranks"])


def step(row, r, replicated, per_rank=None, divided=0.0, records=0, owned=0.0):
    rounds = math.ceil(math.log2(r))
    shared_bytes = 32 * row["shared"]
    halo_bytes = row["received"] - (0 if r <= DIRECT_RANKS else shared_bytes * (r - 1) // r)
    halo = row["peers"] * ALPHA + halo_bytes / BETA
    shared = 0.0 if r <= DIRECT_RANKS else rounds * ALPHA + shared_bytes * (r - 1) / r / BETA
    couples = 0.0
    if divided > 0:
        if r <= DIRECT_RANKS:
            couples = (r - 1) * ALPHA + 144 * records * (r - 1) / r / BETA
        else:
            couples = (rounds * ALPHA * (1 + SECOND)
                       + 144 * (1.125 * records + 2 * r) * (r - 1) / r / BETA)
    return compute(row, r, replicated, per_rank, divided, owned), halo + shared + couples


def main():
    if len(sys.argv) not in (3, 5, 6):
        sys.exit(__doc__)
    rows = read_stats(sys.argv[1])
    replicated = float(sys.argv[2]) * 1e-6
    divided = float(sys.argv[3]) * 1e-6 if len(sys.argv) >= 5 else 0.0
    records = int(sys.argv[4]) if len(sys.argv) >= 5 else 0
    owned = float(sys.argv[5]) * 1e-6 if len(sys.argv) == 6 else 0.0
    extra = dict(divided=divided, records=records, owned=owned)
    e = next(iter(rows.values()))["elements"]
    serial = T_E * e + replicated + divided + owned
    print(f"strong scaling, {e:,} elements, {replicated * 1e6:.1f} us replicated a step"
          + (f", {divided * 1e6:.1f} us divided, {records} records" if divided else "")
          + (f", {owned * 1e6:.1f} us on the shared nodes' owners" if owned else ""))
    print(f"{'R':>5} {'efficiency':>10} {'us/step':>9} {'compute':>8} {'exchange':>9}")
    for r, row in sorted(rows.items()):
        c, x = step(row, r, replicated, **extra)
        print(f"{r:5d} {serial / r / (c + x):10.1%} {1e6 * (c + x):9.1f} {1e6 * c:8.1f} {1e6 * x:9.1f}")
    if 32 in rows:
        per_rank = e / 32
        # A rank's share of the serial work at R = 32: the weak series
        # starts from the strong one's efficiency there.
        one = serial / 32
        print(f"\nweak scaling, {per_rank:,.0f} elements per rank (the loads of R = 32)")
        for r in (32, 64, 128, 256):
            c, x = step(rows[32], r, replicated, per_rank, **extra)
            print(f"{r:5d} {one / (c + x):10.1%}")
        print("\nelements per rank below which the exchange exceeds the compute "
              "(the loads of R = 32 and 256 kept)")
        for r in (32, 256):
            if r not in rows:
                continue
            per = 100.0
            while True:
                c, x = step(rows[r], r, replicated, per, **extra)
                if T_E * rows[r]["computed"] * per >= x:  # the elements' own compute
                    break
                per *= 1.05
            print(f"  R = {r}: {per:,.0f}")


main()
