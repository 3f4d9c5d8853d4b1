#!/usr/bin/env bash
# Whole-run benchmark on the paper's horizontal cracked plate (a = 5e-5 mm,
# eps = 1e-6, dt = 4e-9 s), printed as a Markdown table:
#   - ns per element-step at 1 and 2 threads, median of REPEATS runs of
#     DURATION seconds (all phases: summary.json performance.ns_per_element_step);
#   - the phase split of the 1- and 2-thread medians;
#   - scaling rows: the same plate at mesh sizes 0.48, 0.24 and 0.12 mm
#     (1x, 4x, 16x the elements), 1 thread, dt = 1e-9 s (stable for all
#     three: the contact limit falls with the element size), SCALE_STEPS
#     steps, median of REPEATS (the three sizes interleaved);
#   - peak resident memory (/usr/bin/time -v) of the 1x run, meshing and
#     from the mesh cache, and, unless MILLION=0, of a plate of about one
#     million elements (a few steps).
#   bench/whole_run.sh [fdem binary, default build/fdem]
# Environment: REPEATS (5), DURATION (2e-5), SCALE_STEPS (1000), MILLION (1).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
fdem=${1:-$root/build/fdem}
repeats=${REPEATS:-5} duration=${DURATION:-2e-5} scale_steps=${SCALE_STEPS:-1000}
million=${MILLION:-1}
case_file=$root/cases/paper/horizontal.toml
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# A mesh cache of this benchmark's own, empty at the start: the first run of
# each plate meshes it with Gmsh, the later ones read it (mesh_cache.hpp).
export FDEM_MESH_CACHE=$work/mesh_cache

# run NAME THREADS [--set ...]: one run under /usr/bin/time -v into $work/NAME.
run() {
  local name=$1 threads=$2
  shift 2
  /usr/bin/time -v -o "$work/$name.time" "$fdem" run "$case_file" -o "$work/$name" \
    --threads "$threads" --quiet "$@" >/dev/null
}

short=(--set "time.duration=$duration" --set "analysis.window=[0.0,$duration]")
for ((i = 0; i < repeats; ++i)); do
  for threads in 1 2; do run "t${threads}_$i" "$threads" "${short[@]}"; done
done
scale_t=$(/usr/bin/python3 -c "print($scale_steps * 1e-9)")
scaled=(--set time.dt=1e-9 --set "time.duration=$scale_t" --set "analysis.window=[0.0,$scale_t]")
for ((i = 0; i < repeats; ++i)); do
  for size in 0.48e-3 0.24e-3 0.12e-3; do
    run "scale_${size}_$i" 1 --set "geometry.mesh_size=$size" "${scaled[@]}"
  done
done
if [[ $million == 1 ]]; then
  # 0.0545 mm: (0.48 / 0.0545)^2 x 12,886 = about 1.0 million triangles.
  run million 1 --set geometry.mesh_size=0.0545e-3 --set time.dt=2e-10 \
    --set time.duration=2e-9 --set "analysis.window=[0.0,2e-9]" --set sensors.0.every=1 \
    --set monitors.every=1
fi

/usr/bin/python3 - "$work" "$repeats" "$million" <<'EOF'
import json, re, statistics, sys
work, repeats, million = sys.argv[1], int(sys.argv[2]), sys.argv[3] == "1"

def summary(name):
    return json.load(open(f"{work}/{name}/summary.json"))

def peak_mb(name):
    text = open(f"{work}/{name}.time").read()
    return int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", text).group(1)) / 1024

def median_run(threads):
    runs = [summary(f"t{threads}_{i}") for i in range(repeats)]
    runs.sort(key=lambda s: s["performance"]["ns_per_element_step"])
    return runs[len(runs) // 2], [s["performance"]["ns_per_element_step"] for s in runs]

print(f"| threads | ns/element-step (median of {repeats}) | min | max | mesh elements | "
      "elements | contact detection | contact forces | integration | output |")
print("|---|---|---|---|---|---|---|---|---|---|")
for threads in (1, 2):
    s, all_ns = median_run(threads)
    p = s["performance"]["phases_s"]
    total = sum(p.values())
    split = " | ".join(f"{100 * p[k] / total:.1f}%" for k in
                       ("elements", "contact_detection", "contact_forces", "integration", "output"))
    print(f"| {threads} | {s['performance']['ns_per_element_step']:.2f} | {min(all_ns):.2f} | "
          f"{max(all_ns):.2f} | {s['mesh']['elements']} | {split} |")
print()
print("| plate | elements | ns/element-step (1 thread) | vs 1x | peak RSS [MB] |")
print("|---|---|---|---|---|")
base = None
for size, label in (("0.48e-3", "1x"), ("0.24e-3", "4x"), ("0.12e-3", "16x")):
    names = [f"scale_{size}_{i}" for i in range(repeats)]
    ns = statistics.median(summary(n)["performance"]["ns_per_element_step"] for n in names)
    base = base or ns
    print(f"| {label} ({float(size) * 1e3:g} mm) | {summary(names[0])['mesh']['elements']} | "
          f"{ns:.2f} | {ns / base:.2f} | {max(peak_mb(n) for n in names):.0f} |")
print()
cached = [f"t1_{i}" for i in range(1, repeats)]
print(f"peak RSS, paper plate (1 thread, {summary('t1_0')['mesh']['elements']} elements): "
      f"{peak_mb('t1_0'):.1f} MB meshing it (the first run, Gmsh loaded)"
      + (f", {max(peak_mb(n) for n in cached):.1f} MB from the mesh cache (the later runs)"
         if cached else ""))
if million:
    print(f"peak RSS, {summary('million')['mesh']['elements']} elements: {peak_mb('million'):.0f} MB")
EOF
