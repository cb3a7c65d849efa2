"""The drag reduction of the wind-tunnel runs (rocketbook.measurements.tunnel)."""
import numpy as np
import pytest
from scipy import stats

from rocketbook.measurements import tunnel
from rocketbook.measurements.data import (TUNNEL_REFERENCE_AREA, TUNNEL_STEP, TunnelRun,
                                          wind_tunnel_runs)


@pytest.fixture(scope="module")
def runs():
    return wind_tunnel_runs()


def synthetic_run(q_steps, axial_steps, speeds=None, noise=0.0, seed=0, name="synthetic"):
    """A TunnelRun whose steps have the given mean q and axial force (20 samples each,
    scattered by `noise` newtons about the mean but with exactly that mean)."""
    rng = np.random.default_rng(seed)
    n = TUNNEL_STEP
    q = np.repeat(np.asarray(q_steps, float), n)
    axial = []
    for a in axial_steps:
        e = rng.normal(0.0, noise, n) if noise else np.zeros(n)
        axial.append(a + e - e.mean())
    axial = np.concatenate(axial)
    v = np.repeat(np.sqrt(2 * np.asarray(q_steps, float) / 1.2) if speeds is None
                  else np.asarray(speeds, float), n)
    ones = np.ones_like(q)
    return TunnelRun(name=name, pressure=1e5 * ones, temperature=293 * ones,
                     density=1.2 * ones, airspeed=v, dynamic_pressure=q,
                     angle_of_attack=0 * ones, normal_force=0 * ones, axial_force=axial)


def test_fit_agrees_with_scipy_linregress_on_every_run(runs):
    for run in runs:
        fit = tunnel.drag_fit(run)
        m = run.step_means()
        keep = m["dynamic_pressure"] > tunnel.MIN_Q
        lr = stats.linregress(m["dynamic_pressure"][keep], m["axial_force"][keep])
        assert fit.cd == pytest.approx(lr.slope / TUNNEL_REFERENCE_AREA, rel=1e-10)
        assert fit.tare == pytest.approx(lr.intercept, rel=1e-9, abs=1e-12)
        assert fit.cd_se == pytest.approx(lr.stderr / TUNNEL_REFERENCE_AREA, rel=1e-6)
        assert fit.tare_se == pytest.approx(lr.intercept_stderr, rel=1e-6)
        assert fit.dof == keep.sum() - 2


def test_zero_speed_step_is_left_out_and_read_as_the_tare(runs):
    base = next(r for r in runs if r.name == "2017_TA_Baseline_10am")
    assert len(base.steps()) == 5 and tunnel.drag_fit(base).q.size == 4
    mean, se = tunnel.zero_speed_reading(base)
    assert mean == pytest.approx(0.018, abs=0.001)      # README: "about 0.018 N"
    assert 0 < se < 0.005
    others = [r for r in runs if r is not base]
    assert all(tunnel.zero_speed_reading(r) is None for r in others)


def test_a_clean_line_is_recovered_and_the_naive_cd_drifts_as_one_over_q():
    S = TUNNEL_REFERENCE_AREA
    q = np.array([50.0, 100.0, 200.0, 400.0])
    tare, cd = 0.05, 0.4
    run = synthetic_run(q, [tare + cd * S * x for x in q], noise=0.01)
    fit = tunnel.drag_fit(run)
    assert fit.cd == pytest.approx(cd, rel=1e-9)
    assert fit.tare == pytest.approx(tare, rel=1e-8)
    assert fit.residual_rms < 1e-12 and fit.step_se.min() > 1e-3
    naive = fit.naive_cd
    assert np.all(np.diff(naive) < 0) and np.all(naive > cd)
    # the excess over C_D halves each time q doubles
    assert np.allclose((naive - cd)[1:] / (naive - cd)[:-1], 0.5)


def test_too_few_steps_raise():
    run = synthetic_run([50.0, 200.0], [0.2, 0.7])
    with pytest.raises(ValueError):
        tunnel.drag_fit(run)
    assert tunnel.drag_fit(run, sigma=0.01).dof == 0


def test_given_sigma_sets_the_standard_errors(runs):
    fit = tunnel.drag_fit(runs[1])
    twice = tunnel.drag_fit(runs[1], sigma=2 * fit.sigma)
    assert twice.cd == fit.cd and twice.cd_se == pytest.approx(2 * fit.cd_se)


def test_pooled_sigma_weights_by_degrees_of_freedom(runs):
    fits = [tunnel.drag_fit(r) for r in runs]
    one = tunnel.pooled_sigma(fits[1:2])
    assert one == pytest.approx(fits[1].sigma)
    pooled = tunnel.pooled_sigma(fits)
    assert min(f.sigma for f in fits) < pooled < max(f.sigma for f in fits)


def test_band_is_the_spread_of_the_runs(runs):
    fits = [tunnel.drag_fit(r) for r in runs]
    lo, hi = tunnel.drag_band(fits)
    cds = sorted(f.cd for f in fits)
    assert (lo, hi) == (cds[0], cds[-1]) and lo < hi
    assert 0.2 < lo and hi < 0.6      # finned bottles at low speed, not a bluff plate


def test_speed_trend_finds_a_planted_trend_and_not_an_absent_one():
    S = TUNNEL_REFERENCE_AREA
    v = np.array([8.0, 12.0, 16.0, 20.0, 24.0, 28.0])
    q = 0.5 * 1.2 * v**2
    rng = np.random.default_rng(3)
    wobble = rng.normal(0, 1e-3, v.size)
    flat = synthetic_run(q, 0.03 + 0.35 * S * q + wobble, speeds=v)
    k = 0.01                                    # C_D rises by 0.01 per m/s
    rising = synthetic_run(q, 0.03 + (0.35 + k * (v - 15)) * S * q + wobble, speeds=v)
    t_flat = tunnel.speed_trend([tunnel.drag_fit(flat)])
    t_rise = tunnel.speed_trend([tunnel.drag_fit(rising)])
    assert t_flat.p > 0.01 and abs(t_flat.slope) < 3 * t_flat.slope_se
    assert t_rise.p < 1e-4 and t_rise.slope == pytest.approx(k, rel=0.05)
    assert t_rise.dof == v.size - 3


def test_pooled_trend_keeps_each_runs_own_line(runs):
    fits = [tunnel.drag_fit(r) for r in runs]
    trend = tunnel.speed_trend(fits)
    assert trend.dof == sum(f.q.size for f in fits) - 2 * len(fits) - 1
    assert 0 <= trend.p <= 1 and trend.slope_se > 0
    with pytest.raises(ValueError):
        tunnel.speed_trend([f for f in fits if f.q.size == 3][:1])


def test_the_range_of_n_draws_holds_n_minus_1_over_n_plus_1_on_average():
    rng = np.random.default_rng(14)
    draws = rng.normal(size=(20000, 7))
    lo, hi = draws.min(axis=1), draws.max(axis=1)
    held = stats.norm.cdf(hi) - stats.norm.cdf(lo)
    assert held.mean() == pytest.approx(tunnel.range_coverage(7), abs=0.005)
    with pytest.raises(ValueError, match="n must be"):
        tunnel.range_coverage(1)


def test_the_tolerance_interval_holds_its_coverage_with_its_confidence():
    """Howe's k, checked by drawing: mean ± k·sd of 7 normal draws holds 90 % of the
    population in about 90 % of the trials (Howe is close to exact here)."""
    n, trials = 7, 20000
    k = tunnel.tolerance_factor(n, 0.90, 0.90)
    assert 2.8 < k < 3.0                 # tables: about 2.9 for n = 7, 90 %/90 %
    rng = np.random.default_rng(7)
    draws = rng.normal(size=(trials, n))
    m, s = draws.mean(axis=1), draws.std(axis=1, ddof=1)
    held = stats.norm.cdf(m + k * s) - stats.norm.cdf(m - k * s)
    assert np.mean(held >= 0.90) == pytest.approx(0.90, abs=0.01)
    with pytest.raises(ValueError, match="coverage"):
        tunnel.tolerance_factor(n, 1.2)


def test_the_tolerance_band_is_mean_plus_minus_k_sd(runs):
    fits = [tunnel.drag_fit(r) for r in runs]
    cds = np.array([f.cd for f in fits])
    lo, hi = tunnel.tolerance_band(fits, 0.9, 0.95)
    k = tunnel.tolerance_factor(len(fits), 0.9, 0.95)
    assert (lo + hi) / 2 == pytest.approx(cds.mean())
    assert (hi - lo) / 2 == pytest.approx(k * cds.std(ddof=1))
    assert lo < min(cds) and max(cds) < hi      # wider than the runs' own range


def test_a_channel_of_whole_counts_is_told_from_one_computed_from_it():
    """A pressure read in counts of 0.079 Pa and printed to 1 mPa lies on its grid; a speed
    worked out from it, turned back into a pressure with another density, does not."""
    rng = np.random.default_rng(5)
    count = 0.0790
    steps = [np.round(count * rng.integers(k, k + 12, 20), 3) for k in (400, 1500, 3600)]
    c, share, n = tunnel.count_grid(steps)
    assert c == pytest.approx(count, rel=1e-3) and share == 1.0 and n > 10
    speeds = [np.round(np.sqrt(2 * q / 1.15), 3) for q in steps]
    other = [0.5 * 0.95 * v**2 for v in speeds]
    _, share_other, _ = tunnel.count_grid(other, count=c)
    assert share_other < 0.3


def test_the_tunnel_measured_the_pitot_pressure(runs):
    """The files' own numbers: q on a grid of whole counts, ½ρV² (the airspeed's) not."""
    q = [s for r in runs for s in tunnel.step_samples(r, "dynamic_pressure")]
    v = [s for r in runs for s in tunnel.step_samples(r, "velocity_pressure")]
    count, share, n = tunnel.count_grid(q)
    assert 0.078 < count < 0.080 and share == 1.0 and n > 100
    _, share_v, _ = tunnel.count_grid(v, count=count)
    assert share_v < 0.2


def test_airspeed_from_the_pitot_pressure(runs):
    fit = tunnel.drag_fit(runs[-1])
    rho = float(runs[-1].density.mean())
    again = tunnel.with_airspeed_from_pitot(fit, rho)
    assert again.cd == fit.cd
    assert np.allclose(again.airspeed, fit.airspeed, rtol=2e-3)   # the file's own density
    faster = tunnel.with_airspeed_from_pitot(fit, rho / 1.21)
    assert np.allclose(faster.airspeed, 1.1 * again.airspeed)
    with pytest.raises(ValueError, match="density"):
        tunnel.with_airspeed_from_pitot(fit, 0.0)
    # the tunnel's own software gives its files' density from their pressure and
    # temperature: ours agrees with it to its printed digits (0.2 %: its gas constants)
    run = runs[-1]
    rho = tunnel.air_density(run.pressure.mean(), run.temperature.mean())
    assert rho == pytest.approx(run.density.mean(), rel=3e-3)


def test_one_more_rocket_falls_in_the_prediction_band_with_its_probability():
    rng = np.random.default_rng(21)
    trials, n, hits = 2000, 7, 0
    for row in rng.normal(0.36, 0.07, size=(trials, n + 1)):
        fits = [type("F", (), {"cd": c})() for c in row[:n]]      # seven runs' C_D
        lo, hi = tunnel.prediction_band(fits, 0.90)
        hits += lo <= row[n] <= hi                                # and one more rocket
    assert hits / trials == pytest.approx(0.90, abs=0.02)
    with pytest.raises(ValueError, match="probability"):
        tunnel.prediction_band(fits, 1.0)
