"""The live figures' controls: which ``WaterRocket`` option each one sets, the unit it shows
and its range.  The chapters' HTML and the browser tests read them from here, so a slider
and its test cannot disagree.  (The flight engine itself is ``book/_static/live/flight.js``;
this module holds no physics.)"""
from __future__ import annotations

import math
from dataclasses import dataclass

from rocketbook.teaching import safety


@dataclass(frozen=True)
class Control:
    """One ``<input type="range">``: ``option`` is the ``WaterRocket`` keyword it sets
    (``data-option``), ``low``/``high``/``step`` are in the shown ``unit``; the option's SI
    value is ``value·scale + offset``, or the area ``π (value·scale)²/4`` for a
    ``diameter``."""

    option: str
    label: str
    unit: str
    low: float
    high: float
    step: float
    scale: float = 1.0
    offset: float = 0.0
    diameter: bool = False
    digits: int = 2

    def to_si(self, value: float) -> float:
        """The option's SI value for a shown value."""
        if self.diameter:
            return math.pi * (value * self.scale)**2 / 4
        return value * self.scale + self.offset

    def from_si(self, si: float) -> float:
        """The shown value of an SI option value (the inverse of :meth:`to_si`)."""
        if self.diameter:
            return math.sqrt(4 * si / math.pi) / self.scale
        return (si - self.offset) / self.scale


def designer_controls(p_atm: float) -> tuple[Control, ...]:
    """Chapter 17's six controls.  The pressure is shown as a pump's gauge reads it, in bar,
    and stops at the book's safe gauge pressure (chapter 16)."""
    safe_bar = safety.SAFE_GAUGE_PRESSURE / 1e5
    return (
        Control("p0", "gauge pressure", "bar", 0.2, safe_bar, 0.1, scale=1e5, offset=p_atm,
                digits=1),
        Control("fill", "water fraction", "", 0.05, 0.8, 0.01),
        Control("nozzle_area", "nozzle diameter", "mm", 8.0, 22.0, 0.5, scale=1e-3,
                diameter=True, digits=1),
        Control("dry_mass", "dry mass", "g", 50.0, 300.0, 5.0, scale=1e-3, digits=0),
        Control("drag_coefficient", "drag coefficient", "", 0.0, 1.0, 0.05),
        Control("launch_angle", "launch angle", "°", 30.0, 90.0, 1.0, digits=0),
    )


@dataclass(frozen=True)
class Result:
    """A number the live figure shows: ``key`` is ``event.field`` of the flight
    (``data-result``), shown as ``value·scale`` in ``unit`` with ``digits`` decimals."""

    key: str
    unit: str
    digits: int
    scale: float = 1.0


DESIGNER_RESULTS = (Result("apex.height", "m", 1), Result("landing.downrange", "m", 1),
                    Result("burnout.t", "s", 3), Result("landing.t", "s", 2))


def figure_html(figure: str, base: dict, opening: dict, controls, results,
                fills=()) -> str:
    """The live figure's place in the page: its settings as JSON (the chapter's design and
    fixed parameters, the controls' ranges) and the scripts that build it (loaded once
    however many figures a page has).  Every option
    value in SI units, as ``WaterRocket`` takes it."""
    import json
    from dataclasses import asdict

    names = {c.option for c in controls}
    missing = names - set(opening)
    if missing:
        raise ValueError(f"opening design lacks {sorted(missing)}")
    config = dict(figure=figure, base=base, opening=opening,
                  controls=[asdict(c) for c in controls],
                  results=[asdict(r) for r in results], fills=[float(f) for f in fills])
    text = json.dumps(config).replace("</", "<\\/")      # safe inside <script>
    return (f'<div class="rb-live" data-figure="{figure}">'
            f'<script type="application/json">{text}</script>'
            '<div class="rb-live-body"></div></div>'
            '<link rel="stylesheet" href="_static/vendor/uplot/uPlot.min.css">'
            # classic scripts, deferred: they run in order once the page (the words list
            # after the figure included) is parsed, from a server or from disk alike
            '<script defer src="_static/vendor/uplot/uPlot.iife.min.js"></script>'
            '<script defer src="_static/live/rocketbook-live.js"></script>')


def designer_fills(n_fills: int):
    """The water fractions of the designer's apex-against-fill panel."""
    import numpy as np

    return np.linspace(0.02, 0.8, n_fills)
