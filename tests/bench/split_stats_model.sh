#!/bin/bash
# Bench.split_stats_feed_the_model: the split tools' tables read by the
# scaling model (docs/performance.md, "MPI"), on the paper plate.
#   split_stats_model.sh DOMAIN_SPLIT_STATS METIS_SPLIT_STATS MODEL CASE WORK
# - domain_split_stats's rows, and metis_split_stats's rows of each
#   partition, each give the model's strong-scaling row for every R;
# - domain_split_stats has a line per rank of each R, the busiest's
#   computed elements those of its row;
# - the "bands" rows count fdem's own partition: their owned/mean is the
#   real split's;
# - METIS keeps the elements even (owned/mean within its 0.1% tolerance)
#   and, from 4 ranks on, cuts fewer edges and needs fewer halo nodes than
#   the bands: what it is for.
set -euo pipefail
split_stats=$1 metis_stats=$2 model=$3 case=$4 work=$5
rm -rf "$work" && mkdir -p "$work"
ranks=(2 4 8)
"$split_stats" "$case" -- "${ranks[@]}" > "$work/real.txt"
"$metis_stats" "$case" -- "${ranks[@]}" > "$work/both.txt"
grep ' bands$' "$work/both.txt" > "$work/bands.txt"
grep ' metis$' "$work/both.txt" > "$work/metis.txt"
for table in real bands metis; do
  /usr/bin/python3 "$model" "$work/$table.txt" 2.4 > "$work/model_$table.txt"
  rows=$(grep -cE '^ +(2|4|8) +[0-9.]+% ' "$work/model_$table.txt" || true)
  if [ "$rows" != 3 ]; then
    echo "FAIL: the model read $rows of 3 rows of $table:"; cat "$work/$table.txt" "$work/model_$table.txt"
    exit 1
  fi
done
/usr/bin/python3 - "$work" <<'PY'
import sys
work = sys.argv[1]
def rows(name):
    out = {}
    for line in open(f"{work}/{name}.txt"):
        f = line.split()
        if f and f[0].isdigit():
            out[int(f[0])] = f
    return out
real, bands, metis = rows("real"), rows("bands"), rows("metis")
bad = []
# domain_split_stats's lines per rank, which the model takes the busiest
# rank's work from: R of them for each R, their largest computed count the
# table's computed/mean.
per_rank = {}
for line in open(f"{work}/real.txt"):
    f = line.split()
    if f and f[0] == "rank":
        per_rank.setdefault(int(f[1]), []).append(int(f[3]))
for r in (2, 4, 8):
    got = per_rank.get(r, [])
    mean = int(real[r][1]) / r
    if len(got) != r or f"{max(got) / mean:.4f}" != real[r][4]:
        bad.append(f"R={r}: {len(got)} lines per rank, busiest {max(got, default=0) / mean:.4f} "
                   f"against computed/mean {real[r][4]}")
for r in (2, 4, 8):
    if bands[r][3] != real[r][3]:
        bad.append(f"R={r}: the bands' owned/mean {bands[r][3]} is not the split's {real[r][3]}")
    if float(metis[r][3]) > 1.002:
        bad.append(f"R={r}: METIS's owned/mean {metis[r][3]} is past its tolerance")
    if r >= 4 and not (int(metis[r][11]) < int(bands[r][11]) and int(metis[r][9]) < int(bands[r][9])):
        bad.append(f"R={r}: METIS's edge cut {metis[r][11]} and halo {metis[r][9]} against the bands' "
                   f"{bands[r][11]} and {bands[r][9]}")
if bad:
    sys.exit("FAIL: " + "; ".join(bad))
print("split tables: the model reads all three; bands match the split; METIS even, smaller cut")
PY
