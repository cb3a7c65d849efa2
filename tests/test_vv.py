"""The V&V catalogue (rocketbook.validation.vv, chapter 15): it evaluates, every row links to a page of
the book, verdicts come from the allowed set, the counts add up, and a broken package function
turns its row to a failure (the table can fail)."""
import re

import numpy as np
import pytest

from rocketbook.validation import vv
from rocketbook.validation.vv import registry

FAST = ["closed-forms", "convergence", "ports", "references", "peer"]


@pytest.fixture(scope="module")
def rows():
    return vv.evaluate(groups=FAST)


def test_the_fast_groups_evaluate_and_agree(rows):
    assert len(rows) >= 20
    assert {r.area for r in rows} >= {vv.PORTS, vv.CLOSED, vv.CONVERGENCE, vv.REFERENCES}
    assert all(r.verdict in vv.VERDICTS for r in rows)
    # verification rows: all agree today (the one explained row is the peer's stand)
    failing = [r.compared for r in rows if r.verdict == vv.UNEXPLAINED]
    assert not failing, failing
    assert all(r.result and r.tolerance and r.compared for r in rows)
    assert all(r.seconds >= 0 for r in rows)


def test_every_link_targets_a_notebook_and_one_of_its_headings(rows):
    for r in rows:
        path, anchor = r.target
        stem = path.removesuffix(".ipynb")
        assert (vv.BOOK_DIR / path).is_file(), r.link
        assert anchor, r.link
        assert anchor in {vv.slug(h) for h in vv.headings(stem)}, r.link


def test_link_refuses_missing_pages_and_headings():
    with pytest.raises(FileNotFoundError):
        vv.link("99-no-such-chapter")
    with pytest.raises(KeyError, match="no heading"):
        vv.link("06-validation", "A heading that is not there")
    assert vv.link("06-validation", "The two typos") == (
        "[ch. 6, The two typos](06-validation.ipynb#the-two-typos)")
    assert vv.slug("1 · Every number the paper reports") == (
        "1--every-number-the-paper-reports")


def test_counts_add_up(rows):
    c = vv.counts(rows)
    assert c["total"] == len(rows) == sum(c["verdict"].values())
    assert sum(sum(v.values()) for v in c["area"].values()) == len(rows)
    for area in vv.AREAS:
        assert sum(c["area"][area].values()) == sum(r.area == area for r in rows)


def test_markdown_table_has_one_line_per_row(rows):
    table = vv.markdown_table(rows, seconds=True)
    lines = table.splitlines()
    assert len(lines) == len(rows) + 2
    assert all(line.count(" | ") == lines[0].count(" | ") for line in lines[2:])


def test_a_broken_closed_form_fails_its_row(monkeypatch):
    """The vacuum burn time off by 1e-6: the row that compares with it must fail."""
    from rocketbook.generated import water_jet

    good = vv.evaluate(groups=["closed-forms"])
    assert next(r for r in good if r.check == "vacuum_jet").verdict == vv.AGREES
    real = water_jet.vacuum_burn_time
    monkeypatch.setattr(water_jet, "vacuum_burn_time",
                        lambda **k: real(**k) * (1 + 1e-6))
    broken = vv.evaluate(groups=["closed-forms"])
    row = next(r for r in broken if r.check == "vacuum_jet")
    assert row.verdict == vv.UNEXPLAINED
    assert float(row.result) == pytest.approx(1e-6, rel=1e-3)
    # the other rows do not depend on it
    assert all(r.verdict == vv.AGREES for r in broken if r.check != "vacuum_jet")


def test_a_broken_reference_solver_fails_its_row(monkeypatch):
    from rocketbook.reference import whole_flight as reference

    real = reference.whole_flight_solve_ivp

    def off(rocket, **kw):
        out = dict(real(rocket, **kw))
        out["apex_height"] *= 1.001
        return out
    monkeypatch.setattr(reference, "whole_flight_solve_ivp", off)
    rows = [r for r in vv.evaluate(groups=["references"])
            if r.check == "whole_flight_against_solve_ivp"]
    assert len(rows) == 3 and all(r.verdict == vv.UNEXPLAINED for r in rows)


def test_a_reading_explanation_needs_its_computation(monkeypatch):
    """The end-of-burn readings are 'explained' only while the closed form matches."""
    rows = {r.compared.split(" (")[0]: r for r in vv.water_readings()}
    assert rows["pressure end"].verdict == vv.EXPLAINED
    assert rows["apex height"].verdict == vv.UNEXPLAINED        # the text vs its program
    assert rows["burn time"].verdict == vv.AGREES
    from rocketbook.generated import water_jet

    real = water_jet.air_pressure
    monkeypatch.setattr(water_jet, "air_pressure", lambda **k: real(**k) * 1.01)
    rows = {r.compared.split(" (")[0]: r for r in vv.water_readings()}
    assert rows["pressure end"].verdict == vv.UNEXPLAINED


def test_registry_mechanics(monkeypatch):
    # the registry's own list (vv.CHECKS is only another name for it): an empty catalogue,
    # so that evaluate() runs the checks below and nothing else
    monkeypatch.setattr(registry, "CHECKS", [])

    @vv.check(vv.CLOSED, "demo")
    def demo():
        return vv.row("a", "b", "c", "not a verdict", vv.link("06-validation"))

    with pytest.raises(ValueError, match="verdict"):
        vv.evaluate()
    with pytest.raises(ValueError, match="exists"):
        vv.check(vv.CLOSED, "demo")(demo)
    with pytest.raises(ValueError, match="unknown groups"):
        vv.evaluate(groups=["nope"])

    @vv.check(vv.CLOSED, "empty")
    def empty():
        return []
    with pytest.raises(RuntimeError, match="no rows"):
        vv.evaluate(groups=["empty"])

    @vv.check(vv.MEASUREMENTS, "optional", requires="rocketbook.no_such_module")
    def optional():
        raise AssertionError("must not run")
    assert vv.evaluate(groups=["optional"]) == []
    assert vv.missing_optional() == [("optional", "rocketbook.no_such_module")]

    @vv.check(vv.MEASUREMENTS, "raises")
    def raises():
        raise ZeroDivisionError("a check that cannot run")
    with pytest.raises(ZeroDivisionError):
        vv.evaluate(groups=["raises"])


def test_verdict_helper():
    assert vv.within(1e-9, 1e-8) == vv.AGREES
    assert vv.within(1e-7, 1e-8) == vv.UNEXPLAINED
    assert vv.within(float("nan"), 1.0) == vv.UNEXPLAINED


def test_every_area_and_group_is_used():
    assert {c.area for c in vv.CHECKS} == set(vv.AREAS)
    names = [c.name for c in vv.CHECKS]
    assert len(names) == len(set(names))
    assert re.fullmatch(r"[a-z-]+( [a-z-]+)*", " ".join(vv.groups()))
    assert np.all([callable(c.func) for c in vv.CHECKS])
