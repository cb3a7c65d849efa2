"""The schematic figures, drawn by code: the paper's Figs 1, 2, 9 and 10, the whole flight's
phases and the forces on a rocket in flight.

Every symbol is written as the equations write it: the label text of a symbol is
``sympy.latex`` of the symbol in :mod:`rocketbook.symbolic.symbols`, so a schematic cannot drift from
the equations it illustrates.  Each function returns a :class:`Schematic` (the figure and the
symbols it labels); :func:`svg` turns it into an SVG image for the page, and the tests check
that each schematic labels every symbol its figure needs.
"""
from __future__ import annotations

import dataclasses
import io

import matplotlib.pyplot as plt
import numpy as np
import sympy as sp
from matplotlib import patches

from rocketbook.symbolic import symbols as sym

WATER = "#9ecae1"
AIR = "#f7f7f7"
WALL = "#252525"
ARROW = "#d62728"
FLOW = "#1f77b4"
STYLE = {"mathtext.fontset": "cm", "font.size": 11, "svg.fonttype": "path",
         "svg.hashsalt": "rocketbook"}  # fixed ids: the same SVG on every build


@dataclasses.dataclass
class Schematic:
    """A drawn schematic: ``figure`` and the TeX of every symbol it labels, in order."""

    figure: plt.Figure
    labels: list[str]

    def _repr_svg_(self):  # shown as SVG when a notebook cell ends with a Schematic
        return svg_text(self)


def tex(symbol) -> str:
    """The TeX of a symbol as the equations print it (a SymPy symbol or a TeX string)."""
    return symbol if isinstance(symbol, str) else sp.latex(symbol)


class _Canvas:
    """An axes in drawing units (no ticks) that remembers every symbol it labels."""

    def __init__(self, size, xlim, ylim):
        with plt.rc_context(STYLE):
            self.fig, self.ax = plt.subplots(figsize=size)
        self.ax.set_xlim(*xlim)
        self.ax.set_ylim(*ylim)
        self.ax.set_aspect("equal")
        self.ax.axis("off")
        self.labels: list[str] = []

    def label(self, x, y, *symbols, text="", **kw):
        """Write ``$symbols$`` (comma separated) and an optional plain ``text`` after them."""
        body = r",\ ".join(tex(s) for s in symbols)
        self.labels.extend(tex(s) for s in symbols)
        shown = (f"${body}$" if body else "") + (f" {text}" if text else "")
        kw.setdefault("fontsize", 15 if body else 11)
        kw.setdefault("ha", "center")
        kw.setdefault("va", "center")
        with plt.rc_context(STYLE):
            self.ax.text(x, y, shown, **kw)

    def formula(self, x, y, template: str, *symbols, **kw):
        """Write a formula: ``template`` with one ``{}`` per symbol, e.g. ``"{} {} {}^2"``."""
        self.labels.extend(tex(s) for s in symbols)
        kw.setdefault("fontsize", 15)
        kw.setdefault("ha", "center")
        kw.setdefault("va", "center")
        with plt.rc_context(STYLE):
            self.ax.text(x, y, "$" + template.format(*(tex(s) for s in symbols)) + "$", **kw)

    def arrow(self, start, end, color=ARROW, width=1.8, style="-|>", **kw):
        self.ax.add_patch(patches.FancyArrowPatch(start, end, arrowstyle=style,
                                                  mutation_scale=14, lw=width, color=color,
                                                  shrinkA=0, shrinkB=0, **kw))

    def dimension(self, start, end, *symbols, offset=(0.0, 0.0), **kw):
        """A two-headed dimension line from ``start`` to ``end``, labelled at its middle."""
        self.arrow(start, end, color=WALL, width=0.9, style="<|-|>")
        mid = (0.5 * (start[0] + end[0]) + offset[0], 0.5 * (start[1] + end[1]) + offset[1])
        self.label(*mid, *symbols, **kw)

    def done(self) -> Schematic:
        self.fig.tight_layout(pad=0.2)
        plt.close(self.fig)
        return Schematic(self.fig, self.labels)


def _bottle(c: _Canvas, x0, y0, width, height, neck, water_top, nozzle_down=True):
    """A cylinder with a short neck at the bottom: air above ``water_top``, water below."""
    c.ax.add_patch(patches.Rectangle((x0, y0), width, water_top - y0, fc=WATER, ec="none"))
    c.ax.add_patch(patches.Rectangle((x0, water_top), width, y0 + height - water_top,
                                     fc=AIR, ec="none"))
    c.ax.add_patch(patches.Rectangle((x0, y0), width, height, fc="none", ec=WALL, lw=2))
    mid = x0 + width / 2
    c.ax.add_patch(patches.Rectangle((mid - neck / 2, y0 - 0.35), neck, 0.35, fc=WATER,
                                     ec=WALL, lw=2))
    c.ax.plot([x0, x0 + width], [water_top, water_top], color=FLOW, lw=1.2)
    return mid


def water_rocket() -> Schematic:
    """Fig. 1 of the paper: the bottle as a cylinder of cross-section S₁ and length L with a
    nozzle of effective area S; air at P, T above the water, the water surface at x below the
    top (x is the length of the air column), the jet v into the outside pressure P_A
    (eqs. (2-1)-(2-3))."""
    c = _Canvas((5.2, 4.4), (-1.2, 6.2), (-2.2, 5.2))
    x0, y0, w, h, top = 1.0, 0.0, 2.4, 4.6, 2.0
    mid = _bottle(c, x0, y0, w, h, 0.5, top)
    c.label(mid, 3.3, sym.P, sym.T, text="air", fontsize=13)
    c.label(mid, 1.0, sym.rho, text="water", fontsize=13)
    c.dimension((x0 + w + 0.45, y0), (x0 + w + 0.45, y0 + h), sym.L, offset=(0.35, 0))
    c.dimension((x0 - 0.45, top), (x0 - 0.45, y0 + h), sym.x, offset=(-0.35, 0))
    c.dimension((x0, y0 + h + 0.3), (x0 + w, y0 + h + 0.3), sym.S1, offset=(0, 0.3),
                text="(cross-section)")
    c.label(mid + 0.9, y0 - 0.2, sym.S, text="(nozzle)", ha="left")
    c.arrow((mid, y0 - 0.45), (mid, y0 - 1.7), color=FLOW, width=2.4)
    c.label(mid + 0.35, y0 - 1.2, sym.v, ha="left")
    c.label(4.9, -1.3, sym.P_A, text="outside", ha="center")
    return c.done()


def rocket_motion() -> Schematic:
    """Fig. 2 of the paper: the rocket on a vertical X axis, moving up at V, the water leaving
    the nozzle at v relative to the rocket; thrust ρSv² up, weight Mg down (eq. (3-1))."""
    c = _Canvas((4.6, 4.6), (-1.6, 5.6), (-2.6, 6.0))
    c.arrow((0.0, -2.3), (0.0, 5.6), color=WALL, width=1.2)
    c.label(-0.35, 5.4, sym.X)
    c.ax.plot([-0.15, 0.15], [-2.0, -2.0], color=WALL, lw=1.2)
    c.label(-0.45, -2.0, "0")
    x0, y0, w, h = 1.4, 0.2, 1.6, 3.2
    mid = _bottle(c, x0, y0, w, h, 0.4, 1.3)
    c.ax.add_patch(patches.Polygon([(x0, y0 + h), (mid, y0 + h + 0.9), (x0 + w, y0 + h)],
                                   closed=True, fc=AIR, ec=WALL, lw=2))
    c.label(mid, 2.6, sym.M)
    c.ax.plot([-0.15, 0.15], [y0 - 0.35, y0 - 0.35], color=WALL, lw=1.2)
    c.ax.plot([0.15, x0], [y0 - 0.35, y0 - 0.35], color=WALL, lw=0.6, ls=":")
    c.arrow((x0 + w + 0.5, 1.2), (x0 + w + 0.5, 2.9), color=WALL, width=1.8)
    c.label(x0 + w + 0.85, 2.1, sym.V, ha="left")
    c.arrow((mid, y0 - 0.45), (mid, y0 - 2.0), color=FLOW, width=2.4)
    c.label(mid + 0.3, y0 - 1.5, sym.v, ha="left", text="(relative to the rocket)",
            fontsize=10)
    c.arrow((x0 - 0.35, 1.4), (x0 - 0.35, 3.6), color=ARROW, width=2.2)
    c.formula(x0 - 0.55, 3.9, "{} {} {}^2", sym.rho, sym.S, sym.v)
    c.arrow((x0 + w + 0.5, 0.6), (x0 + w + 0.5, -0.9), color=ARROW, width=2.2)
    c.formula(x0 + w + 0.85, -0.6, "{} {}", sym.M, sym.g, ha="left")
    return c.done()


def stream_tube() -> Schematic:
    """Fig. 9 of the paper: a steady stream tube; at face A the area S_A, speed v_A,
    pressure P_A, density ρ_A and internal energy per mass E_A, likewise at B; the same mass
    m = ρ_A S_A v_A = ρ_B S_B v_B passes each face every second (eq. (4-1))."""
    c = _Canvas((6.4, 3.2), (-0.6, 10.6), (-2.6, 2.8))
    s = np.linspace(0, 10, 200)
    half = 1.5 - 0.9 / (1 + np.exp(-(s - 5) * 1.1))
    c.ax.fill_between(s, -half, half, color=AIR, lw=0)
    c.ax.plot(s, half, color=WALL, lw=2)
    c.ax.plot(s, -half, color=WALL, lw=2)
    for xa, name in ((1.5, "A"), (8.5, "B")):
        r = float(np.interp(xa, s, half))
        c.ax.add_patch(patches.Ellipse((xa, 0), 0.5, 2 * r, fc=WATER, ec=FLOW, lw=1.5,
                                       alpha=0.8))
        c.label(xa, r + 0.45, text=f"face {name}")
    c.arrow((0.2, 0), (1.1, 0), color=FLOW, width=2.4)
    c.arrow((9.0, 0), (10.4, 0), color=FLOW, width=2.4)
    c.label(0.4, -1.95, "S_A", "v_A", "P_A", ha="left")
    c.label(0.4, -2.45, r"\rho_A", "E_A", ha="left")
    c.label(7.3, -1.95, "S_B", "v_B", "P_B", ha="left")
    c.label(7.3, -2.45, r"\rho_B", "E_B", ha="left")
    c.formula(5.0, 0.0, r"m = \rho_A S_A v_A = \rho_B S_B v_B", fontsize=13)
    return c.done()


def gas_vessel() -> Schematic:
    """Fig. 10 of the paper: a vessel of volume V₀ holding gas at P, ρ, T (n moles); the jet
    leaves the nozzle S at speed v with pressure P′ (here P_e, = P_A when subsonic) and
    density ρ′ (here ρ_e), temperature T′ (T_e) (eqs. (5-1)-(5-6))."""
    c = _Canvas((5.6, 3.6), (-0.4, 9.6), (-1.4, 5.0))
    c.ax.add_patch(patches.FancyBboxPatch((0.3, 0.3), 4.6, 3.6, boxstyle="round,pad=0.2",
                                          fc=AIR, ec=WALL, lw=2))
    c.ax.add_patch(patches.Polygon([(5.1, 1.4), (6.0, 1.85), (6.0, 2.35), (5.1, 2.8)],
                                   closed=True, fc=AIR, ec=WALL, lw=2))
    c.label(2.6, 2.9, sym.V0, fontsize=13)
    c.label(2.6, 1.9, sym.P, sym.rho, sym.T, sym.n)
    c.label(6.0, 3.0, sym.S, text="(nozzle)")
    c.arrow((6.1, 2.1), (8.4, 2.1), color=FLOW, width=2.4)
    c.label(7.3, 2.6, sym.v)
    c.label(7.4, 1.2, sym.P_e, sym.rho_e, sym.T_e, fontsize=14)
    c.label(7.4, 0.45, text="(the paper's P′, ρ′, T′)", fontsize=11)
    c.label(8.6, 4.2, sym.P_A, text="outside")
    return c.done()


def flight_phases(angle_deg: float = 60.0) -> Schematic:
    """The whole flight (chapters 8-12): on the launch tube L_t, the water phase, the air
    pulse, the coast with drag to the apex, and the fall to the landing downrange."""
    if not 0 < angle_deg <= 90:
        raise ValueError(f"angle_deg must be in (0, 90], got {angle_deg!r}")
    c = _Canvas((7.6, 3.8), (-3.4, 15.4), (-1.3, 7.2))
    c.ax.plot([-0.8, 15.4], [0, 0], color=WALL, lw=1.5)
    th = np.radians(angle_deg)
    d = np.array([np.cos(th), np.sin(th)])
    # a sketch, not a computed trajectory: powered line, then a drag-skewed arc
    p_tube, p_water, p_pulse = 0.8 * d, 2.2 * d, 2.9 * d
    s = np.linspace(0, 1, 120)
    apex = np.array([7.6, 6.2])
    land = np.array([13.0, 0.0])
    rise = (1 - s)[:, None] ** 2 * p_pulse + 2 * ((1 - s) * s)[:, None] * \
        np.array([p_pulse[0] + 2.2, 6.6]) + (s ** 2)[:, None] * apex
    fall = (1 - s)[:, None] ** 2 * apex + 2 * ((1 - s) * s)[:, None] * \
        np.array([11.4, 6.0]) + (s ** 2)[:, None] * land
    c.ax.plot(*np.c_[[0, 0], p_tube], color="#636363", lw=5, solid_capstyle="butt")
    c.ax.plot(*np.c_[p_tube, p_water], color=FLOW, lw=3)
    c.ax.plot(*np.c_[p_water, p_pulse], color="#ff7f0e", lw=3)
    c.ax.plot(rise[:, 0], rise[:, 1], color=WALL, lw=1.8)
    c.ax.plot(fall[:, 0], fall[:, 1], color=WALL, lw=1.8, ls="--")
    c.label(*(0.4 * d + [-0.35, 0.1]), sym.L_t, text="launch tube", ha="right",
            fontsize=12)
    c.label(*(1.5 * d + [-0.35, 0.1]), text="water jet", ha="right", fontsize=11)
    c.label(*(2.55 * d + [-0.35, 0.1]), text="air pulse", ha="right", fontsize=11)
    c.label(5.0, 5.5, text="coast with drag", fontsize=11, rotation=28)
    c.ax.plot(*apex, "o", color=WALL)
    c.label(apex[0], apex[1] + 0.55, text="apex", fontsize=11)
    c.ax.plot(*land, "o", color=WALL)
    c.label(land[0] + 0.25, 0.45, text="landing", ha="left", fontsize=11)
    c.label(12.2, 3.8, text="fall", ha="left", fontsize=11)
    c.arrow((0.0, -0.55), (land[0], -0.55), color=WALL, width=0.8, style="<|-|>")
    c.label(6.0, -0.95, text="downrange", fontsize=11)
    c.arrow((14.6, 0.0), (14.6, apex[1]), color=WALL, width=0.8, style="<|-|>")
    c.label(14.9, apex[1] / 2, sym.X, ha="left")
    arc = np.linspace(0, th, 30)
    c.ax.plot(1.4 * np.cos(arc), 1.4 * np.sin(arc), color=WALL, lw=0.8)
    c.label(1.8 * np.cos(th / 3), 1.8 * np.sin(th / 3), sym.theta)
    return c.done()


def forces_in_flight(angle_deg: float = 55.0) -> Schematic:
    """The forces on the rocket off the rail (chapters 9-11): thrust F along the velocity V,
    drag D = ½ρ_a C_D A V² against it, weight Mg down; θ the heading above the horizontal."""
    if not 0 < angle_deg <= 90:
        raise ValueError(f"angle_deg must be in (0, 90], got {angle_deg!r}")
    c = _Canvas((5.4, 4.6), (-3.6, 4.2), (-3.6, 4.0))
    th = np.radians(angle_deg)
    d = np.array([np.cos(th), np.sin(th)])
    nrm = np.array([-d[1], d[0]])
    body = [1.3 * d + 0.3 * nrm, 1.9 * d, 1.3 * d - 0.3 * nrm, -1.3 * d - 0.3 * nrm,
            -1.3 * d + 0.3 * nrm]
    c.ax.add_patch(patches.Polygon(body, closed=True, fc=AIR, ec=WALL, lw=2))
    c.ax.plot([-3.2, 3.8], [0, 0], color="#969696", lw=0.8, ls=":")
    arc = np.linspace(0, th, 30)
    c.ax.plot(2.6 * np.cos(arc), 2.6 * np.sin(arc), color=WALL, lw=0.8)
    c.label(3.0 * np.cos(th / 2), 3.0 * np.sin(th / 2), sym.theta)
    c.arrow(tuple(1.9 * d), tuple(3.4 * d), color=ARROW, width=2.2)
    c.label(*(3.5 * d + 0.4 * nrm), sym.F, text="thrust")
    c.arrow(tuple(0.3 * d + 0.55 * nrm), tuple(1.8 * d + 0.55 * nrm), color=WALL,
            width=1.2)
    c.label(*(1.05 * d + 0.95 * nrm), sym.V)
    c.arrow(tuple(-1.3 * d), tuple(-2.7 * d), color=ARROW, width=2.2)
    c.label(*(-2.75 * d + 0.55 * nrm), sym.D, text="drag")
    c.formula(*(-2.4 * d - 1.35 * nrm), r"{} = \frac{{1}}{{2}} {} {} {} {}^2", sym.D,
              sym.rho_a, sym.C_D, sym.A, sym.V, fontsize=13)
    c.arrow((0.0, 0.0), (0.0, -2.2), color=ARROW, width=2.2)
    c.formula(0.35, -2.3, "{} {}", sym.M, sym.g, ha="left")
    c.label(-3.5, 3.8, text="off the rail:\nthrust and drag\nalong the velocity",
            ha="left", va="top", fontsize=11)
    return c.done()


ALL = {"fig-1": water_rocket, "fig-2": rocket_motion, "fig-9": stream_tube,
       "fig-10": gas_vessel, "flight-phases": flight_phases,
       "forces-in-flight": forces_in_flight}
"""Every schematic by the name its figure carries in the book."""


def svg_text(schematic: Schematic) -> str:
    """The schematic as SVG text (paths for every glyph, so it looks the same everywhere)."""
    buf = io.StringIO()
    with plt.rc_context(STYLE):
        schematic.figure.savefig(buf, format="svg", bbox_inches="tight", pad_inches=0.05,
                                 metadata={"Date": None})
    return buf.getvalue()


def svg(schematic: Schematic):
    """The schematic as an IPython SVG object, for ``display`` or ``glue``."""
    from IPython.display import SVG

    return SVG(data=svg_text(schematic))
