"""Chapter 6's verdicts, pinned: each reading's verdict for the port and the accurate
solution, and the cause they point to.  A test fails if any verdict changes."""
import numpy as np
import pytest
import sympy as sp

import rocketbook as rb
from rocketbook import paper
from rocketbook.reference import basic
from rocketbook.validation import readings

WATER_CAUSES = {
    "burn_time": "reproduced", "exhaust_velocity_start": "reproduced",
    "exhaust_velocity_end": "reproduced", "thrust_start": "reproduced",
    "thrust_end": "the text differs from its own program", "mass_start": "reproduced",
    "mass_end": "the text differs from its own program", "acceleration_start": "reproduced",
    "acceleration_end": "the text differs from its own program",
    "pressure_end": "the text differs from its own program",
    "temperature_start": "reproduced", "temperature_end": "the text differs from its own program",
    "kinetic_to_work_start": "reproduced",
    "burnout_height": "the text differs from its own program",
    "burnout_velocity": "the text differs from its own program",
    "apex_time": "the text differs from its own program",
    "apex_height": "the text differs from its own program",
    "best_fill_2atm": "reproduced", "best_fill_3atm": "reproduced", "best_fill_4atm": "reproduced",
}
GAS_CAUSES = {k: "reproduced" for k in paper.GAS_READINGS}
GAS_CAUSES.update(burn_time="the program's numerics",
                  burnout_height="the text differs from its own program")


def test_water_causes():
    best, _ = readings.port_best_fills(np.linspace(0.02, 0.9, 177))   # chapter 6's grid
    port = readings.water_values(basic.wrocket(), best)
    accurate = readings.paper_water_values()
    causes = {k: readings.classify(r, port[k], accurate[k]) for k, r in paper.WATER_READINGS.items()}
    assert causes == WATER_CAUSES


def test_the_port_stops_from_its_limit_fill_on():
    """port_best_fills' limit: the listing stops there, and ran at the grid point before;
    its best fill is one it ran at, below the limit."""
    fills = np.linspace(0.02, 0.9, 23)
    (best,), (limit,) = readings.port_best_fills(fills, pressures=(2e5,))
    i = int(np.flatnonzero(fills == limit)[0])
    x0 = paper.WATER["length"] * (1 - fills)
    with pytest.raises(basic.BasicError):
        basic.wrocket(p0=2e5, x0=x0[i])
    assert basic.wrocket(p0=2e5, x0=x0[i - 1]).apex.height > 0
    assert best < limit and best in fills


def test_gas_causes():
    port = readings.gas_values(basic.grocket(), basic.wrocket(), basic.grocket(p0=6e5).apex.height)
    accurate = readings.paper_gas_values()
    causes = {k: readings.classify(r, port[k], accurate[k]) for k, r in paper.GAS_READINGS.items()}
    assert causes == GAS_CAUSES


def test_classify_covers_every_combination():
    r = paper.Reading("x", 1.0, "", 0.05, "test")
    assert readings.classify(r, 1.0, 1.0) == "reproduced"
    assert readings.classify(r, 1.0, 2.0) == "the program's numerics"
    assert readings.classify(r, 2.0, 2.0) == "the text differs from its own program"
    assert readings.classify(r, 2.0, 1.0) == "the port misses, the accurate solution agrees"


def test_the_text_water_flight_is_not_the_listed_programs():
    """Port and accurate solution agree with each other to < 1 %, both far from 17 m."""
    port, acc = basic.wrocket(), rb.WaterRocket().fly()
    assert port.apex.height == pytest.approx(acc.apex.height, rel=0.01)
    assert port.burnout.velocity == pytest.approx(acc.burnout.velocity, rel=0.01)
    assert min(port.apex.height, acc.apex.height) > 17.5


def test_gas_burn_time_is_the_programs_stopping_rule():
    f = rb.GasRocket().fly(samples=4001)
    stop = int(np.argmax(f.pressure <= f.rocket.p_atm + 200))
    assert paper.GAS_READINGS["burn_time"].agrees(f.t[stop])
    assert not paper.GAS_READINGS["burn_time"].agrees(f.burnout.t)
    assert paper.GAS_READINGS["burn_time"].agrees(basic.grocket().burnout.t)


def test_entropy_of_the_vessel_gas():
    """d(P/rho^gamma)/dt = (gamma-1) S v (P_e - W_e)/(V0 rho^gamma): zero for a consistent exit,
    positive (warmer than the adiabat) for the paper's exit work while choked."""
    paper_f = rb.GasRocket().fly()
    cons_f = rb.GasRocket(consistent_energy=True).fly()
    r = rb.GasRocket()
    for f, warmer in ((paper_f, True), (cons_f, False)):
        adiabat = r.T0 * (f.pressure / r.p0) ** ((r.gamma - 1) / r.gamma)
        dev = f.temperature - adiabat
        if warmer:
            assert np.all(dev >= -1e-9) and dev[-1] > 1.0
        else:
            assert np.max(np.abs(dev)) < 1e-9 * r.T0
    K = paper_f.pressure / paper_f.density ** r.gamma
    choked = np.asarray(paper_f.choked, dtype=bool)
    assert np.all(np.diff(K[choked]) > 0)                        # grows while choked
    assert np.allclose(K[~choked], K[~choked][0], rtol=1e-9)     # constant once subsonic


def test_typo_of_6_3_contradicts_the_stated_ratio():
    from rocketbook.generated import gas_jet as gj
    g = sp.Rational(7, 5)
    printed = float((2 / (g + 1)) ** (g * (g - 1)))          # the paper's misprinted (6-3)
    correct = float(gj.critical_density_ratio(gamma=1.4))         # chapter 4's derivation
    reading = paper.GAS_READINGS["critical_density_ratio"]
    assert reading.agrees(correct) and not reading.agrees(printed)


def test_typo_of_3_1p_would_not_lift_the_rocket():
    f = rb.WaterRocket().fly()
    r = f.rocket
    printed = r.rho * r.nozzle_area * f.exhaust_velocity[0] / f.mass[0] - r.g
    assert printed < 0 < f.acceleration[0]
    assert paper.WATER_READINGS["acceleration_start"].agrees(f.acceleration[0])
