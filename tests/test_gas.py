"""The gas rocket (paper §4-6): GasRocket against an independent solution, the paper's numbers,
the critical ratios, the two options, bad input, and the closed forms chapter 5 derives."""
from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import rocketbook as rb
from rocketbook.validation import readings
from rocketbook import paper
from rocketbook.generated import gas_flight as gf, gas_jet as gj
from rocketbook.reference.ivp import gas_solve_ivp

READ = paper.GAS_READINGS
QUANTITIES = ("burnout_t", "burnout_velocity", "burnout_height", "apex_t", "apex_height")


def solve(rocket):
    return rocket._batch({k: np.atleast_1d(v) for k, v in rocket.params().items()})


@pytest.fixture(scope="module")
def flight():
    return rb.GasRocket().fly()


# --- the paper's parameters are the defaults --------------------------------------------------

def test_defaults_are_the_papers_program():
    r = rb.GasRocket()
    for key, value in paper.GAS.items():
        assert getattr(r, key) == pytest.approx(value, rel=1e-15), key
    assert r.consistent_energy is False and r.pressure_thrust is False
    # C_V = R/(γ-1) is the program's CV = 8.31*5/2 at γ = 1.4
    from rocketbook.generated import compressible_bernoulli as cb
    assert cb.heat_capacity_v(R=8.31, gamma=1.4) == pytest.approx(8.31 * 5 / 2, rel=1e-14)


# --- accuracy against an independent time-stepping solution ---------------------------------

CASES = [
    {},
    {"consistent_energy": True},
    {"pressure_thrust": True},
    {"consistent_energy": True, "pressure_thrust": True},
    {"p0": 8.0e5},
    {"p0": 1.5e5},                      # never choked
    {"p0": 1.0e6, "gamma": 1.67, "molar_mass": 0.004},
    {"dry_mass": 3.0},                  # apex before the thrust ends
    {"p_atm": 0.5e5, "volume": 0.002, "nozzle_area": 5e-5},
]


@pytest.mark.parametrize("changes", CASES, ids=[str(c) or "paper" for c in CASES])
def test_against_solve_ivp(changes):
    rocket = rb.GasRocket().replace(**changes)
    book = solve(rocket)
    ref = gas_solve_ivp(rocket)
    for key in QUANTITIES:
        assert book[key][0] == pytest.approx(ref[key], rel=1e-9, abs=1e-12), key
    assert book["choke_t"][0] == pytest.approx(ref["choke_t"], rel=1e-10, abs=1e-15)


def test_vacuum_against_solve_ivp_and_the_limit_of_small_p_atm():
    vac = rb.GasRocket(p_atm=0.0)
    book = solve(vac)
    ref = gas_solve_ivp(vac)
    assert book["apex_height"][0] == pytest.approx(ref["apex_height"], rel=1e-10)
    assert book["apex_t"][0] == pytest.approx(ref["apex_t"], rel=1e-10)
    # continuity: a very thin atmosphere flies (almost) the same
    thin = solve(vac.replace(p_atm=1.0))
    assert thin["apex_height"][0] == pytest.approx(book["apex_height"][0], rel=1e-4)
    f = vac.fly()
    assert f.burnout == f.apex and np.all(f.choked) and abs(f.velocity[-1]) < 1e-9


def test_sweep_agrees_with_a_much_finer_fixed_rule():
    """The adaptive result against a fixed rule of 64 nodes on each graded panel."""
    ps = np.linspace(1.2e5, 8e5, 12)
    for opts in ({}, {"consistent_energy": True, "pressure_thrust": True}):
        swept = rb.sweep(rb.GasRocket(**opts), p0=ps)
        fine = [rb.GasRocket(p0=float(p), **opts).fly(nodes=64).apex.height for p in ps]
        assert np.allclose(swept, fine, rtol=1e-12, atol=0), opts


def test_sweep_matches_single_rockets_and_broadcasts():
    r = rb.GasRocket()
    ps = np.linspace(2e5, 8e5, 7)
    h = rb.sweep(r, p0=ps)
    assert h.shape == (7,)
    # A batch of 7 against single rockets: matrix products of other shapes (which a BLAS
    # kernel may round differently), panels padded to the batch, turning points refined for
    # the whole batch.  The two differ by the rounding of sums over 5 panels x 16 nodes (at
    # worst ~80·1.1e-16 of V_b, doubled in the apex's V_b²/2g: 2e-14) and by the quadrature
    # error of two panel layouts, which the error estimates put below 1e-15 here; 1e-13 is
    # five times that worst case, and 10^4 below the accuracy contract (1e-9).
    for p, hp in zip(ps, h):
        assert hp == pytest.approx(r.replace(p0=float(p)).fly().apex.height, rel=1e-13)
    grid = rb.sweep(r, p0=ps, dry_mass=[[0.06], [0.1]])
    assert grid.shape == (2, 7) and np.all(grid[1] < grid[0])
    assert np.all(np.diff(h) > 0)                     # Fig. 17: the apex rises with pressure


# --- the paper's numbers (§6), within their rounding -----------------------------------------

def book_values(f):
    """The book's value for each reading of paper.GAS_READINGS (chapter 5 tabulates them)."""
    return readings.gas_values(f, rb.WaterRocket().fly(), rb.GasRocket(p0=6e5).fly().apex.height)


AGREE = ["choking_threshold", "critical_temperature_ratio", "critical_pressure_ratio",
         "critical_density_ratio", "exhaust_velocity_choked", "thrust_start",
         "acceleration_start", "acceleration_ratio_to_water", "temperature_start",
         "temperature_end", "internal_to_work_start", "exit_temperature_start", "choked_until",
         "burnout_velocity", "apex_height", "apex_height_6atm"]
DIFFER = ["burn_time", "burnout_height"]


def test_every_reading_has_a_verdict():
    assert sorted(AGREE + DIFFER) == sorted(READ)


@pytest.mark.parametrize("key", AGREE)
def test_reading_agrees(flight, key):
    value = book_values(flight)[key]
    assert READ[key].agrees(value), (key, value, READ[key].value)


def test_burn_time_differs_because_the_program_stops_at_PA_plus_200(flight):
    """The accurate burn lasts ~2.3 ms longer than the paper's 0.054 s; the program's loop stops
    at P <= P_A + 200 Pa (資料2 line 600), and the model's time at that pressure agrees."""
    r = READ["burn_time"]
    assert not r.agrees(flight.burnout.t)
    assert 0.0015 < flight.burnout.t - r.value < 0.003
    P = flight.pressure
    t_cut = np.interp(flight.rocket.p_atm + 200, P[::-1], flight.t[::-1])
    assert r.agrees(t_cut)


def test_burnout_height_differs_even_at_the_programs_cutoff(flight):
    """0.488 m against the paper's 0.45 m; at the program's cutoff the model is at 0.466 m, still
    0.016 m above the printed value (chapter 5: probably read off Fig. 16)."""
    r = READ["burnout_height"]
    assert not r.agrees(flight.burnout.height)
    assert 0.03 < flight.burnout.height - r.value < 0.045
    h_cut = np.interp(flight.rocket.p_atm + 200, flight.pressure[::-1], flight.height[::-1])
    assert not r.agrees(h_cut) and 0.01 < h_cut - r.value < 0.02
    # the cutoff hardly changes the apex (the last 200 Pa give almost no thrust)
    v_cut = np.interp(flight.rocket.p_atm + 200, flight.pressure[::-1], flight.velocity[::-1])
    assert h_cut + v_cut**2 / (2 * 9.8) == pytest.approx(flight.apex.height, rel=2e-4)


# --- critical ratios (§6) -----------------------------------------------------------------------

@pytest.mark.parametrize("g", [1.4, 1.67, 1.1])
def test_critical_ratios_from_a_numerical_nozzle(g):
    """The critical ratios without their formulas: expand the gas from rest along an
    isentrope, step by step, with only the ideal-gas law and the energy balance (enthalpy +
    v²/2 constant, c_p T per unit mass), find numerically where the mass flux ρv peaks, and
    read the local state there.  The generated critical ratios must match."""
    from scipy.optimize import minimize_scalar
    T0, P0, m0, R = 300.0, 3e5, 0.029, 8.31
    cp = g / (g - 1) * R / m0                      # per unit mass
    rho0 = P0 * m0 / (R * T0)

    def state(T):                                  # isentrope: P ∝ T^(γ/(γ-1)), ρ ∝ P/T
        P = P0 * (T / T0)**(g / (g - 1))
        return P, P * m0 / (R * T), np.sqrt(2 * cp * (T0 - T))

    res = minimize_scalar(lambda T: -state(T)[1] * state(T)[2], bounds=(0.3 * T0, T0),
                          method="bounded", options={"xatol": 1e-12})
    T_star = res.x
    P_star, rho_star, v_star = state(T_star)
    assert gj.critical_temperature_ratio(gamma=g) == pytest.approx(T_star / T0, rel=1e-8)
    assert gj.critical_pressure_ratio(gamma=g) == pytest.approx(P_star / P0, rel=1e-7)
    assert gj.critical_density_ratio(gamma=g) == pytest.approx(rho_star / rho0, rel=1e-7)
    # there the speed is the local sound speed, √(γ P*/ρ*)
    assert v_star == pytest.approx(np.sqrt(g * P_star / rho_star), rel=1e-7)
    assert gj.choking_pressure(P_A=1e5, gamma=g) == pytest.approx(1e5 * P0 / P_star, rel=1e-7)


def test_critical_ratios_are_the_papers_numbers():
    """§6: 0.833, 0.528, 0.634 and 1.89 atm for air (the paper's rounding)."""
    for key, value in (("critical_temperature_ratio", gj.critical_temperature_ratio(gamma=1.4)),
                       ("critical_pressure_ratio", gj.critical_pressure_ratio(gamma=1.4)),
                       ("critical_density_ratio", gj.critical_density_ratio(gamma=1.4)),
                       ("choking_threshold", gj.choking_pressure(P_A=1e5, gamma=1.4))):
        assert READ[key].agrees(float(value)), key


def test_exit_is_continuous_at_the_switch_and_choked_only_above_it(flight):
    P_sw = float(gj.choking_pressure(P_A=1e5, gamma=1.4))
    rho = 2.0
    assert gj.exit_velocity_subsonic(P=P_sw, P_A=1e5, gamma=1.4, rho=rho) == pytest.approx(
        gj.exit_velocity_choked(P=P_sw, gamma=1.4, rho=rho), rel=1e-12)
    assert gj.exit_density_subsonic(P=P_sw, P_A=1e5, gamma=1.4, rho=rho) == pytest.approx(
        gj.exit_density_choked(gamma=1.4, rho=rho), rel=1e-12)
    ch = flight.choked
    assert ch[0] and not ch[-1] and np.all(np.diff(ch.astype(int)) <= 0)   # one switch
    assert np.all(flight.pressure[ch] >= P_sw * (1 - 1e-12))
    assert np.all(flight.pressure[~ch] <= P_sw * (1 + 1e-12))
    assert flight.pressure[ch][-1] == pytest.approx(P_sw, rel=1e-12)      # a sample at the switch
    assert np.all(flight.exit_pressure[ch][:-1] > 1e5) and np.all(flight.exit_pressure[~ch] == 1e5)
    assert flight.exit_pressure[ch][-1] == pytest.approx(1e5, rel=1e-12)   # P* = P_A there


# --- the blowdown: closed forms against the time-stepping solution ---------------------------

@pytest.mark.parametrize("consistent", [False, True])
def test_pressure_is_the_closed_form_function_of_density(consistent):
    r = rb.GasRocket(consistent_energy=consistent)
    ref = gas_solve_ivp(r, dense=True)
    choked_sol, sub_sol = ref["solutions"]
    rho0 = r.rho0
    t = np.linspace(0, ref["choke_t"], 50)
    rho, P = np.exp(choked_sol.sol(t)[:2])           # the reference steps ln ρ, ln P
    closed = (gf.blowdown_pressure_choked_consistent(P_0=r.p0, gamma=r.gamma, rho=rho,
                                                     rho_0=rho0) if consistent
              else gf.blowdown_pressure_choked(P_0=r.p0, P_A=r.p_atm, gamma=r.gamma, rho=rho,
                                               rho_0=rho0))
    assert np.allclose(P, closed, rtol=1e-10)
    # subsonic: isentropic from the switch on
    t2 = np.linspace(ref["choke_t"], sub_sol.t[-1], 50)
    rho2, dP2 = sub_sol.sol(t2)[:2]                  # then ρ and P - P_A
    P2 = r.p_atm + dP2
    assert np.allclose(P2 / rho2**r.gamma, P2[0] / rho2[0]**r.gamma, rtol=1e-10)


def test_dynamic_expansion_leaves_the_gas_warmer_not_colder():
    """Chapter 5: the gas left in the vessel never cools below the quasi-static adiabat; with
    the paper's balance it ends warmer (entropy grows while choked)."""
    paper_f = rb.GasRocket().fly()
    cons_f = rb.GasRocket(consistent_energy=True).fly()
    T_adiabat = 300.0 * (1e5 / 3e5) ** (0.4 / 1.4)
    assert cons_f.temperature[-1] == pytest.approx(T_adiabat, rel=1e-12)
    assert paper_f.temperature[-1] > T_adiabat + 3
    s = paper_f.pressure / paper_f.density**1.4
    ch = paper_f.choked
    assert np.all(np.diff(s[ch]) > 0)
    assert np.allclose(s[~ch], s[~ch][0], rtol=1e-12)
    s_c = cons_f.pressure / cons_f.density**1.4
    assert np.allclose(s_c, s_c[0], rtol=1e-12)


def test_energy_balance_holds_along_the_flight(flight):
    """d/dt of the vessel's internal energy V0 P/(γ-1) is -(U + K + W) (5-5), numerically."""
    f, r = flight, flight.rocket
    U_vessel = r.volume * f.pressure / (r.gamma - 1)
    rate = np.gradient(U_vessel, f.t)
    out = f.internal_energy_power + f.kinetic_power + f.work_power
    inner = slice(5, -5)
    ch = f.choked
    keep = np.zeros_like(ch)
    keep[inner] = True
    keep &= np.r_[ch[1:] == ch[:-1], False] & np.r_[False, ch[1:] == ch[:-1]]   # not at the kink
    assert np.allclose(rate[keep], -out[keep], rtol=2e-3, atol=1e-3 * out.max())


# --- the two options change what they should and nothing else ---------------------------------

def test_pressure_thrust_changes_only_the_thrust():
    base = rb.GasRocket().fly()
    pt = rb.GasRocket(pressure_thrust=True).fly()
    # Exact by construction, not to rounding: the option enters only the thrust (the term
    # (P_e - P_A)·S, exactly 0 once subsonic) and so the acceleration.  The nodes in ρ are
    # the same: the panel edges come from ρ alone (both lift off at once, and the
    # acceleration changes sign only while subsonic, where it is the same), and both
    # flights meet the error estimate at the same level (the same panels: checked first).
    # So t, the state at each ρ and the choke time come from the same operations on the
    # same data, array shapes included, on any CPU.
    panels = [f.method.rsplit(", estimated", 1)[0] for f in (base, pt)]
    assert panels[0] == panels[1]
    for name in ("t", "pressure", "density", "temperature", "exhaust_velocity", "exit_density",
                 "exit_temperature", "exit_pressure", "choked", "kinetic_power", "work_power",
                 "internal_energy_power", "mass"):
        assert np.array_equal(getattr(base, name), getattr(pt, name)), name
    extra = (base.exit_pressure - 1e5) * base.rocket.nozzle_area
    assert np.allclose(pt.thrust - base.thrust, extra, rtol=1e-12, atol=1e-12)
    assert np.all(extra[base.choked][:-1] > 0) and np.all(extra[~base.choked] == 0)
    assert pt.burnout.t == base.burnout.t
    assert pt.apex.height > base.apex.height and pt.burnout.velocity > base.burnout.velocity
    assert solve(rb.GasRocket(pressure_thrust=True))["choke_t"] == solve(rb.GasRocket())["choke_t"]


def test_consistent_energy_changes_only_the_choked_blowdown():
    base = rb.GasRocket().fly()
    ce = rb.GasRocket(consistent_energy=True).fly()
    # the same start: same thrust, jet and exit state
    # Not the same operations: at ρ = ρ0 the consistent P0·(ρ/ρ0)^γ is P0 exactly, the
    # paper's (P0 + c)·1 - c (c ≈ 0.2 P0) within an ulp of P0 + c, i.e. ≈ 2e-16 of P0
    # (elementwise, no product or sum).  The rest are the same formulas of (P, ρ), powers up
    # to 3/2 of P: ≲ 5e-16; 1e-14 leaves a factor 20 and still fails on any real difference.
    for name in ("pressure", "density", "exhaust_velocity", "thrust", "exit_temperature",
                 "acceleration", "kinetic_power", "internal_energy_power"):
        assert getattr(ce, name)[0] == pytest.approx(getattr(base, name)[0], rel=1e-14), name
    # the work term is charged at P* while choked, at P_A after
    S = base.rocket.nozzle_area
    assert np.allclose(ce.work_power, np.where(ce.choked, ce.exit_pressure, 1e5) * S
                       * ce.exhaust_velocity, rtol=1e-13)
    assert np.allclose(base.work_power, 1e5 * S * base.exhaust_velocity, rtol=1e-13)
    # the vessel loses pressure faster while choked: the switch comes earlier
    assert ce.t[ce.choked].max() < base.t[base.choked].max()
    assert ce.apex.height < base.apex.height
    # a rocket that is never choked does not notice the option
    # exact by construction: never choked, ρ_c = ρ0, so the choked phases have a zero
    # Jacobian and add exact zeros whatever their state; the subsonic state has no
    # consistent_energy term; the same data then go through the same operations (and the
    # same error estimates give the same refinement level)
    low = solve(rb.GasRocket(p0=1.5e5))
    low_ce = solve(rb.GasRocket(p0=1.5e5, consistent_energy=True))
    for key in QUANTITIES:
        assert low_ce[key][0] == low[key][0], key


def test_end_of_thrust_is_finite(flight):
    for name, value in flight.series().items():
        if value.dtype != bool:
            assert np.all(np.isfinite(value)), name
    assert flight.pressure[-1] == pytest.approx(1e5, rel=1e-12)
    assert flight.exhaust_velocity[-1] < 1e-3 * flight.exhaust_velocity[0]
    assert flight.t[0] == 0 and np.all(np.diff(flight.t) > 0)
    # t[-1] is the last panel's start (a cumulative sum) plus its running integral (Legendre
    # coefficients); burnout.t the sum of the panels' weights·values (matrix products): other
    # orders, each within ~P·1.1e-16 of the sum of P = 5 positive panel times; 1e-14 > 10x that
    assert flight.t[-1] == pytest.approx(flight.burnout.t, rel=1e-14)
    assert flight.height[-1] == pytest.approx(flight.burnout.height, rel=1e-12)


def test_heavy_rocket_waits_on_its_pad_or_never_leaves():
    never = rb.GasRocket(p0=1.05e5, dry_mass=1.0).fly()
    assert never.liftoff is None and never.apex.height == 0.0
    assert np.all(never.velocity == 0) and np.all(never.height == 0)
    # a dry mass at which the initial thrust just fails: the net force turns upward later?
    # (it cannot: the thrust-to-mass ratio only falls) - so it never lifts either
    f = rb.GasRocket()
    thrust0 = float(f.fly().thrust[0])
    heavier = rb.GasRocket(dry_mass=thrust0 / 9.8).fly()
    assert heavier.liftoff is None


# --- bad input ------------------------------------------------------------------------------

BAD = [
    ("p0", float("nan")), ("p0", float("inf")), ("p0", -1.0), ("p0", 0.9e5), ("p0", 1.0e5),
    ("p_atm", -1.0), ("p_atm", float("nan")), ("p_atm", 4e5),
    ("volume", 0.0), ("volume", -0.001), ("volume", float("inf")),
    ("nozzle_area", 0.0), ("nozzle_area", -1e-4),
    ("dry_mass", 0.0), ("dry_mass", -0.06),
    ("T0", 0.0), ("T0", -300.0),
    ("gamma", 1.0), ("gamma", 0.5), ("gamma", float("nan")),
    ("molar_mass", 0.0), ("R", 0.0), ("R", -8.31), ("g", 0.0), ("g", -9.8),
    ("consistent_energy", 1), ("consistent_energy", "yes"), ("consistent_energy", None),
    ("pressure_thrust", 0), ("pressure_thrust", "no"),
]


@pytest.mark.parametrize("name,value", BAD, ids=[f"{n}={v!r}" for n, v in BAD])
def test_bad_input_raises_naming_the_parameter(name, value):
    with pytest.raises(ValueError, match=name):
        rb.GasRocket(**{name: value})


def test_bad_input_in_a_sweep_raises_before_integrating():
    with pytest.raises(ValueError, match="p0"):
        rb.sweep(rb.GasRocket(), p0=[3e5, 0.5e5])
    with pytest.raises(ValueError, match="pressure_thrust"):
        rb.sweep(rb.GasRocket(), pressure_thrust=[0.5])
    with pytest.raises(ValueError, match="gamma"):
        rb.sweep(rb.GasRocket(), gamma=[1.4, 1.0])


def test_frozen_and_replace():
    r = rb.GasRocket()
    with pytest.raises(dataclasses.FrozenInstanceError):
        r.p0 = 4e5
    assert r.replace(p0=4e5).p0 == 4e5 and r.p0 == 3e5
    with pytest.raises(ValueError, match="p0"):
        r.replace(p0=0.5e5)
