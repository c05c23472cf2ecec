#!/usr/bin/env bash
# Runs the micro-benchmarks and the end-to-end throughput benchmarks; results in <build>/bench/:
# micro.json (Google Benchmark), engine.json (one object per end-to-end configuration), and a
# table on stdout. Throughputs are per CPU second of the benchmark process (the unit of the
# anchor figures in docs/engine.md); on a shared machine repeat and take medians.
set -euo pipefail
build_dir=${1:-build}
out="$build_dir/bench"
mkdir -p "$out"
haff="$build_dir/bin/haff"
py=/usr/bin/python3

echo "== micro-benchmarks (haff-bench) =="
"$build_dir/bin/haff-bench" --benchmark_out="$out/micro.json" --benchmark_out_format=json \
  --benchmark_min_time=0.2s 2>/dev/null || "$build_dir/bin/haff-bench" --benchmark_out="$out/micro.json" \
  --benchmark_out_format=json

echo
echo "== end to end (haff bench engine / thermostat) =="
lines="$out/engine.jsonl"
: > "$lines"
run() { "$haff" bench "$@" --json | tee -a "$lines" > /dev/null; }
# Both engine schemes of each configuration, one right after the other, so that they see the
# same machine load: cells (cell crossings, md/edmd/engine.hpp) and windows (md/edmd/windows/).
both() {
  run engine "$@" --scheme cells
  run engine "$@" --scheme windows
}
# The paper's density, free cooling (r = 0.9) and elastic (r = 1).
for r in 0.9 1; do
  both --d 3 --N 10000 --n 0.02 --r $r --tau 20 --seed 1
  both --d 3 --N 100000 --n 0.02 --r $r --tau 10 --seed 1
  both --d 3 --N 500000 --n 0.02 --r $r --tau 5 --seed 1
  both --d 3 --N 2000000 --n 0.02 --r $r --tau 2 --equilibrate 1 --seed 1
done
# The other collision rules at N = 10^5 (cost per collision against constant r above).
both --d 3 --N 100000 --n 0.02 --r 0.9 --tau 10 --seed 1 --rule rough --beta 0.5
both --d 3 --N 100000 --n 0.02 --tau 10 --seed 1 --rule viscoelastic --b 0.1
# Dense gases (elastic; lattice start above the random-placement limit, longer equilibration).
for phi in 0.1 0.3 0.5; do
  both --d 3 --N 100000 --phi $phi --r 1 --tau 10 --equilibrate 5 --seed 1
done
# The white-noise thermostat at the paper's parameters.
run thermostat --N 500000 --n 0.02 --r 0.8 --A 0.001 --tau 3 --seed 1 --scheme cells
run thermostat --N 500000 --n 0.02 --r 0.8 --A 0.001 --tau 3 --seed 1 --scheme windows
# DSMC of the homogeneous Boltzmann equation (no geometry): both kernels.
run dsmc --N 100000 --r 0.9 --kernel hard-sphere --tau 20
run dsmc --N 100000 --r 0.9 --kernel maxwell --tau 20
run dsmc --N 100000 --r 0.9 --kernel hard-sphere --tau 20 --rule rough --beta 0.5
run dsmc --N 100000 --kernel hard-sphere --tau 20 --rule viscoelastic --b 0.1

"$py" - "$lines" "$out/engine.json" <<'PY'
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1]) if l.strip()]
json.dump(rows, open(sys.argv[2], "w"), indent=1)
print(f"{'config':<52} {'scheme':<8} {'coll/s (CPU)':>13} {'coll/s (wall)':>13} {'ns/coll':>9} {'events/coll':>11} {'RSS B/part':>10}")
def config(j):
    rule = {"rough": f" rough beta={j.get('beta')}", "viscoelastic": f" visco b={j.get('viscoelastic_b')}"}
    return f"d={j['d']} N={j['N']:.0e} phi={j['phi']:.3f} r={j.get('r', '-')}" + rule.get(j.get("rule", "constant"), "")
for j in rows:
    if j["benchmark"] == "engine":
        print(f"{config(j):<52} {j.get('scheme', 'cells'):<8} {j['collisions_per_s']:>13.0f} {j['collisions_per_wall_s']:>13.0f}"
              f" {j['ns_per_collision']:>9.0f} {j['events'] / j['collisions']:>11.2f} {j['peak_rss_bytes_per_particle']:>10.0f}")
# The two schemes side by side (each pair ran back to back).
pairs = {}
for j in rows:
    if j["benchmark"] == "engine":
        pairs.setdefault(config(j), {})[j.get("scheme", "cells")] = j
print(f"\n{'config':<52} {'cells coll/s':>13} {'windows coll/s':>15} {'windows/cells':>14} {'rebuild share':>14}")
for name, p in pairs.items():
    if "cells" in p and "windows" in p:
        c, w = p["cells"]["collisions_per_s"], p["windows"]["collisions_per_s"]
        print(f"{name:<52} {c:>13.0f} {w:>15.0f} {w / c:>14.2f} {p['windows'].get('rebuild_fraction', 0):>14.2f}")
for j in rows:
    if j["benchmark"] == "thermostat":
        print(f"\nthermostat ({j.get('scheme', 'cells')}) N={j['N']} r={j['r']} A={j['A']} dt={j['dt']:.3f}"
              f" ({j['dt_over_mean_free_time']:.3f} mean free times):")
        if "kick_ns_per_particle" in j:
            print(f"  kick {j['kick_ns_per_particle']:.1f} ns/particle (streaming read pass {j['stream_read_ns_per_particle']:.1f}),"
                  f" prediction after kick {j['predict_after_kick_ns_per_particle']:.1f} ns/particle")
        print(f"  heated {j['collisions_per_s_heated']:.0f} coll/s, free {j['collisions_per_s_free']:.0f} coll/s,"
              f" heated/free cost {j['heated_over_free_cost']:.2f}")
for j in rows:
    if j["benchmark"] == "dsmc":
        print(f"dsmc {j['kernel']:<12} {j.get('rule', 'constant'):<12} d={j['d']} N={j['N']} r={j.get('r', '-')}: {j['collisions_per_s']:.3g} coll/s (CPU), {j['ns_per_collision']:.1f} ns/coll")
print(f"\nwritten: {sys.argv[2]}")
PY
