"""Unit checks of the EDMD-DSMC comparison in paper/scripts/analysis.py, on numbers worked by hand.

Usage: check_analysis.py PAPER_SCRIPTS_DIR
"""

import math
import sys
from pathlib import Path
from types import SimpleNamespace

import numpy as np

sys.path.insert(0, sys.argv[1])
import analysis  # noqa: E402

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


# ratio_with_error: 2 +- 0.02 over 1 +- 0.01 is 2 with relative error sqrt(2) %.
q, e = analysis.ratio_with_error(2.0, 0.02, 1.0, 0.01)
check(math.isclose(q, 2.0) and math.isclose(e, 2.0 * math.sqrt(2) * 0.01), f"ratio_with_error: {q}, {e}")

# welch_dof: equal relative errors from 6 and 6 realisations give 2 x 5 = 10; one error dominant
# gives that side's R - 1.
check(math.isclose(analysis.welch_dof(1.0, 0.01, 6, 1.0, 0.01, 6), 10.0), "welch_dof, equal errors")
check(math.isclose(analysis.welch_dof(1.0, 0.01, 6, 1.0, 1e-6, 100), 5.0, rel_tol=1e-6), "welch_dof, one dominant")

# two_sided_p: Student's t with 5 dof has its 97.5% quantile at 2.5706 (two-sided 0.05); the normal
# limit at 1.95996.
check(math.isclose(analysis.two_sided_p(2.5706, 5), 0.05, rel_tol=1e-3), "two_sided_p, 5 dof")
check(math.isclose(analysis.two_sided_p(1.95996, 1e6), 0.05, rel_tol=1e-3), "two_sided_p, normal limit")


def fake(waiting, lags, value, error, count):
    cb = SimpleNamespace(waiting_time=np.array(waiting), lag=np.array(lags), value=np.array(value),
                         error=np.array(error), count=np.array(count))
    return SimpleNamespace(cbar=cb)


# edmd_dsmc_curve keeps the common lags both resolve to 10 %, in EDMD's lag order, and drops the rest:
# lag 3 only EDMD has; at lag 2 DSMC's error is 20 %; at lag 4 EDMD's value is not positive.
edmd = fake([0.0, 5.0], [0.0, 1.0, 2.0, 3.0, 4.0],
            [[1.0, 0.5, 0.25, 0.12, -0.01]] * 2, [[0.0, 0.005, 0.005, 0.005, 0.005]] * 2, [[6] * 5] * 2)
dsmc = fake([0.0], [0.0, 1.0, 2.0, 4.0], [[1.0, 0.49, 0.25, 0.06]], [[0.0, 0.004, 0.05, 0.005]], [[6] * 4])
c = analysis.edmd_dsmc_curve(edmd, dsmc, 0.0)
check(c is not None and list(c["lag"]) == [1.0], f"edmd_dsmc_curve lags: {None if c is None else list(c['lag'])}")
if c is not None and len(c["lag"]) == 1:
    q, e = analysis.ratio_with_error(0.5, 0.005, 0.49, 0.004)
    check(math.isclose(c["ratio_minus_1"][0], q - 1) and math.isclose(c["err"][0], e), "edmd_dsmc_curve ratio")
    dof = analysis.welch_dof(0.5, 0.005, 6, 0.49, 0.004, 6)
    check(math.isclose(c["p"][0], analysis.two_sided_p((q - 1) / e, dof)), "edmd_dsmc_curve p")
check(analysis.edmd_dsmc_curve(edmd, dsmc, 5.0) is None, "a waiting time DSMC lacks is not compared")
rows = analysis.edmd_over_dsmc(edmd, dsmc, [1.0, 2.0])
check(len(rows) == 1 and [p["lag"] for p in rows[0]["points"]] == [1.0], f"edmd_over_dsmc: {rows}")

if failures:
    print("FAIL:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("analysis checks OK")
