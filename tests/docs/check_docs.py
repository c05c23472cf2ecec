#!/usr/bin/python3
"""`make docs` with warnings as errors (scripts/docs.sh --strict: Sphinx -W), then the pages a
reader looks for: the guides, the generated references, the Python API from the docstrings and
the gallery (the notebook and the studies, with their figures).
Usage: check_docs.py DOCS_SH BUILD_DIR OUT_DIR"""
import os
import subprocess
import sys

docs_sh, build, out = sys.argv[1:4]
p = subprocess.run([docs_sh, build, out, "--strict"], capture_output=True, text=True)
if p.returncode != 0:
    sys.exit(f"scripts/docs.sh --strict exited {p.returncode}:\n{p.stdout[-4000:]}{p.stderr[-6000:]}")
html = os.path.join(out, "html")
failures = []


def page(path, *needles):
    f = os.path.join(html, path)
    if not os.path.exists(f):
        failures.append(f"no page {path}")
        return
    with open(f, encoding="utf-8") as fh:
        text = fh.read()
    for n in needles:
        if n not in text:
            failures.append(f"{path} lacks {n!r}")


page("index.html", "docs/config.html", "api.html", "gallery/quickstart.html", "paper/README.html")
page("docs/config.html", "output.snapshots", "production.r")           # the generated key reference
page("docs/output.html", "velocity_autocorrelation_normalised")        # the observable reference
page("docs/validation.html", "check kind")                             # the check-kind reference
page("api.html", "haff.run", "haff.Config.update", "haff.Series.to_xarray", "haff.theory.viscoelastic",
     "haff.plot.temperature")
page("gallery/quickstart.html", "haff.Config.from_toml")
page("paper/README.html", "fig1_temperature_semilog.png")
if not os.path.exists(os.path.join(html, "_images", "fig1_temperature_semilog.png")):
    failures.append("the paper's figures are not in the site")
if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print(f"the documentation site builds without a warning: {html}/index.html")
