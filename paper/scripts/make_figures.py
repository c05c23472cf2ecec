"""`make figures`: run the paper's protocol (cached), compute theory, draw the figures, write the report.

Usage: /usr/bin/python3 paper/scripts/make_figures.py BUILD_DIR SCALE
Environment (all optional; `make figures VAR=value` passes them through):
  R=a,b          only these restitution coefficients (e.g. R=0.9; default: all four)
  REALISATIONS=k realisations instead of the scale's number
  TAU_MAX=x      stop production at tau = x instead of the scale's tau_max (a speed test)
  A partial run (any of these three) caches in out/paper/<scale>-R<k>-tau<x>/ and draws into
  out/figures/<scale>-R<k>-tau<x>-r<a>/, never mixing with the full scale's results.
  FREE=0|1       skip (0) or run (1) the free-cooling companions (default: paper/protocol.toml)
  DSMC=0|1       skip (0) or run (1) the DSMC companions (default: paper/protocol.toml)
  E6=0|1         skip (0) or run (1, the default) the heated viscoelastic companion of r = 0.9 (remark E6)
  THREADS=k      realisations run at once (default: the scale's, 2)
  FORCE=1        re-run a run whose cached output or checkpoint has another configuration
  PAPER_OUT      cache root instead of out/paper;  PAPER_FIGURES  figure directory instead of out/figures
  PAPER_PROTOCOL protocol file instead of paper/protocol.toml;  HAFF  the haff binary
  MPI=K          run each `haff run` across K ranks (mpirun -np K); the files are the same bit for bit
  LAUNCHER="..." the same with any launcher, e.g. LAUNCHER="srun -n 8" (not with MPI)
  CONFIGS_ONLY=1 write every run's configuration to the cache directory and stop (for a job array:
                 paper/README.md, "On a cluster")
"""

from __future__ import annotations

import json
import math
import os
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import numpy as np  # noqa: E402

import analysis  # noqa: E402
import figures  # noqa: E402
import protocol as proto  # noqa: E402
import report  # noqa: E402
import rough  # noqa: E402
import runs as runner  # noqa: E402
import snapshot  # noqa: E402
import viscoelastic  # noqa: E402
import viscoelastic_aging  # noqa: E402
from theory import Theory  # noqa: E402

REPO = HERE.parent.parent


def env_list(name: str) -> list[float] | None:
    v = os.environ.get(name, "").strip()
    return [float(x) for x in v.replace(" ", ",").split(",") if x] if v else None


def env_float(name: str) -> float | None:
    v = os.environ.get(name, "").strip()
    if not v:
        return None
    try:
        x = float(v)
    except ValueError:
        raise SystemExit(f"make figures: {name}={v!r} is not a number")
    if not x > 0:
        raise SystemExit(f"make figures: {name}={v} must be positive")
    return x


def env_int(name: str) -> int | None:
    v = os.environ.get(name, "").strip()
    if not v:
        return None
    try:
        k = int(v)
    except ValueError:
        raise SystemExit(f"make figures: {name}={v!r} is not an integer")
    if k < 1:
        raise SystemExit(f"make figures: {name}={v} must be at least 1")
    return k


def main() -> int:
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    started = time.monotonic()
    build_dir, scale_name = Path(sys.argv[1]), sys.argv[2]
    haff = Path(os.environ.get("HAFF", build_dir / "bin" / "haff")).resolve()
    if not haff.exists():
        raise SystemExit(f"make figures: {haff} does not exist; build first (make build)")
    protocol_path = Path(os.environ.get("PAPER_PROTOCOL", REPO / "paper" / "protocol.toml"))
    protocol = proto.load(protocol_path)

    for old, new in (("ONLY_R", "R"),):
        if os.environ.get(old):
            raise SystemExit(f"make figures: {old} is not an option; use {new}")
    R, only_r, threads = env_int("REALISATIONS"), env_list("R"), env_int("THREADS")
    tau_max = env_float("TAU_MAX")
    free_env = os.environ.get("FREE", "").strip()
    if free_env not in ("", "0", "1"):
        raise SystemExit(f"make figures: FREE={free_env!r}: give 0 or 1")
    free_cooling = None if free_env == "" else free_env == "1"
    dsmc_env = os.environ.get("DSMC", "").strip()
    if dsmc_env not in ("", "0", "1"):
        raise SystemExit(f"make figures: DSMC={dsmc_env!r}: give 0 or 1")
    with_dsmc = None if dsmc_env == "" else dsmc_env == "1"
    e6_env = os.environ.get("E6", "").strip()
    if e6_env not in ("", "0", "1"):
        raise SystemExit(f"make figures: E6={e6_env!r}: give 0 or 1")
    with_e6 = e6_env != "0"
    force = os.environ.get("FORCE", "") == "1"
    scale = proto.scale_of(protocol, scale_name, realisations=R, threads=threads, tau_max=tau_max)
    launcher = runner.launcher_from_env(os.environ, haff)

    tag = scale_name + (f"-R{R}" if R else "") + (f"-tau{tau_max:g}" if tau_max else "")
    out_root = Path(os.environ.get("PAPER_OUT", REPO / "out" / "paper"))
    out_dir = (out_root / tag).resolve()
    partial = bool(R or only_r or tau_max)
    fig_root = Path(os.environ.get("PAPER_FIGURES", REPO / "out" / "figures"))
    fig_dir = (fig_root / tag if partial else fig_root).resolve()
    if partial and only_r:
        fig_dir = fig_dir.with_name(fig_dir.name + "-r" + "_".join(f"{r:.2f}" for r in only_r))
    out_dir.mkdir(parents=True, exist_ok=True)
    fig_dir.mkdir(parents=True, exist_ok=True)

    plan = proto.runs(protocol, scale, out_dir, only_r=only_r, free_cooling=free_cooling, dsmc=with_dsmc)
    pictures = proto.picture_runs(protocol, scale, out_dir)
    runner.say(f"SCALE={scale_name}: N = {scale.N:,}, {scale.realisations} realisations, tau_max = {scale.tau_max:g}, "
               f"r = {sorted({run.r for run in plan})}, {len(plan)} runs; results in {out_dir}, figures in {fig_dir}")

    if os.environ.get("CONFIGS_ONLY", "") == "1":
        for run in plan + pictures:
            print(runner.write_config(run, out_dir))
        runner.say(f"CONFIGS_ONLY=1: wrote {len(plan) + len(pictures)} configurations to {out_dir}; nothing run")
        return 0

    # 1. simulations (cached)
    log: dict = {}
    paths = {}
    for k, run in enumerate(plan, 1):
        runner.say(f"[{k}/{len(plan) + len(pictures)}] {run.name}")
        paths[run.name] = runner.ensure(run, haff, out_dir, force, log, launcher)
    picture_paths = {}
    for k, run in enumerate(pictures, len(plan) + 1):
        runner.say(f"[{k}/{len(plan) + len(pictures)}] {run.name} (pictures of the gas)")
        picture_paths[run.kind] = runner.ensure(run, haff, out_dir, force, log, launcher)
    sim_done = time.monotonic()

    # 2. results and the shared-state check
    runner.say("reading results")
    results = {name: analysis.load(p) for name, p in paths.items()}
    kinds = {run.name: run.kind for run in plan}
    # EDMD runs share EDMD's equilibrated states, DSMC runs DSMC's (the two solvers draw differently).
    shared = check_shared({n: res for n, res in results.items() if kinds[n] != "dsmc"}, "realisation 0's snapshot")
    dsmc_results = {n: res for n, res in results.items() if kinds[n] == "dsmc"}
    shared_dsmc = check_shared(dsmc_results, "no snapshot: DSMC has no positions") if dsmc_results else None
    heated = {run.r: results[run.name] for run in plan if run.kind == "heated"}
    free = {run.r: results[run.name] for run in plan if run.kind == "free"}
    dsmc = {run.r: results[run.name] for run in plan if run.kind == "dsmc"}

    # 3. theory
    runner.say("theory curves (haff theory)")
    theory = Theory(haff, out_dir / "theory")
    th: dict = {}
    th_free: dict = {}
    for r, res in heated.items():
        cfg = res.config
        key = f"r{r:.2f}"
        taus = res.temperature.tau
        ws = res.cbar.waiting_time
        vtaus = sorted({round(w + lag, 10) for w in ws for lag in res.cbar.lag if w + lag <= taus[-1]})
        th[r] = {"steady": theory.steady(cfg, key), "ode": theory.ode(cfg, taus, key),
                 "haff": theory.haff_law(cfg, taus, key),
                 "vacf_hs": theory.vacf(cfg, ws, vtaus, key), "vacf_mx": theory.vacf(cfg, ws, vtaus, key, model="maxwell")}
        if res.field is not None:
            th[r]["structure"] = theory.structure(cfg, key)
    for r, res in free.items():
        cfg = res.config
        key = f"free_r{r:.2f}"
        ws = res.cbar.waiting_time
        vtaus = sorted({round(w + lag, 10) for w in ws for lag in res.cbar.lag if w + lag <= res.temperature.tau[-1]})
        th_free[r] = {"vacf_hs": theory.vacf(cfg, ws, vtaus, key, heated=False)}

    # 4. numbers: plateaus, fits
    windows = {k: tuple(v) for k, v in protocol.get("analysis", {}).get("fit_windows",
                                                                        {"early": [0, 2], "later": [2, 6]}).items()}
    plateau_from = float(protocol.get("analysis", {}).get("plateau_from", 0.5))
    numbers = compute_numbers(heated, free, dsmc, th, th_free, windows, plateau_from)

    # 5. figures
    runner.say(f"figures -> {fig_dir}")
    meta = {"N": scale.N, "realisations": scale.realisations, "scale": tag}
    made = []
    made += figures.fig_temperature(heated, th, meta, fig_dir, loglog=False)
    made += figures.fig_temperature(heated, th, meta, fig_dir, loglog=True)
    rs = sorted(heated)
    made += figures.fig_cbar(heated, th, meta, fig_dir, [r for r in rs if r <= 0.851], "fig3_cbar_tau", "tau", dsmc)
    made += figures.fig_cbar(heated, th, meta, fig_dir, [r for r in rs if r > 0.851], "fig4_cbar_tau", "tau", dsmc)
    made += figures.fig_cbar(heated, th, meta, fig_dir, [r for r in rs if r <= 0.851], "fig3_cbar_t", "t")
    made += figures.fig_cbar(heated, th, meta, fig_dir, [r for r in rs if r > 0.851], "fig4_cbar_t", "t")
    if free:
        made += figures.fig_constant_r(heated, free, th, meta, fig_dir)
    made += figures.fig_rates(numbers["rates"]["early"]["table"], meta, fig_dir, str(list(windows["early"])))
    if dsmc:
        made += figures.fig_edmd_vs_dsmc(heated, dsmc, meta, fig_dir)
    # The velocity field (heated EDMD runs, [field] of paper/protocol.toml), on the same plateau as T.
    plateau_tau = {r: plateau_from * res.temperature.tau[-1] for r, res in heated.items()}
    made += figures.fig_structure(heated, th, meta, fig_dir, plateau_tau)
    made += figures.fig_velocity_correlation(heated, th, meta, fig_dir, plateau_tau)
    made += figures.fig_transverse(heated, th, meta, fig_dir)
    # Pictures of the gas: both drawn with the same colour scales, the same slab and cell size.
    for kind, stem, what in (("picture_free", "figS7_gas_free_cooling", "free cooling"),
                             ("picture_heated", "figS8_gas_heated", "heated (white noise)")):
        if kind in picture_paths:
            c = next(run.config for run in pictures if run.kind == kind)
            made += snapshot.draw(picture_paths[kind], fig_dir / stem,
                                  title=f"{what}: N = {c['system']['N']:,}, n = {c['system']['n']:g}, "
                                        f"r = {c['production']['r']:g}, tau = {c['production']['tau_max']:g}")
    # Beyond the paper's model: viscoelastic spheres (one small ensemble of its own).
    made += viscoelastic.figure(haff, out_dir, fig_dir, runner.say, scale_name)
    # Beyond the paper's model, remark E6: the heated viscoelastic gas beside the constant-r one.
    e6_numbers = None
    e6 = viscoelastic_aging.run_pair(plan, heated, haff, out_dir, force, log, launcher) if with_e6 else None
    if not with_e6:
        runner.say("viscoelastic aging (E6): skipped (E6=0)")
    if e6:
        jf = out_dir / "heated_viscoelastic.run.json"
        e6_numbers = viscoelastic_aging.numbers(e6[0], e6[1], windows["early"], e6[2],
                                                json.loads(jf.read_text()) if jf.exists() else None)
        made += viscoelastic_aging.figure(e6[0], e6[1], e6_numbers, fig_dir)
        report.CAPTIONS.update(viscoelastic_aging.CAPTIONS)
    made += rough.figure(haff, out_dir, fig_dir, runner.say, scale_name)
    for p in made:
        if p.suffix == ".png":
            runner.say(f"  wrote {p.relative_to(fig_dir.parent) if fig_dir.parent in p.parents else p}")

    # 6. report
    timing = {"simulation_s": sim_done - started, "total_s": None}
    runs_info = {}
    for run in plan:
        jf = out_dir / f"{run.name}.run.json"
        res = results[run.name]
        runs_info[run.name] = {
            "status": log.get(run.name, {}).get("status"),
            "dt": res.config.get("thermostat", {}).get("dt"),
            "tau_max": res.config["production"]["tau_max"],
            "summary": json.loads(jf.read_text()) if jf.exists() else None,
            "stored_wall_time_s": res.provenance.get("wall_time_s"),
            "git_commit": res.provenance.get("git_commit"),
        }
    timing["total_s"] = time.monotonic() - started
    context = {"scale": tag, "scale_name": scale_name, "N": scale.N, "realisations": scale.realisations,
               "tau_max": scale.tau_max, "tau_w": scale.tau_w, "threads": scale.threads, "runs": runs_info,
               "shared": shared, "shared_dsmc": shared_dsmc, "numbers": numbers, "timing": timing,
               "protocol_path": str(protocol_path),
               "protocol": protocol, "config_example": next(iter(heated.values())).config, "partial": partial,
               "figures": [p for p in made if p.suffix == ".png"], "fig_dir": str(fig_dir), "out_dir": str(out_dir),
               "windows": {k: list(v) for k, v in windows.items()}}
    context["verdicts"] = report.verdicts(numbers)
    context["viscoelastic_aging"] = e6_numbers
    (fig_dir / "summary.json").write_text(json.dumps(_jsonable(context), indent=1) + "\n")
    report.write_html(context, fig_dir / "report.html")
    runner.say(f"wrote {fig_dir / 'report.html'} and summary.json")
    runner.say(f"done in {timing['total_s']:.0f} s (simulations {timing['simulation_s']:.0f} s)")
    return 0


def _jsonable(x):
    if isinstance(x, dict):
        return {(f"{k[0]}_r{k[1]:.2f}" if isinstance(k, tuple) else str(k)): _jsonable(v)
                for k, v in x.items() if k not in ("protocol", "config_example")}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, Path):
        return str(x)
    if isinstance(x, (np.floating, np.integer)):
        return x.item()
    if isinstance(x, float) and not math.isfinite(x):
        return None
    return x


def check_shared(results: dict, what: str) -> dict:
    """The shared-state check over one solver's runs; stops the pipeline when it fails."""
    shared = analysis.shared_state_check(results)
    if not shared["ok"]:
        bad = [n for n, v in shared["runs"].items() if not v["moments_at_tau0_identical"] or v["snapshot_identical"] is False]
        raise SystemExit("make figures: the runs did not start production from identical equilibrated states "
                         f"({', '.join(bad)} differ from {shared['reference']}); the protocol's shared state is broken")
    if len(results) == 1:
        runner.say(f"shared equilibrated states: one run ({next(iter(results))}), nothing to compare")
    else:
        runner.say(f"shared equilibrated states: identical across {len(results)} runs "
                   f"({shared['realisations']} realisations each, moments at tau = 0; {what})")
    return shared


# Lags (collisions per particle) at which EDMD's C-bar is compared with DSMC's: the early window,
# the later window and beyond (paper/protocol.toml [analysis]).
COMPARISON_LAGS = [1.0, 2.0, 4.0, 6.0, 8.0]


def compute_numbers(heated, free, dsmc, th, th_free, windows, plateau_from) -> dict:
    out: dict = {"temperature": {}, "rates": {}, "edmd_vs_dsmc": {}, "field": {}}
    for r, res in heated.items():
        f = analysis.field_numbers(res, plateau_from * res.temperature.tau[-1])
        if f is not None:
            st = th[r]["structure"]
            f.update({"theory_S_perp_T": st["S_perp"][0], "theory_S_par_T": st["S_par"][0],
                      "theory_k_min": st["k_min"], "xi_perp": st["xi_perp"]})
            out["field"][r] = f
    for r, res in dsmc.items():
        if r in heated:
            out["edmd_vs_dsmc"][r] = analysis.edmd_over_dsmc(heated[r], res, COMPARISON_LAGS)
    for r, res in heated.items():
        T0 = res.config["initial"]["T0"]
        tau_max = res.temperature.tau[-1]
        Tp, Tp_err = analysis.plateau(res.temperature, plateau_from * tau_max)
        a2p, a2p_err = analysis.plateau(res.moments, plateau_from * tau_max, column=2)
        ode = th[r]["ode"]
        Ti = np.interp(res.temperature.tau, ode["tau"], ode["T"])
        rel = res.temperature.value / Ti - 1
        z = (res.temperature.value - Ti) / res.temperature.error
        transient = res.temperature.tau < plateau_from * tau_max
        k = int(np.nanargmax(np.abs(np.where(transient, rel, 0))))
        st = th[r]["steady"]
        out["temperature"][r] = {
            "T_plateau": Tp, "T_plateau_err": Tp_err, "Ts": st["Ts"], "Ts_maxwellian": st["Ts_maxwellian"],
            "plateau_rel": Tp / st["Ts"] - 1, "plateau_z": (Tp - st["Ts"]) / Tp_err if Tp_err else math.nan,
            "a2_plateau": a2p, "a2_plateau_err": a2p_err, "a2_theory": st["a2"],
            "transient_max_rel": float(rel[k]), "transient_max_rel_tau": float(res.temperature.tau[k]),
            "transient_max_rel_z": float(z[k]), "T0": T0,
        }
    for wname, window in windows.items():
        table: dict = {}
        for kind, group, thg in (("heated", heated, th), ("free", free, th_free), ("dsmc", dsmc, th)):
            for r, res in group.items():
                rows = []
                curves = {round(c["tau_w"], 9): c for c in thg[r]["vacf_hs"]["curves"]}
                for i, w in enumerate(res.cbar.waiting_time):
                    ft = analysis.fit_tau_clock(res, i, window)
                    fT = analysis.fit_t_clock(res, i, window)
                    c = curves[round(float(w), 9)]
                    lag_c, t_c, C_c = np.array(c["lag"]), np.array(c["t"]) - c["t_w"], np.array(c["C_normalised"])
                    rows.append({
                        "tau_w": float(w), "tau": ft.rate, "tau_err": ft.error, "t": fT.rate, "t_err": fT.error,
                        "theory_tau": analysis.fit_theory(lag_c, lag_c, C_c, window),
                        "theory_t": analysis.fit_theory(lag_c, t_c, C_c, window),
                        "gamma": thg[r]["vacf_hs"]["gamma"],
                        "maxwell": th[r]["vacf_mx"]["gamma"] if r in th else math.nan,
                    })
                table[(kind, r)] = rows
        out["rates"][wname] = {"window": list(window), "table": table}
    return out


if __name__ == "__main__":
    sys.exit(main())
