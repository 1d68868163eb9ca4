#!/usr/bin/env bash
# Runs one command on a CPU that nothing else uses, as a robot's computer would give its
# real-time loop: every other task and every movable interrupt is moved to the other CPUs for
# the command's duration, the command runs pinned to CPU under SCHED_FIFO, and the affinities
# are put back afterwards (also on Ctrl-C). Needs root (sched_setaffinity of other users'
# tasks, /proc/irq). Per-CPU kernel threads cannot move; the hypervisor's preemption of a
# virtual CPU is outside the guest's reach. Used for the timing figures of docs/performance.md.
#
#   sudo scripts/run_on_isolated_core.sh CPU PRIORITY COMMAND [ARGS...]
#   e.g. scripts/run_on_isolated_core.sh 1 50 build/alphred bench mpc --ipopt-every 10000
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: $0 CPU PRIORITY COMMAND [ARGS...]" >&2
  exit 2
fi
cpu=$1 prio=$2
shift 2
ncpu=$(nproc --all)
if ! [[ "$cpu" =~ ^[0-9]+$ ]] || [ "$cpu" -ge "$ncpu" ] || [ "$ncpu" -lt 2 ]; then
  echo "$0: CPU must be one of 0..$((ncpu - 1)) on a machine with at least 2 CPUs" >&2
  exit 2
fi
if ! [[ "$prio" =~ ^[0-9]+$ ]] || [ "$prio" -lt 1 ] || [ "$prio" -gt 99 ]; then
  echo "$0: PRIORITY must be 1..99 (SCHED_FIFO)" >&2
  exit 2
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "$0: needs root (moves other tasks and interrupts off CPU $cpu)" >&2
  exit 2
fi
all=$(( (1 << ncpu) - 1 ))
others=$(printf '%x' $(( all & ~(1 << cpu) )))
saved=$(mktemp -d)
restore() {
  # Tasks started during the run inherited the reduced mask: give every task the full set back,
  # and each interrupt its saved mask.
  for t in /proc/[0-9]*/task/[0-9]*; do taskset -p "$(printf '%x' $all)" "${t##*/}" >/dev/null 2>&1 || true; done
  for f in "$saved"/irq.*; do
    [ -e "$f" ] || continue
    cat "$f" > "/proc/irq/${f##*.}/smp_affinity" 2>/dev/null || true
  done
  rm -rf "$saved"
}
trap restore EXIT
for t in /proc/[0-9]*/task/[0-9]*; do taskset -p "$others" "${t##*/}" >/dev/null 2>&1 || true; done
for d in /proc/irq/[0-9]*; do
  n=${d##*/}
  cat "$d/smp_affinity" > "$saved/irq.$n" 2>/dev/null || continue
  echo "$others" > "$d/smp_affinity" 2>/dev/null || true
done
echo "run_on_isolated_core: CPU $cpu reserved; load average before: $(cut -d' ' -f1-3 /proc/loadavg)" >&2
taskset -c "$cpu" chrt -f "$prio" "$@"
