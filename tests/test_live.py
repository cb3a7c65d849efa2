"""The live book's flight engine (book/_static/live/flight.js, on the generated JavaScript)
against the Python model, in headless Chromium: random designs across the controls'
ranges, every event to 1e-6."""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

import rocketbook as rb
from rocketbook.teaching.live import designer_controls

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "tools"))

DESIGNS = 40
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
    rng = np.random.default_rng(seed)
    designs = []
    for _ in range(n):
        d = dict(BASE)
        for c in designer_controls(BASE["p_atm"]):
            shown = rng.uniform(c.low, c.high)
            if c.option == "launch_angle" and rng.random() < 0.25:
                shown = 90.0                                   # a quarter vertical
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


# --- the live designer in the built book (test_browser.py and test_japanese.py call this) ----

def _scales(py):
    present = [py[name] for name in EVENTS if py[name] is not None]
    tallest = max([1.0] + [abs(e.height) for e in present])
    return dict(t=max(e.t for e in present), height=tallest,
                velocity=max([1.0] + [e.speed for e in present]),
                downrange=max([tallest] + [abs(e.downrange) for e in present]))


def check_live_designer(browser, url, gauge_word):
    """Chapter 17's page at ``url``: six controls named by data-option with the safe
    pressure limit, each moved in turn; after every move the shown results (data-value)
    are the Python model's for the controls' design to 1e-6, and the charts have changed.
    No console error, no request outside the build.  Returns the redraw times [ms]."""
    from urllib.parse import urlsplit

    from rocketbook.teaching import safety

    page = browser.new_page(viewport={"width": 1280, "height": 900})
    errors, outside = [], []
    origin = "{0.scheme}://{0.netloc}".format(urlsplit(url))
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    page.on("request", lambda q: None if q.url.startswith(origin) else outside.append(q.url))
    try:
        page.goto(url, wait_until="load")
        page.wait_for_selector(".rb-live[data-redraws]", timeout=30_000)
        config = page.evaluate("""() => JSON.parse(document.querySelector(
            ".rb-live script[type='application/json']").textContent)""")
        controls = {c.option: c for c in designer_controls(config["base"]["p_atm"])}
        inputs = page.query_selector_all(".rb-live input[data-option]")
        assert [i.get_attribute("data-option") for i in inputs] == list(controls)
        pressure = page.query_selector(".rb-live input[data-option='p0']")
        limit = controls["p0"].to_si(float(pressure.get_attribute("max")))
        assert limit - config["base"]["p_atm"] == pytest.approx(safety.SAFE_GAUGE_PRESSURE)
        label = pressure.evaluate("e => e.closest('label').textContent")
        assert gauge_word in label, label
        assert page.evaluate("document.querySelector('.tag_rb-static-figure .cell_output')"
                             ".offsetParent") is None        # the static figure gives way
        charts = page.query_selector(".rb-live-charts")
        before = charts.screenshot()
        times, checked = [], 0
        for k, (option, c) in enumerate(controls.items()):
            shown = c.low + (0.3 + 0.1 * k) * (c.high - c.low)
            shown = c.low + round((shown - c.low) / c.step) * c.step
            count = int(page.get_attribute(".rb-live", "data-redraws"))
            ms = page.evaluate("""([option, value]) => {
                const input = document.querySelector(
                    `.rb-live input[data-option='${option}']`);
                input.value = String(value);
                const t0 = performance.now();
                document.querySelector(".rb-live").rocketbookRedraw();
                return performance.now() - t0;
            }""", [option, shown])
            times.append(ms)
            page.evaluate("""([option, value]) => {
                const input = document.querySelector(
                    `.rb-live input[data-option='${option}']`);
                input.dispatchEvent(new Event('input'));
            }""", [option, shown])
            page.wait_for_function(f"Number(document.querySelector('.rb-live')"
                                   f".dataset.redraws) >= {count + 2}")
            design = dict(config["base"])
            for i in inputs:
                ctl = controls[i.get_attribute("data-option")]
                design[ctl.option] = ctl.to_si(float(i.evaluate("e => e.value")))
            py = python_events(design)
            assert "error" not in py, (py, design)
            scales = _scales(py)
            for span in page.query_selector_all(".rb-live [data-result]"):
                event, field = span.get_attribute("data-result").split(".")
                want = getattr(py[event], field)
                have = float(span.get_attribute("data-value"))
                assert abs(have - want) <= RTOL * scales[field], (option, event, field,
                                                                  have, want)
                checked += 1
            after = charts.screenshot()
            assert after != before, f"moving {option} left the charts as they were"
            before = after
        assert checked >= len(controls) * 4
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
