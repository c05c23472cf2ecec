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
# The paper's density, free cooling (r = 0.9) and elastic (r = 1).
for r in 0.9 1; do
  run engine --d 3 --N 10000 --n 0.02 --r $r --tau 20 --seed 1
  run engine --d 3 --N 100000 --n 0.02 --r $r --tau 10 --seed 1
  run engine --d 3 --N 500000 --n 0.02 --r $r --tau 5 --seed 1
  run engine --d 3 --N 2000000 --n 0.02 --r $r --tau 2 --equilibrate 1 --seed 1
done
# Dense gases (elastic; lattice start above the random-placement limit, longer equilibration).
for phi in 0.1 0.3 0.5; do
  run engine --d 3 --N 100000 --phi $phi --r 1 --tau 10 --equilibrate 5 --seed 1
done
# The white-noise thermostat at the paper's parameters.
run thermostat --N 500000 --n 0.02 --r 0.8 --A 0.001 --tau 3 --seed 1

"$py" - "$lines" "$out/engine.json" <<'PY'
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1]) if l.strip()]
json.dump(rows, open(sys.argv[2], "w"), indent=1)
print(f"{'config':<34} {'coll/s (CPU)':>13} {'coll/s (wall)':>13} {'ns/coll':>9} {'events/coll':>11} {'RSS B/part':>10}")
for j in rows:
    if j["benchmark"] == "engine":
        name = f"d={j['d']} N={j['N']:.0e} phi={j['phi']:.3f} r={j['r']}"
        print(f"{name:<34} {j['collisions_per_s']:>13.0f} {j['collisions_per_wall_s']:>13.0f} {j['ns_per_collision']:>9.0f}"
              f" {j['events'] / j['collisions']:>11.2f} {j['peak_rss_bytes_per_particle']:>10.0f}")
for j in rows:
    if j["benchmark"] == "thermostat":
        print(f"\nthermostat N={j['N']} r={j['r']} A={j['A']} dt={j['dt']:.3f} ({j['dt_over_mean_free_time']} mean free times):")
        print(f"  kick {j['kick_ns_per_particle']:.1f} ns/particle (streaming read pass {j['stream_read_ns_per_particle']:.1f}),"
              f" prediction after kick {j['predict_after_kick_ns_per_particle']:.1f} ns/particle")
        print(f"  heated {j['collisions_per_s_heated']:.0f} coll/s, free {j['collisions_per_s_free']:.0f} coll/s,"
              f" heated/free cost {j['heated_over_free_cost']:.2f}")
print(f"\nwritten: {sys.argv[2]}")
PY
