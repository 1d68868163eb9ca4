#!/usr/bin/env bash
# CPU time (user + sys) of CI's build and test steps for one or more commits, without ccache.
#
#   scripts/ci_cpu_time.sh WORKDIR REV [REV...]
#
# Each REV is cloned from this repository into WORKDIR/REV, configured, built with -j2 and
# tested with `ctest -j2`, as .ci/run does (setup.sh is left out: it installs, it does not
# build). CPU time rather than wall time, because this 2-core machine is shared and wall time
# follows the load; CPU time follows it much less (on a VM the other vCPU's work still slows a
# busy one a little, so compare commits measured back to back, under the same load).
# The table goes to stdout and WORKDIR/ci_cpu_time.tsv; every step's log stays in WORKDIR/REV.
set -euo pipefail
if [[ $# -lt 2 ]]; then
  echo "usage: $0 WORKDIR REV [REV...]" >&2
  exit 2
fi
repo="$(cd "$(dirname "$0")/.." && pwd)"
work="$1"
shift
mkdir -p "$work"
table="$work/ci_cpu_time.tsv"
for rev in "$@"; do
  git -C "$repo" rev-parse --verify --quiet "$rev^{commit}" > /dev/null ||
    { echo "$0: $rev: not a commit of $repo" >&2; exit 2; }
done
printf 'rev\tbuild_cpu_s\ttest_cpu_s\ttests_passed\tload_at_start\n' > "$table"
for rev in "$@"; do
  dir="$work/$rev"
  rm -rf "$dir"
  git clone -q "$repo" "$dir"
  git -C "$dir" checkout -q "$rev"
  load="$(cut -d' ' -f1 /proc/loadavg)"
  (
    cd "$dir"
    export CCACHE_DISABLE=1
    cmake -S . -B build > configure.log 2>&1
    /usr/bin/time -o build_time.txt -f '%U %S' cmake --build build -j2 > build.log 2>&1
    # A failing test does not stop the measurement; the pass count goes in the table.
    /usr/bin/time -o test_time.txt -f '%U %S' ctest --test-dir build -j2 > test.log 2>&1 || true
  )
  build_s="$(awk '{printf "%.0f", $1 + $2}' "$dir/build_time.txt")"
  test_s="$(awk '/^[0-9.]+ [0-9.]+$/ {printf "%.0f", $1 + $2}' "$dir/test_time.txt")"
  passed="$(grep -o '[0-9]*% tests passed, [0-9]* tests failed out of [0-9]*' "$dir/test.log" || echo '?')"
  printf '%s\t%s\t%s\t%s\t%s\n' "$rev" "$build_s" "$test_s" "$passed" "$load" >> "$table"
done
column -t -s $'\t' "$table"
