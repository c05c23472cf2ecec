#!/usr/bin/python3
"""Collision moments behind theory/shear.cpp: the uniform shear flow (USF) of inelastic hard
spheres (d = 3) and disks (d = 2) at Grad's level, re-derived from the Boltzmann and Enskog
collision operators rather than taken from the literature.

Printed (and implemented in theory/shear.cpp):

  1. The second-moment collisional moment of Grad's distribution
         f(V) = f_M(V) [1 + (m / (2 n T^2)) Pi_ij V_i V_j],   Pi = P - p I traceless,
     exactly (for Grad's f it is quadratic in Pi):
         Lambda_ij / (p nu_0) = -beta Pi*_ij - zeta* delta_ij
                                + lambda1 (Pi*.Pi*)_ij + lambda2 (Pi*:Pi*) delta_ij,
     Pi* = Pi/p, nu_0 = p/eta_0. The linear part (beta, zeta*) is the one of Santos, Garzo &
     Dufty, Phys. Rev. E 69, 061303 (2004) and of Brey, Dufty, Kim & Santos, Phys. Rev. E 58,
     4638 (1998) at a2 = 0; the quadratic terms are those that Chamorro, Vega Reyes & Garzo,
     Phys. Rev. E 92, 052205 (2015) keep to obtain P_yy != P_zz. The script checks that the
     quadratic part has exactly this tensor form (no other residue), and prints the collisional
     transfer P^c_ij of Grad's f (no shear displacement), which is linear in Pi.
  2. The elastic viscosity in the second Sonine approximation relative to the first,
     [eta]_2/[eta]_1 = M11 M22 / (M11 M22 - M12^2) (Chapman & Cowling ch. 10; 3D: 1 + 3/202).
  3. --mc: Monte Carlo estimates (numpy) of (1), of the Enskog first-order shear terms of
     Lambda_ij and of the collisional transfer P^c_ij (theory/shear.hpp, docs/theory.md sec. 15),
     at finite Pi and a small shear displacement s = a sigma.

Method for (1): with V1 = Gc + G/2, V2 = Gc - G/2 the pair weight f(V1) f(V2), averaged over the
centre-of-mass velocity Gc (Gaussian, variance T/(2m) per component), is
    n^2 phi_G(G) [1 + C/2 + C^2/16 + 2 tau^2 c:c - tau (c.c):GG],  C = c:GG, c = m Pi/(2nT^2),
tau = T/(2m), phi_G Gaussian of variance 2T/m. The impact-direction integral
    K_ij(G) = int de Theta(e.G)(e.G)(G'_i G'_j - G_i G_j),  G' = G - (1 + r)(e.G)e,
is |G|^3 [A ghat ghat + B (1 - ghat ghat)] with the half-sphere moments
M_k = int de Theta(t) t^k = pi^((d-1)/2) Gamma((k+1)/2)/Gamma((k+d)/2):
    A = -2(1+r) M_3 + (1+r)^2 M_5,   B = (1+r)^2 (M_3 - M_5)/(d - 1),
and Lambda_ij = (m sigma^(d-1)/4) int dG n^2 phi_G w K_ij. The remaining Gaussian moments of
|G| times monomials are exact (radial moment times sphere average).

Run:  /usr/bin/python3 theory/derivations/shear_moments.py          (about 30 s)
      /usr/bin/python3 theory/derivations/shear_moments.py --mc     (Monte Carlo checks, about 15 min)
Units in (1): m = T = n = sigma = 1, so p = 1 and nu_0 = 8 pi^((d-1)/2)/((d+2) Gamma(d/2)).
"""
import itertools
import os
import sys

import sympy as sp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

r = sp.symbols("r", positive=True)


def half_sphere_moment(k, d):
    return sp.pi ** sp.Rational(d - 1, 2) * sp.gamma(sp.Rational(k + 1, 2)) / sp.gamma(sp.Rational(k + d, 2))


def nu0(d):
    return 8 * sp.pi ** sp.Rational(d - 1, 2) / ((d + 2) * sp.gamma(sp.Rational(d, 2)))


def gaussian_abs_moment(powers, extra_abs, d, var):
    """E[|G|^extra_abs prod_k G_k^powers[k]] for G ~ N(0, var I_d)."""
    if any(p % 2 for p in powers):
        return sp.Integer(0)
    n_tot = sum(powers)
    q = extra_abs + n_tot
    radial = (2 * var) ** sp.Rational(q, 2) * sp.gamma(sp.Rational(d + q, 2)) / sp.gamma(sp.Rational(d, 2))
    sphere = sp.gamma(sp.Rational(d, 2)) / sp.gamma(sp.Rational(d + n_tot, 2))
    for p in powers:
        sphere *= sp.gamma(sp.Rational(p + 1, 2)) / sp.sqrt(sp.pi)
    return sp.simplify(radial * sphere)


def usf_pressure_symbols(d):
    """Pi* with the USF symmetry: Pi*_xx, Pi*_yy, Pi*_xy (and Pi*_zz = -Pi*_xx - Pi*_yy in 3D)."""
    pxx, pyy, pxy = sp.symbols("Pxx Pyy Pxy", real=True)
    P = sp.zeros(d, d)
    P[0, 0], P[1, 1], P[0, 1], P[1, 0] = pxx, pyy, pxy, pxy
    if d == 3:
        P[2, 2] = -pxx - pyy
    else:
        P[1, 1] = -pxx
    return P


def pair_average(d, P, kernel_gg, kernel_delta, abs_power):
    """E over the Grad pair weight of |G|^abs_power [kernel_gg G_i G_j + kernel_delta |G|^2 delta_ij]
    (n = m = T = 1): the Gc-averaged weight w(G) times the impact-direction kernel."""
    c = P / 2  # c = m Pi/(2 n T^2)
    G = sp.symbols(f"G0:{d}", real=True)
    Gv = sp.Matrix(G)
    tau = sp.Rational(1, 2)
    C = (Gv.T * c * Gv)[0, 0]
    w = sp.expand(1 + C / 2 + C**2 / 16 + 2 * tau**2 * sum(c[i, j] ** 2 for i in range(d) for j in range(d))
                  - tau * (Gv.T * (c * c) * Gv)[0, 0])
    g2 = sum(x**2 for x in G)
    out = sp.zeros(d, d)
    for i, j in itertools.product(range(d), range(d)):
        if j < i:
            continue
        integrand = sp.expand(w * (kernel_gg * G[i] * G[j] + (kernel_delta * g2 if i == j else 0)))
        total = sp.Integer(0)
        for powers, coeff in sp.Poly(integrand, *G).terms():
            total += coeff * gaussian_abs_moment(powers, abs_power, d, 2)
        out[i, j] = out[j, i] = sp.expand(sp.simplify(total))
    return out


def grad_collisional_moment(d):
    """Lambda_ij / (p nu_0) of Grad's f, exactly (it is quadratic in Pi*)."""
    P = usf_pressure_symbols(d)
    M3, M5 = half_sphere_moment(3, d), half_sphere_moment(5, d)
    A = -2 * (1 + r) * M3 + (1 + r) ** 2 * M5
    B = (1 + r) ** 2 * (M3 - M5) / (d - 1)
    # K_ij = |G| [(A - B) G_i G_j + B |G|^2 delta_ij];  Lambda = (1/4) E[w K]
    lam = pair_average(d, P, A - B, B, 1) / 4 / nu0(d)
    return lam.applyfunc(sp.expand), P


def grad_collisional_transfer(d):
    """P^c_ij / (2^(d-2) (1 + r) phi chi n T) of Grad's f without shear displacement, exactly.
    k_ij(G) = int de Theta(e.G)(e.G)^2 e_i e_j = (M4 - B') G_i G_j + B' |G|^2 delta_ij with
    B' = (M2 - M4)/(d - 1); P^c = (1 + r)/4 m sigma^d chi n^2 E[w k] and 2^d phi = n sigma^d area/d."""
    P = usf_pressure_symbols(d)
    M2, M4 = half_sphere_moment(2, d), half_sphere_moment(4, d)
    Bp = (M2 - M4) / (d - 1)
    area = 2 * sp.pi ** sp.Rational(d, 2) / sp.gamma(sp.Rational(d, 2))
    pc = pair_average(d, P, M4 - Bp, Bp, 0) * d / area
    return pc.applyfunc(sp.expand), P


def fit_form(mat, P, d):
    """mat = x0 I + x1 Pi* + x2 Pi*.Pi* + x3 (Pi*:Pi*) I: the coefficients and the residue.
    In 2D a traceless symmetric Pi* has Pi*.Pi* = (Pi*:Pi*) I/2 (Cayley-Hamilton), so the two
    quadratic tensors coincide: there x2 = 0 and x3 carries their sum."""
    xs = list(sp.symbols("x0:4"))
    I = sp.eye(d)
    Q = sum(P[i, j] ** 2 for i in range(d) for j in range(d))
    form = xs[0] * I + xs[1] * P + xs[2] * P * P + xs[3] * Q * I
    if d == 2:
        form = form.subs(xs[2], 0)
    eqs = []
    for i, j in itertools.product(range(d), range(d)):
        eqs.extend(sp.Poly(sp.expand(mat[i, j] - form[i, j]), *P.free_symbols).coeffs())
    unknowns = xs if d == 3 else [xs[0], xs[1], xs[3]]
    sol = sp.solve(eqs, unknowns, dict=True)
    assert len(sol) == 1, "not of the isotropic quadratic form"
    s = sol[0]
    if d == 2:
        s[xs[2]] = sp.Integer(0)
    residue = sp.simplify(sum(abs(sp.expand((mat[i, j] - form[i, j]).subs(s))) for i in range(d) for j in range(d)))
    return [sp.factor(sp.simplify(s[x])) for x in xs], residue


def second_sonine_viscosity_factor():
    """[eta]_2/[eta]_1 for elastic hard spheres in d dimensions, from the brackets of
    psi_1 = Phi(c), psi_2 = Phi(c) S(c^2), S(x) = (d+4)/2 - x (collision_moments machinery)."""
    from collision_moments import add, c1, c1p, c2, c2p, d, dot, expect, norm_sq, scale  # noqa: F401

    def phi_contract(u, v, su, sv):
        return sp.expand(((dot(u, v)) ** 2 - norm_sq(u) * norm_sq(v) / d) * su * sv)

    def S(vec, order):
        return sp.Integer(1) if order == 0 else (d + 4) / 2 - norm_sq(vec)

    def bracket(p, q):
        # E[Delta psi_p : Delta psi_q], Delta psi = psi(c1') + psi(c2') - psi(c1) - psi(c2)
        terms = [(c1p, 1), (c2p, 1), (c1, -1), (c2, -1)]
        total = sp.Integer(0)
        for (u, su), (v, sv) in itertools.product(terms, terms):
            total += su * sv * phi_contract(u, v, S(u, p), S(v, q))
        return expect(total.subs(r, 1) if total.has(r) else total)

    from collision_moments import r as r_cm
    M = {}
    for p, q in ((0, 0), (0, 1), (1, 1)):
        M[(p, q)] = sp.simplify(sp.gammasimp(bracket(p, q).subs(r_cm, 1)))
    ratio = sp.simplify(M[(0, 0)] * M[(1, 1)] / (M[(0, 0)] * M[(1, 1)] - M[(0, 1)] ** 2))
    return sp.factor(ratio), d


def monte_carlo(dd, rv, samples=12_000_000, seed=20240501):
    """Numerical checks of theory/shear.cpp (numpy, no symbolic algebra):
    (i)  Grad weight at a finite Pi*, no shear displacement: Lambda_ij and P^c_ij against the
         exact quadratic forms printed by main();
    (ii) Maxwellian pair, shear displacement s = a sigma inside the collision integral
         (g = V1 - W2 - s e_y x-hat): the slopes d Lambda_xy/ds and d P^c_xy/ds against the
         Enskog first-order terms. Both are odd in s, so the centred difference has an O(s^2)
         error only."""
    import numpy as np
    from math import gamma, pi, sqrt
    rng = np.random.default_rng(seed)
    nu_0 = 8 * pi ** ((dd - 1) / 2) / ((dd + 2) * gamma(dd / 2))
    area = 2 * pi ** (dd / 2) / gamma(dd / 2)
    Pi = np.zeros((dd, dd))
    Pi[0, 0], Pi[1, 1], Pi[0, 1], Pi[1, 0] = 0.16, -0.16, -0.22, -0.22  # traceless
    if dd == 3:
        Pi[1, 1], Pi[2, 2] = -0.06, -0.10
    c = Pi / 2
    s = 0.05
    acc = {"Lambda": [], "Pc": [], "quadLambda": [], "dLambda": [], "dPc": []}
    chunk = 500_000

    def moments(v1, v2, e, wgt, shift):
        g = v1 - v2
        g[:, 0] -= shift * e[:, 1]
        ge = np.einsum("ni,ni->n", g, e)
        hit = ge > 0
        v1p = v1 - ((1 + rv) / 2 * ge)[:, None] * e
        dvv = np.einsum("ni,nj->nij", v1p, v1p) - np.einsum("ni,nj->nij", v1, v1)
        lam = area * (wgt * hit * ge)[:, None, None] * dvv / nu_0
        pc = area * (1 + rv) / 4 * (wgt * hit * ge**2)[:, None, None] * np.einsum("ni,nj->nij", e, e)
        return lam, pc

    for _ in range(samples // chunk):
        v1 = rng.normal(0, 1, (chunk, dd))
        v2 = rng.normal(0, 1, (chunk, dd))
        e = rng.normal(0, 1, (chunk, dd))
        e /= np.linalg.norm(e, axis=1)[:, None]
        wgt = (1 + np.einsum("ni,ij,nj->n", v1, c, v1)) * (1 + np.einsum("ni,ij,nj->n", v2, c, v2))
        lam, pc = moments(v1, v2, e, wgt, 0.0)
        acc["Lambda"].append(lam)
        acc["Pc"].append(pc)
        # quadratic part alone: [Lambda(Pi) + Lambda(-Pi)]/2 - Lambda(0) has the pair weight
        # (c:V1V1)(c:V2V2), so the linear terms and their noise drop out
        quad = np.einsum("ni,ij,nj->n", v1, c, v1) * np.einsum("ni,ij,nj->n", v2, c, v2)
        acc["quadLambda"].append(moments(v1, v2, e, quad, 0.0)[0])
        one = np.ones(chunk)
        lp, pp = moments(v1, v2, e, one, s)
        lm, pm = moments(v1, v2, e, one, -s)
        acc["dLambda"].append((lp - lm) / (2 * s))
        acc["dPc"].append((pp - pm) / (2 * s))
    res = {}
    for k, v in acc.items():
        v = np.concatenate(v)
        res[k] = (v.mean(axis=0), v.std(axis=0) / sqrt(v.shape[0]))
    # Closed forms with n = m = T = sigma = chi = 1: 2^(d-1) phi = area/(2d).
    dnum = float(dd)
    beta = (1 + rv) * (2 * dnum + 3 - 3 * rv) / (4 * dnum)
    zeta = (dnum + 2) * (1 - rv**2) / (4 * dnum)
    l1, l2, t1, t2, t3 = quadratic_coefficients_numeric(dd, rv)
    Q = float((Pi * Pi).sum())
    eye = np.eye(dd)
    lam_theory = -beta * Pi - zeta * eye + l1 * Pi @ Pi + l2 * Q * eye
    quad_theory = l1 * Pi @ Pi + l2 * Q * eye
    two_phi = area / (2 * dnum)
    pc_theory = two_phi / 2 * (1 + rv) * (eye + 2 * Pi / (dnum + 2) + t1 * Pi @ Pi + t2 * Q * eye)
    dlam_theory = np.zeros((dd, dd))
    dlam_theory[0, 1] = dlam_theory[1, 0] = -two_phi / 2 * (1 + rv) * (3 * rv - 1) / (dnum + 2) / nu_0
    dpc_theory = np.zeros((dd, dd))
    dpc_theory[0, 1] = dpc_theory[1, 0] = -two_phi * (1 + rv) / (dnum + 2) / sqrt(pi)
    print(f"MC d={dd} r={rv} ({samples} samples), Pi* = {Pi.round(3).tolist()}, s = +-{s}:")
    for name, theory in (("Lambda", lam_theory), ("quadLambda", quad_theory), ("Pc", pc_theory),
                         ("dLambda", dlam_theory), ("dPc", dpc_theory)):
        mean, err = res[name]
        comps = ((0, 0), (1, 1), (0, 1)) + (((2, 2),) if dd == 3 else ())
        if name.startswith("d"):
            comps = ((0, 1), (0, 0), (1, 1))
        for i, j in comps:
            print(f"   {name:8s}[{i}{j}] MC {mean[i, j]: .5f} +- {err[i, j]:.5f}   closed form {theory[i, j]: .5f}")
    print("   Lambda in units p nu_0 (quadLambda: its part quadratic in Pi*), Pc in units nT, dLambda per unit s")
    print("   in units p nu_0, dPc per unit s in nT.")
    # The quadratic part again with the impact-direction integral done exactly (the kernel
    # K_ij(G) = |G|[(A - B) G_i G_j + B |G|^2 delta_ij], checked by the linear terms, which
    # reproduce BDKS), so that only the pair velocities are sampled: a sharper test of the
    # weight (c:V1V1)(c:V2V2) and its Gaussian moments.
    M3, M5 = (float(half_sphere_moment(k, dd)) for k in (3, 5))
    A = -2 * (1 + rv) * M3 + (1 + rv) ** 2 * M5
    B = (1 + rv) ** 2 * (M3 - M5) / (dd - 1)
    est = []
    for _ in range(40):
        v1 = rng.normal(0, 1, (chunk * 2, dd))
        v2 = rng.normal(0, 1, (chunk * 2, dd))
        G = v1 - v2
        g = np.linalg.norm(G, axis=1)
        quad = np.einsum("ni,ij,nj->n", v1, c, v1) * np.einsum("ni,ij,nj->n", v2, c, v2)
        K = g[:, None, None] * ((A - B) * np.einsum("ni,nj->nij", G, G)
                                + B * (g * g)[:, None, None] * np.eye(dd)[None])
        est.append((quad[:, None, None] * K).mean(axis=0) / 4 / nu_0)
    est = np.array(est)
    mean, err = est.mean(axis=0), est.std(axis=0, ddof=1) / sqrt(len(est))
    for i, j in ((0, 0), (1, 1), (0, 1)) + (((2, 2),) if dd == 3 else ()):
        print(f"   quad (exact kernel)[{i}{j}] MC {mean[i, j]: .6f} +- {err[i, j]:.6f}   closed form {quad_theory[i, j]: .6f}")


_QUAD_CACHE = {}


def quadratic_coefficients_numeric(dd, rv):
    """(lambda1, lambda2) of Lambda and (t1, t2, 0) of P^c at restitution rv."""
    if dd not in _QUAD_CACHE:
        lam, P = grad_collisional_moment(dd)
        xl, _ = fit_form(lam, P, dd)
        pc, P = grad_collisional_transfer(dd)
        xp, _ = fit_form(pc, P, dd)
        _QUAD_CACHE[dd] = [sp.lambdify(r, e) for e in (xl[2], xl[3], xp[2], xp[3])]
    return tuple(float(f(rv)) for f in _QUAD_CACHE[dd]) + (0.0,)


def main():
    for dd in (3, 2):
        lam, P = grad_collisional_moment(dd)
        (x0, x1, x2, x3), residue = fit_form(lam, P, dd)
        beta_ref = (1 + r) * (2 * dd + 3 - 3 * r) / (4 * dd)
        zeta_ref = (dd + 2) * (1 - r**2) / (4 * dd)
        print(f"d = {dd}: Lambda/(p nu0) = -beta Pi* - zeta* I + lambda1 Pi*.Pi* + lambda2 (Pi*:Pi*) I")
        print(f"   beta    = {sp.factor(-x1)}   (equals (1+r)(2d+3-3r)/(4d): {sp.simplify(-x1 - beta_ref) == 0})")
        print(f"   zeta*   = {sp.factor(-x0)}   (equals (d+2)(1-r^2)/(4d): {sp.simplify(-x0 - zeta_ref) == 0})")
        print(f"   lambda1 = {x2}")
        print(f"   lambda2 = {x3}")
        print(f"   residue beyond the isotropic form: {residue}")
        pc, P = grad_collisional_transfer(dd)
        (y0, y1, y2, y3), residue_pc = fit_form(pc, P, dd)
        print(f"   P^c/(2^(d-2)(1+r) phi chi nT) = {y0} + ({y1}) Pi* + ({y2}) Pi*.Pi* + ({y3}) (Pi*:Pi*) I"
              f"   [residue {residue_pc}]")
        for rv in (sp.Rational(1, 2), sp.Rational(7, 10), sp.Rational(9, 10), sp.Integer(1)):
            print(f"   r = {float(rv)}: lambda1 = {float(x2.subs(r, rv)):.10f}, "
                  f"lambda2 = {float(x3.subs(r, rv)):.10f}")
    ratio, d = second_sonine_viscosity_factor()
    print(f"[eta]_2/[eta]_1 (elastic, d dimensions) = {ratio}")
    for dd in (2, 3):
        val = sp.nsimplify(sp.simplify(ratio.subs(d, dd)))
        print(f"   d = {dd}: {val} = {float(val):.10f}")


if __name__ == "__main__":
    if "--mc" in sys.argv:
        monte_carlo(3, 0.7)
        monte_carlo(2, 0.7)
    else:
        main()
