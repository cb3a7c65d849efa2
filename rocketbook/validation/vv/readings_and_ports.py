"""The paper's readings against the book's model, and the faithful ports of the paper's
BASIC programs against the accurate model (chapters 2, 5, 6 and appendix A)."""
from __future__ import annotations

import functools
import re

import numpy as np

from rocketbook.validation.vv.registry import (AGREES, EXPLAINED, PORTS, READINGS, UNEXPLAINED,
                                              check, link, relative_error, row, within)


# -- shared runs (each computed once per process) --------------------------------------------
BEST_FILL_GRID = np.linspace(0.02, 0.9, 89)
"""The port's Fig. 8 sweep here: every 1 % of water (chapter 6 uses every 0.5 %, 177
fractions; the best fractions agree to the 5 % the paper's "about" allows either way)."""


@functools.lru_cache(maxsize=None)
def paper_runs() -> dict:
    import rocketbook as rb
    from rocketbook.reference import basic
    from rocketbook.validation import readings

    best, _ = readings.port_best_fills(BEST_FILL_GRID)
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
    P = wj.air_pressure(P_0=r.p0, x_0=r.x0, x=L, gamma=r.gamma)
    return {"pressure_end": P, "temperature_end": wj.air_temperature(T_0=r.T0, x_0=r.x0, x=L,
                                                                     gamma=r.gamma),
            "thrust_end": wf.thrust(P=P, P_A=r.p_atm, S=r.nozzle_area),
            "mass_end": wf.rocket_mass(L=L, M_0=r.dry_mass, S_1=r.bottle_area, rho=r.rho, x=L),
            "acceleration_end": wf.acceleration(L=L, M_0=r.dry_mass, P=P, P_A=r.p_atm,
                                                S=r.nozzle_area, S_1=r.bottle_area, g=r.g,
                                                rho=r.rho, x=L)}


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
              and relative_error(book, float(end_state[key])) < 1e-9):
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

    runs = paper_runs()
    return _reading_rows(paper.WATER_READINGS, runs["water_accurate"], runs["water_port"],
                         link("06-validation", "The water rocket (§3)"),
                         end_state=_end_state_closed_form())


@check(READINGS, "readings")
def gas_readings():
    """Chapter 6, §1: every §6 reading against the accurate solution (and the port)."""
    from rocketbook import paper

    runs = paper_runs()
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
    f = paper_runs()["accurate_w"]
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
    runs = paper_runs()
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
    runs = paper_runs()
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

    s, d = paper_runs()["port_w"], basic.wrocket(precision="double")
    e = relative_error(s.apex.height, d.apex.height)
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
            text = basic.run_in_pcbasic(listing, workdir, cache=True)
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
