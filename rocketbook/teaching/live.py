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
