"""haff.run, Result.write and haff.read against `haff run` of the same configuration."""
import os
import signal
import threading
import time

import h5py
import numpy as np
import pytest

import haff
from conftest import cli
from h5compare import SCIENCE, differences


def same_as_file(got, path):
    """Asserts that {dataset path: array} holds every science dataset of the file, bit for bit.
    h5py visits an object once, so of the hard links in /particles/all (position/step,
    velocity/step and box/edges/step are one dataset) it names one; each is looked up by path."""
    visited = []
    with h5py.File(path, "r") as f:
        f.visititems(lambda name, obj: visited.append(name)
                     if isinstance(obj, h5py.Dataset) and name.split("/")[0] in SCIENCE else None)
        assert set(visited) <= set(got), sorted(set(visited) - set(got))
        for name, value in got.items():
            assert name in f, f"{name} is not in the file"
            expected = f[name][()]
            a = np.asarray(value)
            assert a.dtype == expected.dtype and a.shape == expected.shape, name
            assert a.tobytes() == expected.tobytes(), name
    assert len(got) >= 50


@pytest.fixture(scope="module")
def cli_file(tmp_path_factory):
    here = os.path.dirname(os.path.abspath(__file__))
    out = tmp_path_factory.mktemp("cli") / "cli.h5"
    cli("run", os.path.join(here, "small_heated.toml"), "-o", out, "--quiet", "--set", "production.r=0.85")
    return str(out)


@pytest.fixture(scope="module")
def result():
    here = os.path.dirname(os.path.abspath(__file__))
    return haff.run(haff.Config.from_toml(os.path.join(here, "small_heated.toml")).set("production.r", 0.85))


def test_write_gives_the_file_haff_run_writes(result, cli_file, tmp_path):
    out = result.write(tmp_path / "python.h5")
    assert differences(cli_file, out) == []


def test_arrays_are_the_datasets_of_the_file(result, cli_file):
    same_as_file(result.datasets(), cli_file)
    T = result.observables["temperature"]
    assert T.value.shape == T.tau.shape == T.error.shape
    assert T.value_per_realisation.shape == (3,) + T.tau.shape
    assert np.array_equal(T.realisation, [0, 1, 2])
    assert result["observables/temperature/value"] is T.value
    C = result.dynamics["velocity_autocorrelation_normalised"]
    assert C.value.shape == (len(C.waiting_time), len(C.lag_time))
    assert result.particles["position/value"].shape == (1, 300, 3)


def test_threads_do_not_change_the_result(result, tmp_path):
    here = os.path.dirname(os.path.abspath(__file__))
    config = haff.Config.from_toml(os.path.join(here, "small_heated.toml")).set("production.r", 0.85)
    two = haff.run(config, threads=2)
    assert differences(result.write(tmp_path / "one.h5"), two.write(tmp_path / "two.h5")) == []
    assert config["ensemble.threads"] == 1  # run() did not change the caller's configuration


def test_read_round_trip(cli_file, tmp_path):
    back = haff.read(cli_file)
    same_as_file(back.datasets(), cli_file)
    assert back.provenance["seed"] == 7
    assert back.config["production.r"] == 0.85
    again = back.write(tmp_path / "again.h5")
    assert differences(cli_file, again) == []


def test_write_refuses_an_existing_file_unless_forced(result, tmp_path):
    path = tmp_path / "r.h5"
    result.write(path)
    with pytest.raises(Exception, match="exists"):
        result.write(path)
    result.write(path, force=True)


def test_a_dict_configuration_runs():
    r = haff.run({"system": {"d": 2, "N": 100, "n": 0.05, "seed": 1},
                  "equilibration": {"tau": 1.0},
                  "production": {"r": 0.9, "tau_max": 2.0},
                  "sampling": {"observables": ["time", "temperature"], "two_time": [],
                               "tau": {"spacing": "linear", "start": 0.0, "points": 3}}})
    T = r.observables["temperature"]
    assert np.array_equal(T.tau, [0.0, 1.0, 2.0])
    assert np.all(T.value[1:] < T.value[0])  # free cooling at r = 0.9 cools


def test_progress_callback_and_bar(small_config_path, capsys):
    reports = []
    config = haff.Config.from_toml(small_config_path).set("production.tau_max", 200.0)
    haff.run(config, progress=reports.append, progress_interval=0.0)
    assert reports, "no progress report in a run of several hundred milliseconds"
    assert all(0.0 <= p["fraction"] <= 1.0 for p in reports)
    assert {"finished", "realisations", "running", "eta_s", "collisions_per_s"} <= set(reports[-1])
    haff.run(config, progress=True)
    assert "haff run (3 realisations)" in capsys.readouterr().err


def test_an_exception_in_the_progress_callback_stops_the_run(small_config_path):
    config = haff.Config.from_toml(small_config_path).set("production.tau_max", 1e6)

    def stop(p):
        raise RuntimeError("stop here")
    started = time.monotonic()
    with pytest.raises(RuntimeError, match="stop here"):
        haff.run(config, progress=stop, progress_interval=0.0)
    assert time.monotonic() - started < 60.0  # tau_max = 1e6 would take hours


def test_ctrl_c_interrupts_the_run(small_config_path):
    config = haff.Config.from_toml(small_config_path).set("production.tau_max", 1e6).set("ensemble.threads", 2)
    timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT))
    started = time.monotonic()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            haff.run(config)
    finally:
        timer.cancel()
    assert time.monotonic() - started < 60.0
    # The module still works after the interrupt.
    assert haff.run(haff.Config.from_toml(small_config_path)).realisations == [0, 1, 2]


def test_run_rejects_what_is_not_a_configuration():
    with pytest.raises(TypeError, match="haff.Config"):
        haff.run(42)
