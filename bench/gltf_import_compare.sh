#!/usr/bin/env bash
# bench/gltf_import_compare.sh OLD_CLI NEW_CLI [FILE...]
#
# Checks that two kinema-cli binaries import glTF files the same way: for each file (by
# default every .gltf and .glb under ../shared/assets and fuzz/regressions), runs
# `CLI import FILE -o OUT.kinema` with each binary and compares, byte for byte, the
# document written, the messages printed (standard output and error) and the exit status.
# A refused file must be refused with the same message. Prints one line per difference
# and a summary; exits 1 if any file differs. Used for the import speed work of issue 13
# (docs/PERFORMANCE.md "Import, third pass"): the old binary is built from the commit
# before, e.g. `git worktree add /tmp/old <commit>`, or a copy of bin/kinema-cli kept aside.
set -uo pipefail

if [[ $# -lt 2 ]]; then
  echo "usage: $0 OLD_CLI NEW_CLI [FILE...]" >&2
  exit 2
fi
old="$1"
new="$2"
shift 2
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
files=("$@")
if [[ ${#files[@]} -eq 0 ]]; then
  mapfile -t files < <(find "$root/../shared/assets" "$root/fuzz/regressions" -type f \( -name '*.gltf' -o -name '*.glb' \) | sort)
fi

work="$(mktemp -d "${TMPDIR:-/tmp}/kinema-import-compare-XXXXXX")"
trap 'rm -rf "$work"' EXIT
differ=0
for f in "${files[@]}"; do
  for side in old new; do
    cli="$old"
    [[ $side == new ]] && cli="$new"
    rm -f "$work/doc.kinema"
    "$cli" import "$f" -o "$work/doc.kinema" --quiet >"$work/out" 2>"$work/err"
    echo "exit $?" >>"$work/err"
    mv "$work/out" "$work/$side.out"
    mv "$work/err" "$work/$side.err"
    if [[ -f "$work/doc.kinema" ]]; then mv "$work/doc.kinema" "$work/$side.kinema"; else : >"$work/$side.kinema"; fi
  done
  for part in kinema out err; do
    if ! cmp -s "$work/old.$part" "$work/new.$part"; then
      echo "DIFFERS ($part): $f"
      differ=$((differ + 1))
    fi
  done
done
echo "${#files[@]} files compared, $differ differences"
[[ $differ -eq 0 ]]
