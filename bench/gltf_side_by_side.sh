#!/usr/bin/env bash
# bench/gltf_side_by_side.sh [BUILD_DIR] (default: build)
#
# glTF throughput of Kinema and of three.js on one file, in one run (issue 3): writes the
# fixture of bench/gltf_fixture.h (100 nodes x TRS x 10 minutes at 60 fps, LINEAR, about
# 187 MB) with kinema-gltf-fixture, times three.js r187's GLTFLoader.parse of it in Node
# (bench/threejs_gltf_parse.mjs), runs kinema-bench's import/export benchmarks on the
# same file, and prints a table with the ratio Kinema / three.js from this run.
#
# Repetitions (the medians are reported): THREE_REPETITIONS (default 5) for three.js,
# IMPORT_REPETITIONS (5) for importGltf and the write, EXPORT_REPETITIONS (3) for
# exportGltf, which takes the longest. The raw results stay in OUT_DIR if it is set.
# Works from a fresh build: `make build && bench/gltf_side_by_side.sh`.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-build}"
[[ "$build" = /* ]] || build="$root/$build"
bin="$build/bin"
for program in kinema-bench kinema-gltf-fixture; do
  if [[ ! -x "$bin/$program" ]]; then
    echo "$bin/$program is missing: build first (make build, or cmake --build $build)" >&2
    exit 1
  fi
done
if [[ ! -d "$root/tests/conformance/node_modules/three" ]]; then
  echo "three.js is not installed: run make deps-npm" >&2
  exit 1
fi

work="$(mktemp -d "${TMPDIR:-/tmp}/kinema-gltf-side-by-side-XXXXXX")"
trap 'rm -rf "$work"' EXIT
out="${OUT_DIR:-$work}"
mkdir -p "$out"
fixture="$work/fixture.glb"

echo "== machine: $(nproc) CPUs, load average $(cut -d' ' -f1-3 /proc/loadavg), $(node --version), commit $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo '?')"
echo "== writing the fixture"
"$bin/kinema-gltf-fixture" "$fixture"

echo "== three.js GLTFLoader.parse, ${THREE_REPETITIONS:-5} repetitions"
node --expose-gc "$root/bench/threejs_gltf_parse.mjs" "$fixture" --repetitions "${THREE_REPETITIONS:-5}" >"$out/threejs.json"

echo "== kinema-bench: importGltf and the write, ${IMPORT_REPETITIONS:-5} repetitions; exportGltf, ${EXPORT_REPETITIONS:-3}"
run_bench() {  # FILTER REPETITIONS OUT.json
  KINEMA_BENCH_GLTF="$fixture" "$bin/kinema-bench" --benchmark_filter="$1" --benchmark_repetitions="$2" \
    --benchmark_display_aggregates_only=true --benchmark_out="$3" --benchmark_out_format=json
}
run_bench '^BM_Gltf(Import|WriteAtomically)' "${IMPORT_REPETITIONS:-5}" "$out/kinema_import.json"
run_bench '^BM_GltfExport' "${EXPORT_REPETITIONS:-3}" "$out/kinema_export.json"

echo "== load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
echo
node "$root/bench/gltf_side_by_side_table.mjs" "$out/threejs.json" "$out/kinema_import.json" "$out/kinema_export.json"
