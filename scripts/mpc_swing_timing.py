#!/usr/bin/env python3
"""When the swing feet lift off, peak and land in a run, against the gait's plan (issue 17).

  /usr/bin/python3 scripts/mpc_swing_timing.py out/mpc_trot/log.csv [--swing-s 0.25] [--after-s 3]

From log.csv (docs/log_format.md; rows every 5 ms): per swing of every limb after --after-s,
the lift-off (limb_state enters liftoff), the apex (largest foot_z, parabolic interpolation),
the foot's x-midpoint crossing and the touchdown (contact switch closes), each relative to the
plan's: apex and midpoint at lift-off + swing_s / 2 (D (4.3)-(4.4) are symmetric), touchdown at
lift-off + swing_s. The lift-off row is up to one row (5 ms) after the event.
"""
import argparse
import csv
import sys

LIFTOFF = 5   # LimbState::kLiftoff (control/limb_state_machine.h)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('log')
    ap.add_argument('--swing-s', type=float, default=0.25)
    ap.add_argument('--after-s', type=float, default=3.0)
    a = ap.parse_args()
    try:
        with open(a.log) as f:
            r = csv.reader(f)
            head = next(r)
            rows = [[float(x) if x not in ('true', 'false', '') else float(x == 'true') for x in row] for row in r]
    except (OSError, StopIteration, ValueError) as e:
        print(f'mpc_swing_timing: {a.log}: {e}', file=sys.stderr)
        return 2
    col = {n: i for i, n in enumerate(head)}
    need = [f'{k}_limb{l}' for l in range(1, 5) for k in ('limb_state', 'contact', 'contact_des')] + \
           [f'foot_{c}_limb{l}_m' for l in range(1, 5) for c in 'xz']
    missing = [n for n in need if n not in col]
    if missing or 't_s' not in col:
        print(f'mpc_swing_timing: {a.log}: no column {(missing or ["t_s"])[0]}', file=sys.stderr)
        return 2
    t = [x[col['t_s']] for x in rows]
    dt = t[1] - t[0]
    T = a.swing_s
    apex, mid, land, switch_off, des_lo = [], [], [], [], []
    for leg in range(1, 5):
        st = [x[col[f'limb_state_limb{leg}']] for x in rows]
        sw = [x[col[f'contact_limb{leg}']] for x in rows]
        cd = [x[col[f'contact_des_limb{leg}']] for x in rows]
        z = [x[col[f'foot_z_limb{leg}_m']] for x in rows]
        fx = [x[col[f'foot_x_limb{leg}_m']] for x in rows]
        for i in range(1, len(rows) - 1):
            if not (st[i] == LIFTOFF and st[i - 1] != LIFTOFF and t[i] > a.after_s):
                continue
            window = [k for k in range(i, len(rows) - 1) if t[k] <= t[i] + T + 0.05]
            if window[-1] >= len(rows) - 2:
                continue
            plan = [k for k in window if t[k] <= t[i] + T]
            k = max(plan, key=lambda k: z[k])
            den = z[k - 1] - 2 * z[k] + z[k + 1]
            apex.append(t[k] + (0.5 * (z[k - 1] - z[k + 1]) / den * dt if den else 0.0) - (t[i] + T / 2))
            x0, x1 = fx[i], fx[plan[-1]]
            xm = 0.5 * (x0 + x1)
            for k in plan[1:]:
                if (fx[k] - xm) * (x1 - x0) >= 0 and fx[k] != fx[k - 1]:
                    mid.append(t[k - 1] + (xm - fx[k - 1]) / (fx[k] - fx[k - 1]) * dt - (t[i] + T / 2))
                    break
            on = [k for k in window if k > i + 2 and sw[k] >= 0.5 and sw[k - 1] < 0.5]
            if on:
                land.append(t[on[0]] - (t[i] + T))
            off = [k for k in range(i - 2, i + 3) if sw[k] < 0.5 <= sw[k - 1]]
            if off:
                switch_off.append(t[off[0]] - t[i])
            lo_des = [k for k in range(i - 3, i + 1) if cd[k] < 0.5 <= cd[k - 1]]
            if lo_des:
                des_lo.append(t[lo_des[0]] - t[i])
    if not apex:
        print(f'mpc_swing_timing: {a.log}: no swing after {a.after_s} s', file=sys.stderr)
        return 2
    ms = lambda v: f'{1e3 * sum(v) / len(v):+.1f} ms ({len(v)})' if v else 'none'
    print(f'{len(apex)} swings; relative to the logged lift-off row + the plan:')
    print(f'  desired contact opens: {ms(des_lo)}; contact switch opens: {ms(switch_off)}')
    print(f'  apex (foot z): {ms(apex)}; x midpoint: {ms(mid)}; touchdown (switch closes): {ms(land)}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
