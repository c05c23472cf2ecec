"""Unit checks of the velocity-field numbers (paper/scripts/analysis.py, field_numbers) and of the
report's verdict on "velocity field correlations develop" (paper/scripts/report.py, field_verdict),
on synthetic numbers worked by hand: one case the rules must call "yes", one they must not.

Usage: check_field.py PAPER_SCRIPTS_DIR
"""

import math
import sys
from types import SimpleNamespace

import numpy as np

sys.path.insert(0, sys.argv[1])
import analysis  # noqa: E402
import report  # noqa: E402

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


# --- field_numbers: plateau means over realisations' time averages, paired growth -----------------
# 4 realisations, samples at tau = 0, 10, 20, 30 (waiting times 0 and 10), 2 shells; column 4 is
# m S_perp/T. Realisation k has m S_perp/T(k_min) = 0.9 + 0.05 k at tau = 0, 1 + 0.1 (k + 1) at tau = 10 and
# 1.2 + 0.1 k, 1.4 + 0.1 k on the plateau (tau >= 20): time averages 1.3 + 0.1 k.
R, taus = 4, np.array([0.0, 10.0, 20.0, 30.0])
per = np.ones((R, len(taus), 2, 5))
for k in range(R):
    per[k, 0, 0, 4] = 0.9 + 0.05 * k
    per[k, 1, 0, 4] = 1 + 0.1 * (k + 1)
    per[k, 2, 0, 4] = 1.2 + 0.1 * k
    per[k, 3, 0, 4] = 1.4 + 0.1 * k
structure = analysis.Series(tau=taus, time=taus, value=per.mean(axis=0), error=per.std(axis=0), per_realisation=per,
                            time_per_realisation=np.tile(taus, (R, 1)))
res = SimpleNamespace(field=analysis.Field(k=np.array([0.1, 0.2]), structure=structure, r=None, correlation=None,
                                           transverse=None),
                      cbar=SimpleNamespace(waiting_time=np.array([0.0, 10.0])))
f = analysis.field_numbers(res, 20.0)
averages = 1.3 + 0.1 * np.arange(R)
se = averages.std(ddof=1) / math.sqrt(R)
check(math.isclose(f["S_perp_T"][0], averages.mean()) and math.isclose(f["S_perp_T_err"][0], se),
      f"plateau mean and error: {f['S_perp_T'][0]}, {f['S_perp_T_err'][0]}")
check(math.isclose(f["excess"], averages.mean() - 1) and math.isclose(f["excess_z"], (averages.mean() - 1) / se),
      f"excess and its z: {f['excess']}, {f['excess_z']}")
check(math.isclose(f["S_perp_T"][1], 1.0) and f["S_perp_T_err"][1] == 0.0, "second shell: 1 with no spread")
check([x["tau_w"] for x in f["by_tau_w"]] == [0.0, 10.0] and math.isclose(f["by_tau_w"][1]["S_perp_T"], 1.25),
      f"values at the waiting times: {f['by_tau_w']}")
growth = 0.2 + 0.05 * np.arange(R)  # paired by realisation: tau_w = 10 minus tau_w = 0
g = f["growth"]
check(math.isclose(g["value"], growth.mean()) and math.isclose(g["err"], growth.std(ddof=1) / math.sqrt(R)),
      f"paired growth: {g}")
check(math.isclose(g["p"], analysis.one_sided_p(g["z"], R - 1)), "growth p is Student's t with R - 1 dof")
# The measured transverse length: realisation k's plateau excess on shells k = 0.1, 0.2 is 0.3 + 0.1 k
# and 0: the fit y = a/k^2 through the origin gives a_k = (0.3 + 0.1 k) x0/(x0^2 + x1^2), x = 1/k^2.
x = 1 / np.array([0.1, 0.2]) ** 2
a = (0.3 + 0.1 * np.arange(R)) * x[0] / (x @ x)
xi = a.mean() ** -0.5
check(math.isclose(f["xi_perp_measured"], xi) and
      math.isclose(f["xi_perp_measured_err"], xi * a.std(ddof=1) / math.sqrt(R) / (2 * a.mean())),
      f"measured transverse length: {f['xi_perp_measured']} +- {f['xi_perp_measured_err']}, expected {xi}")
# An exact 1/(k xi)^2 profile gives xi back; no excess gives no length.
exact = np.tile(1 / (np.array([0.05, 0.07, 0.09, 0.2]) * 12.0) ** 2, (3, 1)) * np.array([[0.9], [1.0], [1.1]])
check(math.isclose(analysis.transverse_length(np.array([0.05, 0.07, 0.09, 0.2]), exact)[0], 12.0),
      "transverse_length recovers xi from 1/(k xi)^2")
check(math.isnan(analysis.transverse_length(np.array([0.1, 0.2]), np.zeros((3, 2)))[0]), "no excess, no length")
# Student's t with 3 dof: the one-sided 0.05 point is 2.3534.
check(math.isclose(analysis.one_sided_p(2.3534, 3), 0.05, rel_tol=1e-3), "one_sided_p, 3 dof")


# --- field_verdict ---------------------------------------------------------------------------------
def field(excess, err, realisations=10, growth=None, growth_err=None):
    z = excess / err
    out = {"excess": excess, "excess_err": err, "excess_z": z, "excess_p": analysis.one_sided_p(z, realisations - 1),
           "theory_S_perp_T": 1 + excess, "k_min": 0.0215, "realisations": realisations, "tau_from": 500.0,
           "growth": None}
    if growth is not None:
        gz = growth / growth_err
        out["growth"] = {"from": 0.0, "to": 200.0, "value": growth, "err": growth_err, "z": gz,
                         "p": analysis.one_sided_p(gz, realisations - 1)}
    return out


def comparison(excess, err, p):
    return [{"tau_w": 0.0, "points": []},
            {"tau_w": 200.0, "points": [{"lag": 1.0, "ratio_minus_1": 0.0, "err": 1.0, "p": 1.0},
                                        {"lag": report.FIELD_CBAR_LAG, "ratio_minus_1": excess, "err": err, "p": p}]}]


# "yes": S_perp/T exceeds 1 by 10 and 5 standard errors and grows from tau_w = 0 by 6 and 5; the C-bar
# excess is resolved at both r (p = 1e-6) and proportional to the field's (1.2% = 0.024 x 0.5,
# 0.6% = 0.024 x 0.25), so the fit through the origin is exact (chi^2 = 0).
yes = {"field": {0.8: field(0.5, 0.05, growth=0.48, growth_err=0.08),
                 0.9: field(0.25, 0.05, growth=0.25, growth_err=0.05)},
       "edmd_vs_dsmc": {0.8: comparison(0.012, 0.001, 1e-6), 0.9: comparison(0.006, 0.001, 1e-6)}}
v = report.field_verdict(yes)
check(v is not None and v["tau"].startswith("<b>yes</b>"), f"yes case: {v and v['tau'][:60]}")
check(v is not None and all(v["excess_above_1"].values()) and all(v["grows_with_tau_w"].values()),
      f"yes case, flags: {v and (v['excess_above_1'], v['grows_with_tau_w'])}")
check(v is not None and v["follows_cbar_excess"] == "yes", f"yes case, relation: {v and v['follows_cbar_excess']}")

# "no": S_perp/T within its errors of 1 (0.2 and 0.4 standard errors) and no growth. The C-bar
# excess is resolved, but with the field's excess unresolved no slope is pinned down: the relation
# is "not resolved" (slope 0.24 +- 0.54), not "yes".
no = {"field": {0.8: field(0.01, 0.05, growth=0.0, growth_err=0.05), 0.9: field(0.02, 0.05)},
      "edmd_vs_dsmc": {0.8: comparison(-0.012, 0.001, 1e-6), 0.9: comparison(0.012, 0.001, 1e-6)}}
v = report.field_verdict(no)
check(v is not None and v["tau"].startswith("<b>not found</b>"), f"no case: {v and v['tau'][:60]}")
check(v is not None and not any(v["excess_above_1"].values()) and not any(v["grows_with_tau_w"].values()),
      f"no case, flags: {v and (v['excess_above_1'], v['grows_with_tau_w'])}")
check(v is not None and v["follows_cbar_excess"] == "not resolved", f"no case, relation: {v and v['follows_cbar_excess']}")

# The field's excess resolved (as in the "yes" case), the C-bar excess resolved but of opposite signs
# at the two r (-1.2%, +1.2%): no slope through the origin fits (chi^2 p << P_CONSTANT): "no".
against = {"field": yes["field"], "edmd_vs_dsmc": {0.8: comparison(-0.012, 0.001, 1e-6),
                                                   0.9: comparison(0.012, 0.001, 1e-6)}}
v = report.field_verdict(against)
check(v is not None and v["tau"].startswith("<b>yes</b>") and v["follows_cbar_excess"] == "no",
      f"opposite-sign case, relation: {v and v['follows_cbar_excess']}")

# Without any resolved C-bar excess the relation is "not resolved", never "yes" or "no".
unresolved = {"field": yes["field"], "edmd_vs_dsmc": {0.8: comparison(0.012, 0.01, 0.2), 0.9: comparison(0.006, 0.01, 0.5)}}
v = report.field_verdict(unresolved)
check(v is not None and v["follows_cbar_excess"].startswith("not resolved"),
      f"unresolved case: {v and v['follows_cbar_excess']}")
# No velocity field, no row.
check(report.field_verdict({"field": {}, "edmd_vs_dsmc": {}}) is None, "a run without the field has no row")

if failures:
    print("FAIL:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("velocity-field checks OK")
