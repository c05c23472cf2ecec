"""Reading haff's HDF5 results and the estimators behind the report: decay rates of C-bar fitted
in a lag window, in the collision clock and in real time, with jackknife errors over realisations.

Why the jackknife: the points of one C-bar curve come from the same realisations, so their errors
are strongly correlated and a weighted least-squares error would be far too small. Leaving out one
realisation at a time and refitting the ensemble mean gives an error that includes those
correlations (Efron & Stein, Ann. Stat. 9, 586 (1981); Miller, Biometrika 61, 1 (1974)).
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass
from pathlib import Path

import h5py
import numpy as np


@dataclass
class Series:
    tau: np.ndarray          # [S]
    time: np.ndarray         # [S] mean production time at each tau
    value: np.ndarray        # [S, ...] ensemble mean
    error: np.ndarray        # [S, ...] standard error
    per_realisation: np.ndarray       # [R, S, ...]
    time_per_realisation: np.ndarray  # [R, S]


@dataclass
class TwoTime:
    waiting_time: np.ndarray  # [W]
    lag: np.ndarray           # [L]
    value: np.ndarray         # [W, L]
    error: np.ndarray
    count: np.ndarray
    per_realisation: np.ndarray  # [R, W, L]


@dataclass
class Field:
    """The velocity-field observables of a run (docs/output.md), when it recorded them."""
    k: np.ndarray                 # [K] mean |k| of each shell
    structure: Series             # [S, K, 5]: S, S_par, S_perp, m S_par/T, m S_perp/T
    r: np.ndarray | None          # [B] distance-bin centres of velocity_correlation
    correlation: Series | None    # [S, B, 3]: g, C_par/T, C_perp/T
    transverse: TwoTime | None    # F_perp / F_perp(k; w, w), [W, L, shells] (the smallest shells)


@dataclass
class Result:
    path: Path
    config: dict
    provenance: dict
    temperature: Series
    moments: Series
    collision_rate: Series
    cbar: TwoTime
    snapshot: tuple[np.ndarray, np.ndarray] | None  # positions, velocities of realisation 0 at tau = 0
    field: Field | None = None


# Columns of observables/structure_factor and observables/velocity_correlation (docs/output.md).
S_PAR_T, S_PERP_T = 3, 4
C_PAR_T, C_PERP_T = 1, 2


def _series(g) -> Series:
    return Series(tau=g["tau"][:], time=g["time"][:], value=g["value"][:], error=g["error"][:],
                  per_realisation=g["value_per_realisation"][:], time_per_realisation=g["time_per_realisation"][:])


def _two_time(g) -> TwoTime:
    return TwoTime(waiting_time=g["waiting_time"][:], lag=g["lag_time"][:], value=g["value"][:], error=g["error"][:],
                   count=g["count"][:], per_realisation=g["value_per_realisation"][:])


def _field(f) -> Field | None:
    if "observables/structure_factor" not in f:
        return None
    sf = f["observables/structure_factor"]
    vc = f["observables/velocity_correlation"] if "observables/velocity_correlation" in f else None
    tc = "dynamics/all/transverse_correlation_normalised"
    return Field(k=sf["k"][:], structure=_series(sf), r=vc["r"][:] if vc is not None else None,
                 correlation=_series(vc) if vc is not None else None, transverse=_two_time(f[tc]) if tc in f else None)


def load(path: Path) -> Result:
    with h5py.File(path, "r") as f:
        text = f["parameters/config_toml"][()]
        cfg = tomllib.loads(text.decode() if isinstance(text, bytes) else text)
        prov = {k: (v.decode() if isinstance(v, bytes) else v) for k, v in f["parameters/provenance"].attrs.items()}
        cbar = _two_time(f["dynamics/all/velocity_autocorrelation_normalised"])
        snap = None
        if "particles/all/position" in f:
            snap = (f["particles/all/position/value"][0], f["particles/all/velocity/value"][0])
        return Result(path=path, config=cfg, provenance=prov, temperature=_series(f["observables/temperature"]),
                      moments=_series(f["observables/velocity_moments"]),
                      collision_rate=_series(f["observables/collision_rate"]), cbar=cbar, snapshot=snap,
                      field=_field(f))


def shared_state_check(results: dict[str, Result]) -> dict:
    """Do all runs start production from the same equilibrated states, bit for bit?

    Compares, across runs, every realisation's <c^2>, <c^4> and a2 at production tau = 0 and
    realisation 0's positions and velocities there."""
    names = list(results)
    ref = results[names[0]]
    i0 = int(np.flatnonzero(ref.moments.tau == 0.0)[0])
    out = {"reference": names[0], "realisations": int(ref.moments.per_realisation.shape[0]), "runs": {}}
    ok = True
    for name in names[1:]:
        res = results[name]
        j0 = int(np.flatnonzero(res.moments.tau == 0.0)[0])
        a, b = ref.moments.per_realisation[:, i0], res.moments.per_realisation[:, j0]
        k = min(len(a), len(b))
        moments_equal = bool(np.array_equal(a[:k], b[:k]))
        snap_equal = None
        if ref.snapshot is not None and res.snapshot is not None:
            snap_equal = bool(np.array_equal(ref.snapshot[0], res.snapshot[0]) and
                              np.array_equal(ref.snapshot[1], res.snapshot[1]))
        out["runs"][name] = {"moments_at_tau0_identical": moments_equal, "snapshot_identical": snap_equal}
        ok &= moments_equal and snap_equal is not False
    out["a2_at_tau0"] = [float(x) for x in ref.moments.per_realisation[:, i0, 2]]
    out["ok"] = bool(ok)
    return out


# --- decay-rate fits -------------------------------------------------------------------------

def _slope(x: np.ndarray, y: np.ndarray) -> float:
    """Least-squares slope of log y against x through the first point's value (free intercept)."""
    if len(x) < 2 or np.any(~np.isfinite(y)) or np.any(y <= 0):
        return math.nan
    A = np.vstack([x, np.ones_like(x)]).T
    coef, *_ = np.linalg.lstsq(A, np.log(y), rcond=None)
    return -float(coef[0])


def jackknife(fn, per_realisation: np.ndarray) -> tuple[float, float]:
    """fn(mean over the given realisations) -> number; returns (estimate on all, jackknife error)."""
    R = per_realisation.shape[0]
    full = fn(np.nanmean(per_realisation, axis=0))
    if R < 2:
        return full, math.nan
    loo = np.array([fn(np.nanmean(np.delete(per_realisation, k, axis=0), axis=0)) for k in range(R)])
    if np.any(~np.isfinite(loo)):
        return full, math.nan
    return full, float(math.sqrt((R - 1) / R * np.sum((loo - loo.mean()) ** 2)))


@dataclass
class Fit:
    rate: float
    error: float
    window: tuple[float, float]


def lag_window(lag: np.ndarray, window: tuple[float, float]) -> np.ndarray:
    return (lag >= window[0] - 1e-9) & (lag <= window[1] + 1e-9)


def fit_tau_clock(res: Result, w_index: int, window: tuple[float, float]) -> Fit:
    """Decay rate per collision of C-bar(tau_w, tau_w + lag) for lag in the window."""
    lag = res.cbar.lag
    m = lag_window(lag, window) & (res.cbar.count[w_index] > 0)
    x = lag[m]
    rate, err = jackknife(lambda mean: _slope(x, mean), res.cbar.per_realisation[:, w_index, :][:, m])
    return Fit(rate, err, window)


def time_at(res: Result, taus: np.ndarray) -> np.ndarray:
    """Per-realisation production time at the given tau (points of the tau grid): [R, len(taus)]."""
    grid = res.temperature.tau
    idx = np.searchsorted(grid, taus - 1e-9)
    if np.any(idx >= len(grid)) or np.any(np.abs(grid[np.minimum(idx, len(grid) - 1)] - taus) > 1e-6):
        raise ValueError(f"{res.path}: the tau grid lacks some tau_w + lag points")
    return res.temperature.time_per_realisation[:, idx]


def fit_t_clock(res: Result, w_index: int, window: tuple[float, float]) -> Fit:
    """Decay rate per unit time of C-bar against t - t_w, same lag window (in tau) as fit_tau_clock."""
    lag = res.cbar.lag
    w = res.cbar.waiting_time[w_index]
    m = lag_window(lag, window) & (res.cbar.count[w_index] > 0)
    t = time_at(res, np.round(w + lag[m], 10))       # [R, M]
    tw = time_at(res, np.array([w]))                  # [R, 1]
    dt = t - tw
    stacked = np.concatenate([res.cbar.per_realisation[:, w_index, :][:, m], dt], axis=1)
    M = int(m.sum())
    rate, err = jackknife(lambda mean: _slope(mean[M:], mean[:M]), stacked)
    return Fit(rate, err, window)


def fit_theory(lag: np.ndarray, x: np.ndarray, cbar: np.ndarray, window: tuple[float, float]) -> float:
    m = lag_window(lag, window)
    return _slope(x[m], cbar[m])


def plateau(series: Series, tau_from: float, column: int | None = None) -> tuple[float, float]:
    """Time average over tau >= tau_from of each realisation, then mean and standard error."""
    m = series.tau >= tau_from
    v = series.per_realisation[:, m] if column is None else series.per_realisation[:, m, column]
    per = np.nanmean(v, axis=1)
    R = len(per)
    return float(per.mean()), (float(per.std(ddof=1) / math.sqrt(R)) if R > 1 else math.nan)


# --- EDMD against DSMC ------------------------------------------------------------------------

# Largest relative standard error of either C-bar at a lag where EDMD and DSMC are compared: the
# ratio's error below is first order in the relative errors, which holds only while they are small
# (further out, a curve near its noise floor makes the ratio's distribution skewed and its
# first-order error too small).
MAX_RELATIVE_ERROR = 0.1


def ratio_with_error(a, ea, b, eb):
    """a / b and its standard error from the independent standard errors of a and b (first order;
    conservative for positively correlated a and b). Scalars or numpy arrays."""
    q = a / b
    return q, np.abs(q) * np.hypot(ea / a, eb / b)


def welch_dof(a, ea, ra: int, b, eb, rb: int):
    """Welch-Satterthwaite degrees of freedom of the relative error of a / b, when ea and eb are
    standard errors of means over ra and rb independent realisations (Welch, Biometrika 34, 28
    (1947)): with few realisations the ratio's z is Student-t distributed, not normal."""
    ua, ub = (ea / a) ** 2, (eb / b) ** 2
    return (ua + ub) ** 2 / (ua ** 2 / (ra - 1) + ub ** 2 / (rb - 1))


def two_sided_p(z, dof):
    """Two-sided p-value of a Student-t statistic z with dof degrees of freedom."""
    from scipy.stats import t as student_t
    return 2.0 * student_t.sf(np.abs(z), dof)


def edmd_dsmc_curve(edmd: Result, dsmc: Result, waiting_time: float) -> dict | None:
    """EDMD's C-bar over DSMC's, minus 1, at every lag the two share and both resolve to within
    MAX_RELATIVE_ERROR, for one waiting time (None if DSMC lacks it). The two ensembles are
    independent (different solvers, different random numbers), so their standard errors combine in
    quadrature; `dof` and `p` weigh each point's z with Student's t (welch_dof)."""
    i = np.flatnonzero(np.isclose(edmd.cbar.waiting_time, waiting_time))
    j = np.flatnonzero(np.isclose(dsmc.cbar.waiting_time, waiting_time))
    if len(i) == 0 or len(j) == 0:
        return None
    i, j = int(i[0]), int(j[0])
    a = [int(k) for k, lag in enumerate(edmd.cbar.lag) if np.isclose(dsmc.cbar.lag, lag).any()]
    b = [int(np.flatnonzero(np.isclose(dsmc.cbar.lag, edmd.cbar.lag[k]))[0]) for k in a]
    ce, ee, ne = edmd.cbar.value[i][a], edmd.cbar.error[i][a], edmd.cbar.count[i][a]
    cd, ed, nd = dsmc.cbar.value[j][b], dsmc.cbar.error[j][b], dsmc.cbar.count[j][b]
    keep = ((ne > 1) & (nd > 1) & (ce > 0) & (cd > 0) & (ee > 0) & (ed > 0)
            & (ee <= MAX_RELATIVE_ERROR * ce) & (ed <= MAX_RELATIVE_ERROR * cd))
    ce, ee, ne, cd, ed, nd = ce[keep], ee[keep], ne[keep], cd[keep], ed[keep], nd[keep]
    q, err = ratio_with_error(ce, ee, cd, ed)
    z = (q - 1) / err
    dof = welch_dof(ce, ee, ne, cd, ed, nd)
    return {"lag": edmd.cbar.lag[a][keep], "edmd": ce, "edmd_err": ee, "dsmc": cd, "dsmc_err": ed,
            "ratio_minus_1": q - 1, "err": err, "z": z, "dof": dof, "p": two_sided_p(z, dof)}


def edmd_over_dsmc(edmd: Result, dsmc: Result, lags: list[float]) -> list[dict]:
    """edmd_dsmc_curve() at the given lags (those it keeps), for every waiting time of EDMD's that
    DSMC shares: [{tau_w, points: [{lag, edmd, edmd_err, dsmc, dsmc_err, ratio_minus_1, err, z, dof,
    p}]}]."""
    rows = []
    for w in edmd.cbar.waiting_time:
        c = edmd_dsmc_curve(edmd, dsmc, float(w))
        if c is None:
            continue
        points = [{key: float(c[key][k]) for key in c} for k in range(len(c["lag"]))
                  if any(np.isclose(c["lag"][k], lag) for lag in lags)]
        rows.append({"tau_w": float(w), "points": points})
    return rows


# --- the velocity field ---------------------------------------------------------------------------

def plateau_per_realisation(series: Series, tau_from: float, column: int) -> np.ndarray:
    """Each realisation's time average over tau >= tau_from of its [shells or bins] profile: [R, K]."""
    m = series.tau >= tau_from - 1e-9
    return np.nanmean(series.per_realisation[:, m][..., column], axis=1)


def plateau_profile(series: Series, tau_from: float, column: int) -> tuple[np.ndarray, np.ndarray, int]:
    """Time average over tau >= tau_from of each realisation's [shells or bins] profile in `column`,
    then the mean over realisations, its standard error and the number of realisations. Successive
    samples of one realisation are correlated; the spread of the per-realisation averages is not."""
    per = plateau_per_realisation(series, tau_from, column)
    R = per.shape[0]
    err = per.std(axis=0, ddof=1) / math.sqrt(R) if R > 1 else np.full(per.shape[1], math.nan)
    return per.mean(axis=0), err, R


def one_sided_p(z, dof):
    """One-sided p-value of a Student-t statistic z (the chance of z or more when the mean is 0)."""
    from scipy.stats import t as student_t
    return float(student_t.sf(z, dof))


def transverse_length(k: np.ndarray, per_realisation: np.ndarray, shells: int = 3) -> tuple[float, float]:
    """The transverse correlation length measured from the smallest shells: fluctuating hydrodynamics
    gives m S_perp/T - 1 = 1/(k xi)^2 there (docs/theory.md section 11), so each realisation's plateau
    profile y[K] is fitted by y = a / k^2 through the origin (least squares over the `shells`
    smallest shells) and xi = a^(-1/2) of the mean a, with the error of a from the spread over
    realisations carried through (xi err = xi a_err / (2 a)). NaN when a is not positive (no
    excess: no length) or there is one realisation."""
    x = 1.0 / np.asarray(k[:shells], dtype=float) ** 2
    a = per_realisation[:, :shells] @ x / (x @ x)
    R = len(a)
    mean = float(np.mean(a))
    if R < 2 or not mean > 0:
        return math.nan, math.nan
    xi = mean ** -0.5
    return float(xi), float(xi * (np.std(a, ddof=1) / math.sqrt(R)) / (2 * mean))


def field_numbers(res: Result, tau_from: float) -> dict | None:
    """m S_perp/T and m S_par/T at the smallest shell k_min: on the plateau (tau >= tau_from; mean of
    per-realisation time averages), at each waiting time (the samples at tau = tau_w), and the growth
    from the first to the last waiting time (paired by realisation, so the realisations' common
    start cancels). Errors are standard errors over realisations; z and p use Student's t with R - 1
    degrees of freedom. None when the run has no velocity field."""
    f = res.field
    if f is None:
        return None
    s = f.structure
    perp, perp_err, R = plateau_profile(s, tau_from, S_PERP_T)
    par, par_err, _ = plateau_profile(s, tau_from, S_PAR_T)
    x = perp[0] - 1
    out = {"k": [float(v) for v in f.k], "k_min": float(f.k[0]), "realisations": R, "tau_from": float(tau_from),
           "S_perp_T": [float(v) for v in perp], "S_perp_T_err": [float(v) for v in perp_err],
           "S_par_T": [float(v) for v in par], "S_par_T_err": [float(v) for v in par_err],
           "excess": float(x), "excess_err": float(perp_err[0]),
           "excess_z": float(x / perp_err[0]) if perp_err[0] > 0 else math.nan}
    excess = plateau_per_realisation(s, tau_from, S_PERP_T) - 1
    out["xi_perp_measured"], out["xi_perp_measured_err"] = transverse_length(f.k, excess)
    out["excess_p"] = one_sided_p(out["excess_z"], R - 1) if R > 1 and math.isfinite(out["excess_z"]) else math.nan
    rows = []
    for w in res.cbar.waiting_time:
        i = np.flatnonzero(np.isclose(s.tau, w))
        if len(i):
            v = s.per_realisation[:, int(i[0]), 0, S_PERP_T]
            rows.append({"tau_w": float(w), "S_perp_T": float(np.mean(v)),
                         "err": float(np.std(v, ddof=1) / math.sqrt(R)) if R > 1 else math.nan, "values": v})
    growth = None
    if len(rows) >= 2 and R > 1:
        d = rows[-1]["values"] - rows[0]["values"]
        e = float(np.std(d, ddof=1) / math.sqrt(R))
        z = float(np.mean(d) / e) if e > 0 else math.nan
        growth = {"from": rows[0]["tau_w"], "to": rows[-1]["tau_w"], "value": float(np.mean(d)), "err": e, "z": z,
                  "p": one_sided_p(z, R - 1) if math.isfinite(z) else math.nan}
    for row in rows:
        del row["values"]
    out["by_tau_w"] = rows
    out["growth"] = growth
    return out
