"""This book's value for each number the paper reports, and the verdict against it.

One place computes "the book's value of reading X" so that the chapters (tables), the
validation chapter and the tests all compare the same thing.  The verdict is computed:
``agrees`` when the value rounds to the paper's printed value (:meth:`Reading.agrees`),
``differs`` otherwise.
"""
from __future__ import annotations

import numpy as np

from rocketbook import paper


def water_values(flight, best_fills) -> dict:
    """Book values of :data:`paper.WATER_READINGS` from a flight of the paper's case and the
    best water fractions at 2, 3 and 4 atm (from a Fig. 8 sweep)."""
    f = flight
    return {
        "burn_time": f.burnout.t,
        "exhaust_velocity_start": f.exhaust_velocity[0],
        "exhaust_velocity_end": f.exhaust_velocity[-1],
        "thrust_start": f.thrust[0],
        "thrust_end": f.thrust[-1],
        "mass_start": f.mass[0],
        "mass_end": f.mass[-1],
        "acceleration_start": f.acceleration[0],
        "acceleration_end": f.acceleration[-1],
        "pressure_end": f.pressure[-1],
        "temperature_start": f.temperature[0],
        "temperature_end": f.temperature[-1],
        "kinetic_to_work_start": f.kinetic_power[0] / f.work_power[0],
        "burnout_height": f.burnout.height,
        "burnout_velocity": f.burnout.velocity,
        "apex_time": f.apex.t,
        "apex_height": f.apex.height,
        "best_fill_2atm": best_fills[0],
        "best_fill_3atm": best_fills[1],
        "best_fill_4atm": best_fills[2],
    }


def best_fills(rocket, pressures=(2.0e5, 3.0e5, 4.0e5), fills=None):
    """Water fraction of the highest apex at each initial pressure (Fig. 8), on a 0.1 % grid."""
    import rocketbook as rb

    fills = np.linspace(0.02, 0.9, 881) if fills is None else np.asarray(fills)
    heights = rb.sweep(rocket, fill=fills, p0=np.asarray(pressures, dtype=float)[:, None])
    return fills[np.argmax(heights, axis=1)]


def port_best_fills(fills, pressures=(2.0e5, 3.0e5, 4.0e5)) -> tuple[list, list]:
    """The listed program's Fig. 8 (chapter 6): at each initial pressure, the water fraction
    of the highest apex the port (``reference.basic.wrocket_apex``, the paper's bottle)
    reaches over the grid ``fills``, and the smallest fraction at which the listing stops
    with an error (NaN if it never does): with much water the air falls to P_A before the
    water is gone, and line 270 takes the SQR of a negative number ("Illegal function
    call")."""
    from rocketbook.reference import basic

    fills = np.asarray(fills, dtype=float)
    length = paper.WATER["length"]
    best, limit = [], []
    for p0 in pressures:
        apex = np.full(len(fills), np.nan)
        for i, fill in enumerate(fills):
            try:
                apex[i] = basic.wrocket_apex(p0=p0, x0=length * (1 - fill))
            except basic.BasicError:
                pass                        # the listing stops: no apex
        best.append(float(fills[int(np.nanargmax(apex))]))
        stops = np.isnan(apex)
        limit.append(float(fills[stops].min()) if stops.any() else np.nan)
    return best, limit


def paper_water_values() -> dict:
    """Book values of every §3 reading for the paper's own case (accurate model)."""
    import rocketbook as rb

    return water_values(rb.WaterRocket().fly(), best_fills(rb.WaterRocket()))


def verdicts(readings: dict, values: dict) -> dict:
    """key -> (paper value, book value, difference, 'agrees' | 'differs')."""
    missing = set(readings) - set(values)
    if missing:
        raise KeyError(f"no book value for readings {sorted(missing)}")
    out = {}
    for key, reading in readings.items():
        value = float(values[key])
        out[key] = (reading.value, value, value - reading.value,
                    "agrees" if reading.agrees(value) else "differs")
    return out


def of_kind(readings: dict, kind: str) -> dict:
    """The readings of one ``kind``: ``"prediction"`` or ``"input"`` (see rocketbook.paper)."""
    if kind not in ("prediction", "input"):
        raise ValueError(f"kind must be 'prediction' or 'input', not {kind!r}")
    return {k: r for k, r in readings.items() if r.kind == kind}


def agreement(readings: dict, values: dict) -> tuple[int, int, list]:
    """(agreeing, total, differing keys) over the *predictions* among ``readings``: inputs
    echoed back agree by construction and are not counted."""
    judged = verdicts(of_kind(readings, "prediction"), values)
    differing = [k for k, v in judged.items() if v[3] == "differs"]
    return len(judged) - len(differing), len(judged), differing


def markdown_escaped(text: str) -> str:
    """``text`` shown as written in a Markdown table cell: the paper's "300[K](27℃)" is
    not a link, nor "*" emphasis, nor "|" a new cell."""
    return "".join("\\" + ch if ch in "\\`*_[]<|" else ch for ch in text)


def markdown_table(readings: dict, columns: dict, kind: str | None = None,
                   extra: dict | None = None) -> str:
    """A Markdown table: reading, source, paper, the paper's own words (its Japanese
    sentence, ``Reading.quote``), then one value and one verdict column per entry of
    ``columns`` (name -> values dict), and a column per entry of ``extra`` (name ->
    {key: text}).  ``kind`` keeps only the predictions or only the inputs echoed back."""
    if kind is not None:
        readings = of_kind(readings, kind)
    extra = extra or {}
    head = ["reading", "source", "paper", "the paper's words"]
    for name in columns:
        head += [name, "verdict"]
    head += list(extra)
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    judged = {name: verdicts(readings, vals) for name, vals in columns.items()}
    for key, r in readings.items():
        row = [key.replace("_", " "), r.source, f"{r.value:g} {r.unit}".strip(),
               markdown_escaped(r.quote) or "—"]
        for name in columns:
            _, value, diff, verdict = judged[name][key]
            row += [f"{value:.4g} ({diff:+.2g})", verdict]
        row += [str(texts[key]) for texts in extra.values()]
        lines.append("| " + " | ".join(row) + " |")
    return "\n".join(lines)


def gas_values(flight, water_flight, apex_6atm: float, gamma: float = 1.4,
               p_atm: float = 1.0e5) -> dict:
    """Book values of :data:`paper.GAS_READINGS`.

    ``flight``: the gas rocket at 3.0 atm; ``water_flight``: the water rocket of §3 (for the
    ratio of initial accelerations); ``apex_6atm``: the apex at 6.0 atm.  The critical ratios
    and the choking threshold come from chapter 4's generated code at ``gamma``, ``p_atm``.
    """
    from rocketbook.generated import gas_jet as gj

    f = flight
    choked = np.asarray(f.choked, dtype=bool)
    return {
        "choking_threshold": float(gj.choking_pressure(P_A=p_atm, gamma=gamma)),
        "critical_temperature_ratio": float(gj.critical_temperature_ratio(gamma=gamma)),
        "critical_pressure_ratio": float(gj.critical_pressure_ratio(gamma=gamma)),
        "critical_density_ratio": float(gj.critical_density_ratio(gamma=gamma)),
        "burn_time": f.burnout.t,
        "exhaust_velocity_choked": f.exhaust_velocity[0],
        "thrust_start": f.thrust[0],
        "acceleration_start": f.acceleration[0],
        "acceleration_ratio_to_water": f.acceleration[0] / water_flight.acceleration[0],
        "temperature_start": f.temperature[0],
        "temperature_end": f.temperature[-1],
        "internal_to_work_start": f.internal_energy_power[0] / f.work_power[0],
        "exit_temperature_start": f.exit_temperature[0],
        "choked_until": float(f.t[choked].max()) if choked.any() else 0.0,
        "burnout_height": f.burnout.height,
        "burnout_velocity": f.burnout.velocity,
        "apex_height": f.apex.height,
        "apex_height_6atm": apex_6atm,
    }


def paper_gas_values() -> dict:
    """Book values of every §6 reading for the paper's own case (accurate model)."""
    import rocketbook as rb

    return gas_values(rb.GasRocket().fly(), rb.WaterRocket().fly(),
                      rb.GasRocket(p0=6.0e5).fly().apex.height)


CAUSES = {
    ("agrees", "agrees"): "reproduced",
    ("agrees", "differs"): "the program's numerics",
    ("differs", "differs"): "the text differs from its own program",
    ("differs", "agrees"): "the port misses, the accurate solution agrees",
}


def classify(reading, port_value: float, accurate_value: float) -> str:
    """Where a reading comes from, judged by which of the two solutions reproduce it.

    - ``reproduced``: both the faithful port and the accurate solution agree with the paper;
    - ``the program's numerics``: the port agrees but the accurate solution of the same
      equations does not, so the paper's number carries the program's step-size error or
      stopping rule;
    - ``the text differs from its own program``: neither agrees, so the number in the text did
      not come from the program as listed (if port and accurate agree with each other, the
      equations are solved right and the text is off);
    - ``the port misses, the accurate solution agrees``: the program's discretisation error
      moved the number away, yet the text has the accurate value.
    """
    key = ("agrees" if reading.agrees(port_value) else "differs",
           "agrees" if reading.agrees(accurate_value) else "differs")
    return CAUSES[key]
