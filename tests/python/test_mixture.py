"""A mixture through the Python module: data/configs/binary_mixture.toml loads, runs, and its
species_temperature and species_velocity_moments come back labelled by species, with the mixture's
temperature sum_s x_s T_s and the heavy species hotter in the cooling state (docs/dsmc.md,
"Mixtures")."""
import os

import numpy as np
import pytest

import haff

xr = pytest.importorskip("xarray")


@pytest.fixture(scope="module")
def result():
    path = os.path.join(os.environ["HAFF_SOURCE_DIR"], "data", "configs", "binary_mixture.toml")
    cfg = haff.Config.from_toml(path).set("system.N", 2000).set("ensemble.realisations", 2)
    return haff.run(cfg)


def test_species_temperature_is_labelled_by_species(result):
    s = result.observables["species_temperature"]
    assert s.value.shape == (61, 2)
    ds = s.to_xarray()
    assert ds["value"].dims == ("tau", "component")
    assert list(ds["component"].values) == ["heavy", "light"]
    # The mixture's temperature is the mole-fraction mean of the species' (x = 1/2 each).
    T = result.observables["temperature"].value
    assert np.allclose(T, 0.5 * (s.value[:, 0] + s.value[:, 1]), rtol=1e-12)
    # The heavy species stays hotter as the gas cools (T1/T2 = 1.33 by DSMC, 1.34 in theory).
    late = ds["value"].sel(tau=slice(20.0, None))
    assert np.all(late.sel(component="heavy").values > 1.15 * late.sel(component="light").values)


def test_species_velocity_moments_have_a_species_axis(result):
    m = result.observables["species_velocity_moments"].to_xarray()
    assert m["value"].dims == ("tau", "species", "component")
    assert list(m["component"].values) == ["<c^2>_s", "<c^4>_s", "a2_s"]
    assert "heavy, light" in m.attrs["description"]
