#!/usr/bin/python3
"""Collision moments of the second Sonine approximation in d dimensions (sympy).

f(c) = phi(c) [1 + a2 S2(c^2) + a3 S3(c^2)], S3(x) = -x^3/6 + (d+4) x^2/4 - (d+2)(d+4) x/8 +
d(d+2)(d+4)/48, kept to first order in a2 and a3 (the weight of a pair is f(c1) f(c2) with the
products of coefficients dropped). Prints mu_2, mu_4, mu_6 (units U_d, as in collision_moments.py,
whose pair-integration machinery is reused here) for every d, then (a2, a3) of the homogeneous
cooling state and of the white-noise steady state for the seed paper's r, next to the first
Sonine a2. theory/second_sonine.cpp implements the printed coefficients; tests/theory checks the
values printed here.

The a3 terms of mu_2 and mu_4 are those of Brilliantov & Poeschel, Europhys. Lett. 74, 424
(2006), who first showed that a3 is of the order of a2.

Run:  /usr/bin/python3 theory/derivations/second_sonine.py   (about 30 s)
"""
import os
import sys

import numpy as np
import sympy as sp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from collision_moments import (OMEGA_HALF, S2, UNIT, a2, c1, c1p, c2, c2p, d, expect, norm_sq, r,  # noqa: E402
                               simplify_d)

a3 = sp.symbols("a3")


def S3(x):
    return -x**3 / 6 + (d + 4) * x**2 / 4 - (d + 2) * (d + 4) * x / 8 + d * (d + 2) * (d + 4) / 48


def moment_coefficients():
    W = sp.expand(1 + a2 * (S2(norm_sq(c1)) + S2(norm_sq(c2))) + a3 * (S3(norm_sq(c1)) + S3(norm_sq(c2))))
    out = {}
    for p in (2, 4, 6):
        delta = (norm_sq(c1p) ** (p // 2) + norm_sq(c2p) ** (p // 2) - norm_sq(c1) ** (p // 2)
                 - norm_sq(c2) ** (p // 2))
        val = sp.expand(-sp.Rational(1, 2) * OMEGA_HALF * expect(sp.expand(W * delta)) / UNIT)
        out[p] = [sp.factor(simplify_d(val.coeff(a2, 0).coeff(a3, 0))),
                  sp.factor(simplify_d(val.coeff(a2, 1).coeff(a3, 0))),
                  sp.factor(simplify_d(val.coeff(a3, 1).coeff(a2, 0)))]
    return out


def check_sixth_moment():
    """<c^6> = d(d+2)(d+4)/8 (1 + 3 a2 - a3) for the truncated f (radial moments of x = c^2 ~ Gamma(d/2))."""
    x = sp.symbols("x", positive=True)
    dens = x ** (d / 2 - 1) * sp.exp(-x) / sp.gamma(d / 2)
    for dd in (2, 3):
        f = (1 + a2 * S2(x) + a3 * S3(x)).subs(d, dd) * dens.subs(d, dd)
        m6 = sp.simplify(sp.integrate(sp.expand(x**3 * f), (x, 0, sp.oo)))
        ref = sp.Rational(dd * (dd + 2) * (dd + 4), 8) * (1 + 3 * a2 - a3)
        print(f"d={dd}: <c^6> = {sp.factor(m6)}; equals d(d+2)(d+4)/8 (1 + 3a2 - a3): {sp.simplify(m6 - ref) == 0}")


def solve(coef, dd, rv, hcs):
    A, B, C = ([float(c.subs({d: dd, r: rv})) for c in coef[p]] for p in (2, 4, 6))
    k4, k6 = dd + 2, 0.75 * (dd + 2) * (dd + 4)
    rhs = -np.array([B[0] - k4 * A[0], C[0] - k6 * A[0]])
    if hcs:
        M = np.array([[B[1] - k4 * (A[1] + A[0]), B[2] - k4 * A[2]],
                      [C[1] - k6 * (A[1] + 3 * A[0]), C[2] - k6 * (A[2] - A[0])]])
        first = rhs[0] / (B[1] - k4 * (A[1] + A[0]))
    else:
        M = np.array([[B[1] - k4 * A[1], B[2] - k4 * A[2]],
                      [C[1] - k6 * (A[1] + A[0]), C[2] - k6 * A[2]]])
        first = rhs[0] / (B[1] - k4 * A[1])
    return first, np.linalg.solve(M, rhs)


def main():
    coef = moment_coefficients()
    for p in (2, 4, 6):
        for name, c in zip(("1", "a2", "a3"), coef[p]):
            print(f"mu{p} [{name}] = {c}")
    check_sixth_moment()
    for dd in (3, 2):
        for rv in (0.8, 0.85, 0.9, 0.95):
            h1, (h2, h3) = solve(coef, dd, rv, True)
            w1, (w2, w3) = solve(coef, dd, rv, False)
            print(f"d={dd} r={rv}: HCS a2 first {h1:.6f}, second {h2:.6f} (a3 {h3:.6f}); "
                  f"white noise a2 first {w1:.6f}, second {w2:.6f} (a3 {w3:.6f})")


if __name__ == "__main__":
    main()
