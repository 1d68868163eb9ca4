#!/bin/bash
# compare_runs.py against an old commit's own robots and scenarios: the old binary run from an
# export of that commit (run from this worktree it would load this tree's robots/), then the new
# binary through compare_runs.py with the old outputs kept, then the summary table.
#   scripts/manip_compare_old_robots.sh OLD_ALPHRED OLD_COMMIT NEW_ALPHRED
# e.g. scripts/manip_compare_old_robots.sh /work/notes/alphred_62b7d2b 62b7d2b build/alphred
set -u
if [ $# -ne 3 ]; then sed -n 2,6p "$0"; exit 2; fi
old_bin=$(realpath "$1"); commit=$2; new_bin=$(realpath "$3")
root=$(cd "$(dirname "$0")/.." && pwd)
export_dir=$(mktemp -d)
trap 'rm -rf "$export_dir"' EXIT
git -C "$root" archive "$commit" robots scenarios | tar -x -C "$export_dir" || exit 2
mkdir -p "$root/out/compare/old"
for f in "$export_dir"/scenarios/*.yaml; do
  n=$(basename "$f" .yaml)
  rm -rf "$root/out/compare/old/$n"
  "$old_bin" run "$f" --out "$root/out/compare/old/$n" --quiet > /dev/null 2>&1
  echo "$n: old rc $?"
done
cd "$root" && ALPHRED_COMPARE_KEEP_OLD=1 /usr/bin/python3 scripts/compare_runs.py "$old_bin" "$new_bin"
/usr/bin/python3 scripts/manip_compare_table.py out/compare
