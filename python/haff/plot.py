"""haff.plot: a run against its theory in one call (matplotlib).

``haff.plot.temperature(results)`` draws T/T0 along the collision clock tau for one or several
results, each with its standard-error band, and the theory of the same run (the configuration's
gas, N, thermostat, r and T0: haff.theory.*(config=...)): Haff's law with its Sonine correction
for free cooling, the temperature ODE and its steady temperature for a heated gas.
``haff.plot.velocity_autocorrelation(result)`` draws the normalised velocity autocorrelation
C(tau_w, tau_w + lag)/C(tau_w, tau_w) for every waiting time against the theory's. Both return
the matplotlib Axes (``ax.figure.savefig(...)``); the curves keep their data, so that what is
drawn can be checked (ax.lines, ax.collections).

The three-r free-cooling study against Haff's law (docs/python.md):

    import haff
    cfg = haff.example("free_cooling_quick")
    results = [haff.run(cfg.copy().set("production.r", r), threads=2) for r in (0.8, 0.9, 0.95)]
    haff.plot.temperature(results).figure.savefig("haff_law.png")
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Iterable, Optional, Sequence, Union

import numpy as _np

from . import theory as _theory

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.axes import Axes

    from .result import Result

__all__ = ["temperature", "velocity_autocorrelation", "temperature_theory"]


def _axes(ax):
    if ax is not None:
        return ax
    import matplotlib.pyplot as plt
    return plt.subplots(figsize=(5.6, 4.0))[1]


def _as_list(results) -> list:
    from .result import Result
    return [results] if isinstance(results, Result) else list(results)


def temperature_theory(result: "Result", tau: Sequence[float]) -> dict:
    """The theory the run's temperature is drawn against, at the collision times `tau`:
    {"T": ..., "label": ..., "Ts": steady temperature or None}. Free cooling (no thermostat):
    Haff's law with the Sonine correction of the cooling state (haff.theory.haff); heated: the
    temperature ODE (haff.theory.ode) and its steady temperature (haff.theory.steady). Both with
    the run's configuration (config=result.config)."""
    cfg = result.config
    run = _theory.run_parameters(cfg)
    tau = _np.asarray(tau, dtype=float)
    if run["gas"]["A"] > 0.0:
        T = _theory.ode(config=cfg, tau=tau)["T"]
        Ts = float(_theory.steady(config=cfg)["Ts"])
        return {"T": T, "label": "temperature ODE", "Ts": Ts}
    return {"T": _theory.haff(config=cfg, tau=tau)["T"], "label": "Haff's law (with a2)", "Ts": None}


def temperature(results: Union["Result", Iterable["Result"]], *, ax: Optional["Axes"] = None,
                labels: Optional[Sequence[str]] = None, log: bool = True) -> "Axes":
    """T(tau)/T0 of each result with its error band (mean +- standard error over realisations),
    and dashed, the theory of the same run (temperature_theory); dotted, a heated run's steady
    temperature. labels: one per result (default "r = ..."); log: logarithmic T axis."""
    ax = _axes(ax)
    for k, result in enumerate(_as_list(results)):
        T = result.observables["temperature"]
        cfg = result.config
        T0 = float(cfg["initial.T0"])
        label = labels[k] if labels is not None else f"r = {cfg['production.r']:g}"
        colour = f"C{k % 10}"
        ax.plot(T.tau, T.value / T0, color=colour, label=label)
        ax.fill_between(T.tau, (T.value - T.error) / T0, (T.value + T.error) / T0, color=colour, alpha=0.25, lw=0)
        prediction = temperature_theory(result, T.tau)
        ax.plot(T.tau, prediction["T"] / T0, "--", color=colour, lw=1.0,
                label=f"{prediction['label']}" if k == 0 else None)
        if prediction["Ts"] is not None:
            ax.axhline(prediction["Ts"] / T0, color=colour, ls=":", lw=0.9)
    if log:
        ax.set_yscale("log")
    ax.set_xlabel(r"$\tau$ (collisions per particle)")
    ax.set_ylabel(r"$T(\tau)/T_0$")
    ax.legend(fontsize=8)
    return ax


def velocity_autocorrelation(result: "Result", *, ax: Optional["Axes"] = None, model: str = "hard-sphere") -> "Axes":
    """Cbar(tau_w, tau_w + lag) = C/C(tau_w, tau_w) for every waiting time of the run, with its
    error band, against the theory of the same run (haff.theory.vacf(config=...), the decay
    of `model`); the lag axis is in collisions per particle (sampling.clock = "tau")."""
    ax = _axes(ax)
    C = result.dynamics["velocity_autocorrelation_normalised"]
    if C.attributes.get("clock", b"tau") not in (b"tau", "tau"):
        raise ValueError("velocity_autocorrelation draws the tau clock (sampling.clock = \"tau\")")
    waits, lags = C.waiting_time, C.lag_time
    taus = sorted({float(w + l) for w in waits for l in lags})
    curves = _theory.vacf(config=result.config, tau_w=waits, tau=taus, model=model)["curves"]
    for k, (w, curve) in enumerate(zip(waits, curves)):
        colour = f"C{k % 10}"
        ok = C.count[k] > 0
        ax.plot(lags[ok], C.value[k][ok], color=colour, label=fr"$\tau_w$ = {w:g}")
        ax.fill_between(lags[ok], (C.value[k] - C.error[k])[ok], (C.value[k] + C.error[k])[ok], color=colour,
                        alpha=0.25, lw=0)
        ax.plot(_np.asarray(curve["lag"]), _np.asarray(curve["C_normalised"]), "--", color=colour, lw=1.0)
    ax.set_yscale("log")
    ax.set_xlabel(r"lag $\tau - \tau_w$ (collisions per particle)")
    ax.set_ylabel(r"$\bar C(\tau_w, \tau)$")
    ax.legend(fontsize=8, title="dashed: theory")
    return ax
