"""haff.validate against `haff validate` of the same scenario (the synthetic simulator: data
drawn around the theory with fixed seeds, so that the test takes seconds)."""
import json

import haff
from conftest import cli


def test_checks_are_those_of_haff_validate(tmp_path):
    report = tmp_path / "cli"
    cli("validate", "--tier", "quick", "--simulator", "synthetic", "--only", "free_cooling_3d", "--no-plots", "-q",
        "--report", report)
    summary = json.loads((report / "summary.json").read_text())
    expected = {c["name"]: c for c in summary["checks"]}
    details = {c["name"]: c for c in summary["details"]}

    lines = []
    checks = haff.validate("quick", simulator="synthetic", only="free_cooling_3d", log=lines.append)
    assert isinstance(checks, list) and len(checks) == len(expected) > 0
    assert checks.synthetic and not checks.failed
    assert lines, "the log callback received no progress line"
    for c in checks:
        assert {**expected[c["name"]], **details[c["name"]]} == c, c["name"]
    assert sum(checks.counts.values()) == len(checks)


def test_an_injected_error_fails_a_check_as_on_the_command_line():
    # The same injection as ctest validation.failing_check_fails.
    checks = haff.validate("quick", simulator="synthetic", only="free_cooling_3d", synthetic_bias={"vacf_rate": 0.3})
    assert checks.failed
    assert any(c["status"] == "fail" for c in checks)
