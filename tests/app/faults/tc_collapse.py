#!/usr/bin/python3
"""Inelastic collapse under the TC model: the message says that t_c is too small for this density
and restitution and suggests a t_c from the measured collision interval (it must not advise the
TC model, which is already in use). Under constant restitution it still advises the TC model.
Usage: tc_collapse.py HAFF WORKDIR"""
import os
import re
import sys

from common import Checks, fresh_dir, run

haff, work = sys.argv[1:3]
fresh_dir(work)
c = Checks("tc_collapse")
cfg = os.path.join(work, "dense.toml")
with open(cfg, "w") as f:
    f.write("""
[system]
N = 1000
n = 0.3
seed = 1
[equilibration]
tau = 5.0
[production]
rule = "tc"
t_c = 1e-12
r = 0.1
tau_max = 2000.0
[sampling]
observables = ["time", "temperature"]
""")
status, _, err, _ = run(haff, "run", cfg, "-o", os.path.join(work, "tc.h5"), "--quiet", timeout=60)
c.check(status == 1 and "inelastic collapse" in err, f"the dense TC run should collapse: status {status}: {err}")
c.check("Use the TC model" not in err, f"under the TC model the advice must not be the TC model: {err}")
c.check("production.t_c = 1e-12 is too small for this density and restitution" in err, f"t_c named: {err}")
interval = re.search(r"mean time between two collisions of a particle is ([0-9.e+-]+)", err)
suggested = re.search(r"try production.t_c = ([0-9.e+-]+)", err)
if c.check(interval and suggested, f"the measured interval and a suggested t_c: {err}"):
    i, s = float(interval.group(1).rstrip(".;")), float(suggested.group(1).rstrip(".;"))
    c.check(1e-12 < s <= 0.1 * i, f"suggested t_c {s} should exceed the given 1e-12 and stay below 0.1 x {i}")

status, _, err, _ = run(haff, "run", cfg, "-o", os.path.join(work, "constant.h5"), "--quiet", "--set",
                        "production.rule=\"constant\"", timeout=60)
c.check(status == 1 and "Use the TC model" in err, f"constant restitution: the TC model is advised: {err}")

c.finish("collapse under the TC model suggests a t_c from the measured collision interval")
