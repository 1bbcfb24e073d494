#!/bin/bash
# fuzz/run.sh BUILD_DIR SECONDS TARGET...: seeds each target's corpus (BUILD_DIR/corpus/T)
# from ../shared/assets, resources/ and fuzz/regressions/T, runs it for SECONDS, and prints
# its executions and coverage. A crash, leak or timeout leaves its input in
# BUILD_DIR/artifacts/T and fails the run (docs/FUZZING.md: every one becomes a test).
# FUZZ_SEED=<n> fixes libFuzzer's seed, so that a run from the same seeds is repeated
# input for input (CI does this); without it each run explores anew.
set -u
build=$1; seconds=$2; shift 2
root=$(cd "$(dirname "$0")/.." && pwd)
assets=$root/../shared/assets
status=0
for t in "$@"; do
  corpus=$build/corpus/$t; artifacts=$build/artifacts/$t
  mkdir -p "$corpus" "$artifacts"
  case $t in
    gltf) find "$assets" -name '*.gltf' -size -256k -exec cp -n {} "$corpus/" \; ;;
    glb) find "$assets" -name '*.glb' -size -256k -exec cp -n {} "$corpus/" \; ;;
    kinema) cp -n "$root"/resources/*.kinema "$corpus/" 2>/dev/null
            find "$root/docs" -name '*.kinema' -exec cp -n {} "$corpus/" \; ;;
    json_sax) cp -n "$root"/resources/*.kinema "$corpus/" 2>/dev/null
              find "$assets" -name '*.gltf' -size -64k -exec cp -n {} "$corpus/" \; ;;
    bvh) cp -n "$root"/tests/data/bvh/*.bvh "$corpus/" ;;
    # Clips, a single clip and an ObjectLoader scene written by three.js itself (needs node
    # and tests/conformance/node_modules; without them the corpus starts from regressions).
    three_json) [ -f "$corpus/scene.json" ] || node "$root/tests/conformance/three_json_import.mjs" generate "$corpus" >/dev/null 2>&1 \
                  || echo "fuzz_three_json: no three.js seeds (node or tests/conformance/node_modules missing)" ;;
  esac
  [ -d "$root/fuzz/regressions/$t" ] && cp -n "$root/fuzz/regressions/$t"/* "$corpus/" 2>/dev/null
  echo "== fuzz_$t for $seconds s, $(ls "$corpus" | wc -l) inputs in the corpus"
  "$build/fuzz_$t" "$corpus" ${FUZZ_SEED:+-seed=$FUZZ_SEED} -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
      -artifact_prefix="$artifacts/" -print_final_stats=1 2>"$build/fuzz_$t.log"
  rc=$?
  grep -E "^(#[0-9]+.*(DONE|pulse)|stat::number_of_executed_units|stat::peak_rss_mb|==.*ERROR)" "$build/fuzz_$t.log" | tail -4
  grep -E "cov: [0-9]+" -o "$build/fuzz_$t.log" | tail -1
  if [ $rc -ne 0 ]; then echo "fuzz_$t: FAILED (exit $rc); see $build/fuzz_$t.log and $artifacts"; status=1; fi
done
exit $status
