"""C-bar of an EDMD run over C-bar of a DSMC run, minus 1, pooled over waiting times.

Usage: /usr/bin/python3 paper/scripts/edmd_vs_dsmc.py EDMD.h5 DSMC.h5 [--lags 1,2,3,4] [--json]

Each realisation's C-bar is first averaged over the waiting times the two files share, so that the
standard error over realisations (independent within each solver, and the two solvers
independent of each other) includes the correlation between waiting times of one realisation. In
a stationary state (the elastic control, paper/controls/) the waiting times are equivalent and
pooling them is exact; in the heated transient it averages over states, which paper/README.md
says where it is used. z is weighed with Student's t at Welch's degrees of freedom
(analysis.welch_dof): with a few realisations per solver it is not normal. The per-waiting-time
comparison is the one `make figures` reports.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import numpy as np  # noqa: E402

import analysis  # noqa: E402


def pooled(res: analysis.Result, waiting: np.ndarray, lag: float) -> tuple[float, float, int]:
    """Mean over realisations of C-bar at `lag` averaged over `waiting`, its standard error, R."""
    cb = res.cbar
    w = [int(np.flatnonzero(np.isclose(cb.waiting_time, x))[0]) for x in waiting]
    hits = np.flatnonzero(np.isclose(cb.lag, lag))
    if len(hits) == 0:
        raise SystemExit(f"edmd_vs_dsmc: lag {lag:g} is not on the lag grid of {res.path}")
    x = cb.per_realisation[:, w, int(hits[0])].mean(axis=1)
    if len(x) < 2:
        raise SystemExit(f"edmd_vs_dsmc: {res.path} has {len(x)} realisation; a standard error needs two")
    return float(x.mean()), float(x.std(ddof=1) / math.sqrt(len(x))), len(x)


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("edmd", type=Path)
    p.add_argument("dsmc", type=Path)
    p.add_argument("--lags", default="1,2,3,4", help="comma-separated lags (collisions per particle)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    args = p.parse_args()
    edmd, dsmc = analysis.load(args.edmd), analysis.load(args.dsmc)
    waiting = np.array([w for w in edmd.cbar.waiting_time if np.isclose(dsmc.cbar.waiting_time, w).any()])
    if len(waiting) == 0:
        raise SystemExit("edmd_vs_dsmc: the two files share no waiting time")
    rows = []
    for lag in (float(x) for x in args.lags.split(",") if x.strip()):
        ce, ee, re = pooled(edmd, waiting, lag)
        cd, ed, rd = pooled(dsmc, waiting, lag)
        q, err = analysis.ratio_with_error(ce, ee, cd, ed)
        z = (q - 1) / err
        dof = analysis.welch_dof(ce, ee, re, cd, ed, rd)
        rows.append({"lag": lag, "edmd": ce, "edmd_err": ee, "dsmc": cd, "dsmc_err": ed,
                     "ratio_minus_1": float(q - 1), "err": float(err), "z": float(z), "dof": float(dof),
                     "p": float(analysis.two_sided_p(z, dof)), "realisations": [re, rd]})
    if args.json:
        print(json.dumps({"waiting_times": waiting.tolist(), "rows": rows}))
        return 0
    re, rd = rows[0]["realisations"]
    print(f"waiting times pooled: {', '.join(f'{w:g}' for w in waiting)}; realisations EDMD {re}, DSMC {rd}")
    print("lag   C-bar EDMD            C-bar DSMC            EDMD/DSMC - 1       z      dof   p (Student t)")
    for r in rows:
        print(f"{r['lag']:<5g} {r['edmd']:.5f} ± {r['edmd_err']:.5f}   {r['dsmc']:.5f} ± {r['dsmc_err']:.5f}   "
              f"{100 * r['ratio_minus_1']:+.2f}% ± {100 * r['err']:.2f}%   {r['z']:+.1f}   {r['dof']:4.1f}  "
              f"{r['p']:.2g}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
