"""haff.Config: the schema, defaults and error messages of `haff run`."""
import json
import os

import pytest

import haff
from conftest import SOURCE_DIR, cli


def cli_config(path, *sets):
    args = ["run", path, "--check", "--json"]
    for s in sets:
        args += ["--set", s]
    return json.loads(cli(*args).stdout)


def test_from_toml_resolves_as_haff_run_check(small_config_path):
    assert haff.Config.from_toml(small_config_path).to_dict() == cli_config(small_config_path)


def test_every_example_configuration_loads_as_on_the_command_line():
    configs = os.path.join(SOURCE_DIR, "data", "configs")
    names = sorted(f for f in os.listdir(configs) if f.endswith(".toml"))
    assert len(names) >= 3
    for name in names:
        path = os.path.join(configs, name)
        assert haff.Config.from_toml(path).to_dict() == cli_config(path), name


def test_dict_gives_the_same_configuration_as_the_file():
    tables = {"system": {"d": 2, "N": 400, "n": 0.05, "seed": 3},
              "production": {"r": 0.9, "tau_max": 10.0},
              "sampling": {"observables": ["time", "temperature"], "tau": {"spacing": "linear", "points": 11}},
              "ensemble": {"realisations": 2}}
    text = """[system]\nd = 2\nN = 400\nn = 0.05\nseed = 3\n[production]\nr = 0.9\ntau_max = 10.0\n
[sampling]\nobservables = ["time", "temperature"]\n[sampling.tau]\nspacing = "linear"\npoints = 11\n
[ensemble]\nrealisations = 2\n"""
    assert haff.Config(tables).to_dict() == haff.Config.from_string(text).to_dict()
    # Keys not given take the schema's defaults.
    assert haff.Config(tables)["initial.T0"] == 1.0


def test_set_overrides_one_key_as_dash_dash_set(small_config_path):
    c = haff.Config.from_toml(small_config_path)
    c.set("production.r", 0.85).set("sampling.tau_w", [0.0, 2.5])
    assert c["production.r"] == 0.85
    assert c.to_dict() == cli_config(small_config_path, "production.r=0.85", "sampling.tau_w=[0.0, 2.5]")
    assert c.overrides == ["production.r=0.85", "sampling.tau_w=[0.0, 2.5]"]


def test_errors_name_the_key_as_the_command_line_does(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[system]\nd = 4\nN = 100\nn = 0.02\n[production]\nr = 1.5\ntau_max = 10.0\n"
                   "[sampling]\nobservables = [\"temperature\", \"no_such_observable\"]\n")
    p = cli("run", bad, "--check", check=False)
    assert p.returncode == 1
    with pytest.raises(haff.ConfigError) as e:
        haff.Config.from_toml(bad)
    errors = e.value.errors
    assert len(errors) >= 3
    assert any("system.d" in x for x in errors)
    assert any("production.r" in x for x in errors)
    for x in errors:
        assert x in p.stderr, f"{x!r} is not what haff run says:\n{p.stderr}"
    assert isinstance(e.value, ValueError)


def test_a_bad_set_is_named_when_the_configuration_is_checked(small_config_path):
    """As with --set on the command line, set() only records an override: the whole
    configuration is checked when it is next read, checked or run, naming the key."""
    c = haff.Config.from_toml(small_config_path)
    c.set("production.r", 1.5)
    cli_errors = cli("run", small_config_path, "--check", "--set", "production.r=1.5", check=False).stderr
    with pytest.raises(haff.ConfigError, match="production.r") as e:
        c.check()
    assert all(x in cli_errors for x in e.value.errors)
    with pytest.raises(haff.ConfigError, match="production.r"):
        c["production.r"]
    with pytest.raises(haff.ConfigError, match="production.r"):
        haff.run(c)
    c.set("production.r", 0.85)  # a later set of the key replaces the bad one
    assert c["production.r"] == 0.85 and c.overrides == ["production.r=0.85"]


def test_update_checks_once_and_leaves_the_configuration_unchanged_on_an_error(small_config_path):
    c = haff.Config.from_toml(small_config_path)
    before = c.to_dict()
    with pytest.raises(haff.ConfigError, match="production.rr"):
        c.update({"production.r": 0.85, "production.rr": 0.5})
    assert c.to_dict() == before and c.overrides == []
    c.update({"production": {"r": 0.85}, "system.N": 200})
    assert c["production.r"] == 0.85 and c["system.N"] == 200


def test_dict_errors_name_the_key():
    with pytest.raises(haff.ConfigError, match="system.N"):
        haff.Config({"system": {"N": -5, "n": 0.02}, "production": {"r": 0.9, "tau_max": 1.0}})
    with pytest.raises(TypeError, match="system.N"):
        haff.Config({"system": {"N": object()}})


def test_missing_file_is_a_file_not_found_error(tmp_path):
    missing = tmp_path / "none.toml"
    with pytest.raises(FileNotFoundError, match="cannot read the configuration file") as e:
        haff.Config.from_toml(missing)
    assert e.value.filename == str(missing)
