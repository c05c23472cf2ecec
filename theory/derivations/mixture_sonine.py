#!/usr/bin/python3
"""Collision rates of a pair of species of inelastic smooth hard spheres (d = 3) and disks (d = 2)
with unequal masses and temperatures, at the first Sonine level, derived exactly (sympy).

Species i (mass m_i, temperature T_i) collides with species j. Each species has the trial
distribution

  f_k(v) = phi_k(v) [1 + a_k S2(c_k^2)],   c_k^2 = m_k v^2 / (2 T_k),
  S2(x) = x^2/2 - (d+2) x/2 + d(d+2)/8,

phi_k the Maxwellian at T_k, so that a_k = d/(d+2) <v^4>_k / <v^2>_k^2 - 1. For a function psi of
the velocity of the i particle the collisional rate per unit time is

  d<psi>_i/dt |_j = n_j chi_ij sigma_ij^(d-1) S_d K[psi],
  K[psi] = E[ Theta(g_n) g_n (psi(v_i') - psi(v_i)) (1 + a_i S2(c_i^2) + a_j S2(c_j^2)) ],

with E the average over the two Maxwellians, S_d = 2 pi^(d/2) / Gamma(d/2) (the impact
direction fixed to e_1 by isotropy), g_n = (v_i - v_j).e_1 the approach speed (the unit vector
e_1 points from i to j) and the collision

  v_i' = v_i - beta g_n e_1,   beta = mu_ji (1 + r_ij),   mu_ji = m_j / (m_i + m_j),

through which alone r and the masses enter.

K is linear in a_i and a_j (their product is dropped: a quadratic term of the second order).
psi = 1 gives the collision frequency, psi = v^2 and v^4 the second and fourth moments.

Variables: v_i = sqrt(p_i) z_i, v_j = sqrt(p_j) z_j with z standard normal and p_k = T_k / m_k.
The normal components are replaced by g = sqrt(p_i) z_i1 - sqrt(p_j) z_j1 (the approach speed,
variance G = p_i + p_j) and h = sqrt(p_j) z_i1 + sqrt(p_i) z_j1, independent of g with the same
variance: z_i1 = (q_i g + q_j h)/G, z_j1 = (-q_j g + q_i h)/G, q_k = sqrt(p_k). Every other
variable enters polynomially and has exact Gaussian moments; the half-line moments of g are
E[Theta(g) g^m] = G^(m/2) 2^(m/2) Gamma((m+1)/2) / (2 sqrt(pi)).

Output: the nine rates K[psi] for psi in (1, v^2, v^4) and the weights (1, S2(c_i^2), S2(c_j^2)),
as functions of (beta, p_i, p_j); the checks below; --cpp writes theory/mixture_sonine_rates.cpp.
Run:  /usr/bin/python3 theory/derivations/mixture_sonine.py [--cpp]   (about 20 s; then clang-format the .cpp)
"""
import sys

import sympy as sp
from sympy.polys.domains import QQ
from sympy.polys.rings import ring

B, PI_, PJ = sp.symbols("beta p_i p_j", positive=True)
MU, R = sp.symbols("mu r", positive=True)
G_ = PI_ + PJ


def setup(d):
    names = ["g", "h"] + [f"zi{k}" for k in range(1, d)] + [f"zj{k}" for k in range(1, d)]
    names += ["qi", "qj", "iG", "b"]
    Rg, *gens = ring(",".join(names), QQ)
    nvel = 2 + 2 * (d - 1)
    g, h = gens[0], gens[1]
    zi_t = gens[2:2 + d - 1]
    zj_t = gens[2 + d - 1:nvel]
    qi, qj, iG, b = gens[nvel:]
    return dict(d=d, R=Rg, g=g, h=h, zi_t=zi_t, zj_t=zj_t, qi=qi, qj=qj, iG=iG, b=b, nvel=nvel)


def gaussian(k, var):
    """E[X^k] for X ~ N(0, var)."""
    if k % 2:
        return sp.Integer(0)
    return sp.factorial2(k - 1) * var ** (k // 2)


def half_line(m):
    """E[Theta(g) g^m] for g ~ N(0, G)."""
    return G_ ** sp.Rational(m, 2) * 2 ** sp.Rational(m, 2) * sp.gamma(sp.Rational(m + 1, 2)) / (2 * sp.sqrt(sp.pi))


def integrate(c, P):
    """E[P] over g (half line, the weight g included in P), h ~ N(0, G), transverse z ~ N(0, 1)."""
    nvel = c["nvel"]
    cache = {}
    total = sp.Integer(0)
    grouped = {}
    for mon, coeff in P.terms():
        vel, par = mon[:nvel], mon[nvel:]
        grouped.setdefault(vel, []).append((par, coeff))
    for vel, items in grouped.items():
        if vel not in cache:
            val = half_line(vel[0]) * gaussian(vel[1], G_)
            for k in vel[2:]:
                val *= gaussian(k, sp.Integer(1))
            cache[vel] = val
        val = cache[vel]
        if val == 0:
            continue
        poly = sp.Integer(0)
        for (ei, ej, eG, eb), coeff in items:
            poly += sp.Rational(coeff.numerator, coeff.denominator) * sp.sqrt(PI_) ** ei * sp.sqrt(PJ) ** ej \
                * G_ ** (-eG) * B ** eb
        total += poly * val
    return total


def rates(d):
    c = setup(d)
    g, h, qi, qj, iG, b = c["g"], c["h"], c["qi"], c["qj"], c["iG"], c["b"]
    zi = [(qi * g + qj * h) * iG] + list(c["zi_t"])
    zj = [(-qj * g + qi * h) * iG] + list(c["zj_t"])
    vi = [qi * z for z in zi]
    vi_p = [vi[0] - b * g] + vi[1:]
    sq = lambda v: sum(x * x for x in v)
    Vi, Vip = sq(vi), sq(vi_p)
    half = QQ(1, 2)

    def S2(x):
        return x**2 * half - QQ(d + 2, 2) * x + QQ(d * (d + 2), 8)

    ci2, cj2 = sq(zi) * half, sq(zj) * half
    psi = {"1": c["R"](1), "v2": Vip - Vi, "v4": Vip**2 - Vi**2}
    weights = {"1": c["R"](1), "ai": S2(ci2), "aj": S2(cj2)}
    out = {}
    for pk, P in psi.items():
        for wk, W in weights.items():
            # the collision weight g; psi = 1 counts collisions (no change of psi, weight 1)
            val = integrate(c, g * P * W)
            out[(pk, wk)] = sp.simplify(sp.factor(sp.expand(val)))
    return out


def check(d, out_beta):
    """Closed forms that the rates must reproduce (each one independent of the expansion)."""
    out = {k: v.subs(B, MU * (1 + R)) for k, v in out_beta.items()}
    pi, pj, mu, r = PI_, PJ, MU, R
    G = pi + pj
    # Collision frequency of the Maxwellians: E[Theta(g) g] = sqrt(G / (2 pi)).
    assert sp.simplify(out[("1", "1")] - sp.sqrt(G / (2 * sp.pi))) == 0
    # Energy: E[g (-2 mu (1+r) g v_i1 + mu^2 (1+r)^2 g^2)] with E[v_i1 | g] = p_i g / G.
    e_g3 = sp.sqrt(2) * G ** sp.Rational(3, 2) / sp.sqrt(sp.pi)
    maxwell_v2 = mu * (1 + r) * e_g3 * (mu * (1 + r) - 2 * pi / G)
    assert sp.simplify(out[("v2", "1")] - maxwell_v2) == 0
    # One species (p_i = p_j = 1/2, mu = 1/2, so v_T = sqrt(2T/m) = 1): the single-species
    # moments of theory/sonine.cpp, mu_2 = U_d (1 - r^2)(1 + 3 a/16) and mu_4 = U_d [m4_0 + m4_1 a]
    # with d<v^p>/dt = -chi n sigma^(d-1) v_T^(p+1) mu_p. Here d<v^p>/dt = chi n sigma^(d-1) S_d K,
    # so mu_p = -S_d K (v_T = 1); a = a_i = a_j (one species), hence the sum of both weights.
    Sd = 2 * sp.pi ** sp.Rational(d, 2) / sp.gamma(sp.Rational(d, 2))
    Ud = sp.pi ** sp.Rational(d - 1, 2) / (sp.sqrt(2) * sp.gamma(sp.Rational(d, 2)))
    one = {PI_: sp.Rational(1, 2), PJ: sp.Rational(1, 2), MU: sp.Rational(1, 2)}
    mu2_0 = sp.simplify(-Sd * out[("v2", "1")].subs(one) / Ud)
    mu2_1 = sp.simplify(-Sd * (out[("v2", "ai")] + out[("v2", "aj")]).subs(one) / Ud)
    mu4_0 = sp.simplify(-Sd * out[("v4", "1")].subs(one) / Ud)
    mu4_1 = sp.simplify(-Sd * (out[("v4", "ai")] + out[("v4", "aj")]).subs(one) / Ud)
    e = 1 - r**2
    assert sp.simplify(mu2_0 - e) == 0, mu2_0
    assert sp.simplify(mu2_1 - 3 * e / 16) == 0, mu2_1
    assert sp.simplify(mu4_0 - e * (2 * d + 3 + 2 * r**2) / 2) == 0, mu4_0
    m41 = (1 + r) * (62 * d - 30 * d * r - 30 * r**3 + 30 * r**2 - 117 * r + 85) / 32
    assert sp.simplify(mu4_1 - m41) == 0, mu4_1
    # Collision frequency with the Sonine correction: omega_M (1 - a/16) for one species.
    f1 = sp.simplify((out[("1", "ai")] + out[("1", "aj")]).subs(one) / out[("1", "1")].subs(one))
    assert sp.simplify(f1 + sp.Rational(1, 16)) == 0, f1
    # Elastic equilibrium (r = 1, T_i = T_j, i.e. m_i p_i = m_j p_j, so p_i/p_j = m_j/m_i =
    # mu/(1 - mu)): the Maxwellians are stationary, every a = 0 rate vanishes.
    eq = {R: 1, PI_: MU, PJ: 1 - MU}
    for pk in ("v2", "v4"):
        assert sp.simplify(out[(pk, "1")].subs(eq)) == 0, pk


CPP_HEAD = """// Generated by theory/derivations/mixture_sonine.py --cpp (then clang-format); do not edit by hand.
// Collisional rates of a species i colliding with a species j (smooth inelastic hard spheres,
// d = 3, and disks, d = 2) for first-Sonine distributions at unequal temperatures, linear in
// a_i and a_j: K[psi][w] with psi = 1, v^2, v^4 and w = 1, a_i, a_j (docs/theory.md, section 14).
// Arguments: beta = mu_ji (1 + r_ij), mu_ji = m_j / (m_i + m_j), p_i = T_i / m_i, p_j = T_j / m_j.
#include "theory/mixture_sonine_rates.hpp"

#include <cmath>
#include <numbers>

namespace haff::theory {

MixturePairRates mixture_pair_rates(int d, double beta, double p_i, double p_j) {
  const double pi = std::numbers::pi;
  MixturePairRates k;
"""


def cpp(outs):
    lines = [CPP_HEAD]
    names = ["1", "v2", "v4"]
    wk = ["1", "ai", "aj"]
    for d in (2, 3):
        lines.append(f"  if (d == {d}) {{\n")
        for a, pk in enumerate(names):
            for b, w in enumerate(wk):
                code = sp.ccode(outs[d][(pk, w)].subs(sp.pi, sp.Symbol("pi")), standard="c99")
                code = code.replace("M_SQRT2", "std::numbers::sqrt2")
                code = code.replace("pow(", "std::pow(").replace("sqrt(", "std::sqrt(")
                lines.append(f"    k.rate[{a}][{b}] = {code};\n")
        lines.append("    return k;\n  }\n")
    lines.append("  return k;\n}\n\n}  // namespace haff::theory\n")
    return "".join(lines)


def main():
    outs = {}
    for d in (2, 3):
        out = rates(d)
        check(d, out)
        outs[d] = out
        print(f"d = {d}")
        for k, v in out.items():
            print(f"  K[{k[0]}] weight {k[1]}: {v}")
    if "--cpp" in sys.argv:
        with open("theory/mixture_sonine_rates.cpp", "w") as fh:
            fh.write(cpp(outs))
        print("wrote theory/mixture_sonine_rates.cpp")


if __name__ == "__main__":
    main()
