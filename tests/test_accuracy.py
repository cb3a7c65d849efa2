"""The accuracy contract (rocketbook.numerics.integrate.CONTRACT): the cases that once went silently
wrong, the error estimate, and a clear error where the target cannot be met."""
import warnings

import numpy as np
import pytest

import rocketbook as rb
from rocketbook.numerics import integrate
from rocketbook.reference.quadpack import water_quadrature
from rocketbook.reference.ivp import gas_solve_ivp, water_solve_ivp


def quiet_fly(rocket, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        return rocket.fly(**kw)


# Found as a new user would (issue 7): a fixed 32-node rule gave 174.22 m for dry_mass=1e-3
# (the accurate 174.365 m), 339.5 m for 1e-5 (about 538 m) with a false note that the rocket
# "sank back below the pad", and 5e-5 off for a light, full bottle in vacuum.
@pytest.mark.parametrize("kw", [dict(dry_mass=1e-3), dict(dry_mass=1e-5),
                                dict(p_atm=0.0, fill=0.9, dry_mass=0.01)])
def test_light_bottles_are_accurate(kw):
    r = rb.WaterRocket(**kw)
    f = quiet_fly(r)
    ref = water_solve_ivp(r, rtol=1e-13)
    quad = water_quadrature(r)
    assert f.apex.height == pytest.approx(ref["apex_height"], rel=1e-9)
    for key, mine in (("burnout_t", f.burnout.t), ("burnout_velocity", f.burnout.velocity),
                      ("burnout_height", f.burnout.height)):
        assert mine == pytest.approx(ref[key], rel=1e-9), key
        assert mine == pytest.approx(quad[key], rel=1e-9), key
    assert not any("sank" in note for note in f.notes)
    assert f.error_estimate <= integrate.CONTRACT


def test_the_light_bottles_apex_is_what_it_should_be():
    assert rb.WaterRocket(dry_mass=1e-3).fly().apex.height == pytest.approx(174.365, abs=5e-4)
    assert rb.WaterRocket(dry_mass=1e-5).fly().apex.height == pytest.approx(538.03, abs=5e-3)


def test_sweep_gives_the_same_as_fly_on_hard_cases():
    masses = np.array([0.06, 1e-3, 1e-4, 1e-5])
    swept = rb.sweep(rb.WaterRocket(), dry_mass=masses)
    one_by_one = [rb.WaterRocket(dry_mass=float(m)).fly().apex.height for m in masses]
    assert np.allclose(swept, one_by_one, rtol=1e-11)


@pytest.mark.parametrize("model,kw", [
    ("water", {}), ("water", dict(dry_mass=1e-5)), ("water", dict(fill=0.5)),
    ("gas", {}), ("gas", dict(p0=1.01e5)), ("gas", dict(p0=20e5, gamma=1.05))])
def test_the_estimate_bounds_the_error(model, kw):
    """The reported estimate is at least the actual error, measured against the result of a
    much finer fixed rule (64 nodes on each graded panel, three halvings)."""
    cls = rb.WaterRocket if model == "water" else rb.GasRocket
    r = cls(**kw)
    f = r.fly()
    p = {k: np.atleast_1d(np.asarray(v, dtype=float) if not isinstance(v, bool) else v)
         for k, v in r.params().items()}
    mod = __import__(f"rocketbook.models.{model}", fromlist=["solve_batch"])
    sol, q = mod.solve_batch(mod.validate(p) if model == "gas" else p)
    exact = mod._level(q, 64)(3, np.array([0]))
    actual = max(abs(float(sol[k][0]) - float(exact[k][0])) / integrate.scales(exact)[k][0]
                 for k in integrate.QUANTITIES)
    assert actual <= max(10 * f.error_estimate, 1e-13)


def test_a_rocket_the_solver_cannot_resolve_raises_a_clear_error(monkeypatch):
    monkeypatch.setattr(integrate, "TOLERANCE", -1.0)      # a target no estimate meets
    with pytest.raises(integrate.ConvergenceError,
                       match=r"relative accuracy -1 for WaterRocket\(p0=200000, fill=0\.2"):
        rb.WaterRocket().fly()
    with pytest.raises(integrate.ConvergenceError, match=r"GasRocket\(p0=300000"):
        rb.sweep(rb.GasRocket(), p0=[3e5, 4e5])


def test_converge_refines_only_the_rows_that_need_it():
    calls = []

    def solve(level, idx):
        calls.append((level, tuple(idx)))
        # row 1 converges only at level 3: its value moves by 10**-level
        value = np.where(idx == 1, 1.0 + 10.0**-(3 * level), 1.0)
        out = {k: value.copy() for k in integrate.QUANTITIES}
        out.update(V_scale=np.ones(len(idx)), X_scale=np.ones(len(idx)))
        return out

    out = integrate.converge(solve, 3, tol=1e-8)
    assert calls[:2] == [(0, (0, 1, 2)), (1, (0, 1, 2))]
    assert all(rows == (1,) for _, rows in calls[2:])
    assert list(out["level"]) == [1, 4, 1]
    assert np.all(out["error_estimate"] <= 1e-8)


def test_nan_is_never_accepted():
    def solve(level, idx):
        out = {k: np.full(len(idx), np.nan) for k in integrate.QUANTITIES}
        out.update(V_scale=np.ones(len(idx)), X_scale=np.ones(len(idx)))
        return out
    with pytest.raises(integrate.ConvergenceError, match="row 0"):
        integrate.converge(solve, 1, max_level=2)


@pytest.mark.parametrize("kw", [dict(p_atm=0.0, gamma=1.05, dry_mass=1e-4),
                                dict(p_atm=0.0, p0=20e5, dry_mass=1e-5)])
def test_vacuum_gas_rocket_whose_apex_comes_long_after_its_jet_is_spent(kw):
    """In vacuum the jet never ends; the model cuts it where its remaining impulse is
    negligible (its density there would otherwise underflow long before the apex)."""
    r = rb.GasRocket(**kw)
    f = quiet_fly(r)
    ref = gas_solve_ivp(r, rtol=1e-13)
    assert f.apex.height == pytest.approx(ref["apex_height"], rel=1e-9)
    assert f.apex.t == pytest.approx(ref["apex_t"], rel=1e-9)
    assert f.burnout.t < f.apex.t and f.burnout.velocity > 0
    assert any("p_atm = 0" in note for note in f.notes)
