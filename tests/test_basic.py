"""The faithful ports of the paper's programs (rocketbook.reference.basic): the BASIC semantics they rely
on, the structure of the two-pass scheme, convergence to the book's accurate water model, and
the paper's readings (which agree, which differ: a changed verdict fails a test).

No expected value here is a number computed by the port: the references are the listings'
structure, the accurate model, an independent solve_ivp of the listing's ODE, and the paper.
"""
from __future__ import annotations

import inspect
import math
import re

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import rocketbook as rb
from rocketbook import paper
from rocketbook.reference import basic

F32 = np.float32


@pytest.fixture(scope="module")
def wrun():
    return basic.wrocket_run()


@pytest.fixture(scope="module")
def grun():
    return basic.grocket_run()


@pytest.fixture(scope="module")
def water_exact():
    return rb.WaterRocket().fly()


# --- BASIC semantics ---------------------------------------------------------------------------

def test_subscripts_and_mod_round_to_integers():
    cint = basic._Basic.cint
    assert cint(899.99994, 0) == 900 and cint(900.4, 0) == 900 and cint(900.5, 0) == 901
    assert cint(-2.5, 0) == -3                       # half away from zero, as CINT
    b = basic._Basic("single")
    assert b.mod(4.71, 3.14, 0) == 2                 # = 5 MOD 3 (operands rounded first)
    assert b.mod(-7.5, 3, 0) == -2                   # = -8 MOD 3, sign of the dividend
    assert b.mod(883.0001, 2, 0) == 1 and b.mod(881.9999, 2, 0) == 0
    with pytest.raises(basic.BasicError, match="Overflow"):
        b.mod(40000.0, 2, 460)


def test_arrays_are_zero_until_set_and_bounded_by_dim():
    b = basic._Basic("single")
    a = b.array(5, 300)
    a.set(2.0000001, F32(1.5), 360)                  # subscript rounded
    assert a.get(2, 520) == 1.5 and a.get(3, 520) == 0 and a.get(5, 520) == 0
    with pytest.raises(basic.BasicError, match="Subscript out of range in 520"):
        a.get(6, 520)
    grow = b.array(None, 300)
    grow.set(10, F32(2.0), 360)
    assert grow.get(10, 0) == 2 and grow.get(11, 0) == 0 and grow.get(10**6, 0) == 0


def test_division_by_zero_gives_machine_infinity_and_a_message():
    b = basic._Basic("single")
    assert b.div(F32(1e5), F32(0), 820) == np.inf
    assert b.messages == ["Division by zero in 820"]


def test_print_using():
    pu = basic.print_using
    assert pu("t=#.### x=#.###", 0.18, 0.2) == "t=0.180 x=0.200"
    assert pu("A=###.# P=######", 71.779, 146357.4) == "A= 71.8 P=146357"
    assert pu("VR=##.##", -0.28) == "VR=-0.28"
    assert pu("V=###", 1234.0) == "V=%1234"            # too wide: % and the whole number
    assert pu("最高点の高さ###.#m", 19.44) == "最高点の高さ 19.4m"
    with pytest.raises(ValueError):
        pu("#.#", 1, 2)


def test_listings_and_repairs():
    """The repaired listings carry the repaired statements the port runs."""
    for text in ("180 S1=.0064", "210 M0=.06", "450 I=I+1", "P0*(X0/X)^H-PA", "/(M0+ROW*S1*",
                 "520 N=T/(DT/2) : IF X(N+2)=0 THEN 620", "TT=TT-DT", "XR+VR^2/19.6"):
        assert text in basic.WROCKET_BAS
    for text in ("260 R0=MA*P0/(8.31*T0)", "550 DEF FNA(P,R)=-(S/V0)", "FNV(P,R)^3+PA",
                 "680 K4=DT*FNA(P+L3,R+K3)", "840 K1=DT*FNC(R(N),RR(N),V(N)): L1=DT*VR",
                 "390 WHILE ( .528*P>=100000! )", "600 WHILE ( P>PA+200)"):
        assert text in basic.GROCKET_BAS
    for listing in (basic.WROCKET_BAS, basic.GROCKET_BAS):
        assert "\\*" not in listing and "<sup>" not in listing
        assert not re.search(r"\b(PO|MO|VO|RO)\b|\bTO\)", listing)   # letter O for zero
        numbers = [int(line.split()[0]) for line in listing.splitlines()]
        assert numbers == sorted(set(numbers))
    assert all(len(r) == 5 and all(r) for r in basic.REPAIRS)


@pytest.mark.parametrize("program", ["WROCKET", "GROCKET"])
def test_side_by_side_shows_every_line_once_beside_the_running_code(program):
    pairs = basic.side_by_side(program)
    listing = getattr(basic, f"{program}_BAS").splitlines()
    assert [ln for bas, _ in pairs for ln in bas.splitlines()] == listing
    func = basic._wrocket_program if program == "WROCKET" else basic._grocket_program
    code = [ln for ln in inspect.getsource(func).splitlines()
            if ln.strip() and not ln.strip().startswith("#")]
    assert [ln for _, py in pairs for ln in py.splitlines()
            if not ln.strip().startswith("#")] == code
    # each ported statement sits beside its own line: e.g. the MOD 2 rule, the end test
    cell = {bas.split()[0]: py for bas, py in pairs if bas}
    assert "B.mod(TT / DT, 2" in (cell["460"] if program == "WROCKET" else cell["740"])
    assert ("X_.get(N + 2, 520) == 0" in cell["520"] if program == "WROCKET"
            else "P_.get(N + 2, 820)" in cell["820"])


def test_overrides_are_checked():
    with pytest.raises(TypeError, match="unknown override"):
        basic.wrocket(fill=0.3)
    with pytest.raises(ValueError, match="precision"):
        basic.wrocket(precision="quad")
    with pytest.raises(ValueError, match="dt"):
        basic.grocket(dt=0)
    with pytest.raises(ValueError, match="x0"):
        basic.wrocket(x0=float("nan"))


def test_interpreter_errors_where_basic_stops():
    # air back at PA before the water is gone: SQR of a negative number in FNA
    with pytest.raises(basic.BasicError, match="Illegal function call in 270"):
        basic.wrocket(x0=0.1)
    # more steps than DIM X(5000!) holds
    with pytest.raises(basic.BasicError, match="Subscript out of range in 360"):
        basic.wrocket(dt=2e-5)
    assert basic.wrocket(dt=2e-5, dim=None).burnout.t > 0


@pytest.mark.parametrize("overrides", [{}, dict(p0=4e5, x0=0.1), dict(p0=3e5, x0=0.15, dt=1e-4)])
def test_the_apex_alone_is_the_runs_apex(overrides):
    """wrocket_apex, the sweep's shortcut, is the very number a whole run prints and
    stores (the same statements, not a second implementation), and stops where it stops."""
    assert basic.wrocket_apex(**overrides) == basic.wrocket(**overrides).apex.height
    with pytest.raises(basic.BasicError, match="Illegal function call in 270"):
        basic.wrocket_apex(x0=0.1)
    with pytest.raises(TypeError, match="unknown override"):
        basic.wrocket_apex(fill=0.3)


# --- the runs with the listings' values ------------------------------------------------------

@pytest.mark.parametrize("which", ["wrun", "grun"])
def test_defaults_run_and_are_finite(which, request):
    run = request.getfixturevalue(which)
    f = run.flight
    assert isinstance(f, rb.Flight) and f.method == f"faithful port of {run.program}"
    for name, series in f.series().items():
        assert np.all(np.isfinite(np.asarray(series, dtype=float))), name
    # f.t is pass 1's T (a float32 sum of Δt), burnout.t pass 2's (a sum of 2Δt)
    assert f.t[0] == 0 and f.t[-1] == pytest.approx(f.burnout.t, abs=1e-5)
    assert f.burnout.t > 0 and f.burnout.velocity > 0 and f.burnout.height > 0
    # the apex lines 620 / 920: T+VR/9.8, XR+VR^2/19.6 at the end of pass 2
    assert f.apex.t == pytest.approx(f.burnout.t + f.burnout.velocity / 9.8, rel=1e-6)
    assert f.apex.height == pytest.approx(f.burnout.height + f.burnout.velocity**2 / 19.6,
                                          rel=1e-6)
    assert run.variables["DT"] == pytest.approx(paper.DT)
    assert f"{f.apex.height:5.1f}" in run.printout.apex


def test_defaults_are_the_listings():
    w, g = basic.WROCKET_DEFAULTS, basic.GROCKET_DEFAULTS
    assert (w["s"], w["s1"], w["p0"], w["pa"], w["m0"], w["l"], w["x0"], w["h"], w["row"],
            w["dt"], w["dim"]) == (.00031 / 2, .0064, 2e5, 1e5, .06, .25, .2, 1.4, 1000, .0002,
                                   5000)
    assert (g["s"], g["v0"], g["p0"], g["ma"], g["cv"], g["dim"]) == (
        .00031 / 2, .0064 * .25, 3e5, .029, 8.31 * 5 / 2, 1000)
    # the same bottle as the book's models
    W = paper.WATER
    assert (w["s"], w["s1"], w["p0"], w["pa"], w["m0"], w["l"], w["row"]) == (
        W["nozzle_area"], W["bottle_area"], W["p0"], W["p_atm"], W["dry_mass"], W["length"],
        W["rho"])
    assert w["x0"] == pytest.approx(W["length"] * (1 - W["fill"]))


def test_pass1_stops_at_the_first_x_beyond_L(wrun):
    x = wrun.printout.pass1.column("x")
    L = F32(.25)
    assert len(x) == wrun.stored
    assert np.all(x.astype(F32) <= L) and np.all(np.diff(x) > 0)
    assert F32(wrun.pass1_exit["X"]) > L                       # the state that ended the loop
    assert wrun.pass1_exit["T"] == pytest.approx(wrun.stored * paper.DT, rel=1e-4)


def test_pass1_gas_stops_at_PA_plus_200(grun):
    P = grun.printout.pass1.column("P")
    assert len(P) == grun.stored and np.all(P > 1e5 + 200) and np.all(np.diff(P) < 0)
    assert grun.pass1_exit["P"] <= 1e5 + 200
    assert grun.pass1_end == "600 WHILE ( P>PA+200)"


@pytest.mark.parametrize("which", ["wrun", "grun"])
def test_tt_is_the_last_even_stored_step(which, request):
    run = request.getfixturevalue(which)
    k = run.tt / paper.DT                 # T is a float32 sum: k is near, not at, an integer
    assert abs(k - round(k)) < 0.05
    k = round(k)
    assert k % 2 == 0 and run.stored - 2 <= k <= run.stored - 1


@pytest.mark.parametrize("which", ["wrun", "grun"])
def test_pass2_steps_twice_dt_and_ends_where_the_stored_data_end(which, request):
    run = request.getfixturevalue(which)
    p2 = run.printout.pass2
    t = p2.column("t")
    assert t[0] == 0 and p2.column("VR")[0] == 0 and p2.column("XR")[0] == 0
    assert np.allclose(np.diff(t), 2 * paper.DT, rtol=1e-3)
    m = run.burnout_index
    assert m % 2 == 0
    # the last double step read indices m-2 .. m (all stored); the next would read m+2 (unset)
    assert m <= run.stored - 1 < m + 2
    assert len(p2) == m // 2
    assert run.flight.burnout.t == pytest.approx(m * paper.DT, rel=1e-4)
    assert run.pass2_end in {"510 WHILE (T<=TT)", "520 IF X(N+2)=0 THEN 620",
                             "800 WHILE (T<=TT)", "820 IF 1-(PA/P(N+2))^((H-1)/H)<=0 THEN 920"}


@pytest.mark.parametrize("which", ["wrun", "grun"])
def test_velocity_and_height_series_are_pass2_at_even_steps(which, request):
    run = request.getfixturevalue(which)
    f, p2 = run.flight, run.printout.pass2
    assert len(f.t) == run.burnout_index + 1
    assert np.array_equal(f.velocity[:-1:2], p2.column("VR"))
    assert np.array_equal(f.height[:-1:2], p2.column("XR"))
    assert f.velocity[-1] == f.burnout.velocity and f.height[-1] == f.burnout.height
    # odd steps: cubic Hermite midpoints, within h·max|dy/dt|/4 of the neighbours' mean
    h = 2 * paper.DT
    for y, dy in ((f.velocity, f.acceleration), (f.height, f.velocity)):
        mean = (y[:-1:2] + y[2::2]) / 2
        assert np.all(np.abs(y[1::2] - mean) <= h * np.max(np.abs(dy)) / 4)
    assert np.all(np.diff(f.height) >= 0)
    assert np.allclose(np.diff(f.t), paper.DT, rtol=1e-3)


def test_pass2_subscripts_needed_rounding(wrun):
    """N=T/(DT/2) is a float: at most double steps it is not an exact integer, and at many it
    is just below one, where truncation (instead of BASIC's rounding) would read X(N-1)."""
    n_steps = len(wrun.printout.pass2)
    assert wrun.inexact_subscripts > n_steps / 2
    assert wrun.low_subscripts > 0


def test_water_printout_formulas(wrun):
    """Line 370's columns are the program's formulas of x."""
    p1 = wrun.printout.pass1
    x, v, P, F, M, A = (p1.column(c) for c in ("x", "v", "P", "F", "M", "A"))
    S, S1, P0, PA, M0, L, X0, H, ROW = .000155, .0064, 2e5, 1e5, .06, .25, .2, 1.4, 1000
    assert np.allclose(P, P0 * (X0 / x)**H, rtol=1e-5)
    assert np.allclose(v, np.sqrt(2 * (P - PA) / ROW), rtol=1e-5)       # = S1/S*FNA(X)
    assert np.allclose(F, ROW * S * v**2, rtol=1e-5)
    assert np.allclose(M, M0 + ROW * S1 * (L - x), rtol=1e-5)
    assert np.allclose(A, F / M - 9.8, rtol=1e-5)
    assert np.allclose(p1.column("ONDO"), 300 * (X0 / x)**.4, rtol=1e-5)
    assert np.allclose(p1.column("K"), (P - PA) * S * v, rtol=1e-5)
    assert np.allclose(p1.column("W"), PA * S * v, rtol=1e-5)
    # K = (P-PA)·S·v is the jet's kinetic-energy rate ½ρSv³
    assert np.allclose(p1.column("K"), 0.5 * ROW * S * v**3, rtol=1e-4)


def test_gas_switches_branch_exactly_where_528P_falls_below_1e5(grun):
    f, p1 = grun.flight, grun.printout.pass1
    P, R = p1.column("P"), p1.column("R")
    choked = F32(.528) * P.astype(F32) >= F32(100000)
    n = grun.choked_steps
    assert 0 < n < grun.stored
    assert np.array_equal(choked, np.arange(grun.stored) < n)           # one switch, at n
    assert np.array_equal(f.choked, choked[:len(f.t)])
    H, PA = 1.4, 1e5
    v_choked = np.sqrt(2 * H * P / (R * (1 + H)))                       # line 280
    v_sub = np.sqrt(2 * H / (H - 1) * (P / R) * (1 - (PA / P)**((H - 1) / H)))   # line 540
    V = p1.column("V")
    assert np.allclose(V[:n], v_choked[:n], rtol=1e-5)
    assert np.allclose(V[n:], v_sub[n:], rtol=1e-4)
    rho_choked = R * (2 / (H + 1))**(1 / (H - 1))                      # line 270
    rho_sub = R * (PA / P)**(1 / H)                                     # line 530
    assert np.allclose(p1.column("R'")[:n], rho_choked[:n], rtol=1e-5)
    assert np.allclose(p1.column("R'")[n:], rho_sub[n:], rtol=1e-5)
    # both branches: thrust ρ'Sv² (no pressure term), energy with PA·S·v
    assert np.allclose(f.thrust, f.exit_density * 0.000155 * f.exhaust_velocity**2, rtol=1e-5)
    assert np.allclose(f.work_power, PA * 0.000155 * f.exhaust_velocity, rtol=1e-5)


def test_tables_thin_and_print():
    pr = basic.wrocket_table(every=50)
    full = basic.wrocket_run().printout
    assert pr.pass1.rows[0] == full.pass1.rows[0] and pr.pass1.rows[-1] == full.pass1.rows[-1]
    assert pr.pass1.rows[1] == full.pass1.rows[50]
    assert len(pr.pass1) == math.ceil(len(full.pass1) / 50) + (
        (len(full.pass1) - 1) % 50 != 0)
    assert pr.pass1.labels == ("t", "x", "v", "P", "F", "M", "A", "ONDO", "K", "W")
    assert pr.pass1.units[3] == "[N/mm]" and pr.pass1.captions[0] == "時刻"
    assert pr.pass1.lines()[0].startswith("t=0.000 x=0.200 v=14.1 P=200000 F=31.0 M=0.380")
    assert "最高点の時間" in pr.apex and "水の割合 20%" in pr.apex
    assert pr.coast is not None and pr.coast.column("VR")[-1] < 0 <= pr.coast.column("VR")[-2]
    g = basic.grocket_table(every=20)
    assert g.pass1.labels == ("t", "R", "R'", "P", "V", "ONDO", "ONSOKU", "HONDO", "KYON")
    assert g.pass2.fmt == "t=#.#### VR=###.# XR=###.###"
    assert "|" in g.pass1.markdown() and "最高点の高さ" in g.text()
    with pytest.raises(ValueError):
        basic.wrocket_table(every=0)


def test_single_and_double_precision_agree(wrun):
    d = basic.wrocket(precision="double")
    assert d.burnout.t == pytest.approx(wrun.flight.burnout.t, abs=1e-6)
    assert d.apex.height == pytest.approx(wrun.flight.apex.height, rel=1e-4)


# --- convergence to the accurate model --------------------------------------------------------

def _listing_ode_solution():
    """x, V, X of WROCKET's equations (lines 270, 280) by DOP853 at a tight tolerance."""
    W = paper.WATER
    S, S1, P0, PA, M0, L = (W[k] for k in ("nozzle_area", "bottle_area", "p0", "p_atm",
                                             "dry_mass", "length"))
    H, ROW, X0 = W["gamma"], W["rho"], W["length"] * (1 - W["fill"])

    def rhs(t, y):
        x, V, _ = y
        P = P0 * (X0 / x)**H
        return [S / S1 * np.sqrt(2 / ROW * (P - PA)), 2 * S * (P - PA) / (M0 + ROW * S1 * (L - x))
                - 9.8, V]

    return solve_ivp(rhs, (0, 0.18), [X0, 0, 0], method="DOP853", rtol=1e-13, atol=1e-15,
                     dense_output=True).sol


def test_burnout_is_the_true_end_floored_to_the_2dt_grid(water_exact):
    """Pass 1 keeps x <= L (indices up to floor(t*/Δt)); TT makes it even; so the port's burn
    ends at t* floored to a multiple of 2Δt: the lag t* - t_b is in [0, 2Δt)."""
    ts = water_exact.burnout.t
    for dt in (4e-4, 2e-4, 1e-4, 5e-5):
        f = basic.wrocket(dt=dt, precision="double")
        lag = ts - f.burnout.t
        assert 0 <= lag < 2 * dt
        assert lag / (2 * dt) == pytest.approx((ts / (2 * dt)) % 1, abs=1e-6)


def test_with_the_lag_removed_the_port_is_fourth_order():
    """At its own burnout time the port's V and X match the listing's ODE to O(Δt⁴): pass 1 is
    RK4, and pass 2 is RK4 with the stored start/middle/end values (Simpson's rule for V)."""
    sol = _listing_ode_solution()
    errs = []
    for dt in (4e-4, 2e-4, 1e-4):
        f = basic.wrocket(dt=dt, precision="double")
        exact = sol(f.burnout.t)
        errs.append((abs(f.burnout.velocity - exact[1]), abs(f.burnout.height - exact[2])))
    errs = np.array(errs)
    orders = np.log2(errs[:-1] / errs[1:])
    assert np.all((orders > 3.5) & (orders < 4.6)), orders


def test_port_converges_to_the_accurate_model_at_first_order(water_exact):
    """Observed order of the port's burnout and apex errors against rb.WaterRocket().fly().

    The error is (t* mod 2Δt)·(d/dt_b) + O(Δt⁴): first order, but its coefficient depends on
    where t* falls in the 2Δt grid (e.g. Δt = 2e-4, 1e-4, 5e-5 give lags 0.75, 0.51, 0.018 of
    2Δt), so two runs alone give an erratic 'order'.  Measure the order of the error bound:
    the largest error over a cluster of 7 steps near each Δt (the lag's phase spread over
    [0, 1)), fitted over a factor 8 in Δt."""
    ex = water_exact
    centres = np.array([4e-4, 2e-4, 1e-4, 5e-5])
    env = []
    for c in centres:
        errs = []
        for j in range(7):
            dt = c * (1 + j / 50)
            f = basic.wrocket(dt=dt, precision="double")
            e = [ex.burnout.t - f.burnout.t, ex.burnout.velocity - f.burnout.velocity,
                 ex.apex.t - f.apex.t, ex.apex.height - f.apex.height]
            # the bound: 2Δt times each quantity's rate at burnout (+ a little curvature)
            rates = [1, ex.acceleration[-1], 1 + ex.acceleration[-1] / 9.8,
                     ex.burnout.velocity * (1 + ex.acceleration[-1] / 9.8)]
            assert np.all(np.array(e) < 2 * dt * np.array(rates) * 1.01), (dt, e)
            errs.append(e)
        errs = np.array(errs)
        assert np.all(errs >= -1e-9)            # the port always ends its burn early
        env.append(errs.max(axis=0))
    env = np.array(env)
    slopes = np.polyfit(np.log(centres), np.log(env), 1)[0]
    assert np.all((slopes > 0.8) & (slopes < 1.2)), slopes
    assert np.all(env[-1] < env[0] / 4)          # the errors shrink


# --- the paper's readings ---------------------------------------------------------------------

WATER_AGREE = {"burn_time", "exhaust_velocity_start", "exhaust_velocity_end", "thrust_start",
               "mass_start", "acceleration_start", "temperature_start", "kinetic_to_work_start",
               "best_fill_2atm", "best_fill_3atm", "best_fill_4atm"}
WATER_DIFFER = {"thrust_end", "mass_end", "acceleration_end", "pressure_end", "temperature_end",
                "burnout_height", "burnout_velocity", "apex_time", "apex_height"}
GAS_DIFFER = {"burnout_height"}


def _best_fill(p0):
    fills = np.round(np.arange(0.05, 0.455, 0.01), 3)
    heights = []
    for fill in fills:
        try:
            heights.append(basic.wrocket(p0=p0, x0=.25 * (1 - fill)).apex.height)
        except basic.BasicError:        # the air reaches PA before the water is gone
            heights.append(np.nan)
    return float(fills[np.nanargmax(heights)])


def test_water_readings_verdicts(wrun):
    f = wrun.flight
    port = dict(
        burn_time=f.burnout.t, exhaust_velocity_start=f.exhaust_velocity[0],
        exhaust_velocity_end=f.exhaust_velocity[-1], thrust_start=f.thrust[0],
        thrust_end=f.thrust[-1], mass_start=f.mass[0], mass_end=f.mass[-1],
        acceleration_start=f.acceleration[0], acceleration_end=f.acceleration[-1],
        pressure_end=f.pressure[-1], temperature_start=f.temperature[0],
        temperature_end=f.temperature[-1],
        kinetic_to_work_start=f.kinetic_power[0] / f.work_power[0],
        burnout_height=f.burnout.height, burnout_velocity=f.burnout.velocity,
        apex_time=f.apex.t, apex_height=f.apex.height,
        best_fill_2atm=_best_fill(2e5), best_fill_3atm=_best_fill(3e5),
        best_fill_4atm=_best_fill(4e5))
    assert set(port) == set(paper.WATER_READINGS) == WATER_AGREE | WATER_DIFFER
    verdicts = {k: paper.WATER_READINGS[k].agrees(v) for k, v in port.items()}
    assert {k for k, ok in verdicts.items() if ok} == WATER_AGREE, port
    assert {k for k, ok in verdicts.items() if not ok} == WATER_DIFFER, port


def test_gas_readings_verdicts(grun, wrun):
    f, v = grun.flight, grun.variables
    H = v["H"]
    port = dict(
        choking_threshold=100000 / .528,                     # line 390's switch
        critical_temperature_ratio=2 / (H + 1),              # FNT, line 300
        critical_pressure_ratio=.528,                        # the literal of line 390
        critical_density_ratio=(2 / (H + 1))**(1 / (H - 1)),  # FNR, line 270
        burn_time=f.burnout.t, exhaust_velocity_choked=f.exhaust_velocity[0],
        thrust_start=f.thrust[0], acceleration_start=f.acceleration[0],
        acceleration_ratio_to_water=f.acceleration[0] / wrun.flight.acceleration[0],
        temperature_start=f.temperature[0], temperature_end=f.temperature[-1],
        internal_to_work_start=f.internal_energy_power[0] / f.work_power[0],
        exit_temperature_start=f.exit_temperature[0],
        choked_until=grun.choked_steps * v["DT"],
        burnout_height=f.burnout.height, burnout_velocity=f.burnout.velocity,
        apex_height=f.apex.height, apex_height_6atm=basic.grocket(p0=6e5).apex.height)
    assert set(port) == set(paper.GAS_READINGS)
    differ = {k for k, val in port.items() if not paper.GAS_READINGS[k].agrees(val)}
    assert differ == GAS_DIFFER, port
