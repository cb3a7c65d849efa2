"""One function per figure of the paper (water rocket, §3), drawn from a :class:`Flight`.

Each function draws the book's curves and marks the paper's stated readings (from
``rocketbook.paper``) as open symbols, so the reader sees at a glance where the two agree.
Figures are returned, not shown: the chapter decides.
"""
from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from rocketbook import paper as _paper

PAPER_STYLE = dict(marker="o", mfc="none", mec="k", ms=8, ls="none", zorder=5)


def _mark(ax, t, value, label=None):
    ax.plot([t], [value], **PAPER_STYLE, label=label)


def _twin(ax, color="C3"):
    tw = ax.twinx()
    tw.tick_params(axis="y", colors=color)
    tw.yaxis.label.set_color(color)
    return tw


def _readings(readings):
    return _paper.WATER_READINGS if readings is None else readings


def _two_series(t, left, right, left_label, right_label, marks_left=(), marks_right=()):
    """A time plot with a second y axis; ``marks_*`` are (t, value) readings of the paper.

    ``left_label`` and ``right_label`` are (legend entry, axis label) pairs: the
    legend names the curve in words, the axis carries only its symbol and unit.
    """
    (left_legend, left_axis), (right_legend, right_axis) = left_label, right_label
    fig, ax = plt.subplots(figsize=(6.4, 3.6))
    ax.plot(t, left, color="C0", label=left_legend)
    ax.set(xlabel=r"$t$ [s]", ylabel=left_axis)
    tw = _twin(ax)
    tw.plot(t, right, color="C3", label=right_legend)
    tw.set_ylabel(right_axis)
    for k, (tm, value) in enumerate(marks_left):
        _mark(ax, tm, value, "paper's readings" if k == 0 else None)
    for tm, value in marks_right:
        _mark(tw, tm, value, None if marks_left else "paper's readings")
    _legend(fig, ax, tw)
    return fig


def _start_end(flight, r, left, right, mark, scale_left=1.0, scale_right=1.0, offset_right=0.0):
    if not mark:
        return (), ()
    tb = flight.burnout.t
    return ([(0, r[f"{left}_start"].value * scale_left), (tb, r[f"{left}_end"].value * scale_left)],
            [(0, r[f"{right}_start"].value * scale_right + offset_right),
             (tb, r[f"{right}_end"].value * scale_right + offset_right)])


def fig3_exhaust_velocity_and_thrust(flight, readings=None, mark=True):
    """Fig. 3: jet speed v [m/s] and thrust ρSv² [N] against t."""
    ml, mr = _start_end(flight, _readings(readings), "exhaust_velocity", "thrust", mark)
    return _two_series(flight.t, flight.exhaust_velocity, flight.thrust,
                       ("jet speed v", r"$v$ [m/s]"), ("thrust F", r"$F$ [N]"),
                       ml, mr)


def fig4_mass_and_acceleration(flight, readings=None, mark=True):
    """Fig. 4: rocket mass M [kg] and acceleration dV/dt [m/s²] against t."""
    ml, mr = _start_end(flight, _readings(readings), "mass", "acceleration", mark)
    return _two_series(flight.t, flight.mass, flight.acceleration,
                       ("mass M", r"$M$ [kg]"),
                       ("acceleration dV/dt", r"$dV/dt$ [m/s²]"), ml, mr)


def fig5_pressure_and_temperature(flight, readings=None, mark=True):
    """Fig. 5: air pressure P [atm = 1e5 Pa] and temperature [°C] against t."""
    r = _readings(readings)
    ml = [(flight.burnout.t, r["pressure_end"].value / _paper.ATM)] if mark else ()
    mr = _start_end(flight, r, "temperature", "temperature", mark, offset_right=-273.0)[1]
    return _two_series(flight.t, flight.pressure / _paper.ATM, flight.temperature - 273.0,
                       ("pressure P", r"$P$ [atm = $10^5$ Pa]"),
                       ("temperature T", r"$T$ [°C]"), ml, mr)


def fig6_energy_rates(flight, readings=None, mark=True):
    """Fig. 6: jet kinetic-energy rate K and atmosphere work rate W [J/s] against t."""
    fig, ax = plt.subplots(figsize=(6.4, 3.6))
    ax.plot(flight.t, flight.kinetic_power, label="K, jet kinetic energy")
    ax.plot(flight.t, flight.work_power, label="W, work on the atmosphere")
    ax.set(xlabel=r"$t$ [s]", ylabel=r"$K$, $W$ [J/s]", ylim=(0, None))
    if mark:
        ratio = _readings(readings)["kinetic_to_work_start"].value
        _mark(ax, 0, ratio * flight.work_power[0], "paper: K = W at the start")
    ax.legend()
    return fig


def fig7_velocity_and_height(flight, readings=None, mark=True):
    """Fig. 7: V–t and X–t, powered phase and coast up to the apex."""
    r = _readings(readings)
    t, h, v = flight.trajectory("apex")
    fig, ax = plt.subplots(figsize=(6.4, 3.6))
    ax.plot(t, v, color="C0", label="velocity V")
    ax.set(xlabel=r"$t$ [s]", ylabel=r"$V$ [m/s]")
    tw = _twin(ax)
    tw.plot(t, h, color="C3", label="height X")
    tw.set_ylabel(r"$X$ [m]")
    ax.axvline(flight.burnout.t, color="0.6", lw=0.8, ls="--")
    if mark:
        _mark(ax, flight.burnout.t, r["burnout_velocity"].value, "paper's readings")
        _mark(tw, flight.burnout.t, r["burnout_height"].value)
        _mark(tw, r["apex_time"].value, r["apex_height"].value)
    _legend(fig, ax, tw)
    return fig


def fig8_apex_against_fill(fills, pressures, heights, best=None, readings=None, mark=True):
    """Fig. 8: apex height against water fraction, one curve per initial pressure."""
    r = _readings(readings)
    fig, ax = plt.subplots(figsize=(6.4, 3.8))
    for k, (p, row) in enumerate(zip(pressures, heights)):
        ax.plot(100 * np.asarray(fills), row, color=f"C{k}", label=f"P0 = {p / _paper.ATM:.1f} atm")
        if best is not None:
            ax.plot(100 * best[k], np.max(row), "v", color=f"C{k}", ms=7)
    if mark:
        first = True
        for p in pressures:
            key = f"best_fill_{p / _paper.ATM:.0f}atm"
            if key in r and np.isclose(p / _paper.ATM, round(p / _paper.ATM)):
                ax.axvline(100 * r[key].value, color="k", lw=0.8, ls=":",
                           label="paper's best fractions" if first else None)
                first = False
    # the water fraction is the filled length over the bottle's, (L - x0)/L
    ax.set(xlabel=r"$(L - x_0)/L$ [%]", ylabel=r"$X_\max$ [m]", ylim=(0, None))
    ax.legend()
    return fig


def _legend(fig, *axes):
    handles, labels = [], []
    for a in axes:
        h, lab = a.get_legend_handles_labels()
        handles += h
        labels += lab
    axes[0].legend(handles, labels, loc="best", fontsize="small")
    fig.tight_layout()
