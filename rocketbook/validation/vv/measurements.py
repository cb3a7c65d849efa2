"""Measurements: the thrust stand's records per year, the ideal stand of chapter 7, and the
wind-tunnel drag band."""
from __future__ import annotations

import functools

import numpy as np

from rocketbook.validation.vv.registry import (AGREES, EXPLAINED, MEASUREMENTS, UNEXPLAINED, check,
                                              link, row)


def _stand_rocket(gauge, water_kg, **options):
    """Chapter 13's model of the course's rocket on the stand (``stand.standard_rocket``:
    the set-up of the records' READMEs, the stand's physics on) at a test's own recorded
    gauge pressure [Pa] and water mass [kg]."""
    from rocketbook.measurements import stand

    return stand.standard_rocket(gauge_pressure=gauge, water_mass=water_kg, **options)


@functools.lru_cache(maxsize=None)
def _stand_years() -> dict:
    """Per year: the records' metrics, the stand's τ (chapter 13's rule: the median fitted
    τ, or a stand that holds its load), and the model's metrics through that stand at each
    test's own recorded water mass and gauge pressure."""
    from rocketbook.measurements import data
    from rocketbook.measurements import stand

    years = {}
    # the tests chapter 13 uses: every year's, and chapter 7's six of 2018 with them
    for s in data.multiyear_static_tests() + data.static_tests():
        years.setdefault(s.year, []).append(s)
    out = {}
    for year, tests in sorted(years.items()):
        fits = [stand.fit_time_constant(s) for s in tests]
        tau = stand.stand_time_constant(fits)
        measured = [stand.metrics(s.t, s.thrust) for s in tests]
        model = []
        for s in tests:
            firing = stand.static_firing(_stand_rocket(s.gauge_pressure, s.water_mass))
            model.append(stand.metrics(firing.t, firing.reading(tau)))
        out[year] = dict(tests=tests, fits=fits, tau=tau, measured=measured, model=model)
    return out


STAND_METRICS = (("peak", "peak", ".0f", "N"), ("burn_time", "burn time", ".3f", "s"),
                 ("impulse", "impulse in the window", ".1f", "N·s"))


@check(MEASUREMENTS, "stand")
def stand_per_year():
    """Chapter 13: per year, the model through the identified stand against the records."""
    rows = []
    where = link("13-thrust-stand", "The model on the stand, compared like with like")
    for year, y in _stand_years().items():
        stand_text = ("a stand that holds" if np.isinf(y["tau"])
                      else f"τ = {y['tau']:.3f} s")
        for key, label, fmt, unit in STAND_METRICS:
            m = [getattr(x, key) for x in y["measured"]]
            p = [getattr(x, key) for x in y["model"]]
            overlap = min(p) <= max(m) and max(p) >= min(m)
            rows.append(row(
                f"{year} ({len(m)} tests, {stand_text}): the model's {label} through the "
                "stand vs the records", "overlap with the measured range",
                f"model {min(p):{fmt}}–{max(p):{fmt}} {unit}, measured "
                f"{min(m):{fmt}}–{max(m):{fmt}} {unit}",
                AGREES if overlap else UNEXPLAINED, where,
                "" if overlap else ("model above" if min(p) > max(m) else "model below")
                + "; chapter 13 bounds the named physics left"))
    return rows


@check(MEASUREMENTS, "stand")
def stand_share_of_gap():
    """Chapters 7 and 13: the share of each relaxing stand's impulse gap (the measured
    impulse above 2 N against the model's true impulse) that the stand itself makes, over
    the time constants fitted to that year's own tests: the stand can account for all of
    it if the span holds 100 %."""
    from rocketbook.measurements import stand

    nominal = stand.static_firing(stand.standard_rocket())
    true_impulse = float(np.trapezoid(nominal.flight.thrust, nominal.flight.t))
    shares, years = [], []
    for year, y in _stand_years().items():
        if np.isinf(y["tau"]):                   # a stand that holds its load
            continue
        measured = np.mean([m.impulse_above_threshold for m in y["measured"]])
        shares += stand.share_of_gap_span(nominal, [f.tau for f in y["fits"]], y["tau"],
                                          true_impulse, measured)
        years.append(year)
    lo, hi = min(shares), max(shares)
    accounts = lo <= 1 <= hi
    return row(f"{', '.join(map(str, years))} (relaxing stands): the stand's share of the "
               "gap between the measured impulse and the model's true one, over each "
               "year's fitted time constants", "the span holds 100 %",
               f"{100 * lo:.0f}–{100 * hi:.0f} %", AGREES if accounts else UNEXPLAINED,
               link("13-thrust-stand", "The model on the stand, compared like with like"),
               "" if accounts else ("the stand makes less than the gap" if hi < 1 else
                                    "the stand makes more than the gap"))


@check(MEASUREMENTS, "stand")
def stand_reads_the_lost_water():
    """Chapter 13's check of the stands that needs no thrust: the weight of the water that
    left, read from each record (a holding stand's settled reading, a relaxing stand's
    integral over τ), against the water's weight: each median within two standard errors
    of a median."""
    import rocketbook as rb
    from rocketbook.measurements import stand

    weight = stand.STANDARD_TEST["water_mass"] * rb.WaterRocket().g
    rows = []
    where = link("13-thrust-stand", "Identifying the stand from its own records")
    for holds, label in ((True, "holding stand, settled reading"),
                         (False, "relaxing stands, integral over τ")):
        values, years = [], []
        for year, y in _stand_years().items():
            if np.isinf(y["tau"]) != holds:
                continue
            years.append(year)
            values += [stand.lost_water_weight(s, f, m.start, holds) for s, f, m in
                       zip(y["tests"], y["fits"], y["measured"])]
        if len(values) < 2:
            continue
        median, se, z = stand.median_against(values, weight)
        rows.append(row(f"{', '.join(map(str, years))} ({label}): the weight of the water "
                        f"that left vs the water's {weight:.2f} N",
                        "median within 2 standard errors",
                        f"median {median:.2f} N ± {se:.2f} N ({z:+.1f} s.e.)",
                        AGREES if abs(z) <= 2 else UNEXPLAINED, where))
    return rows


@check(MEASUREMENTS, "stand")
def stand_scale_causes():
    """Chapter 13: a holding stand's gap in impulse, fitted by each of three causes (a
    velocity coefficient, a gauge reading high, the stand's gain) and each tested on that
    year's peaks.  A cause whose peak falls in the measured range explains both numbers
    (it is not thereby identified: any cause that scales every force alike passes as the
    gain does); none that does leaves the gap unexplained."""
    from rocketbook.measurements import stand

    rows = []
    where = link("13-thrust-stand", "A fitted coefficient, tested on another year")
    for year, y in _stand_years().items():
        if not np.isinf(y["tau"]):
            continue
        target = float(np.mean([m.impulse for m in y["measured"]]))
        peaks = [m.peak for m in y["measured"]]
        causes = stand.scale_causes(target, y["tau"])
        meet = [c.name for c in causes if min(peaks) <= c.peak <= max(peaks)]
        rows.append(row(
            f"{year} (holding stand): three causes fitted to the mean window impulse, "
            "each tested on the peak", "a cause's peak within the measured range",
            "; ".join(f"{c.name} ({c.value:.3f}) {c.peak:.0f} N" for c in causes)
            + f"; measured {min(peaks):.0f}–{max(peaks):.0f} N",
            EXPLAINED if meet else UNEXPLAINED, where,
            f"meets both: {' and '.join(meet)}; a uniform scale of every force (gain or "
            "another) cannot be told apart" if meet else "no cause meets both"))
    return rows


@check(MEASUREMENTS, "stand")
def ideal_stand_chapter7():
    """Chapter 7: the paper's model, read as an ideal stand, against the 2018 records'
    impulse; the difference is explained if the like-with-like comparison through the
    identified stand (chapter 13) agrees for 2018."""
    from rocketbook.measurements import data
    from rocketbook.measurements import stand

    tests = data.static_tests()
    s0 = tests[0]
    firing = stand.static_firing(_stand_rocket(s0.gauge_pressure, s0.water_mass))
    thrust_only = float(np.trapezoid(firing.thrust, firing.t))
    measured = [s.impulse(stand.THRESHOLD) for s in tests]
    inside = min(measured) <= thrust_only <= max(measured)
    y2018 = _stand_years().get(2018)
    like = (y2018 is not None
            and min(x.impulse for x in y2018["model"]) <= max(x.impulse
                                                             for x in y2018["measured"])
            and max(x.impulse for x in y2018["model"]) >= min(x.impulse
                                                             for x in y2018["measured"]))
    verdict = AGREES if inside else (EXPLAINED if like else UNEXPLAINED)
    return row("2018 records (6 tests): the model's thrust impulse vs the impulse "
               f"above {stand.THRESHOLD:g} N read as thrust", "within the measured range",
               f"model {thrust_only:.1f} N·s, measured {min(measured):.1f}–"
               f"{max(measured):.1f} N·s", verdict, link("07-beyond",
                                                           "What agrees, what does not, "
                                                           "and why"),
               "the stand is not an ideal one: through the identified stand the 2018 "
               "impulses overlap (row above)" if verdict == EXPLAINED else
               "model: chapter 13's physics, C_d = 1, test 1's inputs")


# -- the wind-tunnel drag band (an optional check: rocketbook/measurements/tunnel.py) ----------------------
ASSUMED_DRAG_COEFFICIENT = 0.5
"""The C_D chapters 9, 11 and 12 assume ("a bottle with fins, a common estimate"), as the
CU Boulder course's verification case does (``asen2012.verification_case()["CD"]``)."""


BAND_PROBABILITY = 0.90
"""Chapter 14's parameters cell: the chance that one more rocket's C_D falls in the band."""


def _tunnel_fits():
    from rocketbook.measurements import data
    from rocketbook.measurements import tunnel

    runs = data.wind_tunnel_runs()
    sigma = tunnel.pooled_sigma([tunnel.drag_fit(r) for r in runs])
    return runs, [tunnel.drag_fit(r, sigma=sigma) for r in runs]


@check(MEASUREMENTS, "tunnel", requires="rocketbook.measurements.tunnel")
def tunnel_drag_band():
    """Chapter 14: the assumed C_D against the band in which one more rocket like the seven
    measured falls with chapter 14's probability (the runs' own range holds only 75 % of
    such rockets on average).

    Registered with ``requires="rocketbook.measurements.tunnel"``: the one check left out, not failed,
    while that module does not exist.  More tunnel rows go here, in the same group."""
    from rocketbook.reference import asen2012
    from rocketbook.measurements import tunnel

    _, fits = _tunnel_fits()
    lo, hi = tunnel.prediction_band(fits, BAND_PROBABILITY)
    run_lo, run_hi = tunnel.drag_band(fits)
    assumed = asen2012.verification_case()["CD"]
    if assumed != ASSUMED_DRAG_COEFFICIENT:
        raise ValueError("the course's C_D is no longer the chapters' 0.5")
    inside = lo <= assumed <= hi
    return row(f"the C_D = {assumed:g} of chapters 9, 11, 12 and the course vs the band "
               f"of one more rocket like the {len(fits)} tunnel runs "
               f"({BAND_PROBABILITY:.0%}, C_D normal across rockets)",
               "within the band", f"band {lo:.3f}–{hi:.3f} (runs {run_lo:.3f}–{run_hi:.3f})",
               AGREES if inside else UNEXPLAINED,
               link("14-drag-and-bands", "The band over the rockets"),
               "" if inside else (f"{assumed - hi:.3f} above the band: chapter 14 flies the "
                                  "measured band instead" if assumed > hi else
                                  f"{lo - assumed:.3f} below the band"))


@check(MEASUREMENTS, "tunnel", requires="rocketbook.measurements.tunnel")
def tunnel_measured_channel():
    """Chapter 14: the Pitot pressure, not the airspeed, is the channel the tunnel measured:
    its differences within each step are whole counts of a converter, those of ½ρV² from
    the file's airspeed and density are not (the C_D from q stands; the 2016 speeds,
    computed with a density that is not Boulder's, are low)."""
    from rocketbook.measurements import tunnel

    runs, _ = _tunnel_fits()
    q = [s for r in runs for s in tunnel.step_samples(r, "dynamic_pressure")]
    v = [s for r in runs for s in tunnel.step_samples(r, "velocity_pressure")]
    count, share, n = tunnel.count_grid(q)
    _, share_v, n_v = tunnel.count_grid(v, count=count)
    chance = 3e-3 / count
    measured = share == 1.0 and share_v < 3 * chance
    return row("which tunnel channel is raw: the Pitot q's and ½ρV²'s differences within "
               f"each step against whole counts of {count:.4f} Pa",
               "q on the counts, ½ρV² near chance",
               f"q {share:.0%} of {n}, ½ρV² {share_v:.0%} of {n_v} (chance {chance:.0%})",
               AGREES if measured else UNEXPLAINED,
               link("14-drag-and-bands",
                    "Which channel was measured, and how fast the 2016 air really moved"))
