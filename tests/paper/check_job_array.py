#!/usr/bin/python3
"""The Slurm template paper/cluster/haff_array.sbatch, run as Slurm would run it (each task with
its SLURM_ARRAY_TASK_ID, then the MERGE step) on a SCALE=test configuration written by
`make figures CONFIGS_ONLY=1`: the merged file equals a single `haff run` of the configuration
bit for bit, it sits where make figures looks for it, and make figures then takes it from its
cache instead of simulating.
Usage: check_job_array.py MAKE_FIGURES_SH HAFF WORK_DIR"""
import os
import shutil
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "app"))
from h5compare import differences  # noqa: E402

script, haff, work = Path(sys.argv[1]), Path(sys.argv[2]), Path(sys.argv[3])
template = script.parent / "cluster" / "haff_array.sbatch"
shutil.rmtree(work, ignore_errors=True)
work.mkdir(parents=True)
env = {k: v for k, v in os.environ.items() if k not in ("R", "REALISATIONS", "TAU_MAX", "MPI", "LAUNCHER", "FORCE")}
env.update(HAFF=str(haff), PAPER_OUT=str(work / "out"), PAPER_FIGURES=str(work / "figures"), FREE="0", DSMC="0")


def run(args, **extra):
    p = subprocess.run(args, env=dict(env, **extra), capture_output=True, text=True)
    if p.returncode != 0:
        print(f"FAIL: {' '.join(map(str, args))} exited {p.returncode}\n{p.stdout[-2000:]}{p.stderr[-2000:]}")
        sys.exit(1)
    return p


run([str(script), str(haff.parent.parent), "test"], CONFIGS_ONLY="1")
scale_dir = work / "out" / "test"
config = scale_dir / "heated_r0.90.toml"
if not config.exists() or list(scale_dir.glob("*.h5")):
    print(f"FAIL: CONFIGS_ONLY=1 should write {config} and run nothing")
    sys.exit(1)
common = dict(RUN="heated_r0.90", SCALE_DIR=str(scale_dir), PARTS=str(work / "parts"), PER_TASK="1",
              SLURM_CPUS_PER_TASK="1")
for task in ("0", "1"):  # the test scale's two realisations, one per task
    run(["bash", str(template)], SLURM_ARRAY_TASK_ID=task, **common)
run(["bash", str(template)], MERGE="1", **common)
merged = scale_dir / "heated_r0.90.h5"
single = work / "single.h5"
run([str(haff), "run", str(config), "-o", str(single), "--quiet"])
failures = []
if not merged.exists():
    failures.append(f"the merge step did not write {merged}")
else:
    d = differences(str(single), str(merged))
    if d:
        failures.append(f"the merged job array differs from one run: {d}")
    # make figures now finds the run cached (the other r are run; R=0.9 keeps it to this one).
    p = run([str(script), str(haff.parent.parent), "test"], R="0.9")
    if "heated_r0.90: cached" not in p.stderr:
        failures.append("make figures did not take the merged file from its cache:\n" + p.stderr[-1500:])
if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("Slurm job-array template: 2 tasks + merge = one run, bit for bit; make figures uses it")
