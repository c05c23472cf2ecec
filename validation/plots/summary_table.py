#!/usr/bin/python3
"""Prints a validation summary.json as Markdown: the run's provenance, the table of checks (name,
observable, measured +- stderr, predicted, tolerance, z, status) and every deviation with its
explanation, for pasting into docs/validation.md ("Measured").

Usage: /usr/bin/python3 validation/plots/summary_table.py out/validation/standard/summary.json
"""
import json
import sys


def fmt(x, digits=4):
    if x is None:
        return "–"
    if x == 0:
        return "0"
    return f"{x:.{digits}g}"


def main(path):
    with open(path) as f:
        s = json.load(f)
    details = {d["name"]: d for d in s.get("details", [])}
    counts = s["counts"]
    print(f"- command: `{s['command']}`")
    print(f"- commit {s['git_commit']}, haff {s['haff_version']}, created {s['created']}, "
          f"wall time {s['wall_s'] / 60:.1f} min")
    print(f"- simulator: {s['simulator']}{' (SYNTHETIC DATA)' if s['synthetic'] else ''}")
    print(f"- {counts['pass']} pass, {counts['fail']} fail, {counts['deviation']} deviation, "
          f"{counts['skipped']} skipped; suite false-alarm rate {s['suite_false_alarm']} over "
          f"{s['statistical_checks']} statistical checks")
    print()
    print("| check | observable | measured ± stderr | predicted | tolerance | z | status |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for c in s["checks"]:
        z = c["z"]
        print(f"| `{c['name']}` | {c['observable']} | {fmt(c['measured'])} ± {fmt(c['stderr'], 2)} | "
              f"{fmt(c['predicted'])} | {fmt(c['tolerance'], 2)} | {fmt(z, 3)} | {c['status']} |")
    deviations = [c for c in s["checks"] if c["status"] != "pass"]
    if deviations:
        print()
        print("Deviations and failures, with what they show:")
        print()
        for c in deviations:
            note = details.get(c["name"], {}).get("note", "")
            print(f"- `{c['name']}` ({c['status']}): {fmt(c['measured'])} ± {fmt(c['stderr'], 2)} against "
                  f"{fmt(c['predicted'])}, z = {fmt(c['z'], 3)}. {note}")
    if s.get("skipped"):
        scenarios = sorted({c["scenario"] for c in s["skipped"]})
        print()
        print(f"Skipped (this build cannot run them): {', '.join('`' + x + '`' for x in scenarios)}.")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
