"""The study of docs/python.md ("A study in a few lines"), run as it stands: at most 10 lines of
Python, three free-cooling runs against Haff's law. Checked: the figure is written, each result's
curve is its mean temperature and each dashed curve Haff's law of that run's configuration (the
gas, r and T0 from config=, not the defaults), and the measured T(tau = 50) agrees with Haff's
law with its Sonine correction within 5 standard errors plus 2 % (the homogeneous cooling state
of a finite gas: velocity correlations shift the cooling rate by about 1 % at this density,
docs/theory.md)."""
import os
import re

import numpy as np

import haff
from conftest import SOURCE_DIR


def study_code():
    with open(os.path.join(SOURCE_DIR, "docs", "python.md"), encoding="utf-8") as f:
        text = f.read()
    block = re.search(r"<!-- study:begin -->\s*```python\n(.*?)```\s*<!-- study:end -->", text, re.S)
    assert block, "docs/python.md has no study block"
    return block.group(1)


def test_the_study_is_at_most_ten_lines_and_runs(tmp_path, monkeypatch, capsys):
    code = study_code()
    lines = [line for line in code.splitlines() if line.strip() and not line.strip().startswith("#")]
    assert len(lines) <= 10, f"the study takes {len(lines)} lines"
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("MPLBACKEND", "Agg")
    namespace = {}
    exec(compile(code, "docs/python.md (study)", "exec"), namespace)
    assert os.path.getsize(tmp_path / "haff_law.png") > 10000
    assert "temperature" in capsys.readouterr().out
    results, ax = namespace["results"], namespace["ax"]
    assert [r.config["production.r"] for r in results] == [0.8, 0.9, 0.95]
    drawn = [line for line in ax.lines if line.get_linestyle() == "-"]
    theory = [line for line in ax.lines if line.get_linestyle() == "--"]
    assert len(drawn) == 3 and len(theory) == 3
    for r, data, haff_law in zip(results, drawn, theory):
        T = r.observables["temperature"]
        T0 = r.config["initial.T0"]
        assert np.array_equal(data.get_ydata(), T.value / T0)
        expected = haff.theory.haff(r=r.config["production.r"], tau=T.tau, n=0.02, d=3)["T"]
        assert np.array_equal(haff_law.get_ydata(), expected / T0)
        end = T.tau == 50.0
        gap = abs(T.value[end][0] - expected[end][0])
        assert gap < 5 * T.error[end][0] + 0.02 * expected[end][0], (r.config["production.r"], gap)
