"""The live book's flight engine (book/_static/live/flight.js, on the generated JavaScript)
against the Python model, in headless Chromium: random designs across the controls'
ranges, every event to 1e-6."""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

import rocketbook as rb
from rocketbook.teaching.live import designer_controls, gauge_pressure, water_fraction

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "tools"))

DESIGNS = 60
RTOL = 1e-6
# chapter 17's rocket: the paper's bottle with the air pulse and drag, on a 0.1 m rail
BASE = dict(p_atm=1.0e5, bottle_area=0.0064, length=0.25, air_pulse=True,
            frontal_area=0.0064, rail_length=0.1)
EVENTS = ("liftoff", "water_out", "burnout", "rail_exit", "apex", "landing")
FIELDS = ("t", "height", "velocity", "downrange")

FLY = """
async ([src, designs]) => {
  const { fly } = await import(src);
  return designs.map(d => {
    try {
      const { series, ...events } = fly(d);
      return events;
    } catch (e) {
      return { error: `${e.name}: ${e.message}` };
    }
  });
}
"""


@pytest.fixture(scope="module")
def live_page(browser, tmp_path_factory):
    from chromium import serve
    import live

    root = tmp_path_factory.mktemp("live")
    live.assemble(root)
    (root / "index.html").write_text('<!doctype html><link rel="icon" href="data:,">'
                                     "<title>live</title>", encoding="utf-8")
    with serve(root) as url:
        page = browser.new_page()
        errors, outside = [], []
        page.on("pageerror", lambda e: errors.append(str(e)))
        page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
        page.on("request", lambda q: None if q.url.startswith(url) else outside.append(q.url))
        page.goto(url + "/")
        yield page, url, errors, outside
        page.close()


def random_designs(n, seed=19):
    """Designs across the live figures' controls: chapter 17's six, with and without the
    air's mass on board, and the paper's model under chapter 2's two (the pressure and the
    water fraction, every option off)."""
    rng = np.random.default_rng(seed)
    designs = []
    for k in range(n):
        if k % 4 == 3:                               # the paper's model (chapter 2)
            d = {c.option: c.to_si(rng.uniform(c.low, c.high))
                 for c in (gauge_pressure(1e5), water_fraction(0.02, 0.9))}
            designs.append(d)
            continue
        d = dict(BASE, air_mass=bool(rng.random() < 0.5))
        for c in designer_controls(BASE["p_atm"]):
            shown = rng.uniform(c.low, c.high)
            if c.option == "launch_angle" and rng.random() < 0.25:
                shown = 90.0                                   # some vertical
            d[c.option] = c.to_si(shown)
        designs.append(d)
    return designs


def python_events(design):
    try:
        f = rb.WaterRocket(**design).fly()
    except ValueError as e:
        return {"error": str(e)}
    return {name: getattr(f, name) for name in EVENTS}


def test_the_page_flies_the_python_model_to_1e_6(live_page):
    page, url, errors, outside = live_page
    designs = random_designs(DESIGNS)
    got = page.evaluate(FLY, [f"{url}/live/flight.js", designs])
    worst, compared, refused = 0.0, 0, 0
    for design, js in zip(designs, got):
        py = python_events(design)
        if "error" in py:                     # the model refuses it: so must the page
            assert js.get("error", "").startswith("RangeError: " + py["error"][:40]), (
                js, py, design)
            refused += 1
            continue
        assert "error" not in js, (js, design)
        # each quantity relative to its scale in this flight: a time to the last event,
        # a height to the highest, a velocity to the fastest (the apex's is 0), a
        # distance to the farthest or, vertically, to the highest (1 m at least: a
        # rocket that never leaves the pad has heights of 0)
        present = [py[name] for name in EVENTS if py[name] is not None]
        tallest = max([1.0] + [abs(e.height) for e in present])
        scales = dict(t=max(e.t for e in present), height=tallest,
                      velocity=max([1.0] + [e.speed for e in present]),
                      downrange=max([tallest] + [abs(e.downrange) for e in present]))
        for name in EVENTS:
            assert (js[name] is None) == (py[name] is None), (name, design)
            if py[name] is None:
                continue
            for field in FIELDS:
                want, have = getattr(py[name], field), js[name][field]
                err = abs(have - want) / scales[field]
                worst = max(worst, err)
                compared += 1
                assert err <= RTOL, (name, field, have, want, design)
    assert refused <= DESIGNS // 4 and compared >= (DESIGNS - refused) * 4 * len(FIELDS)
    assert not errors and not outside
    print(f"{len(designs)} designs ({refused} refused by both), {compared} values, "
          f"worst relative {worst:.2e}")


# --- the live figures in the built book (test_browser.py and test_japanese.py call this) ----

def _scales(py):
    present = [py[name] for name in EVENTS if py[name] is not None]
    tallest = max([1.0] + [abs(e.height) for e in present])
    return dict(t=max(e.t for e in present), height=tallest,
                velocity=max([1.0] + [e.speed for e in present]),
                downrange=max([tallest] + [abs(e.downrange) for e in present]))


MOVE = """(root, [option, value]) => {
    const input = root.querySelector(`input[data-option='${option}']`);
    input.value = String(value);
    const t0 = performance.now();
    root.rocketbookRedraw();                  // timed: one redraw
    const ms = performance.now() - t0;
    input.dispatchEvent(new Event('input'));  // and as a student's move does it
    return ms;
}"""


def check_live_figures(browser, url, labels):
    """Every live figure of the page at ``url``: its controls named by data-option (a
    pressure stops at the safe gauge limit), each moved in turn; after every move each
    shown result (data-value) is the Python model's for its line's design to 1e-6, and the
    charts have changed.  ``labels`` maps options to a word their label must hold.  No
    console error, no request outside the build.  Returns the redraw times [ms]."""
    from urllib.parse import urlsplit

    from rocketbook.teaching import safety
    from rocketbook.teaching.live import Control

    page = browser.new_page(viewport={"width": 1280, "height": 900})
    errors, outside = [], []
    origin = "{0.scheme}://{0.netloc}".format(urlsplit(url))
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    page.on("request", lambda q: None if q.url.startswith(origin) else outside.append(q.url))
    flown = {}

    def model(design):
        key = tuple(sorted(design.items()))
        if key not in flown:
            flown[key] = python_events(design)
        return flown[key]

    try:
        page.goto(url, wait_until="load")
        page.wait_for_function("[...document.querySelectorAll('.rb-live')].length > 0 && "
                               "[...document.querySelectorAll('.rb-live')]"
                               ".every(r => r.dataset.redraws)", timeout=30_000)
        static = page.query_selector_all(".tag_rb-static-figure .cell_output")
        assert all(s.evaluate("e => e.offsetParent") is None for s in static)
        times, checked = [], 0
        for n, root in enumerate(page.query_selector_all(".rb-live")):
            config = root.evaluate("""r => JSON.parse(r.querySelector(
                "script[type='application/json']").textContent)""")
            controls = [Control(**c) for c in config["controls"]]
            inputs = root.query_selector_all("input[data-option]")
            assert [i.get_attribute("data-option") for i in inputs] == [
                c.option for c in controls]
            for c, i in zip(controls, inputs):
                label = i.evaluate("e => e.closest('label').textContent")
                assert labels.get(c.option, "") in label, label
                if c.option == "p0":
                    top = c.to_si(float(i.get_attribute("max"))) - config["base"]["p_atm"]
                    assert top == pytest.approx(safety.SAFE_GAUGE_PRESSURE)
            charts = root.query_selector(".rb-live-charts")
            before = charts.screenshot()
            opening = {**config["base"], **config["opening"]}
            for k, (c, i) in enumerate(zip(controls, inputs)):
                # a value on the slider's steps, away from where it stands
                was = float(i.evaluate("e => e.value"))
                for fraction in (0.3 + 0.1 * k, 0.85 - 0.1 * k, 0.05):
                    shown = c.low + round(fraction * (c.high - c.low) / c.step) * c.step
                    if abs(shown - was) > c.step / 2:
                        break
                count = int(root.get_attribute("data-redraws"))
                times.append(root.evaluate(MOVE, [c.option, shown]))
                page.wait_for_function(
                    f"Number(document.querySelectorAll('.rb-live')[{n}].dataset.redraws)"
                    f" >= {count + 2}")
                now = dict(config["base"])
                for ctl, i in zip(controls, inputs):
                    now[ctl.option] = ctl.to_si(float(i.evaluate("e => e.value")))
                for span in root.query_selector_all("[data-result]"):
                    line = config["lines"][span.get_attribute("data-line") or "now"]
                    design = {**(opening if line["opening"] else now), **(line["set"] or {})}
                    py = model(design)
                    assert "error" not in py, (py, design)
                    event, field = span.get_attribute("data-result").split(".")
                    want = getattr(py[event], field)
                    have = float(span.get_attribute("data-value"))
                    assert abs(have - want) <= RTOL * _scales(py)[field], (
                        config["figure"], c.option, line["key"], event, field, have, want)
                    checked += 1
                after = charts.screenshot()
                assert after != before, f"moving {c.option} left the charts as they were"
                before = after
            assert checked >= len(controls) * len(config["results"])
        assert not errors and not outside, (errors, outside)
        return times
    finally:
        page.close()


def test_vendored_chart_library_is_as_fetched():
    import hashlib

    folder = REPO / "book" / "_static" / "vendor" / "uplot"
    for line in (folder / "SHA256SUMS").read_text().splitlines():
        digest, name = line.split()
        assert hashlib.sha256((folder / name).read_bytes()).hexdigest() == digest, name


BAD = """
async ([src, cases]) => {
  const { fly } = await import(src);
  return cases.map(c => {
    try { fly(c); return "flew"; } catch (e) { return `${e.name}: ${e.message}`; }
  });
}
"""


def test_bad_options_are_refused_by_name(live_page):
    """As WaterRocket does: a value out of range, or an option the page cannot fly, is a
    RangeError naming it, before any step (never a NaN in a figure)."""
    page, url, errors, outside = live_page
    cases = [({"fill": 1.5}, "fill"), ({"p0": 5e4}, "p0"),
             ({"drag_coefficient": -1}, "drag_coefficient"),
             ({"launch_angle": 60}, "rail_length"), ({"nozzle_area": 1.0}, "nozzle_area"),
             ({"inertial_head": True}, "inertial_head"), ({"air_pulse": 1}, "air_pulse"),
             ({"p_atm": 0}, "p_atm")]
    got = page.evaluate(BAD, [f"{url}/live/flight.js", [c for c, _ in cases]])
    for (case, name), message in zip(cases, got):
        assert message.startswith(f"RangeError: {name}"), (case, message)
