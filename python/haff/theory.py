"""haff.theory: the kinetic-theory predictions of ``haff theory <subcommand>`` (steady, a2, ode,
haff, vacf, stability, table, structure, rough, viscoelastic, mixture, shear).

Each function returns the mapping that ``haff theory <name> --json`` prints, with the same keys
and the same numbers: both come from one C++ function per command (theory/queries/). Lists of
numbers come back as numpy arrays.

Scalar parameters (r, n, A, N, T0, ...) also accept numpy arrays (or lists): the prediction is
then computed for every element of their broadcast shape, and every number in the mapping
becomes an array of that shape (followed by its own shape, e.g. [len(r), len(tau)] for ode's T).
For example ``haff.theory.steady(r=np.linspace(0.7, 0.95, 6))["Ts"]`` gives Ts for six r.

The gas and thermostat parameters, with the command line's defaults (the seed paper's):
d = 3, n = 0.02, sigma = 1, mass = 1, A = 0.001, N = 500000, noise_variance = 1/12 (uniform
kick), sonine = "linear" ("none", "linear" or "nonlinear"). A bad value raises ValueError
naming the parameter as the command line does (e.g. "--model").

``config=`` (a haff.Config, a dict of TOML tables or a path to a run configuration), as
``haff theory ... --config FILE``, takes every parameter the run fixes and the call does not
give from the run: d, n, sigma, mass, N, A (0 without a thermostat: free cooling), the kick
variance, r and T0 (and beta, q of rough spheres, b of viscoelastic ones), so that a comparison
with a run never silently uses the defaults above::

    cfg = haff.Config.from_toml("data/configs/free_cooling_quick.toml")
    haff.theory.ode(config=cfg, tau=np.linspace(0, 50, 51))["T"]   # free cooling, N = 2000, r = 0.9

A new prediction follows the same pattern: a C++ function in theory/queries/, a binding in
python/bindings/theory.cpp taking the gas dict, and here a function whose gas keyword
arguments default to None, resolved by ``_inputs(config, gas, keys)``.
"""
from __future__ import annotations

import json as _json
import math as _math
import os as _os
from typing import Any, Dict, Optional, Sequence, Union

import numpy as _np

from . import _haff

__all__ = ["steady", "a2", "ode", "haff", "vacf", "stability", "table", "structure", "rough", "viscoelastic",
           "mixture", "shear", "defaults", "run_parameters"]

Number = Union[float, Sequence[float], _np.ndarray]

_GAS = ("d", "n", "sigma", "mass", "A", "N", "noise_variance", "sonine")
_NO_HEATING = ("d", "n", "sigma", "mass", "sonine")
_GAS_ONLY = ("d", "n", "sigma", "mass")
_INTEGERS = ("d", "N")


def defaults():
    """The default gas and thermostat parameters (the command line's)."""
    return _json.loads(_haff.theory_defaults())


def _grid(start, stop, step):
    """The points of the command line's start:stop:step, computed the same way."""
    count = int(_np.floor((stop - start) / step + 1e-9))
    points = [start + i * step for i in range(count + 1)]
    if abs((stop - start) / step - count) < 1e-9:
        points[-1] = stop
    return points


def _numbers(x):
    """JSON lists of numbers (null for a non-finite value) as float arrays, recursively."""
    if isinstance(x, dict):
        return {k: _numbers(v) for k, v in x.items()}
    if isinstance(x, list):
        if all(v is None or (isinstance(v, (int, float)) and not isinstance(v, bool)) for v in x):
            return _np.array([_np.nan if v is None else v for v in x], dtype=float)
        return [_numbers(v) for v in x]
    return x


def _stack(values, shape):
    """The results for every point of `shape` (flattened, C order) as one mapping of arrays."""
    first = values[0]
    if isinstance(first, dict):
        return {k: _stack([v[k] for v in values], shape) for k in first}
    if isinstance(first, list):
        return [_stack([v[i] for v in values], shape) for i in range(len(first))]
    if isinstance(first, str):
        if all(v == first for v in values):
            return first
        return _np.array(values, dtype=object).reshape(shape)
    if first is None or isinstance(first, (bool, int, float)):
        if isinstance(first, bool):
            return _np.array(values, dtype=bool).reshape(shape)
        return _np.array([_np.nan if v is None else v for v in values], dtype=float).reshape(shape)
    arrays = [_np.asarray(v) for v in values]
    return _np.stack(arrays).reshape(tuple(shape) + arrays[0].shape)


def _evaluate(call, scalars):
    """call(**scalars) for scalar inputs; over the broadcast shape when some are arrays."""
    given = {k: v for k, v in scalars.items() if v is not None}
    arrays = {k: _np.asarray(v) for k, v in given.items() if not isinstance(v, str) and _np.ndim(v) > 0}
    for k, a in arrays.items():
        if a.size == 0:
            raise ValueError(f"{k} is empty: give a number or at least one value")
    for k in _INTEGERS:
        if k in given and not isinstance(given[k], str):
            values = _np.ravel(_np.asarray(given[k], dtype=float))
            if not _np.all(values == _np.round(values)):
                raise ValueError(f"{k} must be an integer, got {given[k]!r}")
    if not arrays:
        return _numbers(_json.loads(call(**given)))
    shape = _np.broadcast_shapes(*(a.shape for a in arrays.values()))
    grids = {k: _np.broadcast_to(a, shape).ravel() for k, a in arrays.items()}
    values = []
    for i in range(int(_np.prod(shape))):
        point = dict(given)
        for k, g in grids.items():
            point[k] = int(g[i]) if k in _INTEGERS else float(g[i])
        values.append(_numbers(_json.loads(call(**point))))
    return _stack(values, shape)


def run_parameters(config) -> Dict[str, Any]:
    """What a run configuration (haff.Config, dict of tables or path) fixes for the theory, as
    ``haff theory ... --config`` reads it: {"gas": {d, n, sigma, mass, A, N, noise_variance},
    "r", "T0", "box", "rule", "beta", "q", "b"} (None where the rule has no such parameter)."""
    from .config import Config
    if isinstance(config, (str, _os.PathLike)):
        config = Config.from_toml(config)
    elif isinstance(config, dict):
        config = Config(config)
    elif not isinstance(config, Config):
        raise TypeError("config must be a haff.Config, a dict of TOML tables, or a path to a TOML file")
    return _json.loads(_haff.theory_run_parameters(config._c))


def _inputs(config, given: Dict[str, Any], keys: Sequence[str]) -> Dict[str, Any]:
    """`given` with each of `keys` that is None taken from the run of `config` (when given):
    gas keys from its gas, r, T0, beta, q and b from the run itself."""
    if config is None:
        return dict(given)
    run = run_parameters(config)
    out = dict(given)
    for k in keys:
        if out.get(k) is None:
            value = run["gas"].get(k, run.get(k))
            if value is not None:
                out[k] = value
    return out


def _required(value, name: str):
    if value is None:
        raise ValueError(f"{name} is required (or config=, a run configuration that sets it)")
    return value


def _call_with_gas(native, gas_keys):
    def call(**point):
        gas = {k: point.pop(k) for k in gas_keys if k in point}
        return native(gas, **point)
    return call


def steady(r: Optional[Number] = None, *, config=None, d=None, n=None, sigma=None, mass=None, A=None, N=None,
           noise_variance=None, sonine=None) -> Dict[str, Any]:
    """Heated steady state (``haff theory steady --json``): Ts (with a2), Ts_maxwellian, a2,
    heating_rate, eps_tau, relaxation_rate_tau and _t, omega_Ts, mean_free_time, mean_free_path,
    packing_fraction, chi, r and the inputs.

    >>> haff.theory.steady(d=3, n=0.02, r=0.8, A=0.001, N=500000)["Ts"]
    """
    p = _inputs(config, dict(d=d, n=n, sigma=sigma, mass=mass, A=A, N=N, noise_variance=noise_variance,
                             sonine=sonine, r=r), _GAS + ("r",))
    _required(p["r"], "r")
    return _evaluate(_call_with_gas(_haff.theory_steady, _GAS), p)


def a2(r: Optional[Number] = None, *, d: Optional[int] = None, config=None) -> Dict[str, Any]:
    """Sonine coefficient a2 (``haff theory a2 --json``): {"d", "rows"}, one row per r (default
    0.8, 0.85, 0.9, 0.95; with config the run's r) with hcs_linear, hcs_nonlinear,
    white_noise_linear, white_noise_nonlinear."""
    p = _inputs(config, dict(r=r, d=d), ("r", "d"))
    r = (0.8, 0.85, 0.9, 0.95) if p["r"] is None else p["r"]
    rs = [float(x) for x in _np.atleast_1d(_np.asarray(r, dtype=float)).ravel()]
    return _numbers(_json.loads(_haff.theory_a2(int(3 if p["d"] is None else p["d"]), rs)))


def _times(tau, t, default):
    if tau is not None and t is not None:
        raise ValueError("give tau or t, not both (as --tau and --t)")
    if t is not None:
        return [], [float(x) for x in _np.atleast_1d(t)]
    if tau is None:
        tau = default
    return [float(x) for x in _np.atleast_1d(tau)], []


def ode(r: Optional[Number] = None, *, T0: Optional[Number] = None, tau=None, t=None, a2_evolution="constant",
        a2_initial=0.0, config=None, d=None, n=None, sigma=None, mass=None, A=None, N=None, noise_variance=None,
        sonine=None) -> Dict[str, Any]:
    """The temperature ODE by CVODE (``haff theory ode --json``): T, t and a2 at the collision
    times `tau` (default 0, 100, ..., 1000), or tau, T and a2 at the real times `t`; also
    T_closed_form (constant a2), Ts (heated), heating_rate, eps_tau. a2_evolution: "constant"
    or "relaxing" (a2 follows its moment equation from a2_initial)."""
    taus, ts = _times(tau, t, _grid(0.0, 1000.0, 100.0))
    p = _inputs(config, dict(d=d, n=n, sigma=sigma, mass=mass, A=A, N=N, noise_variance=noise_variance,
                             sonine=sonine, r=r, T0=T0), _GAS + ("r", "T0"))
    _required(p["r"], "r")
    p["T0"] = 1.0 if p["T0"] is None else p["T0"]

    def call(**q):
        g = {k: q.pop(k) for k in _GAS if k in q}
        return _haff.theory_ode(g, q["r"], q["T0"], taus, ts, a2_evolution, q["a2_initial"])
    return _evaluate(call, dict(p, a2_initial=a2_initial))


def haff(r: Optional[Number] = None, *, T0: Optional[Number] = None, tau=None, t=None, config=None, d=None, n=None,
         sigma=None, mass=None, sonine=None) -> Dict[str, Any]:
    """Haff's law of free cooling in closed form (``haff theory haff --json``): T and t at `tau`
    (default 0, 100, ..., 1000) or T and tau at `t`, t0, eps_tau, a2."""
    taus, ts = _times(tau, t, _grid(0.0, 1000.0, 100.0))
    p = _inputs(config, dict(d=d, n=n, sigma=sigma, mass=mass, sonine=sonine, r=r, T0=T0),
                _NO_HEATING + ("r", "T0"))
    _required(p["r"], "r")
    p["T0"] = 1.0 if p["T0"] is None else p["T0"]

    def call(**q):
        g = {k: q.pop(k) for k in _NO_HEATING if k in q}
        return _haff.theory_haff(g, q["r"], q["T0"], taus, ts)
    return _evaluate(call, p)


def vacf(r: Optional[Number] = None, *, T0: Optional[Number] = None, model="hard-sphere", closure="standard",
         tau_w=(0.0,), tau=None, config=None, d=None, n=None, sigma=None, mass=None, A=None, N=None,
         noise_variance=None, sonine=None) -> Dict[str, Any]:
    """Velocity autocorrelation (``haff theory vacf --json``): the decay rate per collision gamma
    (and gamma_maxwellian, gamma_standard, gamma_initial_slope), a2, and one curve per waiting
    time in `tau_w` with tau_w, t_w, T_w and tau, lag, t, C, C_normalised at the collision times
    `tau` >= tau_w (default 0, 10, ..., 300). model: "hard-sphere" or "maxwell"; closure:
    "standard", "modified" or "none"."""
    tau_list = [float(x) for x in _np.atleast_1d(_grid(0.0, 300.0, 10.0) if tau is None else tau)]
    tau_w_list = [float(x) for x in _np.atleast_1d(tau_w)]
    p = _inputs(config, dict(d=d, n=n, sigma=sigma, mass=mass, A=A, N=N, noise_variance=noise_variance,
                             sonine=sonine, r=r, T0=T0), _GAS + ("r", "T0"))
    _required(p["r"], "r")
    p["T0"] = 1.0 if p["T0"] is None else p["T0"]

    def call(**q):
        g = {k: q.pop(k) for k in _GAS if k in q}
        return _haff.theory_vacf(g, q["r"], q["T0"], model, closure, tau_w_list, tau_list)
    return _evaluate(call, p)


def stability(r: Optional[Number] = None, *, L: Optional[Number] = None, config=None, d=None, n=None, sigma=None,
              mass=None, sonine=None) -> Dict[str, Any]:
    """Linear stability of the homogeneous cooling state (``haff theory stability --json``):
    critical wave numbers and lengths (k_c_shear, k_c_heat, L_c_shear, L_c_heat, ...), the dilute
    transport coefficients, and with a box edge L (with config: the run's longest edge) the box's
    fate ("box", "unstable")."""
    p = _inputs(config, dict(d=d, n=n, sigma=sigma, mass=mass, sonine=sonine, r=r), _NO_HEATING + ("r",))
    _required(p["r"], "r")
    if L is None and config is not None:
        L = max(run_parameters(config)["box"])
    p["L"] = L

    def call(**q):
        g = {k: q.pop(k) for k in _NO_HEATING if k in q}
        return _haff.theory_stability(g, q["r"], q.get("L"))
    return _evaluate(call, p)


def table(r: Optional[Number] = None, *, L: Optional[float] = None, config=None, d=None, n=None, sigma=None,
          mass=None, A=None, N=None, noise_variance=None, sonine=None) -> Dict[str, Any]:
    """The paper's numbers for several r (``haff theory table --json``): {"L", "rows",
    "inputs"}, one row per r (default 0.8, 0.85, 0.9, 0.95; with config the run's) with Ts,
    Ts_maxwellian, a2_white_noise, a2_hcs, gamma, gamma_hcs, gamma_maxwell_model, L_c_shear,
    L_c_heat, box_unstable, relaxation_rate_tau, omega_Ts, for the box edge L (default
    (N/n)^(1/d); with config the run's longest edge)."""
    p = _inputs(config, dict(d=d, n=n, sigma=sigma, mass=mass, A=A, N=N, noise_variance=noise_variance,
                             sonine=sonine, r=r), _GAS + ("r",))
    rs = p.pop("r")
    rs = [float(x) for x in _np.atleast_1d((0.8, 0.85, 0.9, 0.95) if rs is None else rs)]
    if L is None and config is not None:
        L = max(run_parameters(config)["box"])
    gas = {k: v for k, v in p.items() if v is not None}
    return _numbers(_json.loads(_haff.theory_table(gas, rs, None if L is None else float(L))))


def structure(r: Optional[Number] = None, *, n2_max: int = 9, extra: int = 16, k_max: float = 4.0 * _math.pi,
              tau=(0.0, 5.0, 10.0, 20.0, 40.0, 80.0), config=None, d=None, n=None, sigma=None, mass=None, A=None,
              N=None, noise_variance=None, sonine=None) -> Dict[str, Any]:
    """Structure factors of the heated gas from linear fluctuating hydrodynamics (``haff theory
    structure --json``): k, S, S_par, S_perp, S_equilibrium, the correlation lengths xi_perp and
    xi_par, the shear rates, the transport inputs (T, a2, zeta, omega, nu, ...), and for r < 1
    "cooling": S_perp(k_min, tau)/T of free cooling at the collision times `tau`. The wave
    numbers are the box's (edge (N/n)^(1/d)) with ``|n|^2 <= n2_max``, then ``extra`` log-spaced ones
    up to k_max."""
    p = _inputs(config, dict(d=d, n=n, sigma=sigma, mass=mass, A=A, N=N, noise_variance=noise_variance,
                             sonine=sonine, r=r), _GAS + ("r",))
    _required(p["r"], "r")
    taus = [float(x) for x in _np.atleast_1d(tau)]

    def call(**q):
        g = {k: q.pop(k) for k in _GAS if k in q}
        return _haff.theory_structure(g, q["r"], int(n2_max), int(extra), float(k_max), taus)
    return _evaluate(call, p)


def rough(r: Optional[Number] = None, beta: Optional[Number] = None, *, q: Optional[Number] = None,
          T0: Optional[Number] = None, T_rot0: Number = 0.0, tau=None, heated: bool = False, config=None, d=None,
          n=None, sigma=None, mass=None, A=None, N=None, noise_variance=None, sonine=None) -> Dict[str, Any]:
    """Rough spheres (``haff theory rough --json``), normal restitution r, tangential beta
    (-1 smooth, +1 perfectly rough), inertia I = q m sigma^2 / 4 (default q = 0.4): the cooling
    state's T_rot/T_tr and rates (cooling_rate, relaxation_rate, the Sonine level's a20, a02,
    a11), the white-noise state (T_rot_over_T_tr_heated, T_tr_heated, T_rot_heated), the
    autocorrelation rates, and the curves tau, t, T_tr, T_rot from (T0, T_rot0) at the collision
    times `tau` (default 0, 5, ..., 100), heated or freely cooling."""
    p = _inputs(config, dict(d=d, n=n, sigma=sigma, mass=mass, A=A, N=N, noise_variance=noise_variance,
                             sonine=sonine, r=r, beta=beta, q=q, T0=T0), _GAS + ("r", "beta", "q", "T0"))
    _required(p["r"], "r")
    _required(p["beta"], "beta")
    p["q"] = 0.4 if p["q"] is None else p["q"]
    p["T0"] = 1.0 if p["T0"] is None else p["T0"]
    taus = [float(x) for x in _np.atleast_1d(_grid(0.0, 100.0, 5.0) if tau is None else tau)]

    def call(**x):
        g = {k: x.pop(k) for k in _GAS if k in x}
        return _haff.theory_rough(g, x["r"], x["beta"], x["q"], x["T0"], x["T_rot0"], taus, bool(heated))
    return _evaluate(call, dict(p, T_rot0=T_rot0))


def viscoelastic(b: Optional[Number] = None, *, T0: Optional[Number] = None, a2_initial: Number = 0.0, t=None,
                 t_min: float = 0.1, t_max: float = 1e8, per_decade: int = 4, law: str = "exact", config=None,
                 d=None, n=None, sigma=None, mass=None, A=None, N=None, noise_variance=None,
                 sonine=None) -> Dict[str, Any]:
    """Viscoelastic spheres (``haff theory viscoelastic --json``), material constant b (r =
    R(b v_n^(1/5))): t, T, a2 and tau from T0 at the times `t` (default 0 and `per_decade`
    log-spaced times from t_min to t_max), the late exponent d ln T / d ln t, the leading-order
    law (T_leading_order, t0_leading_order) of free cooling, and with A > 0 the steady state.
    A defaults to 0 (free cooling), as on the command line. law: "exact" or "series"."""
    p = _inputs(config, dict(d=d, n=n, sigma=sigma, mass=mass, A=A, N=N, noise_variance=noise_variance,
                             sonine=sonine, b=b, T0=T0), _GAS + ("b", "T0"))
    _required(p["b"], "b")
    p["T0"] = 1.0 if p["T0"] is None else p["T0"]
    p["A"] = 0.0 if p["A"] is None else p["A"]
    times = (list(_haff.theory_log_times(float(t_min), float(t_max), int(per_decade))) if t is None
             else [float(x) for x in _np.atleast_1d(t)])

    def call(**x):
        g = {k: x.pop(k) for k in _GAS if k in x}
        return _haff.theory_viscoelastic(g, x["b"], x["T0"], x["a2_initial"], law, times)
    return _evaluate(call, dict(p, a2_initial=a2_initial))


def mixture(*, mass_ratio=None, size_ratio=None, x1=None, r=None, r11=None, r22=None, r12=None, d=None, n=None,
            mass=None, sigma=None, A=None, N=None, noise_variance=None, force_reference_mass=None):
    """A binary granular mixture (``haff theory mixture --json``): T1/T2 of the homogeneous cooling
    state (temperature_ratio_hcs) and of the white-noise steady states with force kicks
    (temperature_ratio_heated_force, kicks ~ 1/m_i) and velocity kicks
    (temperature_ratio_heated_velocity), the steady T1, T2, T for the amplitude A (T1_heated_force,
    ...; None without a steady state, NaN in arrays), the cooling rate per collision
    (cooling_rate) and per unit time at T = 1 (cooling_rate_t), the first-Sonine values (keys
    ending in _sonine, with the a2 of each species), chi_ij, the heating rates and the inputs.

    Units: species 2 is the reference, mass = m_2 and sigma = sigma_2 (defaults 1); m_1 =
    mass_ratio m_2, sigma_1 = size_ratio sigma_2; n is the total number density. `r` sets every pair
    restitution that r11, r22, r12 leave unset. Defaults as on the command line (d = 3, n = 0.02,
    mass_ratio = size_ratio = 1, x1 = 0.5, A = 0.001, N = 500000, noise_variance = 1/12,
    force_reference_mass = 0: the mean mass).

    >>> haff.theory.mixture(mass_ratio=4, r=0.8)["temperature_ratio_hcs"]
    """
    inputs = dict(mass_ratio=mass_ratio, size_ratio=size_ratio, x1=x1, r=r, r11=r11, r22=r22, r12=r12, d=d, n=n,
                  mass=mass, sigma=sigma, A=A, N=N, noise_variance=noise_variance,
                  force_reference_mass=force_reference_mass)
    return _evaluate(lambda **p: _haff.theory_mixture(p), inputs)


def shear(r, *, model="grad", density_model="enskog", a=None, T=None, d=None, n=None, sigma=None, mass=None):
    """Steady uniform shear flow (``haff theory shear --json``): a_star = a/nu_0(T), the reduced
    pressure tensor P_xx, P_yy, P_zz (None in 2D), P_xy (total, by nT) and its kinetic part
    ("kinetic"), eta_star = -P_xy/(a eta_0), zeta_star, pressure, N1, N2, a2,
    energy_balance_residual, eta_navier_stokes(_second_sonine), packing_fraction, chi, and the
    inputs. model: "grad", "grad-nonlinear" or "bgk"; density_model: "enskog", "chi" or
    "boltzmann". With a shear rate `a` also "steady" (T, nu_0, eta_0, P_xy, zeta, collision
    frequency; None at r = 1), with `a` and `T` also "viscous_heating" (the Navier-Stokes dT/dt
    at T: the elastic-limit check at r = 1).

    >>> haff.theory.shear(d=3, r=0.7, density_model="boltzmann")["eta_star"]
    """
    if T is not None and a is None:
        raise ValueError("T needs a shear rate a (as --T requires --a)")
    gas = dict(d=d, n=n, sigma=sigma, mass=mass)

    def call(**p):
        g = {k: p.pop(k) for k in _GAS_ONLY if k in p}
        return _haff.theory_shear(g, p["r"], model, density_model, p.get("a"), p.get("T"))
    return _evaluate(call, dict(gas, r=r, a=a, T=T))
