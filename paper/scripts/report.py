"""out/figures/report.html: the reproduction report, self-contained (figures embedded as base64 PNG,
inline CSS, no scripts, no external resources), and the claims-and-verdicts logic it shares with
summary.json.
"""

from __future__ import annotations

import base64
import html
import math
import re
from pathlib import Path

import numpy as np

from analysis import ratio_with_error

REPO = Path(__file__).resolve().parent.parent.parent

CAPTIONS = {
    "fig_beyond_viscoelastic": "Beyond the paper's model: free cooling of viscoelastic spheres (restitution rising "
                               "towards 1 as impacts soften; production.rule = \"viscoelastic\", b = 0.1, N = 2000, "
                               "8 realisations), T(t) on log-log axes against the Brilliantov-Poeschel moment equations "
                               "(haff theory viscoelastic), with Haff's t^-2 of constant restitution and the t^-5/3 law, "
                               "both drawn through the theory at the last time.",
    "fig_beyond_rough": "Beyond the paper's model: free cooling of rough spheres (production.rule = \"rough\", r = 0.9, "
                        "q = 0.4) at three tangential restitutions beta, T_tr (filled) and T_rot (open) against tau "
                        "from a spinless Maxwellian; EDMD (circles, squares) and DSMC (+, x) against the energy "
                        "balances at the Maxwellian level (haff theory rough; Huthmann & Zippelius 1997).",
    "fig1_temperature_semilog": "Fig. 1. T(τ)/T(0) against τ, semi-log, for the four r (bands: ±1 standard error "
    "over realisations). Thin solid lines: Haff's law T0 exp(−ε_τ τ/d), the free-cooling law the paper draws; "
    "dashed: the heated temperature equation (Sonine a2 relaxing from the Maxwellian start), which the data follow.",
    "fig2_temperature_loglog": "Fig. 2. The same on log-log axes: the plateaus, with the predicted steady "
    "temperature Ts/T0 dotted. Lower panel: haff against the heated ODE, in per cent.",
    "fig3_cbar_tau": "Fig. 3. C̄(τ_w, τ) for r = 0.80 and 0.85 against the lag τ − τ_w (log C̄, linear lag) "
    "for each waiting time; black: hard-sphere kinetic theory exp(−γ(τ − τ_w)) with its Sonine factor; grey "
    "dash-dot: the inelastic Maxwell model's rate (1 + r)/(2d) that the paper quotes; thin dashed (when the "
    "DSMC companions ran): DSMC of the same heated protocol, molecular chaos exact. Curves stop where "
    "they reach the noise.",
    "fig4_cbar_tau": "Fig. 4. The same for r = 0.90 and 0.95.",
    "fig3_cbar_t": "Fig. 3 in real time: C̄ against t − t_w (mean production time at each sample); dashed: "
    "theory in real time from the heated ODE's τ(t). The waiting-time dependence here is the changing "
    "collision rate.",
    "fig4_cbar_t": "Fig. 4 in real time, r = 0.90 and 0.95.",
    "figS1_heated_vs_free_cooling": "Supplementary Fig. S1. The paper's 'comparison with constant-r systems': "
    "heated runs (solid with bands) against free cooling at the same r from the same equilibrated states "
    "(dotted), for three waiting times; top: collision clock, bottom: real time.",
    "figS2_decay_rates": "Supplementary Fig. S2. Fitted decay rates of C̄ in the early lag window: per "
    "collision (left) and per unit time (right), heated (filled), free cooling (open squares) and DSMC of "
    "the heated protocol (open triangles), with the "
    "theory (lines; on the right the same fit applied to the theory curves). Errors: jackknife over "
    "realisations.",
    "figS4_velocity_structure": "Supplementary Fig. S4. The velocity structure factors m S_⊥(k)/T (left) and "
    "m S_∥(k)/T (right) of the heated gas on the T plateau, for the four r (points: the mean of each realisation's "
    "time average, ±1 standard error over realisations), against linear fluctuating hydrodynamics with Enskog-level "
    "transport coefficients (lines, haff theory structure, docs/theory.md §11). 1 (dotted) is a gas without "
    "velocity correlations; the thermostat's noise, which viscosity drains only at νk², lifts the long waves "
    "above it, m S_⊥/T = 1 + 1/(kξ_⊥)².",
    "figS5_velocity_correlation": "Supplementary Fig. S5. The real-space velocity correlation m⟨c_i·c_j⟩/T of pairs "
    "at distance r, per component, along r̂_ij (left) and across it (right), on the T plateau (bands: ±1 "
    "standard error over realisations), with the long-range tails A/r that the small-k excesses of Fig. S4 give "
    "(dashed); pairs are binned by the distance of their mesh cells, and in a periodic box the measured "
    "correlation falls below A/r towards L/2. The fixed total momentum shifts every pair's correlation by "
    "about −1/(N − 1); the first bins hold the short-range correlations of colliding pairs, which "
    "hydrodynamics leaves out.",
    "figS6_transverse_correlation": "Supplementary Fig. S6. The two-time transverse current correlation "
    "F_⊥(k_min; τ_w, τ)/F_⊥(k_min; τ_w, τ_w) of the smallest wave number against the lag, for the paper's "
    "waiting times: the velocity field's counterpart of C̄(τ_w, τ) in Figs. 3-4. Black: the steady state's "
    "shear mode, exp(−νk²(τ − τ_w)/ω). Curves stop where they reach the noise.",
    "figS7_gas_free_cooling": "Supplementary Fig. S7. A picture of the gas cooling freely beyond the shear "
    "instability's critical length ([pictures] of paper/protocol.toml): left, the particles of a slab "
    "|z − L/2| < L/16 coloured by their speed in units of the thermal speed; right, the slab's density on a "
    "mesh of cells about two mean free paths wide (relative to its mean) and each cell's mean velocity. "
    "Coherent flows (vortices) and dense and dilute regions (clusters) have grown from the homogeneous start.",
    "figS8_gas_heated": "Supplementary Fig. S8. The same gas in the same box, heated by white noise at its "
    "steady temperature, drawn with the same scales: homogeneous, the cell velocities only the noise of "
    "a few particles per cell.",
    "figS3_edmd_vs_dsmc": "Supplementary Fig. S3. C̄ of EDMD over C̄ of DSMC (the same heated protocol, "
    "molecular chaos exact, the same χ), minus 1, against the lag for each waiting time; bands: ±1 standard "
    "error of the two independent ensembles combined. Zero is molecular chaos; the Sonine truncation of the "
    "theory curves does not enter.",
}


def fmt(x, digits=4):
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "—"
    if isinstance(x, (int, np.integer)):
        return f"{x:,}"
    if x != 0 and (abs(x) < 1e-3 or abs(x) >= 1e5):
        return f"{x:.{digits - 1}e}"
    return f"{x:.{digits}g}"


def pm(v, e, digits=4):
    if e is None or not math.isfinite(e):
        return fmt(v, digits)
    return f"{fmt(v, digits)} ± {fmt(e, 2)}"


def _cell(c) -> str:
    """Escaped cell text; <b>...</b> (used by the verdicts) survives."""
    return html.escape(str(c)).replace("&lt;b&gt;", "<b>").replace("&lt;/b&gt;", "</b>")


def table(headers, rows) -> str:
    h = "".join(f"<th>{html.escape(str(x))}</th>" for x in headers)
    body = "".join("<tr>" + "".join(f"<td>{_cell(c)}</td>" for c in row) + "</tr>" for row in rows)
    return f"<table><thead><tr>{h}</tr></thead><tbody>{body}</tbody></table>"


def weighted_constancy(values, errors):
    """chi^2 of values about their weighted mean, its degrees of freedom, and the spread max - min."""
    v, e = np.array(values, float), np.array(errors, float)
    ok = np.isfinite(v) & np.isfinite(e) & (e > 0)
    v, e = v[ok], e[ok]
    if len(v) < 2:
        return math.nan, 0, math.nan
    w = 1 / e**2
    mean = np.sum(w * v) / np.sum(w)
    return float(np.sum(((v - mean) / e) ** 2)), len(v) - 1, float(v.max() - v.min())


def _significant(z: float, threshold: float = 3.0) -> bool:
    return math.isfinite(z) and abs(z) >= threshold


# A deviation counts as found when it is at least 3 standard errors (jackknife over realisations);
# a set of rates counts as constant when chi^2 about their weighted mean has p > 0.01.
Z_FOUND = 3.0
P_CONSTANT = 0.01
# EDMD against DSMC: a point counts as different when its two-sided Student-t p-value (Welch's
# degrees of freedom, analysis.welch_dof) is below FAMILY_ALPHA divided by the number of points
# compared (Bonferroni), so that with six realisations per solver, and tens of correlated points,
# chance alone makes the verdict "yes" with probability at most FAMILY_ALPHA. The same family-wise
# level as the validation reference (docs/validation.md).
FAMILY_ALPHA = 0.01
# The hard-sphere gamma is a first-Sonine result (docs/theory.md, section 6): already for elastic
# spheres the higher Chapman-Cowling approximations change the self-diffusion coefficient by a few
# per cent, and a fit over a lag window sees the curvature the first approximation leaves out. A
# rate within this fraction of it agrees with kinetic theory even when its statistical error is
# smaller.
MODEL_ERROR = 0.03


# The velocity field: m S_perp(k_min)/T counts as above 1, and as grown between the first and the
# last waiting time, when its one-sided Student-t p-value (R - 1 degrees of freedom, R the
# realisations) is below FAMILY_ALPHA divided by the number of r tested (Bonferroni). The excess of
# EDMD's C-bar over DSMC's is compared with it at this lag and the last waiting time, where both
# are in the steady state of the plateau the field is averaged over.
FIELD_CBAR_LAG = 4.0


def _fit_through_origin(x, ex, y, ey) -> dict:
    """Weighted least squares of y = a x through the origin with errors in both (effective
    variance ey^2 + a^2 ex^2, iterated): the slope, its error, chi^2 and its degrees of freedom."""
    from scipy.stats import chi2 as chi2_dist
    x, ex, y, ey = (np.asarray(v, float) for v in (x, ex, y, ey))
    a = float(np.sum(x * y / ey**2) / np.sum(x**2 / ey**2))
    for _ in range(20):
        w = 1 / (ey**2 + a**2 * ex**2)
        a = float(np.sum(w * x * y) / np.sum(w * x**2))
    w = 1 / (ey**2 + a**2 * ex**2)
    err = float(1 / math.sqrt(np.sum(w * x**2)))
    chi2 = float(np.sum(w * (y - a * x) ** 2))
    dof = len(x) - 1
    return {"slope": a, "err": err, "chi2": chi2, "dof": dof,
            "p": float(chi2_dist.sf(chi2, dof)) if dof > 0 else math.nan}


def field_verdict(numbers: dict) -> dict | None:
    """The paper's claim that velocity-field correlations develop, from the measured m S_perp/T at
    the smallest k (numbers["field"], analysis.field_numbers) and its relation across r to the
    excess of EDMD's C-bar over DSMC's (numbers["edmd_vs_dsmc"]). None without a velocity field."""
    field = {r: f for r, f in sorted(numbers.get("field", {}).items()) if f}
    if not field:
        return None
    level = FAMILY_ALPHA / len(field)
    above = {r: math.isfinite(f["excess_p"]) and f["excess_p"] < level for r, f in field.items()}
    grown = {r: bool(f["growth"]) and math.isfinite(f["growth"]["p"]) and f["growth"]["p"] < level
             for r, f in field.items()}
    lines = []
    for r, f in field.items():
        g = f["growth"]
        lines.append(f"r = {r:.2f}: {pm(1 + f['excess'], f['excess_err'], 4)} (theory {fmt(f['theory_S_perp_T'], 4)}; "
                     f"{f['excess_z']:+.1f}σ, p = {f['excess_p']:.2g})"
                     + (f", τ_w = {g['from']:g} → {g['to']:g}: {g['value']:+.3f} ± {g['err']:.3f} (p = {g['p']:.2g})"
                        if g else ""))
    first = next(iter(field.values()))
    below = [r for r, f in field.items() if math.isfinite(f["excess_p"]) and 1 - f["excess_p"] < level]
    word = ("not found" if not any(above.values()) else _count_text(list(above.values()), "yes"))
    text = (f"<b>{word}</b> — m S_⊥(k_min)/T on the plateau (k_min = "
            f"{first['k_min']:.4g}, mean of {first['realisations']} realisations' time averages over τ ≥ "
            f"{first['tau_from']:g}; 1 = no correlations) "
            + ("exceeds 1" if all(above.values()) else f"exceeds 1 at {sum(above.values())} of {len(above)} r")
            + (f", lies below 1 at r = {', '.join(f'{r:.2f}' for r in below)}" if below else "")
            + f" (one-sided Student t, p < {level:.2g}, family-wise {FAMILY_ALPHA:g}); it grows from the first "
            f"to the last waiting time at {sum(grown.values())} of {len(grown)} r at the same level: "
            + "; ".join(lines) + ". ")

    # Across r: does the EDMD-over-DSMC excess of C-bar follow the field's excess?
    vs = numbers.get("edmd_vs_dsmc", {})
    pairs = []
    for r, f in field.items():
        rows = vs.get(r, [])
        if not rows:
            continue
        pts = [p for p in rows[-1]["points"] if math.isclose(p["lag"], FIELD_CBAR_LAG)]
        if pts and math.isfinite(pts[0]["err"]) and pts[0]["err"] > 0:
            pairs.append((r, f["excess"], f["excess_err"], pts[0], rows[-1]["tau_w"]))
    relation = None
    if len(pairs) < 2:
        text += (f"C̄ of EDMD over DSMC at lag {FIELD_CBAR_LAG:g}: compared at {len(pairs)} r, too few to relate "
                 "across r.")
    else:
        cl = FAMILY_ALPHA / len(pairs)
        resolved = [x for x in pairs if x[3]["p"] < cl]
        fit = _fit_through_origin([x[1] for x in pairs], [x[2] for x in pairs],
                                  [x[3]["ratio_minus_1"] for x in pairs], [x[3]["err"] for x in pairs])
        z = fit["slope"] / fit["err"] if fit["err"] > 0 else math.nan
        if not resolved:
            word = "not resolved (no C̄ excess beyond its errors)"
        elif math.isfinite(fit["p"]) and fit["p"] <= P_CONSTANT or z <= -Z_FOUND:
            word = "no"
        elif z >= Z_FOUND:
            word = "yes"
        else:
            word = "not resolved"
        relation = word
        text += (f"Does the EDMD-over-DSMC excess of C̄ follow it across r? <b>{word}</b> — C̄_EDMD/C̄_DSMC − 1 at "
                 f"lag {FIELD_CBAR_LAG:g}, τ_w = {pairs[0][4]:g}: "
                 + ", ".join(f"r = {r:.2f}: {100 * p['ratio_minus_1']:+.2f}% ± {100 * p['err']:.2f}%" for r, _, _, p, _ in pairs)
                 + f" (beyond its errors at {len(resolved)} of {len(pairs)} r, p < {cl:.2g}); fitted as "
                 f"slope × (m S_⊥(k_min)/T − 1): slope {pm(fit['slope'], fit['err'], 3)} ({z:+.1f}σ), "
                 f"χ²/dof = {fit['chi2']:.1f}/{fit['dof']} (p = {fit['p']:.2g}); 'yes' needs the slope ≥ "
                 f"{Z_FOUND:g}σ above 0 and χ² p > {P_CONSTANT:g}.")
    return {"claim": "Velocity field correlations develop (the paper's explanation of the slower decay)",
            "tau": text, "t": "— (the field is compared in the collision clock)",
            "excess_above_1": above, "grows_with_tau_w": grown, "follows_cbar_excess": relation}


def _count_text(flags: list[bool], word: str) -> str:
    return word if all(flags) else ("no" if not any(flags) else f"{word} in {sum(flags)} of {len(flags)}")


def _correlation_word(above: int, below: int, total: int) -> str:
    if above and not below:
        return f"yes at {above} of {total} points"
    if below and not above:
        return f"no: faster than molecular chaos at {below} of {total} points"
    if above and below:
        return f"mixed: slower at {above}, faster at {below} of {total} points"
    return "not resolved"


def verdicts(numbers: dict) -> list[dict]:
    """The paper's claims with what haff measures, in the tau and t clocks.

    Every "yes"/"no" below is decided from the measured numbers by the thresholds above, never
    written in advance: a smaller or a different run can come out differently."""
    from scipy.stats import chi2 as chi2_dist

    early = numbers["rates"]["early"]["table"]
    later = numbers["rates"].get("later", {}).get("table", {})
    heated = {r: rows for (k, r), rows in early.items() if k == "heated"}
    free = {r: rows for (k, r), rows in early.items() if k == "free"}
    out = []

    # 1. exponential early decay at the hard-sphere rate; slower than exponential later?
    zs, rel = [], []
    lat_tau, lat_t = [], []  # (r, tau_w, ratio, err, theory ratio)
    for r, rows in heated.items():
        for x in rows:
            if math.isfinite(x["tau_err"]) and x["tau_err"] > 0:
                zs.append((x["tau"] - x["theory_tau"]) / x["tau_err"])
            rel.append(x["tau"] / x["theory_tau"] - 1)
        for x, y in zip(rows, later.get(("heated", r), [])):
            q, e = ratio_with_error(y["tau"], y["tau_err"], x["tau"], x["tau_err"])
            lat_tau.append((r, x["tau_w"], q, e, y["theory_tau"] / x["theory_tau"]))
            q, e = ratio_with_error(y["t"], y["t_err"], x["t"], x["t_err"])
            lat_t.append((r, x["tau_w"], q, e, y["theory_t"] / x["theory_t"]))
    mx = {r: rows[0]["maxwell"] for r, rows in heated.items()}
    measured = [x["tau"] for rows in heated.values() for x in rows]
    if zs:
        zmax = max(abs(z) for z in zs)
        slow_later = [v for v in lat_tau if math.isfinite(v[3]) and (v[2] - 1) / v[3] <= -Z_FOUND]
        fast_later = [v for v in lat_tau if math.isfinite(v[3]) and (v[2] - 1) / v[3] >= Z_FOUND]
        tau_text = (f"Early-window rates (lag {numbers['rates']['early']['window']}) are "
                    f"{min(rel) * 100:+.1f}% to {max(rel) * 100:+.1f}% from the hard-sphere γ = (1 + r)/d × Sonine "
                    f"factor (max |z| = {zmax:.1f} over {len(zs)} fits"
                    + ("; consistent with the statistical errors" if zmax < Z_FOUND else
                       "; beyond the statistical errors" + (f", within the ±{MODEL_ERROR * 100:g}% model error"
                                                           if max(abs(x) for x in rel) <= MODEL_ERROR else ""))
                    + "). "
                    f"The Maxwell-model rate the paper quotes, (1 + r)/(2d) = "
                    f"{', '.join(f'{v:.3f}' for v in mx.values())}, is {min(measured) / max(mx.values()):.2f}–"
                    f"{max(measured) / min(mx.values()):.2f} times too small. ")
        if lat_tau:
            qs = [v[2] for v in lat_tau]
            tau_text += (f"Later-window / early-window rate: {min(qs):.3f}–{max(qs):.3f} (theory "
                         f"{min(v[4] for v in lat_tau):.3f}–{max(v[4] for v in lat_tau):.3f}; 1 = one exponential); "
                         + (f"significantly slower later (≥ {Z_FOUND:g}σ) in {len(slow_later)} of {len(lat_tau)} "
                            "curves" if slow_later else f"no curve significantly slower later (all < {Z_FOUND:g}σ)")
                         + (f", significantly faster in {len(fast_later)}" if fast_later else "") + ".")
        off = [x for x in rel if abs(x) > MODEL_ERROR]
        if slow_later:
            verdict = "early exponential, slower later"
        elif zmax < Z_FOUND or not off:
            verdict = ("yes, exponential at the hard-sphere rate" + ("" if zmax < Z_FOUND else
                       f" within the first-Sonine model error (±{MODEL_ERROR * 100:g}%)")
                       + ", and no slower decay later")
        else:
            verdict = f"exponential, but {len(off)} rates more than {MODEL_ERROR * 100:g}% off the theory rate"
        tau_text = f"<b>{verdict}</b> — " + tau_text
    else:
        tau_text = "no fits"
    t_text = "—"
    if lat_t:
        w0 = [v for v in lat_t if v[1] == 0]
        wl = [v for v in lat_t if v[1] == max(x[1] for x in lat_t)]
        bent = [f"{v[0]:.2f}" for v in w0 if math.isfinite(v[3]) and (1 - v[2]) / v[3] >= Z_FOUND]
        t_text = ((f"<b>not one exponential from τ_w = 0</b> for r = {', '.join(bent)} (later/early rate ≥ {Z_FOUND:g}σ "
                   "below 1)" if bent else f"<b>no significant bending</b> from τ_w = 0 (all < {Z_FOUND:g}σ)")
                  + ": later/early rate per unit time "
                  f"{', '.join(f'{v[2]:.2f}' for v in w0)} (r = {', '.join(f'{v[0]:.2f}' for v in w0)}; "
                  f"theory {', '.join(f'{v[4]:.2f}' for v in w0)}; the collision rate falls with T "
                  f"during the decay); at the last waiting time τ_w = {wl[0][1]:g} {', '.join(f'{v[2]:.2f}' for v in wl)} "
                  f"(theory {', '.join(f'{v[4]:.2f}' for v in wl)}).")
    out.append({"claim": "C̄ decays exponentially at early times, slower than exponentially later", "tau": tau_text,
                "t": t_text})

    # 2. aging: slower decay with increasing tau_w
    tau_lines, t_lines, aging_tau = [], [], []
    for r, rows in heated.items():
        chi2, dof, spread = weighted_constancy([x["tau"] for x in rows], [x["tau_err"] for x in rows])
        p = float(chi2_dist.sf(chi2, dof)) if dof > 0 and math.isfinite(chi2) else math.nan
        aging_tau.append(math.isfinite(p) and p < P_CONSTANT)
        tau_lines.append(f"r = {r:.2f}: spread {spread:.4f}, χ²/dof = {chi2:.1f}/{dof} (p = {p:.2g})")
        first, last = rows[0], rows[-1]
        t_lines.append(f"r = {r:.2f}: {fmt(first['t'], 3)} at τ_w = {first['tau_w']:g} → {fmt(last['t'], 3)} at "
                       f"τ_w = {last['tau_w']:g} (theory {fmt(first['theory_t'], 3)} → {fmt(last['theory_t'], 3)})")
    slower_t = [rows[-1]["t"] < rows[0]["t"] - Z_FOUND * math.hypot(rows[-1]["t_err"], rows[0]["t_err"])
                for rows in heated.values()]
    out.append({
        "claim": "The decay becomes slower as τ_w increases (aging)",
        "tau": (("<b>no</b> — the early rates do not depend on τ_w (χ² test of one constant rate, p > "
                 f"{P_CONSTANT:g} for every r; theory: no τ_w dependence at all)" if not any(aging_tau) else
                 f"<b>yes for {sum(aging_tau)} of {len(aging_tau)} r</b> — the rates vary with τ_w beyond their "
                 f"errors (p < {P_CONSTANT:g})") + ": " + "; ".join(tau_lines) + "."),
        "t": (("<b>yes</b>" if all(slower_t) else f"<b>for {sum(slower_t)} of {len(slower_t)} r</b>")
              + " — rate per unit time " + "; ".join(t_lines) + ". The theory lines contain no velocity "
              "correlations, only the collision rate falling with T from τ_w = 0 to the plateau; the change "
              "stops once τ_w is in the steady state."),
    })

    # 3. dependence on r: the paper says r = 0.80 decays slower than r = 0.90
    if 0.8 in heated and 0.9 in heated:
        a, b = heated[0.8], heated[0.9]
        d_tau = [(x["tau"] - y["tau"], math.hypot(x["tau_err"], y["tau_err"])) for x, y in zip(a, b)]
        th_tau = a[0]["theory_tau"] - b[0]["theory_tau"]
        ratios_t = [x["t"] / y["t"] for x, y in zip(a, b)]
        th_ratios_t = [x["theory_t"] / y["theory_t"] for x, y in zip(a, b)]
        slower_tau = sum(d + Z_FOUND * e <= 0 for d, e in d_tau)
        out.append({
            "claim": "Stronger dissipation (r = 0.80) decays slower than weaker (r = 0.90): 'stronger memory'",
            "tau": (f"<b>{'yes' if slower_tau == len(d_tau) else f'in {slower_tau} of {len(d_tau)} τ_w'}</b>, "
                    "by the amount kinetic theory gives for uncorrelated velocities (a collision transfers "
                    f"(1 + r)/2 of the elastic momentum): γ(0.80) − γ(0.90) = "
                    f"{', '.join(pm(d, e, 3) for d, e in d_tau)} per τ_w (theory {th_tau:.4f}). No 'memory' "
                    "beyond molecular chaos is needed."),
            "t": (f"<b>{'yes' if all(x < 1 for x in ratios_t) else 'not at every τ_w'}</b> — rate per unit time "
                  f"ratio (0.80/0.90) per τ_w {', '.join(f'{x:.3f}' for x in ratios_t)} (theory "
                  f"{', '.join(f'{x:.3f}' for x in th_ratios_t)}): stronger, because the r = 0.80 gas is colder "
                  "and collides less often."),
        })

    # 4. velocity correlations: EDMD against DSMC of the same protocol
    vs = numbers.get("edmd_vs_dsmc", {})
    pts = [(r, row["tau_w"], p) for r, rows in sorted(vs.items()) for row in rows for p in row["points"]
           if math.isfinite(p["p"])]
    if pts:
        level = FAMILY_ALPHA / len(pts)
        above = [x for x in pts if x[2]["p"] < level and x[2]["z"] > 0]
        below = [x for x in pts if x[2]["p"] < level and x[2]["z"] < 0]
        spread = [100 * x[2]["ratio_minus_1"] for x in pts]
        listed = ", ".join(f"r = {r:.2f}, τ_w = {w:g}, lag {p['lag']:g}: {100 * p['ratio_minus_1']:+.1f}% "
                           f"({p['z']:+.1f}σ, p = {p['p']:.1g})" for r, w, p in above + below)
        out.append({
            "claim": "C̄ decays more slowly than molecular chaos allows (velocity correlations)",
            "tau": (f"<b>{_correlation_word(len(above), len(below), len(pts))}</b> — EDMD/DSMC − 1 of "
                    f"C̄ at lags {', '.join(f'{x:g}' for x in sorted({p['lag'] for _, _, p in pts}))} ranges "
                    f"{min(spread):+.1f}% to {max(spread):+.1f}%; different at the family-wise level "
                    f"{FAMILY_ALPHA:g} (p < {level:.1g}, Student's t): {len(above)} above, {len(below)} below"
                    + (f" ({listed})" if listed else "") + ". DSMC solves the Boltzmann–Enskog "
                    "equation of the same gas, so a difference is correlations, not kinetic theory's truncation "
                    "(whether they are granular needs an elastic control, paper/README.md); the smallest "
                    "resolved difference is set by the errors at each lag."),
            "t": "— (compared in the collision clock only)",
        })

    # 5. velocity-field correlations, and whether the excess of C-bar over molecular chaos follows them
    fv = field_verdict(numbers)
    if fv is not None:
        out.append(fv)

    # 6. comparison with constant-r (free-cooling) systems: "the heated gas decays faster"
    if free:
        tau_d, t_r = [], []
        for r in sorted(free):
            if r not in heated:
                continue
            for x, y in zip(heated[r], free[r]):
                if x["tau_w"] == 0:
                    continue
                tau_d.append((x["tau"] - y["tau"]) / math.hypot(x["tau_err"], y["tau_err"]))
                q, e = ratio_with_error(x["t"], x["t_err"], y["t"], y["t_err"])
                t_r.append((r, x["tau_w"], q, x["theory_t"] / y["theory_t"], (q - 1) / e if e > 0 else math.nan))
        faster_tau = [z for z in tau_d if z >= Z_FOUND]
        slower_tau_f = [z for z in tau_d if z <= -Z_FOUND]
        out.append({
            "claim": "The heated ('variable r') gas decays faster than constant-r systems",
            "tau": ((f"<b>{'no' if not faster_tau else f'yes in {len(faster_tau)} of {len(tau_d)}'}</b> — heated "
                     f"− free-cooling rates at τ_w > 0 differ by {min(tau_d):+.1f}σ to {max(tau_d):+.1f}σ"
                     + (f" (free cooling faster in {len(slower_tau_f)})" if slower_tau_f else "")
                     + ". Both gases have the same constant r; nothing in the model changes r (errata E6).")
                    if tau_d else "—"),
            "t": ((f"<b>{_count_text([x[4] >= Z_FOUND for x in t_r], 'yes')}</b> (heated faster by ≥ {Z_FOUND:g}σ; "
                   f"equal within {Z_FOUND:g}σ: "
                   + (", ".join(f"r = {x[0]:.2f} at τ_w = {x[1]:g}" for x in t_r if abs(x[4]) < Z_FOUND) or "none")
                   + ") — the thermostat keeps the heated gas hotter, so it collides more often per unit time: "
                   "heated/free rate per unit time "
                   + ", ".join(f"{ratio:.3g} (r = {r:.2f}, τ_w = {w:g}; theory {thr:.3g})"
                               for r, w, ratio, thr, _ in t_r) + ".") if t_r else "—"),
        })
    return out


def errata_items() -> list[str]:
    path = REPO / "paper" / "errata.md"
    if not path.exists():
        return []
    return [m.group(1) for m in re.finditer(r"^## (E\d+b?\..*)$", path.read_text(), re.M)]


def image(path: Path) -> str:
    data = base64.b64encode(path.read_bytes()).decode()
    cap = CAPTIONS.get(path.stem, path.stem)
    return (f'<figure id="{html.escape(path.stem)}"><img alt="{html.escape(path.stem)}" '
            f'src="data:image/png;base64,{data}">'
            f"<figcaption><b>{html.escape(path.stem)}</b> ({html.escape(path.stem)}.png / .pdf). "
            f"{html.escape(cap)}</figcaption></figure>")


def write_html(ctx: dict, path: Path) -> None:
    n = ctx["numbers"]
    parts = [f"<h1>Reproduction of Shah, Kumari &amp; Ahmad with haff — {html.escape(ctx['scale'])} scale</h1>"]
    if ctx["partial"]:
        parts.append("<p class=warn>A partial run (reduced realisations or a subset of r): numbers are for "
                     "checking the pipeline and measuring speed, not the paper's statistics; with fewer than about five "
                     "realisations the jackknife errors, and the verdicts built on them, are not reliable, and a "
                     "shortened τ_max may end before the plateau.</p>")
    cfg = ctx["config_example"]
    th = cfg.get("thermostat", {})
    parts.append("<h2>Protocol</h2>")
    rows = [
        ("dimension d", cfg["system"]["d"]), ("N", f"{ctx['N']:,}"), ("number density n", cfg["system"]["n"]),
        ("σ, m", f"{cfg['system']['sigma']}, {cfg['system']['mass']}"), ("seed", cfg["system"]["seed"]),
        ("initial state", f"{cfg['initial']['placement']} positions, {cfg['initial']['velocity']} velocities, "
                          f"zero momentum, T0 = {cfg['initial']['T0']}"),
        ("equilibration", f"elastic, unheated, to τ = {cfg['equilibration']['tau']}; the same states for every r"),
        ("production", f"constant r ∈ {{{', '.join(f'{r:.2f}' for r in ctx['protocol']['protocol']['r'])}}} to "
                       f"τ = {ctx['tau_max']:g}"),
        ("thermostat", f"{th.get('kind')}, A = {th.get('A')}, noise {th.get('noise')} (variance 1/12), "
                       "dt = thermostat default (0.1 mean free times at Ts)"),
        ("waiting times τ_w", ", ".join(f"{w:g}" for w in ctx["tau_w"])),
        ("realisations", f"{ctx['realisations']} ({ctx['threads']} at a time)"),
        ("fit windows (lag)", ", ".join(f"{k} {v}" for k, v in ctx["windows"].items())),
    ]
    parts.append(table(["parameter", "value"], rows))
    parts.append("<p>Every parameter and the reason for it: <code>paper/protocol.toml</code>; the resolved "
                 "configuration of each run is stored in its HDF5 file (<code>parameters/config_toml</code>).</p>")

    parts.append("<h2>Runs</h2>")
    rr = []
    for name, info in ctx["runs"].items():
        s = info["summary"] or {}
        rr.append((name, info["status"], fmt(info["dt"]) if info["dt"] else "—", f"{info['tau_max']:g}",
                   fmt(s.get("collisions")), fmt(s.get("wall_s"), 3), fmt(s.get("collisions_per_s"), 3),
                   fmt(s.get("peak_rss_bytes", 0) / 2**20, 3) if s else "—", info.get("git_commit")))
    parts.append(table(["run", "this time", "dt", "τ_max", "collisions", "wall s", "collisions/s", "peak MiB",
                        "commit"], rr))
    t = ctx["timing"]
    parts.append(f"<p>This invocation: {t['total_s']:.0f} s in all, {t['simulation_s']:.0f} s of it in "
                 "simulations (0 when every run was cached; the table's wall times are those of the runs that "
                 "produced the cached files).</p>")
    sh = ctx["shared"]
    parts.append(f"<p><b>Shared equilibrated states:</b> {'identical' if sh['ok'] else 'NOT identical'} — "
                 f"every realisation's ⟨c²⟩, ⟨c⁴⟩ and a2 at production τ = 0 and realisation 0's positions "
                 f"and velocities agree bit for bit across {len(sh['runs']) + 1} EDMD runs (a2 at τ = 0: "
                 f"{', '.join(f'{x:+.4f}' for x in sh['a2_at_tau0'][:8])}{' ...' if len(sh['a2_at_tau0']) > 8 else ''}).</p>")
    sd = ctx.get("shared_dsmc")
    if sd:
        parts.append(f"<p><b>DSMC companions:</b> their own equilibrated states (DSMC draws differently and has "
                     f"no positions) are {'identical' if sd['ok'] else 'NOT identical'} across "
                     f"{len(sd['runs']) + 1} runs (⟨c²⟩, ⟨c⁴⟩, a2 of every realisation at τ = 0).</p>")

    parts.append("<h2>Claims of the paper and what haff finds</h2>")
    parts.append(table(["claim", "collision clock τ", "real time t"],
                       [(v["claim"], v["tau"], v["t"]) for v in ctx["verdicts"]]))

    parts.append("<h2>Temperature</h2>")
    tr = []
    for r, x in sorted(n["temperature"].items()):
        tr.append((f"{r:.2f}", pm(x["T_plateau"], x["T_plateau_err"], 5), fmt(x["Ts"], 5),
                   f"{x['plateau_rel'] * 100:+.2f}% ({x['plateau_z']:+.1f}σ)",
                   pm(x["a2_plateau"], x["a2_plateau_err"], 3), fmt(x["a2_theory"], 3),
                   f"{x['transient_max_rel'] * 100:+.2f}% at τ = {x['transient_max_rel_tau']:.3g} "
                   f"({x['transient_max_rel_z']:+.1f}σ)"))
    parts.append(table(["r", "T plateau (haff)", "Ts theory", "haff/theory − 1", "a2 plateau (haff)",
                        "a2 theory", "largest deviation from the ODE before the plateau"], tr))

    for wname, block in n["rates"].items():
        parts.append(f"<h2>Decay rates of C̄, {wname} window (lag {block['window']})</h2>")
        rows = []
        for (kind, r), lst in sorted(block["table"].items(), key=lambda kv: (kv[0][0] != "heated", kv[0][1])):
            for x in lst:
                z = (x["tau"] - x["theory_tau"]) / x["tau_err"] if x["tau_err"] and math.isfinite(x["tau_err"]) else math.nan
                rows.append((kind, f"{r:.2f}", f"{x['tau_w']:g}", pm(x["tau"], x["tau_err"]), fmt(x["theory_tau"]),
                             f"{z:+.1f}" if math.isfinite(z) else "—", fmt(x["maxwell"]),
                             pm(x["t"], x["t_err"], 3), fmt(x["theory_t"], 3)))
        parts.append(table(["run", "r", "τ_w", "rate per collision (haff)", "hard-sphere theory", "z",
                            "Maxwell model", "rate per unit time (haff)", "theory"], rows))

    vs = n.get("edmd_vs_dsmc", {})
    if vs:
        parts.append("<h2>C̄ of EDMD against DSMC (the same heated protocol)</h2>")
        rows = []
        for r, lst in sorted(vs.items()):
            for row in lst:
                for p in row["points"]:
                    rows.append((f"{r:.2f}", f"{row['tau_w']:g}", f"{p['lag']:g}", pm(p["edmd"], p["edmd_err"]),
                                 pm(p["dsmc"], p["dsmc_err"]),
                                 f"{100 * p['ratio_minus_1']:+.2f}% ± {100 * p['err']:.2f}%",
                                 f"{p['z']:+.1f}" if math.isfinite(p["z"]) else "—", f"{p['dof']:.0f}",
                                 f"{p['p']:.2g}" if math.isfinite(p["p"]) else "—"))
        parts.append(table(["r", "τ_w", "lag", "C̄ EDMD", "C̄ DSMC", "EDMD/DSMC − 1", "z", "dof (Welch)", "p (t)"],
                           rows))

    if ctx.get("viscoelastic_aging"):
        import viscoelastic_aging  # the E6 section: its own file (matplotlib is imported only here)

        parts.append(viscoelastic_aging.section(ctx["viscoelastic_aging"]))
    fl = n.get("field", {})
    if fl:
        parts.append("<h2>The velocity field at the smallest wave number</h2>")
        rows = []
        for r, f in sorted(fl.items()):
            g = f["growth"]
            rows.append((f"{r:.2f}", f"{f['k_min']:.4g}", pm(f["S_perp_T"][0], f["S_perp_T_err"][0]),
                         fmt(f["theory_S_perp_T"]), f"{f['excess_z']:+.1f}" if math.isfinite(f["excess_z"]) else "—",
                         pm(f["S_par_T"][0], f["S_par_T_err"][0]), fmt(f["theory_S_par_T"]),
                         ", ".join(f"{x['tau_w']:g}: {pm(x['S_perp_T'], x['err'], 3)}" for x in f["by_tau_w"]),
                         f"{pm(g['value'], g['err'], 3)} (p = {g['p']:.2g})" if g else "—",
                         pm(f["xi_perp_measured"], f["xi_perp_measured_err"], 3)
                         if math.isfinite(f.get("xi_perp_measured", math.nan)) else "—", fmt(f["xi_perp"], 3)))
        parts.append(table(["r", "k_min", "m S_⊥/T plateau (haff)", "theory", "z (vs 1)", "m S_∥/T plateau (haff)",
                            "theory", "m S_⊥/T at τ_w", "growth first → last τ_w", "ξ_⊥ (haff, 3 smallest shells)",
                            "ξ_⊥ theory"], rows))

    parts.append("<h2>Figures</h2>")
    parts += [image(Path(p)) for p in ctx["figures"]]

    items = errata_items()
    if items:
        parts.append("<h2>Errata of the paper</h2><p>In full, with derivations and sources: "
                     "<code>paper/errata.md</code>.</p><ul>"
                     + "".join(f"<li>{html.escape(x)}</li>" for x in items) + "</ul>")
    parts.append("<p class=small>Generated by <code>make figures</code> (paper/make_figures.sh, "
                 "paper/scripts/). Results cached in <code>" + html.escape(ctx["out_dir"]) + "</code>.</p>")
    css = ("body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;line-height:1.4}"
           "table{border-collapse:collapse;margin:1em 0;font-size:90%}td,th{border:1px solid #bbb;padding:3px 6px;"
           "vertical-align:top}th{background:#eee}img{max-width:100%}figure{margin:1.5em 0}"
           "figcaption{font-size:90%}.warn{background:#fee;padding:.5em}.small{font-size:80%;color:#555}")
    doc = ("<!DOCTYPE html><html lang=en><head><meta charset=utf-8><title>haff: paper reproduction</title>"
           f"<style>{css}</style></head><body>" + "\n".join(parts) + "</body></html>\n")
    path.write_text(doc)
