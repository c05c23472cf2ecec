"""haff.validate: the validation suite (docs/validation.md) from Python."""
from __future__ import annotations

import json as _json
import os as _os
from typing import Any, Callable, Dict, Iterable, Mapping, Optional, Union

from . import _haff
from ._share import share_path as _share_path

__all__ = ["validate", "Checks"]


class Checks(list):
    """The checks of a validation run, each a dict as in summary.json's details: name, scenario,
    observable, estimator, prediction, measured, stderr, predicted, tolerance, z, status ("pass",
    "fail", "deviation", "skipped"), distribution, dof, k, false_alarm, model terms, note.
    Also: ``counts`` (per status), ``failed`` (any check failed), ``synthetic``, ``tier``."""

    def __init__(self, summary: Dict[str, Any]) -> None:
        super().__init__(summary["checks"])
        self.counts = summary["counts"]
        self.failed = summary["failed"]
        self.synthetic = summary["synthetic"]
        self.tier = summary["tier"]
        self.simulator = summary["simulator"]

    def by_name(self) -> Dict[str, Dict[str, Any]]:
        """{check name: check}."""
        return {c["name"]: c for c in self}


def validate(tier: str = "quick", *, only: Union[str, Iterable[str]] = (), simulator: str = "haff",
             threads: int = 0, sets: Union[str, Iterable[str]] = (), report: Optional[Union[str, _os.PathLike]] = None,
             plots: bool = False, scenarios: Optional[Union[str, _os.PathLike]] = None,
             log: Optional[Callable[[str], Any]] = None,
             synthetic_bias: Optional[Mapping[str, float]] = None) -> "Checks":
    """Runs the validation scenarios of `tier` ("quick", "standard" or "full") as
    ``haff validate --tier TIER`` does and returns their checks (haff.Checks, a list of dicts).

    only: scenario or variant names to run (default all); simulator: "haff" (this build's
    solvers) or "synthetic" (data drawn around the theory: a self-test of the harness);
    threads: ensemble threads (0: each scenario's); sets: "key=value" overrides for every
    scenario; report: a directory to write the report to (report.html, summary.json, ...), with
    figures when plots=True; log: a callable receiving the progress lines (print for the command
    line's); synthetic_bias: with simulator="synthetic", systematic errors to inject, e.g.
    {"vacf_rate": 0.3} (cooling_rate, vacf_rate, collision_rate, pressure, a2, temperature), to
    see the harness fail. The quick tier takes minutes; Ctrl-C takes effect once the suite has finished.
    """
    if isinstance(only, str):
        only = [only]
    if isinstance(sets, str):
        sets = [sets]
    args = dict(tier=tier, only=list(only), simulator=simulator, threads=int(threads), sets=list(sets),
                report="" if report is None else _os.fspath(report), plots=bool(plots), log=log,
                synthetic_bias=dict(synthetic_bias or {}))
    args["scenarios"] = _share_path("scenarios") if scenarios is None else _os.fspath(scenarios)
    args["plot_script"] = _share_path("scripts", "plot_report.py")
    return Checks(_json.loads(_haff.validate(**args)))
