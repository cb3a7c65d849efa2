"""The stand's response, its identification from a record, and the held rocket."""
import numpy as np
import pytest
from scipy.integrate import solve_ivp

import rocketbook as rb
from rocketbook.measurements import stand
from rocketbook.measurements.data import SAMPLE_RATE, multiyear_static_tests, static_tests


def test_high_pass_against_an_ode_solution_of_a_smooth_force():
    # an independent solution of y' = x' - y/τ by an adaptive integrator
    tau = 0.3
    t = np.linspace(0, 1.5, 3001)

    def x(s):
        return 150 * np.sin(np.pi * np.clip(s, 0, 0.2) / 0.2) ** 2 + 9.8 * (s > 0.2)

    def dx(s):
        return (150 * np.pi / 0.2 * np.sin(2 * np.pi * s / 0.2)) * (s < 0.2)

    ref = solve_ivp(lambda s, y: dx(s) - y / tau, (0, 0.2), [0.0], t_eval=t[t <= 0.2],
                    rtol=1e-11, atol=1e-11)
    y = stand.high_pass(t, np.where(t > 0.2, 9.8, x(t)), tau)
    inside = t <= 0.2
    # second-order accurate for a smooth force: error ~ (dt)² x''
    assert np.allclose(y[inside], ref.y[0], atol=2e-3)


def test_high_pass_forgets_a_step_and_keeps_the_identity():
    t = np.arange(0, 8, 1 / SAMPLE_RATE)
    x = np.where(t > 0.1, 9.8, 0.0)
    y = stand.high_pass(t, x, 0.3)
    assert abs(y[-1]) < 1e-9                              # forgotten
    assert np.trapezoid(y, t) == pytest.approx(0.3 * 9.8, rel=1e-3)   # ∫y = τ W_l
    assert np.array_equal(stand.high_pass(t, x, np.inf), x - x[0])   # an ideal stand
    with pytest.raises(ValueError, match="tau"):
        stand.high_pass(t, x, 0.0)


def test_identification_recovers_a_known_time_constant():
    """A synthetic record: a known force through a known stand, plus noise."""
    rng = np.random.default_rng(1)
    firing = stand.static_firing(rb.WaterRocket(p0=3.6e5, p_atm=8.34e4, fill=0.5,
                                                bottle_area=0.00866, length=0.231,
                                                nozzle_area=3.46e-4, air_pulse=True),
                                 duration=6.0, lead=1.0)
    for tau in (0.25, 0.4):
        reading = firing.reading(tau) + rng.normal(0, 0.05, firing.t.size)
        record = type(static_tests()[0])(name="synthetic", t=firing.t - firing.t[0],
                                         thrust=reading, water_mass=1.0,
                                         gauge_pressure=2.76e5, temperature=284.0,
                                         year=2000)
        fit = stand.fit_time_constant(record)
        assert fit.tau == pytest.approx(tau, rel=2e-3)
    record = type(record)(name="holding", t=record.t,
                          thrust=firing.force + rng.normal(0, 0.05, firing.t.size),
                          water_mass=1.0, gauge_pressure=2.76e5, temperature=284.0)
    fit = stand.fit_time_constant(record)
    assert np.isinf(fit.tau) or fit.tau > 100
    assert fit.amplitude == pytest.approx(firing.weight_change[-1], rel=0.02)


def test_the_records_have_two_kinds_of_stand():
    fits = [stand.fit_time_constant(s) for s in multiyear_static_tests()]
    early = [f.tau for f in fits if f.year < 2020]
    late = [f for f in fits if f.year == 2020]
    assert 0.25 < np.median(early) < 0.35 and np.ptp(early) < 0.06
    assert all(np.isinf(f.tau) or f.tau > 100 for f in late)


def test_static_firing_is_the_flight_on_the_pad():
    r = rb.WaterRocket(p0=3.6e5, p_atm=8.34e4, fill=0.5, bottle_area=0.00866,
                       length=0.231, nozzle_area=3.46e-4)
    held = stand.static_firing(r)
    # with no option on, the paper's thrust, which does not depend on the motion
    f = r.fly(samples=4001)
    I_paper = np.trapezoid(f.thrust, f.t)
    assert np.trapezoid(held.flight.thrust, held.flight.t) == pytest.approx(I_paper,
                                                                          rel=1e-6)
    # sampled like a record (1.652 kHz): the drop at water-out falls between samples
    assert np.trapezoid(held.thrust, held.t) == pytest.approx(I_paper, rel=5e-3)
    assert held.weight_change[-1] == pytest.approx(r.g * r.rho * r.fill * r.length
                                                   * r.bottle_area, rel=1e-9)
    assert held.flight.liftoff is None
    with pytest.raises(ValueError, match="dry_mass"):
        stand.static_firing(rb.WaterRocket(dry_mass=2e5))


def test_metrics_of_a_known_pulse():
    t = np.arange(-0.1, 1.0, 1 / SAMPLE_RATE)
    y = np.where((t >= 0) & (t < 0.2), 100.0, 0.0)
    m = stand.metrics(t, y)
    assert m.peak == pytest.approx(100.0)
    assert m.burn_time == pytest.approx(0.2, abs=2 / SAMPLE_RATE + stand.SMOOTHING)
    assert m.impulse == pytest.approx(20.0, rel=5e-3)
    assert m.impulse_above_threshold == pytest.approx(20.0, rel=5e-3)


def test_share_of_gap_is_all_of_it_when_the_records_read_what_the_stand_reads():
    """stand.share_of_gap: 1 where the measured impulse is the model's own reading on that
    stand, 0 where it is the true impulse itself, and more than 1 on a stand that forgets
    faster than the one the records were read on."""
    firing = stand.static_firing(stand.standard_rocket())
    true = np.trapezoid(firing.thrust, firing.t)
    read = stand.metrics(firing.t, firing.reading(0.3)).impulse_above_threshold
    assert read < true
    one, faster = stand.share_of_gap(firing, [0.3, 0.2], true, read)
    assert one == pytest.approx(1.0, rel=1e-12)
    assert faster > 1
    half_gap = true - 0.5 * (true - read)
    assert stand.share_of_gap(firing, [0.3], true, half_gap)[0] == pytest.approx(2.0, rel=1e-9)


def test_the_error_of_a_median_is_what_medians_scatter_by():
    """median_against's error, √(π/2)·sd/√n, against the scatter of the medians of many
    samples of 25 normal draws; and its z against a reference."""
    rng = np.random.default_rng(13)
    samples = rng.normal(9.8, 1.0, size=(4000, 25))
    errors = [stand.median_against(s, 9.8)[1] for s in samples[:400]]
    assert np.mean(errors) == pytest.approx(np.median(samples, axis=1).std(), rel=0.08)
    median, se, z = stand.median_against([9.0, 10.0, 11.0], 8.0)
    assert median == 10.0 and se > 0 and z > 0          # the reference lies below
    assert np.isnan(stand.median_against([9.8], 9.8)[2])


def test_each_scale_cause_reproduces_the_impulse_it_was_fitted_to():
    """stand.scale_causes: C_v and the gauge's factor, fitted by root finding, give the
    target window impulse when the model is flown again with them (on a holding stand and
    a relaxing one), and each lowers the peak by a different law, so the three peaks
    differ."""
    import math

    from rocketbook.measurements import stand

    for tau in (math.inf, 0.28):
        base = stand.static_firing(stand.standard_rocket())
        nominal = stand.metrics(base.t, base.reading(tau))
        target = 0.8 * nominal.impulse
        cv, gauge, gain = stand.scale_causes(target, tau)
        for options in (dict(velocity_coefficient=cv.value),
                        dict(gauge_pressure=stand.STANDARD_TEST["gauge_pressure"]
                             * gauge.value)):
            again = stand.static_firing(stand.standard_rocket(**options))
            impulse = stand.metrics(again.t, again.reading(tau)).impulse
            assert abs(impulse / target - 1) < 2e-3, (tau, options)
        assert gain.value == pytest.approx(0.8)
        assert cv.peak < gauge.peak < gain.peak
