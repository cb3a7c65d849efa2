"""Prediction bands (rocketbook.measurements.bands): uncertainties as data, propagated through sweep."""
import functools
import math

import numpy as np
import pytest

import rocketbook as rb
from rocketbook.reference import asen2012
from rocketbook.measurements import bands

PSI = asen2012.PSI


@pytest.fixture(scope="module")
def course():
    rocket = bands.course_rocket().replace(launch_angle=90.0)
    mapping = functools.partial(bands.course_parameters, rocket)
    unc = {"gauge_pressure": bands.Uncertain(39.5 * PSI, 40.5 * PSI),
           "water_mass": bands.Uncertain(0.99, 1.01),
           "drag_coefficient": bands.Uncertain(0.25, 0.47, 0.35),
           "ambient_pressure": bands.Uncertain(82.8e3, 83.4e3, 83.0e3)}
    return rocket, mapping, unc


def test_uncertain_checks_and_samples():
    with pytest.raises(ValueError):
        bands.Uncertain(2.0, 1.0)
    with pytest.raises(ValueError):
        bands.Uncertain(1.0, 2.0, nominal=3.0)
    with pytest.raises(ValueError):
        bands.Uncertain(1.0, 2.0, distribution="lognormal")
    u = bands.Uncertain(1.0, 3.0)
    assert u.nominal == 2.0
    x = u.sample(np.random.default_rng(0), 20000)
    assert x.min() >= 1.0 and x.max() <= 3.0
    assert x.std() == pytest.approx(2.0 / math.sqrt(12), rel=0.02)
    y = bands.Uncertain(1.0, 3.0, distribution="normal").sample(
        np.random.default_rng(0), 20000)
    assert y.std() == pytest.approx(0.5, rel=0.02) and y.mean() == pytest.approx(2, abs=0.02)


def test_course_parameters_reproduce_the_verification_case():
    """Mapping the case's own measured inputs gives the case's rocket back."""
    case = asen2012.verification_case()
    rocket = bands.course_rocket()
    p = bands.course_parameters(rocket, case["p_gage"], 1.0, case["CD"], case["p_amb"])
    assert float(p["p0"]) == pytest.approx(case["p_abs"], rel=1e-12)
    assert float(p["p_atm"]) == pytest.approx(case["p_amb"], rel=1e-12)
    assert float(p["fill"]) == pytest.approx(0.5, rel=1e-12)        # 1 kg in 2 L
    assert float(p["air_density"]) == pytest.approx(case["rho_air_amb"], rel=1e-12)
    f = rocket.fly()
    # their first thrust, 2 C_d A_t (P - P_a), as chapter 11 asserts
    thrust0 = 2 * case["Cd"] * case["A_throat"] * (case["p_abs"] - case["p_amb"])
    assert f.thrust[0] == pytest.approx(thrust0, rel=1e-12)


def test_ambient_moves_absolute_pressure_but_not_gauge():
    rocket = bands.course_rocket()
    amb = np.array([82.8e3, 83.4e3])
    p = bands.course_parameters(rocket, 40 * PSI, 1.0, 0.4, amb)
    assert np.allclose(p["p0"] - p["p_atm"], 40 * PSI)
    assert np.allclose(np.diff(p["p0"]), np.diff(amb))
    assert p["air_density"][1] > p["air_density"][0]


def test_monte_carlo_is_reproducible_and_brackets_the_nominal(course):
    rocket, mapping, unc = course
    a = bands.monte_carlo(rocket, "apex_height", unc, mapping, n=200, seed=14)
    b = bands.monte_carlo(rocket, "apex_height", unc, mapping, n=200, seed=14)
    c = bands.monte_carlo(rocket, "apex_height", unc, mapping, n=200, seed=15)
    assert np.array_equal(a.samples, b.samples)
    assert not np.array_equal(a.samples, c.samples)
    assert a.low < a.median < a.high and a.low < a.nominal < a.high
    assert a.samples.shape == (200,) and a.levels == (5.0, 95.0)
    assert np.percentile(a.samples, 5) == a.low


def test_nominal_is_a_single_flight(course):
    rocket, mapping, unc = course
    band = bands.monte_carlo(rocket, "apex_height", unc, mapping, n=50, seed=1)
    nominal = {k: u.nominal for k, u in unc.items()}
    p = {k: float(v) for k, v in mapping(**nominal).items()}
    f = rocket.replace(**p).fly()
    assert band.nominal == pytest.approx(f.apex.height, rel=1e-6)


def test_fixed_inputs_give_a_band_of_zero_width(course):
    rocket, mapping, unc = course
    fixed = {k: bands.Uncertain(u.nominal, u.nominal) for k, u in unc.items()}
    band = bands.monte_carlo(rocket, "apex_height", fixed, mapping, n=20, seed=0)
    # exact by construction: the 20 draws of a range low = high are low + 0·u (bitwise the
    # nominal), and bands.predict flies bit-identical parameter rows once, so the samples and
    # the nominal are the same one-row sweep (not 20 rows against 1, whose matrix products a
    # BLAS kernel may round differently); a percentile of equal values is that value
    assert band.width == 0.0 and band.low == band.nominal


def test_one_at_a_time_directions_and_dominant(course):
    rocket, mapping, unc = course
    sw = bands.one_at_a_time(rocket, "apex_height", unc, mapping)
    assert list(sw) == list(unc)
    assert sw["gauge_pressure"][1] > sw["gauge_pressure"][0]     # more pressure, higher
    assert sw["drag_coefficient"][1] < sw["drag_coefficient"][0]  # more drag, lower
    assert bands.dominant(sw) == "drag_coefficient"
    assert bands.dominant({"a": (0, 1), "b": (3, 1), "c": (5, 5)}) == "b"
    # an input without uncertainty swings nothing
    unc2 = dict(unc, water_mass=bands.Uncertain(1.0, 1.0))
    sw2 = bands.one_at_a_time(rocket, "apex_height", unc2, mapping)
    # exact by construction: its low and high rows are bit-identical, and bands.predict flies
    # them as one row (two rows of one batch sit at different places in the collocation's
    # matrix products, which a BLAS kernel may round differently)
    assert sw2["water_mass"][0] == sw2["water_mass"][1]
    assert sw2["gauge_pressure"] == pytest.approx(sw["gauge_pressure"], rel=1e-12)


def test_monte_carlo_spread_matches_the_one_at_a_time_swings(course):
    """For small, nearly linear effects the variance adds: a check of both routes."""
    rocket, mapping, unc = course
    band = bands.monte_carlo(rocket, "apex_height", unc, mapping, n=800, seed=3)
    sw = bands.one_at_a_time(rocket, "apex_height", unc, mapping)
    sd = math.sqrt(sum((hi - lo) ** 2 / 12 for lo, hi in sw.values()))
    assert band.samples.std() == pytest.approx(sd, rel=0.1)


def test_sweep_stays_the_function_after_its_module_is_imported():
    # a fresh interpreter: rocketbook.measurements.bands imports the submodule rocketbook.models.sweep first
    import subprocess
    import sys
    code = ("import rocketbook.measurements.bands, rocketbook.models.sweep, rocketbook as rb; "
            "assert callable(rb.sweep), rb.sweep")
    subprocess.run([sys.executable, "-c", code], check=True)
