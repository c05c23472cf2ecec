#!/usr/bin/python3
"""A small, independent direct simulation Monte Carlo (DSMC) of the steady uniform shear flow of
the dilute granular gas (the homogeneous Boltzmann equation with the shear term), written only
to measure how far the theory levels of theory/shear.cpp are from the Boltzmann equation itself.
It is not haff's DSMC (md/dsmc/), shares no code with it, and is not used by any test.

Peculiar velocities V of N particles (m = 1, n sigma^(d-1) = 1). Per time step dt:
  * shear streaming, exact: V_x -= a V_y dt (the force-free motion in the sheared frame);
  * collisions by Bird's no-time-counter scheme on disjoint random pairs: (N/2) sigma_T g_max dt
    candidates with sigma_T = pi^((d-1)/2)/Gamma((d+1)/2) sigma^(d-1), accepted with probability
    g/g_max; the impact direction e has density proportional to Theta(g.e)(g.e) (3D: (g.e)e =
    (g - |g| u)/2 with u uniform on the sphere; 2D: sin of the angle to g uniform on [-1, 1]);
    V1' = V1 - (1+r)/2 (g.e)e, V2' = V2 + (1+r)/2 (g.e)e.
The temperature relaxes to its steady value at the imposed a; every reduced quantity is averaged
over the second part of the run: a* = a/nu_0(T), P*_ij = <V_i V_j>/T, eta* = -P*_xy/a*,
a2 = d/(d+2) <V^4>/<V^2>^2 - 1, zeta* from the energy the collisions remove.

Run:  /usr/bin/python3 theory/derivations/shear_dsmc.py [--d 3] [--r 0.7] [--N 100000]
      [--collisions 120] [--dt-factor 0.02] [--seed 1]
Errors quoted: standard error of block averages (10 blocks over the measured part).
"""
import argparse
import math

import numpy as np


def nu0_unit(d):
    """nu_0 = p/eta_0 at T = m = n = sigma = 1."""
    return 8 * math.pi ** ((d - 1) / 2) / ((d + 2) * math.gamma(d / 2))


def grad_a_star(d, r):
    beta = (1 + r) * (2 * d + 3 - 3 * r) / (4 * d)
    zeta = (d + 2) * (1 - r * r) / (4 * d)
    return math.sqrt(d * zeta * beta * beta / (2 * (beta - zeta)))


def run(d, r, N, collisions, dt_factor, seed, a=1.0, T0=None):
    rng = np.random.default_rng(seed)
    sigma_T = math.pi ** ((d - 1) / 2) / math.gamma((d + 1) / 2)
    # start at the grad steady temperature for this a (saves most of the transient)
    if T0 is None:
        T0 = (a / (grad_a_star(d, r) * nu0_unit(d))) ** 2
    V = rng.normal(0.0, math.sqrt(T0), (N, d))
    V -= V.mean(axis=0)
    omega0 = sigma_T * 2 * math.sqrt(2 * T0) * math.gamma((d + 1) / 2) / math.gamma(d / 2)  # n sigma_T <g>
    dt = dt_factor / omega0
    steps = int(collisions / (omega0 * dt))
    start = steps // 3
    carry = 0.0
    samples = []
    lost = 0.0
    lost_time = 0.0
    for step in range(steps):
        V[:, 0] -= a * V[:, 1] * dt
        T = float((V * V).sum()) / (N * d)
        g_max = 6.0 * math.sqrt(2.0 * T)
        expected = 0.5 * N * sigma_T * g_max * dt + carry
        m = int(expected)
        carry = expected - m
        m = min(m, N // 2)
        perm = rng.permutation(N)[: 2 * m]
        i, j = perm[0::2], perm[1::2]
        g = V[i] - V[j]
        gn = np.sqrt((g * g).sum(axis=1))
        accept = rng.random(m) * g_max < gn
        i, j, g, gn = i[accept], j[accept], g[accept], gn[accept]
        if d == 3:
            u = rng.normal(size=(len(i), 3))
            u /= np.linalg.norm(u, axis=1)[:, None]
            ge_e = 0.5 * (g - gn[:, None] * u)  # (g.e) e with e ~ Theta(g.e)(g.e)
        else:
            s = rng.uniform(-1.0, 1.0, len(i))
            c = np.sqrt(1.0 - s * s)
            gh = g / gn[:, None]
            e = np.stack([c * gh[:, 0] - s * gh[:, 1], s * gh[:, 0] + c * gh[:, 1]], axis=1)
            ge_e = (g * e).sum(axis=1)[:, None] * e
        kick = 0.5 * (1.0 + r) * ge_e
        if step >= start:
            # energy removed: (1 - r^2)/4 m (g.e)^2 per collision
            lost += 0.25 * (1.0 - r * r) * float((ge_e * ge_e).sum())
            lost_time += dt
        V[i] -= kick
        V[j] += kick
        if step >= start and step % 5 == 0:
            T = float((V * V).sum()) / (N * d)
            P = (V.T @ V) / N / T
            v2 = (V * V).sum(axis=1)
            a2 = d / (d + 2) * float((v2 * v2).mean()) / (d * T) ** 2 - 1.0
            a_star = a / (nu0_unit(d) * math.sqrt(T))
            samples.append((a_star, P[0, 0], P[1, 1], P[2, 2] if d == 3 else np.nan, P[0, 1], a2, T))
    S = np.array(samples)
    blocks = np.array_split(S, 10)
    means = np.array([b.mean(axis=0) for b in blocks])
    mean = S.mean(axis=0)
    err = means.std(axis=0, ddof=1) / math.sqrt(len(blocks))
    T_mean = mean[6]
    zeta = lost / lost_time / (0.5 * d * N * T_mean)  # per unit time, n = N/V with V = N (n = 1)
    zeta_star = zeta / (nu0_unit(d) * math.sqrt(T_mean))
    eta = -S[:, 4] / S[:, 0]
    eta_blocks = np.array([(-b[:, 4] / b[:, 0]).mean() for b in blocks])
    out = {
        "a_star": (mean[0], err[0]),
        "P_xx": (mean[1], err[1]),
        "P_yy": (mean[2], err[2]),
        "P_zz": (mean[3], err[3]),
        "P_xy": (mean[4], err[4]),
        "eta_star": (eta.mean(), eta_blocks.std(ddof=1) / math.sqrt(len(blocks))),
        "a2": (mean[5], err[5]),
        "zeta_star": (zeta_star, float("nan")),
    }
    return out, dict(steps=steps, dt=dt, omega_dt=omega0 * dt)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--d", type=int, default=3)
    ap.add_argument("--r", type=float, default=0.7)
    ap.add_argument("--N", type=int, default=100_000)
    ap.add_argument("--collisions", type=float, default=120.0, help="collisions per particle in the run")
    ap.add_argument("--dt-factor", type=float, default=0.02, help="omega dt (fraction of particles colliding per step)")
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    out, info = run(args.d, args.r, args.N, args.collisions, args.dt_factor, args.seed)
    print(f"DSMC d={args.d} r={args.r} N={args.N} steps={info['steps']} omega*dt={info['omega_dt']:.3f}")
    for k, (m, e) in out.items():
        print(f"   {k:10s} {m: .5f} +- {e:.5f}")
    a_s, pxy = out["a_star"][0], out["P_xy"][0]
    print(f"   energy balance a* P*_xy + (d/2) zeta* = {a_s * pxy + 0.5 * args.d * out['zeta_star'][0]: .5f}")


if __name__ == "__main__":
    main()
