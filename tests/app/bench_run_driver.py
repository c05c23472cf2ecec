#!/usr/bin/python3
"""`haff bench engine` and `haff bench dsmc` go through the run driver at a tiny scale: --scheme
auto takes the scheme `haff run` takes, each rule runs with the parameters it declares (and only
those), and bad values are the configuration's errors naming the key, before any run.
Usage: bench_run_driver.py HAFF"""
import json
import subprocess
import sys

haff = sys.argv[1]
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


def bench(*args):
    done = subprocess.run([haff, "bench", *args, "--json"], capture_output=True, text=True)
    if done.returncode != 0:
        return None, done.stderr
    return json.loads(done.stdout.strip().splitlines()[-1]), done.stderr


small = ["--N", "2000", "--n", "0.02", "--tau", "0.5", "--equilibrate", "0.5"]
j, err = bench("engine", *small)
check(j is not None, f"engine, defaults: {err}")
if j:
    # auto: cells below N = 50000 (md/run/windows_solver.hpp), as haff run.
    check(j["scheme"] == "cells" and j["rule"] == "constant" and j["r"] == 0.9, f"engine defaults: {j}")
    check(j["tau"] >= 0.5 and j["collisions"] > 0, "engine: the timed phase ran to --tau")
j, err = bench("engine", *small, "--scheme", "windows")
check(j is not None and j["scheme"] == "windows", f"engine --scheme windows: {err}")
j, err = bench("engine", "--N", "60000", "--n", "0.02", "--tau", "0.002", "--equilibrate", "0")
check(j is not None and j["scheme"] == "windows", f"engine, auto at N = 60000 takes windows: {err}")

j, err = bench("engine", *small, "--rule", "rough", "--beta", "0.3")
check(j is not None, f"engine --rule rough: {err}")
if j:
    check(j["beta"] == 0.3 and j["inertia_q"] == 0.4 and j["r"] == 0.9, f"rough parameters: {j}")
j, err = bench("engine", *small, "--rule", "viscoelastic", "--b", "0.2")
check(j is not None, f"engine --rule viscoelastic: {err}")
if j:
    check("r" not in j and j["viscoelastic_b"] == 0.2 and j["t_c"] == 0.0, f"viscoelastic parameters: {j}")
    check("beta" not in j, "viscoelastic: no rough parameter")

j, err = bench("engine", *small, "--r", "1.5")
check(j is None and "production.r" in err, f"engine --r 1.5 is refused naming production.r: {err}")
j, err = bench("engine", *small, "--rule", "tc")
check(j is None and "production.t_c is required" in err, f"engine --rule tc without t_c: {err}")
j, err = bench("engine", *small, "--rule", "tc", "--set", "production.t_c=0.001")
check(j is not None and j.get("t_c") == 0.001, f"engine --rule tc --set production.t_c: {err}")

dsmc = ["--N", "2000", "--tau", "1", "--warmup-tau", "0.5"]
j, err = bench("dsmc", *dsmc)
check(j is not None and j["kernel"] == "hard-sphere" and j["r"] == 0.9 and j["chi"] > 1, f"dsmc defaults: {err}")
j, err = bench("dsmc", *dsmc, "--rule", "rough", "--beta", "0.2")
check(j is not None and j["rule"] == "rough" and j["beta"] == 0.2, f"dsmc --rule rough: {err}")
j, err = bench("dsmc", *dsmc, "--kernel", "maxwell")
check(j is not None and j["kernel"] == "maxwell" and j["chi"] is None, f"dsmc --kernel maxwell: {err}")
j, err = bench("dsmc", *dsmc, "--kernel", "maxwell", "--rule", "rough")
check(j is None and "not available with dsmc.kernel" in err, f"dsmc maxwell with rough is refused: {err}")
j, err = bench("dsmc", *dsmc, "--rule", "tc", "--set", "production.t_c=0.001")
check(j is None and "not available with system.solver" in err, f"dsmc with the TC rule is refused: {err}")

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
