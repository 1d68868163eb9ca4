#!/bin/sh
# A change to robots/ (the model) against an older build: the old binary must read the old
# robot files, which compare_runs.py (one tree) cannot give it. This runs OLD on the
# scenarios of REF's tree (its robots beside them) into out/compare/old, then compare_runs.py
# with ALPHRED_COMPARE_KEEP_OLD=1 for the new side, then prints the summary figures that
# moved (scripts/summary_delta.py).
#   scripts/compare_model_change.sh OLD_ALPHRED REF NEW_ALPHRED
#   e.g. scripts/compare_model_change.sh /work/main/build/alphred main build/alphred
set -eu
old_bin=$(realpath "$1"); ref=$2; new_bin=$(realpath "$3")
root=$(cd "$(dirname "$0")/.." && pwd)
tree=$(mktemp -d)
trap 'rm -rf "$tree"' EXIT
git -C "$root" archive "$ref" robots scenarios | tar -x -C "$tree"
for sc in "$tree"/scenarios/*.yaml; do
  name=$(basename "$sc" .yaml)
  rm -rf "$root/out/compare/old/$name"
  mkdir -p "$root/out/compare/old"
  "$old_bin" run "$sc" --out "$root/out/compare/old/$name" --quiet > /dev/null 2>&1 || echo "$name: old run exited $?"
done
ALPHRED_COMPARE_KEEP_OLD=1 /usr/bin/python3 "$root/scripts/compare_runs.py" "$old_bin" "$new_bin" || true
/usr/bin/python3 "$root/scripts/summary_delta.py" "$root/out/compare/old" "$root/out/compare/new"
