"""Verification and validation: every comparison the book makes, as one catalogue (chapter 15).

Each entry of the catalogue is a small *check*: a function, registered with :func:`check`,
that calls the same package functions the chapters and the tests call, compares two things
and returns one or more :class:`Row`.  Nothing physical is computed here that the package
does not compute; the only numbers typed in are tolerances and the chapters' choice of
cases.  Expected values come from where the package holds them: the paper's printed readings
(``rocketbook.paper``), the peer model's published figures (``rocketbook.reference.asen2012``) and the
measured records (``rocketbook.measurements.data``).

A row says what is compared with what, the tolerance (a number and its meaning), the result
(the number obtained, computed when the catalogue is evaluated), a verdict from
:data:`VERDICTS`, and where the book shows it (:func:`link`).  A verdict of
``differs — explained`` needs a *computed* explanation (a second comparison that holds);
without one a difference is ``differs — not explained``.  A check that cannot run raises:
nothing is skipped silently.  The one exception is a check that ``requires`` a module
(:func:`check`), which is left out while that module does not exist (the wind-tunnel drag
band, ``rocketbook.measurements.tunnel``); :func:`missing_optional` lists what was left out, so a page can
say so.

    rows = evaluate()                 # or evaluate(groups=["readings", "ports"])
    print(markdown_table(rows))
    counts(rows)["verdict"]           # rows per verdict; counts(rows)["area"] per area

Adding a row: write a function returning ``Row``s (use :func:`row`), decorate it with
``@check(area, group)``, and give it a link to where a chapter shows the comparison.
"""
from __future__ import annotations

import functools
import importlib.util
import json
import re
import time
from collections import Counter
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

BOOK_DIR = Path(__file__).resolve().parents[2] / "book"

# -- areas and verdicts -----------------------------------------------------------------------
READINGS = "the paper's readings"
PORTS = "faithful ports of the BASIC programs"
CLOSED = "closed forms and limits"
CONVERGENCE = "convergence"
REFERENCES = "independent reference solvers and peer models"
MEASUREMENTS = "measurements"
AREAS = (READINGS, PORTS, CLOSED, CONVERGENCE, REFERENCES, MEASUREMENTS)

AGREES = "agrees"
EXPLAINED = "differs — explained"
UNEXPLAINED = "differs — not explained"
VERDICTS = (AGREES, EXPLAINED, UNEXPLAINED)
"""The only verdicts a row can have.  ``differs — not explained`` is the failure: a
verification that misses its tolerance lands there, as does a difference from the paper or
a measurement that no computed argument accounts for."""


@dataclass(frozen=True)
class Row:
    """One comparison."""

    area: str          # one of AREAS
    group: str         # the check's group (evaluate(groups=...) selects by it)
    check: str         # the check's name (the registered function)
    compared: str      # what is compared with what
    tolerance: str     # the tolerance: a number and its meaning
    result: str        # the number obtained
    verdict: str       # one of VERDICTS
    link: str          # Markdown link to where the book shows it
    note: str = ""     # the explanation, or a cheaper setting than the chapter's
    seconds: float = 0.0   # run time of the check that produced the row

    @property
    def target(self) -> tuple[str, str]:
        """(notebook file, anchor) of the link."""
        m = re.search(r"\]\(([^)#]+)(?:#([^)]*))?\)", self.link)
        if not m:
            raise ValueError(f"row {self.check!r}: no Markdown link in {self.link!r}")
        return m.group(1), m.group(2) or ""


@dataclass(frozen=True)
class Check:
    name: str
    area: str
    group: str
    func: object
    requires: str | None = None


CHECKS: list[Check] = []
"""The registry, in the order the table lists the rows."""


def check(area: str, group: str, requires: str | None = None):
    """Register a check.  ``requires``: a module the check needs; while it cannot be found
    (``importlib.util.find_spec``) the check is left out, and listed by
    :func:`missing_optional`.  Use it only for a module that is still being written."""
    if area not in AREAS:
        raise ValueError(f"unknown area {area!r}")

    def register(func):
        if any(c.name == func.__name__ for c in CHECKS):
            raise ValueError(f"a check named {func.__name__!r} exists")
        CHECKS.append(Check(func.__name__, area, group, func, requires))
        return func
    return register


def _available(module: str) -> bool:
    try:
        return importlib.util.find_spec(module) is not None
    except ModuleNotFoundError:
        return False


def missing_optional() -> list[tuple[str, str]]:
    """(check, module) of every registered check left out because its module is missing."""
    return [(c.name, c.requires) for c in CHECKS
            if c.requires is not None and not _available(c.requires)]


def groups() -> list[str]:
    return list(dict.fromkeys(c.group for c in CHECKS))


def evaluate(groups=None) -> list[Row]:
    """Run the registered checks (all, or those of the given groups) and return their rows.
    Every check must return at least one row; a check that raises stops the evaluation."""
    if groups is not None:
        unknown = set(groups) - {c.group for c in CHECKS}
        if unknown:
            raise ValueError(f"unknown groups {sorted(unknown)}; known: {_groups()}")
    rows = []
    for c in CHECKS:
        if groups is not None and c.group not in groups:
            continue
        if c.requires is not None and not _available(c.requires):
            continue
        t0 = time.perf_counter()
        out = c.func()
        seconds = time.perf_counter() - t0
        out = [out] if isinstance(out, Row) else list(out)
        if not out:
            raise RuntimeError(f"check {c.name} returned no rows")
        for r in out:
            if r.verdict not in VERDICTS:
                raise ValueError(f"check {c.name}: verdict {r.verdict!r} not in {VERDICTS}")
            r.target       # has a link
            rows.append(replace(r, area=c.area, group=c.group, check=c.name,
                                seconds=seconds))
    return rows


_groups = groups


def counts(rows) -> dict:
    """Rows per verdict (``"verdict"``), per area and verdict (``"area"``), and ``"total"``."""
    by_verdict = Counter(r.verdict for r in rows)
    by_area = {a: Counter(r.verdict for r in rows if r.area == a) for a in AREAS}
    return {"total": len(rows),
            "verdict": {v: by_verdict.get(v, 0) for v in VERDICTS},
            "area": {a: {v: c.get(v, 0) for v in VERDICTS} for a, c in by_area.items()}}


def _cell(text) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def markdown_table(rows, seconds: bool = False) -> str:
    """The rows as one Markdown table (in the order given)."""
    head = ["compared", "tolerance", "result", "verdict", "where"]
    if seconds:
        head.append("time")
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in rows:
        verdict = r.verdict if r.verdict == AGREES else f"**{r.verdict}**"
        compared = r.compared + (f" — *{r.note}*" if r.note else "")
        cells = [compared, r.tolerance, r.result, verdict, r.link]
        if seconds:
            cells.append(f"{r.seconds:.2f} s")
        lines.append("| " + " | ".join(_cell(c) for c in cells) + " |")
    return "\n".join(lines)


# -- links ------------------------------------------------------------------------------------
def _slug(title: str) -> str:
    """MyST's heading anchor (myst_heading_anchors; mdit_py_plugins.anchors' slugify)."""
    return re.sub(r"[^\w\u4e00-\u9fff\- ]", "", title.lower().replace(" ", "-"))


@functools.lru_cache(maxsize=None)
def _headings(stem: str) -> tuple[str, ...]:
    path = BOOK_DIR / f"{stem}.ipynb"
    if not path.is_file():
        raise FileNotFoundError(f"no notebook {path}")
    out = []
    for cell in json.loads(path.read_text(encoding="utf-8"))["cells"]:
        if cell["cell_type"] != "markdown":
            continue
        fence = False
        for line in "".join(cell["source"]).splitlines():
            if re.match(r"^\s*(```|~~~|:::)", line):
                fence = not fence
            m = re.match(r"^(#{1,3})\s+(.*?)\s*$", line)
            if m and not fence:
                out.append(m.group(2))
    return tuple(out)


def link(stem: str, heading: str | None = None) -> str:
    """A Markdown link to a chapter, and to one of its headings (level 1-3, which get MyST
    anchors).  Raises if the notebook or the heading does not exist."""
    heads = _headings(stem)
    m = re.match(r"^(\d+)-", stem)
    label = f"ch. {int(m.group(1))}" if m else f"app. {stem.split('-')[0]}"
    if heading is None:
        return f"[{label}]({stem}.ipynb)"
    if heading not in heads:
        raise KeyError(f"{stem}.ipynb has no heading {heading!r}")
    short = heading if len(heading) <= 40 else heading[:38].rstrip() + "…"
    return f"[{label}, {short}]({stem}.ipynb#{_slug(heading)})"


def row(compared, tolerance, result, verdict, link, note="") -> Row:
    """A row of the calling check (area, group and name are filled in by ``evaluate``)."""
    return Row(area=READINGS, group="", check="", compared=compared, tolerance=tolerance,
               result=result, verdict=verdict, link=link, note=note)


def within(error: float, tol: float) -> str:
    """AGREES when ``error <= tol`` (and is a number), else UNEXPLAINED."""
    return AGREES if np.isfinite(error) and error <= tol else UNEXPLAINED


def _rel(a, b) -> float:
    return float(abs(a - b) / abs(b))


# -- shared runs (each computed once per process) --------------------------------------------
BEST_FILL_GRID = np.linspace(0.02, 0.9, 89)
"""The port's Fig. 8 sweep here: every 1 % of water (chapter 6 uses every 0.5 %, 177
fractions; the best fractions agree to the 5 % the paper's "about" allows either way)."""


@functools.lru_cache(maxsize=None)
def _paper_runs() -> dict:
    import rocketbook as rb
    from rocketbook import paper
    from rocketbook.reference import basic
    from rocketbook.validation import readings

    L = paper.WATER["length"]
    best = []
    for p0 in (2e5, 3e5, 4e5):
        apex = []
        for f in BEST_FILL_GRID:
            try:
                apex.append(basic.wrocket(p0=p0, x0=L * (1 - f)).apex.height)
            except basic.BasicError:      # the listing stops ("Illegal function call")
                apex.append(np.nan)
        best.append(float(BEST_FILL_GRID[int(np.nanargmax(apex))]))
    port_w, port_g = basic.wrocket(), basic.grocket()
    return dict(
        port_w=port_w, port_g=port_g, accurate_w=rb.WaterRocket().fly(),
        accurate_g=rb.GasRocket().fly(samples=4001),
        water_port=readings.water_values(port_w, best),
        water_accurate=readings.paper_water_values(),
        gas_port=readings.gas_values(port_g, port_w, basic.grocket(p0=6e5).apex.height),
        gas_accurate=readings.paper_gas_values())


# == the paper's readings ===================================================================
def _end_state_closed_form() -> dict:
    """The end of the water phase, fixed by the adiabat (2-3) at x = L (chapter 1-2's
    generated functions): the values the §3 end-of-burn readings must have whatever the
    integrator."""
    import rocketbook as rb
    from rocketbook.generated import water_flight as wf, water_jet as wj

    r = rb.WaterRocket()
    L = r.length
    P = wj.air_pressure(r.p0, r.x0, L, r.gamma)
    return {"pressure_end": P, "temperature_end": wj.air_temperature(r.T0, r.x0, L, r.gamma),
            "thrust_end": wf.thrust(P, r.p_atm, r.nozzle_area),
            "mass_end": wf.rocket_mass(L, r.dry_mass, r.bottle_area, r.rho, L),
            "acceleration_end": wf.acceleration(L, r.dry_mass, P, r.p_atm, r.nozzle_area,
                                                r.bottle_area, r.g, r.rho, L)}


def _reading_rows(readings_, accurate, port, where, end_state=None):
    from rocketbook.validation import readings as rd

    rows = []
    for key, r in readings_.items():
        book, prog = float(accurate[key]), float(port[key])
        unit = f" {r.unit}" if r.unit else ""
        cause = rd.classify(r, prog, book)
        note = ""
        if r.agrees(book):
            verdict = AGREES
            if r.kind == "input":
                note = "an input echoed back: agrees by construction, not counted"
        elif cause == "the program's numerics":
            verdict = EXPLAINED
            note = ("the listed program agrees: the paper's number carries the program's "
                    "step or stopping rule")
        elif (end_state is not None and key in end_state
              and _rel(book, float(end_state[key])) < 1e-9):
            verdict = EXPLAINED
            note = ("fixed by the adiabat (2-3) at x = L, matched to 1e-9; the text reads "
                    "its graph coarsely")
        else:
            verdict = UNEXPLAINED
            note = (f"{cause}; the port gives {prog:.4g}{unit}"
                    if cause != "reproduced" else "")
        rows.append(row(
            f"{key.replace('_', ' ')} ({r.source}): accurate solution vs the paper's "
            f"{r.value:g}{unit}",
            f"±{r.rounding:g}{unit} (half the paper's last printed digit)",
            f"{book:.4g}{unit} ({book - r.value:+.2g}); port {prog:.4g}",
            verdict, where, note))
    return rows


@check(READINGS, "readings")
def water_readings():
    """Chapter 6, §1: every §3 reading against the accurate solution (and the port)."""
    from rocketbook import paper

    runs = _paper_runs()
    return _reading_rows(paper.WATER_READINGS, runs["water_accurate"], runs["water_port"],
                         link("06-validation", "The water rocket (§3)"),
                         end_state=_end_state_closed_form())


@check(READINGS, "readings")
def gas_readings():
    """Chapter 6, §1: every §6 reading against the accurate solution (and the port)."""
    from rocketbook import paper

    runs = _paper_runs()
    return _reading_rows(paper.GAS_READINGS, runs["gas_accurate"], runs["gas_port"],
                         link("06-validation", "The gas rocket (§6)"))


@check(READINGS, "readings")
def printed_formulas():
    """Chapter 6, §4: the two misprinted formulas against the paper's own numbers."""
    import sympy as sp

    from rocketbook import paper
    from rocketbook.symbolic import codegen
    from rocketbook.symbolic.symbols import gamma

    where = link("06-validation", "The two typos")
    f = _paper_runs()["accurate_w"]
    r = f.rocket
    a_printed = r.rho * r.nozzle_area * f.exhaust_velocity[0] / f.mass[0] - r.g   # (3-1′)
    reading = paper.WATER_READINGS["acceleration_start"]
    ok = a_printed < 0 < f.acceleration[0] and reading.agrees(f.acceleration[0])
    rows = [row("(3-1′) as printed, ρSv/M − g, vs the paper's 72 m/s² at the start",
                f"±{reading.rounding:g} m/s²", f"{a_printed:.1f} m/s² (ρSv²/M − g: "
                f"{f.acceleration[0]:.1f})", EXPLAINED if ok else UNEXPLAINED, where,
                "a misprint: the dimensionally correct ρSv²/M − g gives the paper's number"
                if ok else "")]
    g14 = sp.Rational(7, 5)
    printed = float((2 / (g14 + 1))**(g14 * (g14 - 1)))                        # (6-3)
    correct = float(codegen.load("gas_jet")["critical_density_ratio"].subs(gamma, g14))
    reading = paper.GAS_READINGS["critical_density_ratio"]
    ok = reading.agrees(correct) and not reading.agrees(printed)
    rows.append(row("(6-3) as printed, (2/(γ+1))^(γ(γ−1)), vs the paper's ρ*/ρ = 0.634",
                    f"±{reading.rounding:g}", f"{printed:.3f} (exponent 1/(γ−1): "
                    f"{correct:.3f})", EXPLAINED if ok else UNEXPLAINED, where,
                    "a misprint: chapter 4's exponent 1/(γ−1), which 資料2 line 270 uses, "
                    "gives the paper's number" if ok else ""))
    return rows


@check(READINGS, "readings")
def dynamic_adiabatic_expansion():
    """Chapter 6, §4: the paper's claim that the vessel gas ends colder than the adiabat."""
    import rocketbook as rb

    r = rb.GasRocket()
    paper_f, cons_f = rb.GasRocket().fly(), rb.GasRocket(consistent_energy=True).fly()

    def above_adiabat(f):
        return f.temperature - r.T0 * (f.pressure / r.p0)**((r.gamma - 1) / r.gamma)

    dev, dev_c = above_adiabat(paper_f), above_adiabat(cons_f)
    explained = bool(np.all(dev >= -1e-9) and dev[-1] > 0.1
                     and np.max(np.abs(dev_c)) < 1e-6 * r.T0)
    return row("§6's claim: the vessel gas ends colder than the quasi-static adiabat",
               "sign of T − T_adiabat at burnout", f"{dev[-1]:+.1f} K (paper's exit work); "
               f"{np.max(np.abs(dev_c)):.0e} K (consistent)",
               EXPLAINED if explained else UNEXPLAINED,
               link("06-validation", 'What "dynamic adiabatic expansion" really is'),
               "warmer, not colder: d(P/ρ^γ)/dt = (γ−1)Sv(P_e − W_e)/(V0 ρ^γ) > 0 while "
               "the exit work is charged at P_A" if explained else "")


# == the faithful ports =====================================================================
@check(PORTS, "ports")
def water_port_vs_accurate():
    """Chapter 6 / appendix A: 資料1's port against the accurate solution of its equations."""
    runs = _paper_runs()
    port, acc = runs["port_w"], runs["accurate_w"]
    from rocketbook import paper

    dt = paper.DT
    a_b = acc.acceleration[-1]
    items = {"burnout time": (acc.burnout.t, port.burnout.t, 1.0),
             "burnout velocity": (acc.burnout.velocity, port.burnout.velocity, a_b),
             "burnout height": (acc.burnout.height, port.burnout.height,
                                acc.burnout.velocity),
             "apex height": (acc.apex.height, port.apex.height,
                             acc.burnout.velocity * (1 + a_b / acc.rocket.g))}
    worst = max((a - p) / (2 * dt * rate) for a, p, rate in items.values())
    early = min(a - p for a, p, _ in items.values()) >= -1e-9
    return row("WROCKET.BAS port (Δt = 0.0002 s) vs the accurate solution: burnout t, v, "
               "h and apex", "0 ≤ accurate − port ≤ 2Δt × rate at burnout (the MOD 2 end "
               "of pass 1)", f"largest (accurate − port)/bound {worst:.2f}; apex "
               f"{port.apex.height:.3f} vs {acc.apex.height:.3f} m",
               AGREES if early and worst <= 1.0 else UNEXPLAINED,
               link("A-basic-programs", "Why the burn ends early"))


@check(PORTS, "ports")
def gas_port_vs_accurate():
    """Chapter 6: GROCKET's burn ends at P = P_A + 200 Pa; the accurate solution there."""
    runs = _paper_runs()
    port, f = runs["port_g"], runs["accurate_g"]
    from rocketbook import paper

    stop = int(np.argmax(f.pressure <= f.rocket.p_atm + 200))   # line 600's WHILE
    d = abs(port.burnout.t - f.t[stop])
    tol = 2 * paper.DT + (f.t[1] - f.t[0])
    return row("GROCKET.BAS port's burn time vs the accurate solution's time of "
               "P = P_A + 200 Pa (line 600)", f"2Δt + one sample = {tol:.1e} s",
               f"{port.burnout.t:.4f} vs {f.t[stop]:.4f} s (Δ {d:.1e} s)", within(d, tol),
               link("06-validation", "The gas rocket (§6)"))


@check(PORTS, "ports")
def port_precision():
    """Appendix A: single precision (the listing's) against double."""
    from rocketbook.reference import basic

    s, d = _paper_runs()["port_w"], basic.wrocket(precision="double")
    e = _rel(s.apex.height, d.apex.height)
    return row("WROCKET.BAS port in single (N88-BASIC) vs double precision: apex",
               "relative 1e-4", f"{e:.1e}", within(e, 1e-4),
               link("A-basic-programs", "The BASIC that matters"))


PCBASIC_PROGRAMS = ("WROCKET",)
"""The listings run in PC-BASIC on the page (each takes ~13 s here); tests/test_pcbasic.py
compares both, field by field."""


@check(PORTS, "pcbasic")
def pcbasic_apex_line():
    """Appendix A: the repaired listing run in PC-BASIC prints the port's apex line."""
    import tempfile

    from rocketbook.reference import basic

    rows = []
    for program in PCBASIC_PROGRAMS:
        listing = getattr(basic, f"{program}_BAS")
        port = getattr(basic, f"{program.lower()}_run")().printout.apex
        with tempfile.TemporaryDirectory() as workdir:
            text = basic.run_in_pcbasic(listing, workdir)
        expected = [ln.strip() for ln in port.splitlines() if ln.strip()]
        printed = [ln.strip() for ln in text.splitlines()]
        numbers = [re.sub(r"[^\x20-\x7e]", "", ln).strip() for ln in expected]
        found = [n for n in numbers if any(n and n in re.sub(r"[^\x20-\x7e]", "", p)
                                           for p in printed)]
        rows.append(row(f"{program}.BAS in PC-BASIC (GW-BASIC, MBF single precision) vs "
                        "the port: the apex lines", "digit for digit",
                        f"{len(found)} of {len(numbers)} lines identical",
                        AGREES if numbers and len(found) == len(numbers) else UNEXPLAINED,
                        link("A-basic-programs",
                             "The programs against the paper's text and the accurate "
                             "solution"),
                        "the other program and every table field: tests/test_pcbasic.py"))
    return rows


# == closed forms and limits ================================================================
@check(CLOSED, "closed-forms")
def vacuum_jet():
    """Chapters 1 and 6: the jet into vacuum against its closed form."""
    import rocketbook as rb
    from rocketbook.generated import water_jet as wj

    r = rb.WaterRocket(p_atm=0.0)
    f = r.fly()
    x = wj.vacuum_surface_position(r.p0, r.nozzle_area, r.bottle_area, r.gamma, r.rho, f.t,
                                   r.x0)
    tb = wj.vacuum_burn_time(r.length, r.p0, r.nozzle_area, r.bottle_area, r.gamma, r.rho,
                             r.x0)
    e = max(np.max(np.abs(f.water_position - x) / x), _rel(f.burnout.t, tb))
    return row("water jet into vacuum: x(t) and burn time vs the closed form",
               "relative 1e-10", f"{e:.0e}", within(e, 1e-10),
               link("06-validation", "The vacuum jet (chapter 1)"))


@check(CLOSED, "closed-forms")
def gas_law_along_the_burn():
    """Chapter 6: P V / T constant along the water phase (two separate laws of ch. 1)."""
    f = _paper_runs()["accurate_w"]
    q = f.pressure * f.water_position / f.temperature
    e = float(np.ptp(q) / q[0])
    return row("P V / T along the paper's burn (P from (2-3), T from TV^(γ−1))",
               "relative spread 1e-12", f"{e:.0e}", within(e, 1e-12),
               link("06-validation", "The water rocket (§3)"))


@check(CLOSED, "closed-forms")
def choked_blowdown():
    """Chapter 6: the consistent gas model's choked blowdown is the isentrope P0(ρ/ρ0)^γ."""
    import rocketbook as rb
    from rocketbook.generated import gas_flight as gfl

    r = rb.GasRocket(consistent_energy=True)
    f = r.fly()
    ch = np.asarray(f.choked, dtype=bool)
    P = gfl.blowdown_pressure_choked_consistent(r.p0, r.gamma, f.density[ch], r.rho0)
    e = float(np.max(np.abs(f.pressure[ch] - P) / P))
    return row("consistent gas rocket, choked: P against the isentrope P0 (ρ/ρ0)^γ",
               "relative 1e-8", f"{e:.0e} over {int(ch.sum())} samples", within(e, 1e-8),
               link("06-validation", "The choked blowdown of the consistent gas model"),
               "the page checks P(ρ); chapter 6 checks the closed form P(t) as well")


@check(CLOSED, "closed-forms")
def whole_flight_limit_is_the_paper():
    """Chapter 8: with the air pulse on, the water phase is the paper's engine's."""
    import rocketbook as rb

    fp = rb.WaterRocket(p0=4e5, fill=1 / 3).fly()
    fa = rb.WaterRocket(p0=4e5, fill=1 / 3, air_pulse=True).fly(samples=2001)
    e = max(_rel(getattr(fa.water_out, k), getattr(fp.water_out, k))
            for k in ("t", "height", "velocity"))
    return row("whole-flight engine (air pulse on) vs the paper's engine: state at water "
               "out (4 atm, 1/3 water)", "relative 1e-9", f"{e:.0e}", within(e, 1e-9),
               link("08-air-pulse", "One flight, two rockets"))


@check(CLOSED, "closed-forms")
def air_pulse_is_the_gas_rocket():
    """Chapter 8: the pulse against chapter 5's GasRocket from the water-out state."""
    import rocketbook as rb
    from rocketbook.generated import air_pulse as pulse

    r = rb.WaterRocket(p0=4e5, fill=1 / 3, air_pulse=True)
    fa = r.fly(samples=2001)
    x0 = r.length * (1 - r.fill)
    gas = rb.GasRocket(p0=pulse.pulse_start_pressure(r.length, r.p0, r.gamma, x0),
                       p_atm=r.p_atm, T0=pulse.pulse_start_temperature(r.length, r.T0,
                                                                       r.gamma, x0),
                       gamma=r.gamma, volume=r.bottle_area * r.length,
                       nozzle_area=r.nozzle_area, dry_mass=r.dry_mass,
                       consistent_energy=True, pressure_thrust=True)
    gf = gas.fly(samples=2001)
    air = fa.phase == 2
    t_w = fa.water_out.t
    F = np.interp(fa.t[air] - t_w, gf.t, gf.thrust)
    thrust_gap = float(np.max(np.abs(F - fa.thrust[air])) / gf.thrust.max())
    time_gap = _rel(gf.burnout.t, fa.burnout.t - t_w)
    ok = thrust_gap < 1e-6 and time_gap < 1e-8
    return row("air pulse (4 atm, 1/3 water) vs GasRocket from the water-out state: "
               "thrust curve and duration", "relative 1e-6 (thrust), 1e-8 (duration)",
               f"{thrust_gap:.0e}, {time_gap:.0e}", AGREES if ok else UNEXPLAINED,
               link("08-air-pulse", "The air pulse is the paper's gas rocket"))


@check(CLOSED, "closed-forms")
def coast_closed_forms():
    """Chapter 9: the vertical coast with drag against its closed forms."""
    import rocketbook as rb
    from rocketbook.generated import drag

    r = rb.WaterRocket(p0=4e5, fill=1 / 3, drag_coefficient=0.5)
    f = r.fly()
    p = r.params()
    rho_air = p["p_atm"] * p["molar_mass"] / (p["R"] * p["T0"])
    vt = drag.terminal_speed(p["bottle_area"], 0.5, f.mass[-1], p["g"], rho_air)
    b = f.burnout
    H = b.height + drag.rise_height(b.velocity, p["g"], vt)
    t_up = drag.time_to_apex(b.velocity, p["g"], vt)
    pairs = [(f.apex.height, H), (f.apex.t, b.t + t_up),
             (f.landing.t, b.t + t_up + drag.fall_time(H, p["g"], vt)),
             (f.landing.speed, drag.impact_speed(H, p["g"], vt))]
    e = max(_rel(a, c) for a, c in pairs)
    return row("vertical coast with drag (C_D 0.5): apex, its time, landing time and "
               "speed vs chapter 9's closed forms", "relative 1e-9", f"{e:.0e}",
               within(e, 1e-9), link("09-drag-coast", "Checking the coast twice"))


@check(CLOSED, "closed-forms")
def ballistic_range():
    """Chapter 11: without drag, burnout + ballistic range = the solver's landing."""
    import rocketbook as rb
    from rocketbook.generated import distance

    r = rb.WaterRocket(p0=4e5, fill=1 / 3, rail_length=0.5, launch_angle=45.0,
                       air_pulse=True)
    angles = np.linspace(30.0, 80.0, 6)
    keys = ("burnout_speed", "burnout_velocity", "burnout_height", "burnout_downrange")
    bo = {k: rb.sweep(r, quantity=k, launch_angle=angles) for k in keys}
    land = rb.sweep(r, quantity="landing_downrange", launch_angle=angles)
    heading = np.arcsin(bo["burnout_velocity"] / bo["burnout_speed"])
    coast = distance.ballistic_range(bo["burnout_speed"], heading, bo["burnout_height"],
                                     r.g)
    e = float(np.max(np.abs(bo["burnout_downrange"] + coast - land) / land))
    return row("drag-free slanted flights (6 angles, 30–80°): landing vs burnout + the "
               "ballistic range R(V_b, θ_b, h_b)", "relative 1e-8", f"{e:.0e}",
               within(e, 1e-8), link("11-distance", "Range against launch angle"),
               "6 angles here; chapter 11 checks its whole sweep")


@check(CLOSED, "closed-forms")
def velocity_coefficient_scaling():
    """Chapter 10: with C_v the thrust scales as C_v², the burn time as 1/C_v."""
    import rocketbook as rb

    base = rb.WaterRocket(p0=4e5, fill=1 / 3, dry_mass=1e5)      # held on the pad
    cv = 0.9
    f1, fc = base.fly(), base.replace(velocity_coefficient=cv).fly()
    e = max(_rel(fc.thrust.max(), cv**2 * f1.thrust.max()),
            _rel(fc.burnout.t, f1.burnout.t / cv),
            _rel(np.trapezoid(fc.thrust, fc.t), cv * np.trapezoid(f1.thrust, f1.t)))
    return row("velocity coefficient C_v = 0.9 on the pad: peak thrust ∝ C_v², burn time "
               "∝ 1/C_v, impulse ∝ C_v", "relative 1e-8 (impulse: trapezoid on the "
               "samples)", f"{e:.0e}", within(e, 1e-8),
               link("10-real-nozzle-launch", "The velocity coefficient in flight"))


@check(CLOSED, "closed-forms")
def launch_tube_exit():
    """Chapter 10: speed at the tube's end against the adiabatic work in closed form."""
    import rocketbook as rb
    from rocketbook.generated import real_jet as rj

    area, length = np.pi * 0.006**2, 0.10
    r = rb.WaterRocket(p0=4e5, fill=1 / 3, launch_tube_length=length, launch_tube_area=area)
    f = r.fly(samples=4001)
    p = r.params()
    x_start = r.length * (1 - r.fill)
    W = rj.tube_work(area, length, r.p0, r.p_atm, r.bottle_area, r.gamma, x_start)
    M = f.mass[0]
    v = np.sqrt(2 * (W - M * p["g"] * length) / M)
    e = _rel(f.speed[f.phase == 0][-1], v)
    return row("launch tube (10 cm, 12 mm): speed at the tube's end vs √(2(W − Mg L_t)/M)",
               "relative 1e-9", f"{e:.0e}", within(e, 1e-9),
               link("10-real-nozzle-launch", "The launch tube in flight"))


# == convergence ============================================================================
PORT_STEPS = (4e-4, 2e-4, 1e-4, 5e-5)
"""The port's steps here (chapter 6 goes on to 2.5e-5 s)."""


@check(CONVERGENCE, "convergence")
def port_first_order_bound():
    """Chapter 6: the port's error under its first-order bound at every step."""
    from rocketbook.reference import basic

    ref = _paper_runs()["accurate_w"]
    a_b = ref.acceleration[-1]
    worst = 0.0
    for dt in PORT_STEPS:
        f = basic.wrocket(dt=dt, precision="double", dim=None)
        for got, exact, rate in ((f.burnout.t, ref.burnout.t, 1.0),
                                 (f.burnout.velocity, ref.burnout.velocity, a_b),
                                 (f.apex.height, ref.apex.height,
                                  ref.burnout.velocity * (1 + a_b / ref.g))):
            worst = max(worst, abs(got - exact) / (2 * dt * abs(rate)))
    return row(f"WROCKET port at Δt = {', '.join(f'{d:g}' for d in PORT_STEPS)} s vs the "
               "accurate solution", "error ≤ 1.05 × 2Δt × rate (first order, erratic)",
               f"largest error/bound {worst:.2f}", within(worst, 1.05),
               link("06-validation", "Order of convergence"),
               "4 steps here; chapter 6 adds 2.5e-5 s")


@check(CONVERGENCE, "convergence")
def quadrature_nodes():
    """Chapter 6: the fixed-rule quadrature converges exponentially in the node count."""
    import rocketbook as rb
    from rocketbook.numerics import integrate

    ref = _paper_runs()["accurate_w"]
    first = None
    for n in (4, 6, 8, 10, 12, 16, 20, 24, 32):
        e = _rel(rb.WaterRocket().fly(nodes=n).apex.height, ref.apex.height)
        if e < 1e-10:
            first = n
            break
    ok = first is not None and first <= integrate.NODES
    return row("Gauss–Legendre quadrature with n fixed nodes per panel: apex vs the "
               "adaptive solution", f"relative 1e-10 by n ≤ {integrate.NODES} (the "
               "default)", f"first n below: {first}", AGREES if ok else UNEXPLAINED,
               link("06-validation", "Order of convergence"))


@check(CONVERGENCE, "convergence")
def error_estimates_meet_the_contract():
    """Chapter 6's accuracy contract: the estimate reported with the paper's two cases."""
    from rocketbook.numerics import integrate

    runs = _paper_runs()
    e = max(runs["accurate_w"].error_estimate, runs["accurate_g"].error_estimate)
    return row("error estimates of the paper's water and gas flights vs the accuracy "
               "contract", f"≤ {integrate.CONTRACT:.0e} (the promise)", f"{e:.0e}",
               within(e, integrate.CONTRACT), link("06-validation", "The accuracy contract"))


@check(CONVERGENCE, "convergence")
def sweep_is_fly():
    """tests/test_accuracy.py: the vectorised sweep gives what fly gives, on hard cases."""
    import rocketbook as rb

    masses = np.array([0.06, 1e-3, 1e-4, 1e-5])
    swept = rb.sweep(rb.WaterRocket(), dry_mass=masses)
    one = np.array([rb.WaterRocket(dry_mass=float(m)).fly().apex.height for m in masses])
    e = float(np.max(np.abs(swept - one) / one))
    return row("rb.sweep vs WaterRocket.fly one by one, dry mass 0.06 kg to 10 mg",
               "relative 1e-11", f"{e:.0e}", within(e, 1e-11),
               link("06-validation", "The accuracy contract"))


# == independent reference solvers and peer models ==========================================
@check(REFERENCES, "references")
def three_methods():
    """Chapter 6: quadrature vs solve_ivp vs QUADPACK on four water rockets."""
    import rocketbook as rb
    from rocketbook.reference.quadpack import water_quadrature
    from rocketbook.reference.ivp import water_solve_ivp

    cases = [{}, dict(p0=4e5, fill=0.3), dict(p_atm=0.0), dict(fill=0.5)]
    worst = 0.0
    for kw in cases:
        r = rb.WaterRocket(**kw)
        f, ivp, qd = r.fly(), water_solve_ivp(r), water_quadrature(r)
        for key, mine in (("burnout_t", f.burnout.t), ("burnout_velocity",
                                                        f.burnout.velocity),
                          ("burnout_height", f.burnout.height)):
            worst = max(worst, _rel(ivp[key], mine), _rel(qd[key], mine))
    return row("water phase, 4 cases: the book's quadrature vs solve_ivp (DOP853) and "
               "QUADPACK", "relative 1e-8", f"{worst:.0e}", within(worst, 1e-8),
               link("06-validation", "Three independent methods"))


HARD_WATER = (dict(dry_mass=1e-3), dict(dry_mass=1e-5), dict(p_atm=0.0, fill=0.9,
              dry_mass=0.01), dict(p0=1.5e5, fill=0.309))
HARD_GAS = (dict(p0=20e5, gamma=1.05), dict(p0=1.01e5))
"""A subset of chapter 6's hard cases (it flies 7 water and 4 gas rockets)."""


@check(REFERENCES, "references")
def hard_cases():
    """Chapter 6: the hardest rockets against solve_ivp at rtol 1e-13, on the contract's
    scales."""
    import rocketbook as rb
    from rocketbook.numerics import integrate
    from rocketbook.reference.ivp import gas_solve_ivp, water_solve_ivp

    worst = 0.0
    for cls, cases, solve in ((rb.WaterRocket, HARD_WATER, water_solve_ivp),
                              (rb.GasRocket, HARD_GAS, gas_solve_ivp)):
        for kw in cases:
            r = cls(**kw)
            f, ref = r.fly(), solve(r, rtol=1e-13)
            got = dict(burnout_t=f.burnout.t, burnout_velocity=f.burnout.velocity,
                       burnout_height=f.burnout.height, apex_t=f.apex.t,
                       apex_height=f.apex.height)
            scale = f.scales()
            worst = max(worst, max(abs(got[k] - ref[k]) / scale[k]
                                   for k in integrate.QUANTITIES))
    return row(f"{len(HARD_WATER)} hard water and {len(HARD_GAS)} hard gas rockets vs "
               "solve_ivp at rtol 1e-13", f"{integrate.CONTRACT:.0e} of each quantity's "
               "scale (the contract)", f"{worst:.0e}", within(worst, integrate.CONTRACT),
               link("06-validation", "The accuracy contract"),
               "6 of chapter 6's 11 hard cases")


@check(REFERENCES, "references")
def gas_against_solve_ivp():
    """Chapter 5: the paper's gas rocket against its time-stepping solution."""
    import rocketbook as rb
    from rocketbook.reference.ivp import gas_solve_ivp

    r = rb.GasRocket()
    f, ref = r.fly(), gas_solve_ivp(r)
    e = max(_rel(f.burnout.t, ref["burnout_t"]), _rel(f.burnout.velocity,
                                                       ref["burnout_velocity"]),
            _rel(f.burnout.height, ref["burnout_height"]), _rel(f.apex.t, ref["apex_t"]),
            _rel(f.apex.height, ref["apex_height"]))
    return row("the paper's gas rocket vs gas_solve_ivp: burnout t, v, h and apex",
               "relative 1e-6", f"{e:.0e}", within(e, 1e-6),
               link("05-gas-flight", "Flying the paper's gas rocket"))


@check(REFERENCES, "references")
def water_energy_balance():
    """Chapter 2: K + W given out = U lost, in the time-stepping solution."""
    import rocketbook as rb
    from rocketbook.reference.ivp import water_solve_ivp

    ivp = water_solve_ivp(rb.WaterRocket())
    e = _rel(ivp["energy_out"], ivp["internal_energy_drop"])
    return row("solve_ivp's integrated K + W vs the drop of the air's U (the paper's "
               "case)", "relative 1e-9", f"{e:.0e}", within(e, 1e-9),
               link("02-water-flight", "The paper's flight"))


WHOLE_CASES = {
    "drag, 4 atm, 1/3 water (ch. 9)": dict(p0=4e5, fill=1 / 3, drag_coefficient=0.5),
    "launch tube (ch. 10)": dict(p0=4e5, fill=1 / 3, launch_tube_length=0.10,
                                 launch_tube_area=np.pi * 0.006**2),
    "all of ch. 10 at 60° on a rail": dict(
        p0=4e5, fill=1 / 3, velocity_coefficient=0.95, inertial_head=True, air_mass=True,
        air_pulse=True, drag_coefficient=0.5, launch_angle=60.0, rail_length=0.5),
}


@check(REFERENCES, "references")
def whole_flight_against_solve_ivp():
    """Chapters 9, 10: the whole flight against whole_flight_solve_ivp."""
    import rocketbook as rb
    from rocketbook.reference.ivp import whole_flight_solve_ivp

    rows = []
    where = {"drag": link("09-drag-coast", "Checking the coast twice"),
             "launch": link("10-real-nozzle-launch", "The launch tube in flight"),
             "all": link("10-real-nozzle-launch", "All four together")}
    for (name, kw), key in zip(WHOLE_CASES.items(), where):
        r = rb.WaterRocket(**kw)
        f, ref = r.fly(), whole_flight_solve_ivp(r, rtol=1e-13)
        pairs = [(f.apex.height, ref["apex_height"]), (f.apex.t, ref["apex_t"]),
                 (f.landing.t, ref["landing_t"]), (f.landing.speed, ref["landing_speed"])]
        e = max(_rel(a, b) for a, b in pairs)
        rows.append(row(f"whole flight, {name}: apex, its time, landing time and speed vs "
                        "whole_flight_solve_ivp", "relative 1e-9", f"{e:.0e}",
                        within(e, 1e-9), where[key]))
    return rows


@check(REFERENCES, "references")
def work_integrals():
    """Chapter 12: the model's thrust and drag work against the reference's."""
    import rocketbook as rb
    from rocketbook.reference.ivp import whole_flight_solve_ivp

    r = rb.WaterRocket(p0=4e5, fill=1 / 3, drag_coefficient=0.5, air_pulse=True)
    ref = whole_flight_solve_ivp(r, rtol=1e-13)
    e = max(_rel(rb.sweep(r, quantity=q, p0=[r.p0])[0], ref[q])
            for q in ("thrust_work", "drag_work"))
    balance = abs(ref["thrust_work"] - ref["drag_work"] - ref["ejecta_energy"]
                  - _mechanical_energy_at_landing(r, ref)) / ref["thrust_work"]
    rows = [row("thrust and drag work of the whole flight (4 atm, pulse, drag) vs "
                "whole_flight_solve_ivp", "relative 1e-8", f"{e:.0e}", within(e, 1e-8),
                link("12-loss-budget", "Where the energy goes")),
            row("energy budget W_T − W_D − E_m − E_landing of the reference flight",
                "relative to W_T: 1e-9", f"{balance:.0e}", within(balance, 1e-9),
                link("12-loss-budget", "Where the energy goes"))]
    return rows


def _mechanical_energy_at_landing(r, ref):
    from rocketbook.generated import energy_budget as budget

    return budget.mechanical_energy(ref["mass_end"], ref["landing_velocity"], r.g,
                                    ref["landing_height"])


GENERATED = ("water_jet", "water_flight", "compressible_bernoulli", "gas_jet", "gas_flight",
             "air_pulse", "drag", "real_jet", "distance", "energy_budget")


@check(REFERENCES, "generated")
def generated_code_vs_mpmath():
    """Every chapter's code generation: each generated NumPy function against its stored
    SymPy expression evaluated by mpmath at 30 digits (as tests/test_codegen.py does)."""
    import inspect

    import mpmath
    import sympy as sp

    from rocketbook.symbolic import codegen

    rng = np.random.default_rng(7)
    checked, worst = 0, 0.0
    for name in GENERATED:
        mod = importlib.import_module(f"rocketbook.generated.{name}")
        exprs = codegen.load(name)
        for fname in mod.__all__:
            fn, expr = getattr(mod, fname), exprs[fname]
            params = list(inspect.signature(fn).parameters)
            by_name = {codegen.identifier(s): s for s in expr.free_symbols}
            ref_fn = sp.lambdify([by_name[k] for k in by_name], expr, modules="mpmath")
            for _ in range(2):
                vals = {p: float(rng.uniform(0.5, 2.0)) for p in params}
                if "gamma" in vals:
                    vals["gamma"] = float(rng.uniform(1.1, 1.6))
                with np.errstate(invalid="ignore"):
                    got = complex(fn(**vals))
                if got.imag != 0:              # outside the function's real domain
                    continue
                got = got.real
                with mpmath.workdps(30):
                    ref = ref_fn(*(mpmath.mpf(vals[k]) for k in by_name))
                if isinstance(ref, mpmath.mpc) or not np.isfinite(got):
                    continue
                worst = max(worst, abs(got - float(ref)) / max(abs(float(ref)), 1e-300))
                checked += 1
    return row(f"generated NumPy functions of {len(GENERATED)} modules vs their SymPy "
               "expressions in mpmath (30 digits)", "relative 1e-12",
               f"{worst:.0e} over {checked} values", within(worst, 1e-12),
               link("01-water-jet", "Code generation"),
               "2 random points per function here; each chapter verifies its own module")


def _peer():
    """Chapter 11's mapping of the CU Boulder verification case onto our options."""
    import rocketbook as rb
    from rocketbook.reference import asen2012

    case = asen2012.verification_case()
    return case, rb.WaterRocket(**asen2012.water_rocket_options(case))


@check(REFERENCES, "peer")
def peer_published():
    """Chapter 11: the port of the CU Boulder model against its published figures."""
    from rocketbook.reference import asen2012

    tight = asen2012.fly(rtol=1e-10, atol=1e-12)
    loose = asen2012.fly()
    where = link("11-distance", "A peer model: the CU Boulder bottle rocket")
    rows = []
    for key, label in (("max_height", "max height"), ("range", "range")):
        pub = asen2012.PUBLISHED[key]
        d = abs(tight[key] - pub)
        rows.append(row(f"CU Boulder port (rtol 1e-10) vs the published {label} {pub:g} m",
                        "0.05 m (ode45 at its default tolerances)",
                        f"{tight[key]:.3f} m ({tight[key] - pub:+.3f}); RK45 at "
                        f"defaults {loose[key]:.3f}", within(d, 0.05), where,
                        "the published figure carries ode45's integration error"))
    return rows


@check(REFERENCES, "peer")
def peer_against_ours():
    """Chapter 11: our mapped rocket against the port's exact solution."""
    from rocketbook.reference import asen2012

    case, peer = _peer()
    tight = asen2012.fly(rtol=1e-10, atol=1e-12)
    ours = peer.fly(samples=2001)
    thrust0 = 2 * case["Cd"] * case["A_throat"] * (case["p_abs"] - case["p_amb"])
    e0 = _rel(ours.thrust[0], thrust0)
    alike = peer.replace(launch_angle=float(tight["stand_exit_angle"])).fly()
    e_alike = max(_rel(alike.apex.height, tight["max_height_above_launch"]),
                  _rel(alike.landing.downrange, tight["range_at_launch_height"]))
    d_apex = _rel(ours.apex.height, tight["max_height_above_launch"])
    where = link("11-distance", "Where the two models differ")
    return [
        row("our mapped rocket vs the CU Boulder port: first thrust 2 C_d A_t (P − P_a)",
            "relative 1e-12", f"{e0:.0e}", within(e0, 1e-12),
            link("11-distance", "A peer model: the CU Boulder bottle rocket")),
        row("our mapped rocket (45° rail) vs the port (rtol 1e-10): apex above the launch "
            "point", "relative 2e-3", f"{ours.apex.height:.3f} vs "
            f"{tight['max_height_above_launch']:.3f} m ({100 * d_apex:+.1f} %)",
            AGREES if d_apex <= 2e-3 else (EXPLAINED if e_alike <= 2e-3 else UNEXPLAINED),
            where, f"their stand has no normal force: launched at their exit angle "
            f"{tight['stand_exit_angle']:.2f}° ours agrees to {e_alike:.0e}"),
        row(f"ours launched at the port's stand-exit angle {tight['stand_exit_angle']:.2f}°"
            " vs the port: apex and range at the launch height", "relative 2e-3",
            f"{e_alike:.0e}", within(e_alike, 2e-3), where,
            "what is left: the pressure thrust on A_t instead of C_d A_t, the sag on the "
            "stand")]


# == measurements ==========================================================================
def _stand_rocket(gauge, water_kg, **options):
    """Chapter 13's model of the course's rocket on the stand (``stand.standard_rocket``:
    the set-up of the records' READMEs, the stand's physics on) at a test's own recorded
    gauge pressure [Pa] and water mass [kg]."""
    from rocketbook.measurements import stand

    return stand.standard_rocket(gauge_pressure=gauge, water_mass=water_kg, **options)


@functools.lru_cache(maxsize=None)
def _stand_years() -> dict:
    """Per year: the records' metrics, the stand's τ (chapter 13's rule: the median fitted
    τ, or a stand that holds its load), and the model's metrics through that stand at each
    test's own recorded water mass and gauge pressure."""
    from rocketbook.measurements import data
    from rocketbook.measurements import stand

    years = {}
    for s in data.multiyear_static_tests():
        years.setdefault(s.year, []).append(s)
    out = {}
    for year, tests in sorted(years.items()):
        fits = [stand.fit_time_constant(s) for s in tests]
        tau = stand.stand_time_constant(fits)
        measured = [stand.metrics(s.t, s.thrust) for s in tests]
        model = []
        for s in tests:
            firing = stand.static_firing(_stand_rocket(s.gauge_pressure, s.water_mass))
            model.append(stand.metrics(firing.t, firing.reading(tau)))
        out[year] = dict(tests=tests, tau=tau, measured=measured, model=model)
    return out


STAND_METRICS = (("peak", "peak", ".0f", "N"), ("burn_time", "burn time", ".3f", "s"),
                 ("impulse", "impulse in the window", ".1f", "N·s"))


@check(MEASUREMENTS, "stand")
def stand_per_year():
    """Chapter 13: per year, the model through the identified stand against the records."""
    rows = []
    where = link("13-thrust-stand", "The model on the stand, compared like with like")
    for year, y in _stand_years().items():
        stand_text = ("a stand that holds" if np.isinf(y["tau"])
                      else f"τ = {y['tau']:.3f} s")
        for key, label, fmt, unit in STAND_METRICS:
            m = [getattr(x, key) for x in y["measured"]]
            p = [getattr(x, key) for x in y["model"]]
            overlap = min(p) <= max(m) and max(p) >= min(m)
            rows.append(row(
                f"{year} ({len(m)} tests, {stand_text}): the model's {label} through the "
                "stand vs the records", "overlap with the measured range",
                f"model {min(p):{fmt}}–{max(p):{fmt}} {unit}, measured "
                f"{min(m):{fmt}}–{max(m):{fmt}} {unit}",
                AGREES if overlap else UNEXPLAINED, where,
                "" if overlap else ("model above" if min(p) > max(m) else "model below")
                + "; chapter 13 bounds the named physics left"))
    return rows


@check(MEASUREMENTS, "stand")
def ideal_stand_chapter7():
    """Chapter 7: the paper's model, read as an ideal stand, against the 2018 records'
    impulse; the difference is explained if the like-with-like comparison through the
    identified stand (chapter 13) agrees for 2018."""
    from rocketbook.measurements import data
    from rocketbook.measurements import stand

    tests = data.static_tests()
    s0 = tests[0]
    firing = stand.static_firing(_stand_rocket(s0.gauge_pressure, s0.water_mass))
    thrust_only = float(np.trapezoid(firing.thrust, firing.t))
    measured = [s.impulse(stand.THRESHOLD) for s in tests]
    inside = min(measured) <= thrust_only <= max(measured)
    y2018 = _stand_years().get(2018)
    like = (y2018 is not None
            and min(x.impulse for x in y2018["model"]) <= max(x.impulse
                                                             for x in y2018["measured"])
            and max(x.impulse for x in y2018["model"]) >= min(x.impulse
                                                             for x in y2018["measured"]))
    verdict = AGREES if inside else (EXPLAINED if like else UNEXPLAINED)
    return row("2018 records (6 tests): the model's thrust impulse vs the impulse "
               f"above {stand.THRESHOLD:g} N read as thrust", "within the measured range",
               f"model {thrust_only:.1f} N·s, measured {min(measured):.1f}–"
               f"{max(measured):.1f} N·s", verdict, link("07-beyond",
                                                           "What agrees, what does not, "
                                                           "and why"),
               "the stand is not an ideal one: through the identified stand the 2018 "
               "impulses overlap (row above)" if verdict == EXPLAINED else
               "model: chapter 13's physics, C_d = 1, test 1's inputs")


# -- the wind-tunnel drag band (an optional check: rocketbook/measurements/tunnel.py) ----------------------
ASSUMED_DRAG_COEFFICIENT = 0.5
"""The C_D chapters 9, 11 and 12 assume ("a bottle with fins, a common estimate"), as the
CU Boulder course's verification case does (``asen2012.verification_case()["CD"]``)."""


@check(MEASUREMENTS, "tunnel", requires="rocketbook.measurements.tunnel")
def tunnel_drag_band():
    """Chapter 14: the assumed C_D against the band the wind-tunnel runs give.

    Registered with ``requires="rocketbook.measurements.tunnel"``: the one check left out, not failed,
    while that module does not exist.  More tunnel rows go here, in the same group."""
    from rocketbook.reference import asen2012
    from rocketbook.measurements import data
    from rocketbook.measurements import tunnel

    runs = data.wind_tunnel_runs()
    own = [tunnel.drag_fit(r) for r in runs]
    sigma = tunnel.pooled_sigma(own)
    fits = [tunnel.drag_fit(r, sigma=sigma) for r in runs]
    lo, hi = tunnel.drag_band(fits)
    assumed = asen2012.verification_case()["CD"]
    if assumed != ASSUMED_DRAG_COEFFICIENT:
        raise ValueError("the course's C_D is no longer the chapters' 0.5")
    inside = lo <= assumed <= hi
    return row(f"the C_D = {assumed:g} of chapters 9, 11, 12 and the course vs the "
               f"wind-tunnel band over {len(fits)} tunnel runs", "within the measured band",
               f"band {lo:.3f}–{hi:.3f}", AGREES if inside else UNEXPLAINED,
               link("14-drag-and-bands", "The band over the rockets"),
               "" if inside else ("above the band: chapter 14 flies the measured band "
                                  "instead" if assumed > hi else "below the band"))
