#!/usr/bin/env python3
"""The 1 kHz yaw-rate gap of issue 17 without legs, contacts or an estimator: a yaw-only model.

  /usr/bin/python3 scripts/mpc_yaw_block_model.py [--alpha 1.65e-6]

Plant: I_zz theta'' = u + d(t), I_zz = 0.68 kg m^2 (mpc_config.h EffectiveYawInertia for
ALPHRED-2), d(t) a known swing yaw moment, 1.6 N m at 4 Hz plus 0.8 N m at 8 Hz. Controller:
the MPC's yaw channel, re-solved every 1 ms (1 kHz) or 4 ms (250 Hz), first move held in
between: N = 10 stages of T = 0.03 s, u and d held over each stage (d sampled at the stage's
start, as mpc/discretization.h's affine term), cost sum_k theta_k^2 (Table 4.1's theta weight
1, omega 0) + alpha_m sum_k |u_k - u_ref,k|^2. alpha_m (--alpha, per (N m)^2) is D (4.57)'s
alpha = 1e-6 per N^2 on two stance feet 1.1 m apart making the moment as a couple. u_ref = 0
is D (4.57) (the default before issue 17's fifth pass), u_ref = -d the swing-centred cost
(mpc_config.h swing_force_reference). Prints the first move's gains on the stage-0 and stage-1
disturbance, the closed loop's yaw-angle (mean removed) and yaw-rate RMS over 1-3 s, per
rate. Pure Python, deterministic.
"""
import argparse
import math

I_ZZ, T, N = 0.68, 0.03, 10


def solve(A, b):
    """Gaussian elimination with partial pivoting (A square, small)."""
    n = len(b)
    M = [row[:] + [b[i]] for i, row in enumerate(A)]
    for c in range(n):
        p = max(range(c, n), key=lambda r: abs(M[r][c]))
        M[c], M[p] = M[p], M[c]
        for r in range(c + 1, n):
            f = M[r][c] / M[c][c]
            for k in range(c, n + 1):
                M[r][k] -= f * M[c][k]
    x = [0.0] * n
    for r in range(n - 1, -1, -1):
        x[r] = (M[r][n] - sum(M[r][k] * x[k] for k in range(r + 1, n))) / M[r][r]
    return x


def first_move(alpha, centred):
    """Gains of u_0 on theta_0, omega_0 and each stage's disturbance d_j (u_0 is linear in them)."""
    # theta_{k+1} = theta_0 + (k+1) T omega_0 + sum_{j<=k} G[k][j] (u_j + d_j) / I
    G = [[(T * T / 2 + (k - j) * T * T) / I_ZZ if j <= k else 0.0 for j in range(N)] for k in range(N)]
    H = [[sum(G[k][i] * G[k][j] for k in range(N)) + (alpha if i == j else 0.0) for j in range(N)] for i in range(N)]

    def u0(th0, om0, d):
        free = [th0 + (k + 1) * T * om0 + sum(G[k][j] * d[j] for j in range(N)) for k in range(N)]
        b = [-sum(G[k][i] * free[k] for k in range(N)) - (alpha * d[i] if centred else 0.0) for i in range(N)]
        return solve(H, b)[0]

    unit = lambda i: [1.0 if j == i else 0.0 for j in range(N)]
    return u0(1, 0, [0.0] * N), u0(0, 1, [0.0] * N), [u0(0, 0, unit(i)) for i in range(N)]


def closed_loop(gains, hold_s):
    k_th, k_om, k_d = gains
    d = lambda t: 1.6 * math.sin(2 * math.pi * 4 * t) + 0.8 * math.sin(2 * math.pi * 8 * t + 0.7)
    h = 1e-4
    hold = int(round(hold_s / h))
    th = om = u = 0.0
    ths, oms = [], []
    for n in range(int(3.0 / h)):
        t = n * h
        if n % hold == 0:
            u = k_th * th + k_om * om + sum(k_d[j] * d(t + j * T) for j in range(N))
        a = (u + d(t)) / I_ZZ
        th += om * h + 0.5 * a * h * h
        om += a * h
        if t >= 1.0 and n % 10 == 0:
            ths.append(th)
            oms.append(om)
    m = sum(ths) / len(ths)
    rms = lambda v: math.sqrt(sum(x * x for x in v) / len(v))
    return rms([x - m for x in ths]), rms(oms)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--alpha', type=float, default=1.65e-6, help='moment weight per (N m)^2')
    a = ap.parse_args()
    if not (a.alpha > 0 and math.isfinite(a.alpha)):
        ap.error('--alpha must be positive')
    for centred in (False, True):
        g = first_move(a.alpha, centred)
        name = 'alpha |u + d|^2 (swing-centred)' if centred else 'alpha |u|^2 (D (4.57))'
        print(f'{name}: u_0 = {g[2][0]:+.3f} d_0 {g[2][1]:+.3f} d_1 ...')
        for rate, hold in (('1 kHz', 0.001), ('250 Hz', 0.004)):
            th, om = closed_loop(g, hold)
            print(f'  {rate:>6}: yaw angle RMS {1e3 * th:.3f} mrad, yaw rate RMS {om:.4f} rad/s')
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
