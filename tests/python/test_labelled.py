"""Labelled results: Series.to_xarray() / Result.to_xarray() (python3-xarray) and to_pandas()
hold the very numbers of the arrays, on named dimensions (tau or t, realisation, component,
waiting time and lag) with the series' units and descriptions as attributes; and the notebook
views (_repr_html_)."""
import numpy as np
import pytest

import haff

xr = pytest.importorskip("xarray")
pd = pytest.importorskip("pandas")


@pytest.fixture(scope="module")
def result():
    cfg = haff.Config.from_toml(__file__.replace("test_labelled.py", "small_heated.toml"))
    return haff.run(cfg)


def test_series_to_xarray_on_the_tau_grid(result):
    T = result.observables["temperature"]
    ds = T.to_xarray()
    assert ds["value"].dims == ("tau",)
    assert np.array_equal(ds["tau"].values, T.tau) and np.array_equal(ds["time"].values, T.time)
    assert np.array_equal(ds["value"].values, T.value) and np.array_equal(ds["error"].values, T.error, equal_nan=True)
    assert ds["value_per_realisation"].dims == ("realisation", "tau")
    assert list(ds["realisation"].values) == [0, 1, 2]
    assert np.array_equal(ds["value_per_realisation"].values, T.value_per_realisation)
    assert ds.attrs["units"] == "mass length^2 / time^2" and "granular temperature" in ds.attrs["description"]
    assert ds["value"].attrs["units"] == ds.attrs["units"]
    # The mean over realisations of the labelled records is the stored mean.
    assert np.allclose(ds["value_per_realisation"].mean("realisation").values, T.value, rtol=1e-13)


def test_vectors_the_t_grid_two_time_functions_and_histograms(result):
    m = result.observables["velocity_moments"].to_xarray()
    assert m["value"].dims == ("tau", "component")
    assert list(m["component"].values) == ["<c^2>", "<c^4>", "a2"]
    assert np.array_equal(m["value"].sel(component="a2").values, result.observables["velocity_moments"].value[:, 2])
    t = result.observables["t_grid/temperature"].to_xarray()
    assert t["value"].dims == ("t",) and t.attrs["clock"] == "t"
    assert np.array_equal(t["tau"].values, result.observables["t_grid/temperature"].tau, equal_nan=True)
    C = result.dynamics["velocity_autocorrelation"].to_xarray()
    assert C["value"].dims == ("waiting_time", "lag_time")
    assert list(C["waiting_time"].values) == [0.0, 5.0]
    h = result.observables["velocity_histogram/speed"].to_xarray()
    assert h["value"].dims == ("tau", "bin") and h["bin"].size == 20


def test_result_to_xarray_and_to_pandas(result):
    ds = result.to_xarray()
    assert ds["temperature"].dims == ("tau",)
    assert ds["collision_rate"].dims == ("tau",)
    assert ds["temperature/per_realisation"].dims == ("realisation", "tau")
    assert ds["velocity_moments"].dims == ("tau", "velocity_moments/component")
    assert ds["t_grid/temperature"].dims == ("t",)
    assert ds["velocity_autocorrelation"].dims == ("velocity_autocorrelation/waiting_time",
                                                   "velocity_autocorrelation/lag_time")
    assert np.array_equal(ds["temperature"].values, result.observables["temperature"].value)
    assert ds["temperature"].attrs["units"] == "mass length^2 / time^2"
    assert "config_toml" in ds.attrs
    frame = result.to_pandas()
    assert frame.index.name == "tau" and np.array_equal(frame.index.values, result.observables["temperature"].tau)
    assert np.array_equal(frame["temperature"].values, result.observables["temperature"].value)
    assert "temperature_error" in frame and "time" in frame
    s = result.observables["velocity_moments"].to_pandas()
    assert list(s.index.names) == ["tau", "component"] and len(s) == 21 * 3


def test_notebook_views(result):
    html = result._repr_html_()
    assert "temperature" in html and "3 realisations" in html and "<table>" in html
    assert "granular temperature" in result.observables["temperature"]._repr_html_()
