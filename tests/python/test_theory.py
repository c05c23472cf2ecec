"""haff.theory against `haff theory ... --json`: the same keys and bit-for-bit the same numbers,
scalar calls and numpy-array calls alike."""
import numpy as np
import pytest

import haff
from conftest import cli, cli_json


def same(python, json_value, where="result"):
    """Asserts that a haff.theory result equals the command line's JSON (lists as arrays, null
    as NaN), exactly."""
    if isinstance(json_value, dict):
        assert isinstance(python, dict), where
        assert sorted(python) == sorted(json_value), f"{where}: keys differ"
        for k in json_value:
            same(python[k], json_value[k], f"{where}.{k}")
    elif isinstance(json_value, list) and json_value and isinstance(json_value[0], dict):
        assert len(python) == len(json_value), where
        for i, (a, b) in enumerate(zip(python, json_value)):
            same(a, b, f"{where}[{i}]")
    elif isinstance(json_value, list):
        expected = np.array([np.nan if v is None else v for v in json_value], dtype=float)
        got = np.asarray(python, dtype=float)
        assert got.shape == expected.shape, where
        assert np.array_equal(got, expected, equal_nan=True), f"{where}: {got} != {expected}"
    else:
        assert python == json_value or (json_value is None and python is None), f"{where}: {python!r} != {json_value!r}"


def test_steady_matches_cli():
    expected = cli_json("theory", "steady", "--d", 3, "--n", 0.02, "--r", 0.8, "--A", 0.001, "--N", 500000)
    same(haff.theory.steady(d=3, n=0.02, r=0.8, A=0.001, N=500000), expected)


def test_steady_defaults_are_the_cli_defaults():
    same(haff.theory.steady(r=0.85), cli_json("theory", "steady", "--r", 0.85))


def test_steady_2d_nonlinear_matches_cli():
    expected = cli_json("theory", "steady", "--d", 2, "--n", 0.05, "--r", 0.7, "--A", 0.01, "--N", 1000,
                        "--sonine", "nonlinear", "--sigma", 1.5, "--mass", 2)
    same(haff.theory.steady(d=2, n=0.05, r=0.7, A=0.01, N=1000, sonine="nonlinear", sigma=1.5, mass=2), expected)


def test_steady_over_an_array_of_r_gives_the_cli_numbers_per_element():
    rs = np.array([0.7, 0.8, 0.9, 0.95])
    out = haff.theory.steady(r=rs, n=0.03)
    assert out["Ts"].shape == (4,)
    for i, r in enumerate(rs):
        one = cli_json("theory", "steady", "--r", repr(float(r)), "--n", 0.03)
        assert out["Ts"][i] == one["Ts"]
        assert out["a2"][i] == one["a2"]
        assert out["inputs"]["n"][i] == one["inputs"]["n"]
    assert out["inputs"]["sonine"] == "linear"


def test_broadcasting_two_arrays():
    out = haff.theory.steady(r=np.array([[0.8], [0.9]]), A=np.array([0.001, 0.002, 0.004]))
    assert out["Ts"].shape == (2, 3)
    assert out["Ts"][1, 2] == haff.theory.steady(r=0.9, A=0.004)["Ts"]
    # More heating, hotter steady state: the arrays are not mixed up.
    assert np.all(np.diff(out["Ts"], axis=1) > 0)


def test_a2_matches_cli():
    same(haff.theory.a2(r=[0.6, 0.8, 0.9], d=2), cli_json("theory", "a2", "--d", 2, "--r", "0.6,0.8,0.9"))
    same(haff.theory.a2(), cli_json("theory", "a2"))


def test_ode_matches_cli():
    same(haff.theory.ode(r=0.8, T0=1.0), cli_json("theory", "ode", "--r", 0.8))
    same(haff.theory.ode(r=0.9, tau=[0, 5, 50], a2_evolution="relaxing", a2_initial=0.01, A=0.0),
         cli_json("theory", "ode", "--r", 0.9, "--tau", "0,5,50", "--a2-evolution", "relaxing",
                  "--a2-initial", 0.01, "--A", 0))
    same(haff.theory.ode(r=0.85, t=[0, 10, 100]), cli_json("theory", "ode", "--r", 0.85, "--t", "0,10,100"))


def test_ode_over_r_stacks_histories():
    out = haff.theory.ode(r=np.array([0.8, 0.9]), tau=[0, 100, 400])
    assert out["T"].shape == (2, 3)
    assert np.array_equal(out["T"][1], haff.theory.ode(r=0.9, tau=[0, 100, 400])["T"])


def test_haff_law_matches_cli():
    same(haff.theory.haff(r=0.9, tau=[0, 10, 100]), cli_json("theory", "haff", "--r", 0.9, "--tau", "0,10,100"))
    same(haff.theory.haff(r=1.0), cli_json("theory", "haff", "--r", 1.0))  # t0 is null (infinite)


def test_vacf_matches_cli():
    same(haff.theory.vacf(r=0.8, tau_w=[0, 50], tau=[50, 100, 200]),
         cli_json("theory", "vacf", "--r", 0.8, "--tau-w", "0,50", "--tau", "50,100,200"))
    same(haff.theory.vacf(r=0.9, model="maxwell", closure="none", A=0.0),
         cli_json("theory", "vacf", "--r", 0.9, "--model", "maxwell", "--closure", "none", "--A", 0))


def test_stability_matches_cli():
    same(haff.theory.stability(r=0.9), cli_json("theory", "stability", "--r", 0.9))
    same(haff.theory.stability(r=0.8, L=200.0, n=0.05), cli_json("theory", "stability", "--r", 0.8, "--L", 200,
                                                                  "--n", 0.05))


def test_bad_parameters_raise_the_cli_message():
    p = cli("theory", "vacf", "--r", 0.8, "--model", "soft", check=False)
    assert p.returncode != 0
    with pytest.raises(ValueError, match="--model soft is not one of hard-sphere, maxwell") as e:
        haff.theory.vacf(r=0.8, model="soft")
    assert str(e.value) in p.stderr
    with pytest.raises(ValueError, match="--sonine"):
        haff.theory.steady(r=0.8, sonine="cubic")
    with pytest.raises(ValueError):
        haff.theory.steady(r=0.8, d=4)


def test_mixture_matches_cli():
    same(haff.theory.mixture(mass_ratio=4, x1=0.5, r11=0.8, r22=0.8, r12=0.8, A=0.001),
         cli_json("theory", "mixture", "--mass-ratio", 4, "--x1", 0.5, "--r11", 0.8, "--r22", 0.8, "--r12", 0.8,
                  "--A", 0.001))
    same(haff.theory.mixture(d=2, n=0.05, mass_ratio=2, size_ratio=2, x1=0.3, r=0.9, r12=0.85, N=1000, sigma=1.5,
                             mass=2, force_reference_mass=3),
         cli_json("theory", "mixture", "--d", 2, "--n", 0.05, "--mass-ratio", 2, "--size-ratio", 2, "--x1", 0.3,
                  "--r", 0.9, "--r12", 0.85, "--N", 1000, "--sigma", 1.5, "--mass", 2, "--force-reference-mass", 3))


def test_mixture_keys_and_limits():
    out = haff.theory.mixture(mass_ratio=4, r=0.8)
    for key in ("temperature_ratio_hcs", "temperature_ratio_heated_force", "temperature_ratio_heated_velocity",
                "cooling_rate", "temperature_ratio_hcs_sonine", "a2_1_hcs_sonine", "inputs"):
        assert key in out
    assert out["temperature_ratio_hcs"] > 1.0  # the heavy species is the hotter one
    assert out["temperature_ratio_heated_force"] < 1.0 < out["temperature_ratio_heated_velocity"]
    # The mass ratio swapped gives the inverse ratio.
    swapped = haff.theory.mixture(mass_ratio=0.25, r=0.8)
    assert abs(out["temperature_ratio_hcs"] * swapped["temperature_ratio_hcs"] - 1.0) < 1e-13
    # The elastic control: equipartition; no steady temperatures (null on the command line, NaN here).
    elastic = haff.theory.mixture(mass_ratio=4, size_ratio=2, r=1.0)
    assert elastic["temperature_ratio_hcs"] == 1.0
    assert elastic["temperature_ratio_heated_velocity"] == 1.0
    assert elastic["T1_heated_force"] is None


def test_mixture_over_an_array_of_mass_ratios():
    mu = np.array([1.0, 2.0, 4.0])
    out = haff.theory.mixture(mass_ratio=mu, r=0.8)
    assert out["temperature_ratio_hcs"].shape == (3,)
    assert out["temperature_ratio_hcs"][0] == 1.0
    assert np.all(np.diff(out["temperature_ratio_hcs"]) > 0)
    assert out["temperature_ratio_hcs"][2] == haff.theory.mixture(mass_ratio=4.0, r=0.8)["temperature_ratio_hcs"]


def test_mixture_bad_parameters_raise_the_cli_message():
    p = cli("theory", "mixture", "--r11", 0.9, "--r12", 0.9, check=False)
    assert p.returncode != 0
    with pytest.raises(ValueError, match="--r22") as e:
        haff.theory.mixture(r11=0.9, r12=0.9)
    assert str(e.value) in p.stderr
    with pytest.raises(ValueError, match="x_1 = 1.5"):
        haff.theory.mixture(r=0.9, x1=1.5)


def test_shear_matches_cli():
    same(haff.theory.shear(r=0.7), cli_json("theory", "shear", "--r", 0.7))
    same(haff.theory.shear(d=2, r=0.5, n=0.05, model="grad-nonlinear", density_model="chi", a=0.01),
         cli_json("theory", "shear", "--d", 2, "--r", 0.5, "--n", 0.05, "--model", "grad-nonlinear",
                  "--density-model", "chi", "--a", 0.01))
    same(haff.theory.shear(r=1.0, model="bgk", a=0.001, T=1.0),
         cli_json("theory", "shear", "--r", 1, "--model", "bgk", "--a", 0.001, "--T", 1))


def test_shear_keys_and_the_energy_balance():
    out = haff.theory.shear(d=3, r=0.7, density_model="boltzmann")
    for key in ("a_star", "P_xx", "P_yy", "P_zz", "P_xy", "eta_star", "zeta_star", "inputs"):
        assert key in out
    assert out["a_star"] * out["P_xy"] == pytest.approx(-1.5 * out["zeta_star"], abs=1e-14)
    assert out["P_xx"] + out["P_yy"] + out["P_zz"] == pytest.approx(3.0, abs=1e-14)
    assert haff.theory.shear(d=2, r=0.7)["P_zz"] is None


def test_shear_over_an_array_of_r():
    rs = np.array([0.5, 0.7, 0.9])
    out = haff.theory.shear(r=rs, model="bgk", a=0.02)
    assert out["eta_star"].shape == (3,)
    for i, r in enumerate(rs):
        one = cli_json("theory", "shear", "--r", repr(float(r)), "--model", "bgk", "--a", 0.02)
        assert out["eta_star"][i] == one["eta_star"]
        assert out["a2"][i] == one["a2"]
        assert out["steady"]["T"][i] == one["steady"]["T"]


def test_shear_bad_parameters_raise_the_cli_message():
    p = cli("theory", "shear", "--r", 0.7, "--model", "burnett", check=False)
    assert p.returncode != 0
    with pytest.raises(ValueError, match="--model burnett is not one of grad, grad-nonlinear, bgk") as e:
        haff.theory.shear(r=0.7, model="burnett")
    assert str(e.value) in p.stderr
    with pytest.raises(ValueError, match="--density-model"):
        haff.theory.shear(r=0.7, density_model="dense")
    with pytest.raises(ValueError, match="needs a shear rate"):
        haff.theory.shear(r=0.7, T=1.0)
