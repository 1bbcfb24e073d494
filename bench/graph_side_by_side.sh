#!/usr/bin/env bash
# bench/graph_side_by_side.sh [BUILD_DIR] (default: build)
#
# Blend-graph evaluation beside a single clip's sampling and beside three.js's mixer, in
# one run (issue 5): kinema-bench's BM_GraphCrossfadeAdditive, BM_GraphSingleClip and
# BM_PoseEvaluation/quat_linear on 1,000 nodes, then three.js r187's AnimationMixer on the
# same clips exported as glTF (kinema-graph-fixture, bench/threejs_graph_mixer.mjs).
# Figures: ns per node-sample (one node's full TRS at one frame).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-build}"
[[ "$build" = /* ]] || build="$root/$build"
bin="$build/bin"
for program in kinema-bench kinema-graph-fixture; do
  if [[ ! -x "$bin/$program" ]]; then
    echo "$bin/$program is missing: build first (cmake --build $build --target $program)" >&2
    exit 1
  fi
done
work="$(mktemp -d "${TMPDIR:-/tmp}/kinema-graph-side-by-side-XXXXXX")"
trap 'rm -rf "$work"' EXIT

echo "== machine: $(nproc) CPUs, load average $(cut -d' ' -f1-3 /proc/loadavg), $(node --version), commit $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo '?')"
"$bin/kinema-graph-fixture" "$work/graph.glb" 1000 >/dev/null
"$bin/kinema-bench" --benchmark_filter='BM_Graph|BM_PoseEvaluation/quat_linear/nodes:1000' \
  --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_format=json --benchmark_out="$work/kinema.json" --benchmark_out_format=json >/dev/null
node "$root/bench/threejs_graph_mixer.mjs" "$work/graph.glb" 1500 5 >"$work/three.json"
# Python reads the benchmark JSON: Google Benchmark writes NaN for the coefficient of
# variation of a counter that is always 0 (allocs), which JSON.parse refuses.
python3 - "$work/kinema.json" "$work/three.json" <<'PY'
import json, sys
k = json.load(open(sys.argv[1]))
t = json.load(open(sys.argv[2]))
def median(name):
    return next(b for b in k["benchmarks"] if b["name"].startswith(name) and b.get("aggregate_name") == "median")["per_node"] * 1e9
rows = [
    ("two clips crossfading + additive layer", median("BM_GraphCrossfadeAdditive"), t["crossfadeAdditiveNsPerNode"]),
    ("single clip through a graph", median("BM_GraphSingleClip"), t["singleClipNsPerNode"]),
    ("single clip, applyClip (no graph)", median("BM_PoseEvaluation/quat_linear"), None),
]
print("| 1,000 nodes, ns per node-sample | Kinema | three.js mixer | Kinema / three.js |")
print("|---|---|---|---|")
for name, mine, three in rows:
    print(f"| {name} | {mine:.0f} | {'-' if three is None else f'{three:.0f}'} | {'-' if three is None else f'{mine / three:.2f}'} |")
PY
