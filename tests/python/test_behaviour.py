"""The Python module behaves like the command line: overrides checked together (their order does
not matter), configurations that round-trip through dicts, the standard exceptions for paths
and names (with the nearest name), an output path checked before the run, and the theory of
every `haff theory` subcommand, also taken from a run configuration as `--config FILE` does."""
import os

import numpy as np
import pytest

import haff
from conftest import cli, cli_json
from test_theory import same


def test_the_order_of_two_sets_does_not_matter(small_config_path):
    # The thermostat's dt must be positive; set first to a kind without thermostat, the dt
    # would have no effect: checked together, either order gives the same configuration.
    a = haff.Config.from_toml(small_config_path).set("thermostat.A", 0.002).set("production.r", 0.7)
    b = haff.Config.from_toml(small_config_path).set("production.r", 0.7).set("thermostat.A", 0.002)
    assert a.to_dict() == b.to_dict()
    # An order the old per-call check refused: a key valid only once the other is set.
    c = haff.Config.from_toml(small_config_path)
    c.set("production.beta", 0.5).set("production.rule", "rough")
    d = haff.Config.from_toml(small_config_path)
    d.set("production.rule", "rough").set("production.beta", 0.5)
    assert c.to_dict() == d.to_dict()
    assert c.to_dict() == cli_json("run", small_config_path, "--check", "--set", "production.beta=0.5",
                                   "--set", "production.rule=rough")


def test_to_dict_round_trips_after_edits(small_config_path):
    c = haff.Config.from_toml(small_config_path).set("production.r", 0.85).set("system.N", 250)
    again = haff.Config(c.to_dict())
    assert again.to_dict() == c.to_dict()
    assert again.to_toml() == c.to_toml()
    for name in ("free_cooling_quick", "heated_steady_state", "free_cooling_2d", "paper_protocol_small"):
        e = haff.example(name)
        assert haff.Config(e.to_dict()).to_dict() == e.to_dict(), name


def test_standard_exceptions_for_paths(small_config_path, tmp_path):
    with pytest.raises(FileNotFoundError):
        haff.read(tmp_path / "missing.h5")
    r = haff.run(small_config_path, output=tmp_path / "out.h5")
    assert os.path.exists(tmp_path / "out.h5")
    with pytest.raises(FileExistsError):
        r.write(tmp_path / "out.h5")
    with pytest.raises(IsADirectoryError):
        r.write(tmp_path)


def test_an_output_path_is_checked_before_the_run(small_config_path, tmp_path):
    existing = tmp_path / "taken.h5"
    existing.write_bytes(b"not to be lost")
    calls = []
    with pytest.raises(FileExistsError):
        haff.run(small_config_path, output=existing, progress=lambda p: calls.append(p), progress_interval=0.0)
    assert calls == [], "the run started before the path was checked"
    assert existing.read_bytes() == b"not to be lost"
    haff.run(small_config_path, output=existing, force=True)
    assert haff.read(existing).observables["temperature"].value.shape == (21,)


def test_names_that_are_not_there_suggest_the_nearest(small_config_path, tmp_path):
    r = haff.run(small_config_path)
    with pytest.raises(KeyError, match="did you mean 'temperature'"):
        r.observables["temprature"]
    with pytest.raises(KeyError, match="did you mean 'velocity_autocorrelation'"):
        r.dynamics["velocity_autocorelation"]
    with pytest.raises(KeyError, match="did you mean 'production.r'"):
        haff.Config.from_toml(small_config_path)["production.rr"]
    with pytest.raises(KeyError, match="did you mean 'free_cooling_quick'"):
        haff.example("free_coling_quick")


def test_the_four_theory_functions_match_the_cli():
    same(haff.theory.table(r=[0.8, 0.9], n=0.03), cli_json("theory", "table", "--r", "0.8,0.9", "--n", 0.03))
    same(haff.theory.structure(r=0.8, n2_max=4, extra=3, tau=[0, 10]),
         cli_json("theory", "structure", "--r", 0.8, "--n2-max", 4, "--extra", 3, "--tau", "0,10"))
    same(haff.theory.rough(r=0.8, beta=0.4, tau=[0, 5, 10], heated=True),
         cli_json("theory", "rough", "--r", 0.8, "--beta", 0.4, "--tau", "0,5,10", "--heated"))
    same(haff.theory.viscoelastic(b=0.1, t_min=1, t_max=1e4, per_decade=2),
         cli_json("theory", "viscoelastic", "--b", 0.1, "--t-min", 1, "--t-max", 1e4, "--per-decade", 2))
    with pytest.raises(ValueError, match="beta"):
        haff.theory.rough(r=0.8, beta=1.5)


def test_theory_from_a_run_configuration_matches_dash_dash_config(small_config_path):
    """haff.theory.*(config=...) and `haff theory ... --config FILE` take the same values from
    the run: here a heated gas of N = 300 at r = 0.8, A = 0.001, not the defaults (N = 500000)."""
    cfg = haff.Config.from_toml(small_config_path)
    run = haff.theory.run_parameters(cfg)
    assert run["gas"]["N"] == 300 and run["r"] == 0.8 and run["gas"]["A"] == 0.001
    same(haff.theory.steady(config=cfg), cli_json("theory", "steady", "--config", small_config_path))
    expected = cli_json("theory", "steady", "--r", 0.8, "--N", 300, "--A", 0.001, "--n", 0.02)
    same(haff.theory.steady(config=cfg), expected)
    assert haff.theory.steady(config=cfg)["Ts"] != haff.theory.steady(r=0.8)["Ts"]
    same(haff.theory.ode(config=cfg, tau=[0, 10, 20]),
         cli_json("theory", "ode", "--config", small_config_path, "--tau", "0,10,20"))
    # Given values win over the run's, as options do over --config.
    same(haff.theory.ode(config=cfg, r=0.9, tau=[0, 10]),
         cli_json("theory", "ode", "--config", small_config_path, "--r", 0.9, "--tau", "0,10"))
    same(haff.theory.table(config=cfg), cli_json("theory", "table", "--config", small_config_path))
    same(haff.theory.stability(config=cfg), cli_json("theory", "stability", "--config", small_config_path))
    # Free cooling: A = 0 from a run without a thermostat.
    fc = haff.example("free_cooling_quick")
    ode = haff.theory.ode(config=fc, tau=[0.0, 50.0])
    assert ode["inputs"]["A"] == 0.0 and ode["inputs"]["N"] == 2000 and ode["heating_rate"] == 0.0
    same(ode, cli_json("theory", "ode", "--config", os.path.join(haff._share.share_dir(), "configs",
                                                                  "free_cooling_quick.toml"), "--tau", "0,50"))
    assert ode["T"][1] < 0.05  # cooled, where the default heated gas would sit at its plateau


def test_a_required_parameter_is_named():
    with pytest.raises(ValueError, match="r is required"):
        haff.theory.steady()
    p = cli("theory", "steady", check=False)
    assert p.returncode == 1 and "--r is required" in p.stderr
