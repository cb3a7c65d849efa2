"""Safe pressures for PET bottles: the paper's own limit, and the book's margin below it.

The paper closes its gas-rocket results (Fig. 17) with "PET bottles are thought to reach their
limit of strength at about 6.0-8.0 atm".  Its pressures are absolute (the outside air is
P_A = 1 atm), so the limit is read as absolute too, the cautious reading: were it a gauge
pressure, the bottle would hold 1 atm more.  A launch in class stays a factor
``SAFETY_FACTOR`` below the low end of that range.  Chapter 16 (launch day) explains the
margin; every chapter whose parameters reach above the safe pressure says so on its page
(``pressure_warning``), whether the page's author or a student set the value.
"""
from __future__ import annotations

import numpy as np

ATM = 1.0e5
"""The paper's atmosphere [Pa] (its programs use 1 atm = 1.0e5 Pa)."""

BURST_PRESSURE_RANGE = (6.0 * ATM, 8.0 * ATM)
"""Where a PET bottle may burst, the paper's 6.0-8.0 atm, absolute [Pa]."""

SAFETY_FACTOR = 1.5
"""How far below the low end of the burst range a class launches."""

SAFE_PRESSURE = BURST_PRESSURE_RANGE[0] / SAFETY_FACTOR
"""The highest launch pressure this book recommends, absolute [Pa] (4 atm)."""


def _highest(pressures) -> float:
    values = np.asarray(pressures, dtype=float).ravel()
    if values.size == 0 or not np.all(np.isfinite(values)):
        raise ValueError(f"pressures must be finite numbers, got {pressures!r}")
    return float(values.max())


def above_safe_limit(pressures) -> bool:
    """True when any of ``pressures`` (absolute, Pa) is above ``SAFE_PRESSURE``."""
    return _highest(pressures) > SAFE_PRESSURE


def pressure_warning(pressures, what: str = "This page's pressure") -> str:
    """A MyST warning box when any of ``pressures`` (absolute, Pa) is above the safe limit.

    Returns ``""`` when every pressure is at or below ``SAFE_PRESSURE``, so a chapter can
    display the result unconditionally and a student who raises a pressure sees the box.
    ``what`` names the parameter or sweep, e.g. ``"Fig. 17's sweep"``.
    """
    highest = _highest(pressures)
    if highest <= SAFE_PRESSURE:
        return ""
    low, high = (p / ATM for p in BURST_PRESSURE_RANGE)
    if highest >= BURST_PRESSURE_RANGE[0]:
        where = (f"inside or above the {low:.0f}–{high:.0f} atm at which the paper expects "
                 "a PET bottle to burst")
    else:
        where = (f"below the paper's {low:.0f}–{high:.0f} atm bursting limit but above this "
                 f"book's safe launch pressure of {SAFE_PRESSURE / ATM:.1f} atm, a factor "
                 f"{SAFETY_FACTOR:g} below it")
    return (":::{admonition} Above the safe limit for a real bottle\n:class: warning\n\n"
            f"{what} reaches {highest / ATM:.1f} atm (absolute), {where}. The numbers "
            "here are physics, not a launch plan: never pressurise a bottle this far. "
            f"A class launches at {SAFE_PRESSURE / ATM:.1f} atm or less; see "
            "{doc}`16-launch-day`.\n:::")


def show_pressure_warning(pressures, what: str = "This page's pressure") -> None:
    """Display ``pressure_warning`` in a notebook (nothing when the pressures are safe)."""
    text = pressure_warning(pressures, what)
    if text:
        from IPython.display import Markdown, display

        display(Markdown(text))
