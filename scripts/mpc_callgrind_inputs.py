#!/usr/bin/env python3
"""Per-input instruction counts of `alphred bench mpc --callgrind-inputs` (load-independent).

Run the bench under callgrind with every dump in one file, then this script on that file:
  valgrind --tool=callgrind --instr-atstart=no --combine-dumps=yes --dump-instr=no \
      --callgrind-out-file=cg.bench build/alphred bench mpc --ipopt-every 10000 --callgrind-inputs 0-999
  /usr/bin/python3 scripts/mpc_callgrind_inputs.py cg.bench
Prints, per case (form, N, swing dynamics, backend), the median / p90 / p99 / max instructions
of one Mpc::Solve (formulate + solve) and the inputs that took the most; with --unconstrained,
also the difference active_set - riccati on the inputs both solve on the unconstrained path
(both below --below instructions, default: 1.05 x riccati's median).
"""
import argparse
import collections
import math
import re
import sys


def read(path):
    counts = collections.defaultdict(dict)
    case = None
    with open(path) as f:
        for line in f:
            if line.startswith('desc: Trigger: Client Request: input '):
                m = re.match(r'desc: Trigger: Client Request: input (\d+) (.*)', line)
                case = (int(m.group(1)), m.group(2).strip())
            elif line.startswith('totals:') and case:
                counts[case[1]][case[0]] = int(line.split()[1])
                case = None
    return counts


def rank(v, q):
    """Nearest rank, as core/order_stats.h."""
    return v[min(len(v) - 1, max(0, math.ceil(q * len(v)) - 1))]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('file')
    ap.add_argument('--unconstrained', action='store_true')
    ap.add_argument('--top', type=int, default=10)
    a = ap.parse_args()
    try:
        counts = read(a.file)
    except OSError as e:
        print(f'mpc_callgrind_inputs: {a.file}: {e.strerror}', file=sys.stderr)
        return 2
    if not counts:
        print(f'mpc_callgrind_inputs: {a.file}: no "input I ..." dumps (run the bench with --callgrind-inputs)',
              file=sys.stderr)
        return 2
    for case, d in sorted(counts.items()):
        v = sorted(d.values())
        top = sorted(d, key=d.get, reverse=True)[:a.top]
        print(f'{case}: {len(v)} inputs, instructions median {v[len(v) // 2]} p90 {rank(v, 0.9)} '
              f'p99 {rank(v, 0.99)} max {v[-1]}; most: ' + ' '.join(f'#{i} {d[i]}' for i in top))
    if a.unconstrained:
        for n in sorted({c.split(' ')[1] for c in counts}):
            aset = counts.get(f'direct {n} swing_on active_set')
            ric = counts.get(f'direct {n} swing_on riccati')
            if not aset or not ric:
                continue
            below = 1.05 * sorted(ric.values())[len(ric) // 2]
            both = [i for i in aset if i in ric and aset[i] < below and ric[i] < below]
            diff = sorted(aset[i] - ric[i] for i in both)
            base = sorted(ric[i] for i in both)
            print(f'{n}: {len(both)} inputs on the unconstrained path in both: active_set - riccati median '
                  f'{diff[len(diff) // 2]} (min {diff[0]}, max {diff[-1]}) on riccati median {base[len(base) // 2]}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
