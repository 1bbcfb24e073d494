#!/usr/bin/env bash
# bench/reduce_side_by_side.sh [BUILD_DIR] (default: build)
#
# Keyframe reduction beside glTF-Transform's resample() (issue 13), on the same files at
# the same tolerance: a dense 60 fps bake of smooth motion (written by
# tests/conformance/reduce_vs_resample.mjs without Kinema: 4 joints x TRS, 6 s) and the
# sampled Blender exports in ../shared/assets/blender-io-scenes (*__default.glb). For each,
# resample() at tolerance E and `kinema-cli reduce` with the tolerances that hold E
# (docs/REDUCE.md: distances within E, rotations within 4 asin(E/2)), then three.js
# (GLTFLoader + AnimationMixer) plays the input and both outputs at every input key and
# INSIDE points inside each input interval, and a table gives keys, bytes and the largest
# position / rotation (degrees) / scale / weight error each output plays. "resample held"
# is resample() at E/2, E/4, ... until three.js plays its output within E.
#
# TOLERANCES (default "1e-4 1e-3"): the E values; INSIDE (default 15). The raw JSON stays in
# OUT_DIR if it is set. Needs kinema-cli built and `make deps-npm` (glTF-Transform, three.js).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-build}"
[[ "$build" = /* ]] || build="$root/$build"
cli="$build/bin/kinema-cli"
conformance="$root/tests/conformance"
if [[ ! -x "$cli" ]]; then
  echo "$cli is missing: build first (cmake --build $build --target kinema-cli)" >&2
  exit 1
fi
if [[ ! -d "$conformance/node_modules/@gltf-transform/functions" || ! -d "$conformance/node_modules/three" ]]; then
  echo "glTF-Transform or three.js is not installed: run make deps-npm" >&2
  exit 1
fi
assets="${KINEMA_SHARED_DIR:-$root/../shared}/assets/blender-io-scenes"

work="$(mktemp -d "${TMPDIR:-/tmp}/kinema-reduce-side-by-side-XXXXXX")"
trap 'rm -rf "$work"' EXIT
out="${OUT_DIR:-$work}"
mkdir -p "$out"
inside="${INSIDE:-15}"

echo "== machine: $(nproc) CPUs, load average $(cut -d' ' -f1-3 /proc/loadavg), $(node --version), commit $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo '?'), $(date -u '+%Y-%m-%d %H:%M UTC')"
node "$conformance/reduce_vs_resample.mjs" generate "$work/dense60.glb" >/dev/null
inputs=("$work/dense60.glb")
for f in "$assets"/*__default.glb; do [[ -e "$f" ]] && inputs+=("$f"); done

: >"$out/results.jsonl"
for e in ${TOLERANCES:-1e-4 1e-3}; do
  read -r pos scl wgt rot < <(node "$conformance/reduce_vs_resample.mjs" tolerances "$e" |
    node -e 'const t = JSON.parse(require("fs").readFileSync(0, "utf8")); console.log(t.position, t.scale, t.weight, t.rotationDeg)')
  echo "== tolerance $e: kinema-cli reduce --position-tolerance $pos --scale-tolerance $scl --weight-tolerance $wgt --rotation-tolerance-deg $rot"
  for f in "${inputs[@]}"; do
    name="$(basename "$f" .glb)"
    reduced="$work/$name-kinema-$e.glb"
    "$cli" reduce "$f" -o "$reduced" --position-tolerance "$pos" --scale-tolerance "$scl" \
      --weight-tolerance "$wgt" --rotation-tolerance-deg "$rot" --json >"$out/$name-kinema-$e.json"
    node "$conformance/reduce_vs_resample.mjs" compare "$f" --kinema "$reduced" --tolerance "$e" \
      --resampled "$work/$name-resample-$e.glb" --inside "$inside" --until-held >>"$out/results.jsonl"
  done
done
echo "== load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
echo
node "$root/bench/reduce_side_by_side_table.mjs" "$out/results.jsonl"
