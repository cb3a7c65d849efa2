"""The whole flight's two rules in one batch (rocketbook.numerics.collocation.PaddedRule, PairedRule).

The error estimate flies every rocket under a fine and a coarse rule; both run as one batch,
the coarse rule laid out on the fine rule's slots.  These tests check that the layout
changes nothing: a flight under the padded rule is the flight under the plain Gauss rule,
and each half of a paired batch is the flight its rule gives alone.
"""
import numpy as np
import pytest

import rocketbook as rb
from rocketbook.numerics import collocation
from rocketbook.models import whole
from rocketbook.models.batch import batch_rows
from rocketbook.models.whole import sampling, solver
from rocketbook.numerics.gauss import gauss_grid

ROCKETS = [
    dict(p0=4e5, fill=1 / 3, drag_coefficient=0.5, air_pulse=True, air_mass=True),
    dict(p0=4e5, fill=1 / 3, drag_coefficient=0.5, air_pulse=True, launch_angle=40,
         rail_length=0.3),
    dict(p0=3e5, fill=0.4, launch_angle=70, launch_tube_length=0.08,
         launch_tube_area=1e-4, drag_coefficient=0.7, air_pulse=True, inertial_head=True),
    dict(p0=2e5, fill=0.55, drag_coefficient=0.5, air_pulse=True, air_mass=True),
    # ^ its apex comes during the air pulse: it falls from burnout
]


def batch(options):
    singles = [sampling.single(rb.WaterRocket(**o)) for o in options]
    return whole.prepare({k: np.concatenate([s[k] for s in singles]) for k in singles[0]})


def assert_same_flights(a, b, q, rel):
    """Every reported event of two results for the batch q, each against its scale (as the
    error estimate judges them); NaN where both are."""
    scales = solver.scales(a, q)
    for k in whole.REPORTED:
        x, y = a[k], b[k]
        assert np.array_equal(np.isnan(x), np.isnan(y)), k
        ok = ~np.isnan(x)
        assert np.all(np.abs(x[ok] - y[ok]) <= rel * scales[k][ok]), (k, x, y)


def test_a_padded_rule_flies_as_its_gauss_rule():
    q = batch(ROCKETS)
    padded = solver.fly_batch(q, 0, collocation.PaddedRule(8, 10), None)
    plain = solver.fly_batch(q, 0, gauss_grid(8), None)
    assert_same_flights(padded, plain, q, rel=1e-11)


def test_each_half_of_a_paired_batch_is_its_rule_alone():
    q = batch(ROCKETS)
    n = len(ROCKETS)
    fine, coarse = gauss_grid(10), collocation.PaddedRule(8, 10)
    both = batch_rows(q, np.tile(np.arange(n), 2))
    pair = solver.fly_batch(both, 0, collocation.PairedRule(fine, coarse, n), None)
    first, second = solver.split_rules(pair, n)
    assert_same_flights(first, solver.fly_batch(q, 0, fine, None), q, rel=1e-11)
    assert_same_flights(second, solver.fly_batch(q, 0, coarse, None), q, rel=1e-11)
    # the two rules differ: the error estimate compares something
    assert np.max(solver.estimate(first, second, q)) > 0


def test_a_padded_rule_adds_nothing_to_the_interpolant():
    rule, base = collocation.PaddedRule(6, 9), gauss_grid(6)
    assert np.all(rule.weights[6:] == 0) and np.all(rule.nodes[6:] == base.nodes[-1])
    xi = np.linspace(-1, 1, 7)
    assert np.allclose(rule.interpolation(xi)[:, :6], base.interpolation(xi), atol=1e-13)
    assert np.all(rule.interpolation(xi)[:, 6:] == 0)
    # the repeated slots take the value of the last node
    values = np.exp(np.linspace(0, 1, 9))[None, None, :, None]
    local, _, _ = collocation.accumulate(values, np.zeros((1, 1)), np.ones((1, 1)), rule)
    assert np.all(local[0, 0, 6:, 0] == local[0, 0, 5, 0])


def test_subgrid_keeps_each_rows_rule():
    fine, coarse = gauss_grid(10), collocation.PaddedRule(8, 10)
    pair = collocation.PairedRule(fine, coarse, 4)
    assert collocation.subgrid(pair, np.array([0, 2, 3])) is fine
    assert collocation.subgrid(pair, np.array([4, 7])) is coarse
    sub = collocation.subgrid(pair, np.array([1, 3, 5, 6]))
    assert isinstance(sub, collocation.PairedRule) and sub.split == 2
    with pytest.raises(ValueError, match="increasing"):
        collocation.subgrid(pair, np.array([5, 1]))
    with pytest.raises(ValueError, match="2 <= m < n"):
        collocation.PaddedRule(10, 10)
