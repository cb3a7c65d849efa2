"""The whole flight of a water rocket, from the pad to the landing (beyond the paper).

``WaterRocket`` gains options, all off by default, each adding one piece of physics that a
chapter derives (8: the air pulse, 9: drag and the coast, 10: the real nozzle and the launch).
With every option at its default ``WaterRocket.fly()`` is the paper's model of
``rocketbook.models.water``, bit for bit; with any option on, this module flies the rocket.

The flight is a sequence of phases, each taking the state at its start and returning its
segment and its end state; a phase an option switches off is absent (empty):

1. launch tube (``launch_tube_length`` > 0): the bottle slides up the tube, pushed by the air
   on the tube's cross-section, no water leaving (chapter 10);
2. water: the paper's jet (chapter 1) with the velocity coefficient, the inertial head and
   the air's mass as options (chapter 10);
3. air pulse (``air_pulse``): the air left in the bottle vents, choked, then subsonic, until it
   is back at p_atm: chapter 5's gas rocket with the consistent exit work and pressure
   thrust, started from the end of the water phase (chapter 8);
4. coast: drag and gravity only; vertical coasts in closed form (chapter 9: the rise, and
   the fall, also from a downward speed at burnout), slanted ones by quadrature over the
   heading with chapter 9's hodograph, the landing by Newton's method; a descent that turns
   vertical before it lands, and the sampled path of a single flight, by collocation in
   time.

The motion in every phase: speed V along the heading θ,
dV/dt = (T - D)/M - g sin θ, D = ½ ρ_a C_D A V|V|; the heading is held at ``launch_angle``
while the distance travelled is below max(``rail_length``, ``launch_tube_length``), then it
turns with the velocity, V dθ/dt = -g cos θ.  A vertical launch stays vertical (V signed).
The rocket waits on the pad while the net force along the heading is not positive.

How: each powered phase runs over its natural variable (x for the water, the air's density
for the pulse, the distance up the tube), in which the gas state is known in closed form;
the motion (V, θ) is solved over it by spectral collocation (``rocketbook.numerics.collocation``),
all rockets of a batch at once, and time, position and the energy integrals follow by
quadrature.  The substitutions of ``rocketbook.models.water`` and ``rocketbook.models.gas`` remove the
square-root ends of the jets (x = x_e - w², ρ = ρ_b + w²).  Every phase is solved with 16 and
with 12 nodes per panel (10 and 8 from a tolerance of ``LOOSE`` up), both in one batch of
twice the rows (``collocation.PairedRule``); their difference is the error estimate, and the
panels are halved until it is below ``TOLERANCE`` for every rocket of the batch
(``Flight.error_estimate``).
tests/test_whole.py checks the results against ``rocketbook.reference.ivp.whole_flight_solve_ivp``
(an independent time-stepping solution) over random rockets and every option.

Limits of the model, each a clear error rather than a silent answer: a launch angle below 90
needs a rail or a tube (a gravity turn from rest is singular); the air pulse needs p_atm > 0
(into vacuum the air never stops venting); the inertial head needs the water to run out
before the air is back at p_atm and a nozzle below half the bottle's cross-section; the rail
must end before the thrust does.
"""
from __future__ import annotations

import numpy as np

from rocketbook.numerics.collocation import (PICARD_TOL, PaddedRule, PairedRule, accumulate,
                                             first_root, first_rule, interpolate, nodes, picard,
                                             quadrature, subgrid)
from rocketbook.numerics.integrate import (ConvergenceError, first_crossing, gauss_grid,
                                           graded_edges, refine)
from rocketbook import paper
from rocketbook.models.flight import Event, Flight
from rocketbook.models.parameters import check, check_flag, check_tolerance
from rocketbook.models.water import (PAPER, describe_rows, singular_distances,
                                     validate as validate_paper)

OPTIONS = {
    "air_pulse": False,
    "drag_coefficient": 0.0,
    "frontal_area": None,
    "air_density": None,
    "velocity_coefficient": 1.0,
    "inertial_head": False,
    "air_mass": False,
    "launch_angle": 90.0,
    "rail_length": 0.0,
    "launch_tube_length": 0.0,
    "launch_tube_area": None,
}
"""The whole flight's options on ``WaterRocket`` and their defaults (the paper's model)."""

FLAGS = ("air_pulse", "inertial_head", "air_mass")
OPTIONAL = ("frontal_area", "air_density", "launch_tube_area")   # None: derived defaults

NODES, COARSE = 16, 12
TOLERANCE = 1e-10
"""Largest estimated relative error of the reported events (each against its scale), by
default; ``solve(..., tolerance=...)`` (and ``sweep``, ``fly``) asks for another."""
_FIXED_POINT = [None]
"""The Picard tolerance of the solve in progress (``solve`` sets it: a thousandth of the
error asked for, and never tighter than ``collocation.PICARD_TOL``)."""
LOOSE = 1e-8
"""From this tolerance up, 10 and 8 nodes per panel instead of 16 and 12 (a quicker sweep
for sliders; the estimate still holds every rocket to the tolerance asked for)."""
MAX_LEVEL = 6
MAX_LOG_SPAN = 3.0      # largest range of ln ρ per panel of the choked air pulse
MAX_TURNS = 4           # sign changes of the speed on a held heading within one phase
COAST_PANELS = 8
EVENTS = ("liftoff", "tube_exit", "water_out", "rail_exit", "burnout", "apex", "landing")

# state vector: time, speed along the heading, heading, downrange, height, path length,
# work of the thrust, work against the drag
T_, V_, TH, X_, H_, S_, WT, WD = range(8)
K_STATE = 8


def _gen():
    from rocketbook.generated import air_pulse, drag, gas_jet, real_jet, water_jet
    return water_jet, air_pulse, gas_jet, drag, real_jet


def is_paper(p: dict) -> bool:
    """True when every option of the batch ``p`` is at its default (the paper's model)."""
    for name, default in OPTIONS.items():
        value = p.get(name, default)
        if default is None:
            if value is not None:
                return False
        elif np.any(np.asarray(value, dtype=float) != float(default)):
            return False
    return True


def validate(p: dict) -> dict:
    """Check the options (arrays, the paper's parameters already validated): ValueError
    naming the option; resolves the None defaults.  Returns a new dict."""
    q = dict(p)
    for name in FLAGS:
        q[name] = check_flag(name, p.get(name, OPTIONS[name]))
    q["molar_mass"] = check("molar_mass", p.get("molar_mass", paper.GAS["molar_mass"]), 0, None, unit="kg/mol")
    q["R"] = check("R", p.get("R", paper.GAS["R"]), 0, None, unit="J/(mol K)")
    q["drag_coefficient"] = check("drag_coefficient", p.get("drag_coefficient", 0.0), 0, None,
                                  low_open=False)
    fa = p.get("frontal_area")
    q["frontal_area"] = (np.asarray(p["bottle_area"], dtype=float) if fa is None
                         else check("frontal_area", fa, 0, None, unit="m^2"))
    ad = p.get("air_density")
    q["air_density"] = (p["p_atm"] * q["molar_mass"] / (q["R"] * p["T0"]) if ad is None
                        else check("air_density", ad, 0, None, low_open=False, unit="kg/m^3"))
    q["velocity_coefficient"] = check("velocity_coefficient", p.get("velocity_coefficient", 1.0),
                                      0, 1, high_open=False)
    q["launch_angle"] = check("launch_angle", p.get("launch_angle", 90.0), 0, 90,
                              high_open=False, unit="degrees")
    q["rail_length"] = check("rail_length", p.get("rail_length", 0.0), 0, None, low_open=False,
                             unit="m")
    q["launch_tube_length"] = check("launch_tube_length", p.get("launch_tube_length", 0.0),
                                    0, None, low_open=False, unit="m")
    ta = p.get("launch_tube_area")
    q["launch_tube_area"] = (np.asarray(p["nozzle_area"], dtype=float) if ta is None
                             else check("launch_tube_area", ta, 0, None, unit="m^2"))
    b = np.broadcast_arrays(*[np.asarray(v, dtype=float) for v in q.values()])
    q = dict(zip(q, b))
    for name in FLAGS:
        q[name] = q[name] == 1
    L, S1, S, fill = q["length"], q["bottle_area"], q["nozzle_area"], q["fill"]
    x0 = L * (1 - fill)
    tube = q["launch_tube_length"] > 0

    def bad(mask, message):
        if np.any(mask):
            i = np.flatnonzero(mask)[0]
            raise ValueError(message.format(**{k: float(v.flat[i]) for k, v in q.items()},
                                            x0=float(x0.flat[i])))

    bad(tube & (q["launch_tube_length"] >= L),
        "launch_tube_length must be < length ({length:g} m), got {launch_tube_length:g}")
    bad(tube & (q["launch_tube_area"] >= S1),
        "launch_tube_area must be < bottle_area ({bottle_area:g} m^2), got "
        "{launch_tube_area:g}")
    bad(tube & (q["launch_tube_area"] * q["launch_tube_length"] >= S1 * x0),
        "launch_tube_length·launch_tube_area must be below the air volume "
        "bottle_area·length·(1 - fill) = {x0:g}·bottle_area, got launch_tube_length="
        "{launch_tube_length:g}, launch_tube_area={launch_tube_area:g}")
    bad((q["launch_angle"] < 90) & (np.maximum(q["rail_length"], q["launch_tube_length"]) <= 0),
        "launch_angle below 90 needs rail_length > 0 (or a launch tube): a rocket turned by "
        "gravity from rest has no defined heading; got launch_angle={launch_angle:g}, "
        "rail_length=0")
    bad(q["air_pulse"] & (q["p_atm"] <= 0),
        "air_pulse needs p_atm > 0: into vacuum the air never stops venting")
    bad(q["inertial_head"] & (S >= S1 / 2),
        "inertial_head needs nozzle_area < bottle_area/2, got nozzle_area={nozzle_area:g}, "
        "bottle_area={bottle_area:g}")
    q["x0"] = x0
    return q


# --- the rocket's state at the start of the water phase ---------------------------------------

def prepare(q: dict) -> dict:
    """Derived per-rocket quantities: the tube, the water phase's start and end, the pulse."""
    wj, ap, gj, dr, rj = _gen()
    q = dict(q)
    P0, PA, gam, L, S1, S = (q[k] for k in ("p0", "p_atm", "gamma", "length", "bottle_area",
                                            "nozzle_area"))
    x0, At, Lt = q["x0"], q["launch_tube_area"], q["launch_tube_length"]
    tube = Lt > 0
    Lt_safe = np.where(tube, Lt, 0.0)      # no tube: the formulas give p0 and T0
    q["tube"] = tube
    q["P_w0"] = np.where(tube, rj.tube_exit_pressure(At, Lt_safe, P0, S1, gam, x0), P0)
    q["T_w0"] = np.where(tube, rj.tube_exit_temperature(At, Lt_safe, S1, q["T0"], gam, x0),
                         q["T0"])
    air_volume = np.where(tube, S1 * x0 - At * Lt, S1 * x0)
    q["m_air"] = np.where(q["air_mass"], rj.air_mass(P0, q["R"], q["T0"], air_volume,
                                                     q["molar_mass"]), 0.0)
    q["k"] = 0.5 * q["air_density"] * q["drag_coefficient"] * q["frontal_area"]
    q["theta0"] = np.deg2rad(q["launch_angle"])
    q["vertical"] = q["launch_angle"] == 90
    q["sin0"] = np.where(q["vertical"], 1.0, np.sin(q["theta0"]))
    q["rail"] = np.where(q["vertical"], np.inf,
                         np.maximum(q["rail_length"], q["launch_tube_length"]))
    vacuum = PA == 0
    with np.errstate(divide="ignore"):
        x_e = np.where(vacuum, np.inf, wj.jet_stop_position(q["P_w0"], np.where(vacuum, 1, PA),
                                                            gam, x0))
    q["x_e"] = x_e
    q["x_end"] = np.minimum(x_e, L)
    q["jet_stops"] = x_e < L
    bad = q["inertial_head"] & q["jet_stops"]
    if bad.any():
        raise ValueError("inertial_head needs the water to run out before the air is back at "
                         "p_atm (x_e > length); here the jet stops with water on board")
    q["use_w"] = np.isfinite(x_e) & (x_e < L + 2 * (L - x0))
    q["pulse"] = q["air_pulse"] & ~q["jet_stops"]
    q["dry_total"] = q["dry_mass"] + q["m_air"]          # the mass without the water
    # the air pulse: the bottle's air when the water is gone, its choke and end densities
    V_b = S1 * L
    q["V_b"] = V_b
    q["P_1"] = ap.pulse_start_pressure(L, q["P_w0"], gam, x0)
    q["T_1"] = ap.pulse_start_temperature(L, q["T_w0"], gam, x0)
    q["rho_1"] = ap.pulse_start_density(L, q["P_w0"], q["R"], q["T_w0"], q["molar_mass"], x0)
    PA_safe = np.where(vacuum, 1.0, PA)
    P_ch = gj.choking_pressure(PA_safe, gam)
    q["rho_c"] = q["rho_1"] * np.minimum(P_ch / q["P_1"], 1.0)**(1 / gam)
    q["rho_b"] = q["rho_1"] * np.minimum(PA_safe / q["P_1"], 1.0)**(1 / gam)
    return q


def _rows(q, idx):
    return {k: (v[idx] if isinstance(v, np.ndarray) and v.ndim == 1 else v)
            for k, v in q.items()}


# --- the powered phases: what each knows of its natural variable --------------------------

class WaterPhase:
    """Phase 2: the water leaves; natural variable x (or w with x = x_e - w²)."""

    name = "water"

    def __init__(self, q):
        self.q = q

    def geometry(self, r, a, b, sig):
        """x, dx/dσ and d = x_e - x at σ for rows with the phase from x = a to b."""
        use_w = r["use_w"][:, None, None]
        x_e = np.where(r["use_w"], r["x_e"], 0.0)[:, None, None]
        a3, b3 = a[:, None, None], b[:, None, None]
        u = (sig + 1) / 2
        wa = np.sqrt(np.where(use_w, x_e - a3, 0.0))
        wb = np.sqrt(np.where(use_w, np.maximum(x_e - b3, 0.0), 0.0))
        w = wa + (wb - wa) * u
        x = np.where(use_w, x_e - w**2, a3 + (b3 - a3) * u)
        jac = np.where(use_w, w * (wa - wb), (b3 - a3) / 2)
        finite = np.isfinite(r["x_e"])[:, None, None]
        d = np.where(use_w, w**2, np.where(finite, np.maximum(np.where(finite, r["x_e"][:, None,
                                                                        None], 0) - x, 0), 1))
        return x, np.broadcast_to(jac, x.shape), d

    def sigma(self, r, a, b, xs):
        """σ of air-column lengths xs (rows, samples) -> (rows, samples, 1): the inverse
        of :meth:`geometry`."""
        use_w = r["use_w"][:, None]
        x_e = np.where(r["use_w"], r["x_e"], 0.0)[:, None]
        wa = np.sqrt(np.where(use_w, x_e - a[:, None], 0.0))
        wb = np.sqrt(np.where(use_w, np.maximum(x_e - b[:, None], 0.0), 0.0))
        w = np.sqrt(np.where(use_w, np.maximum(x_e - xs, 0.0), 0.0))
        with np.errstate(divide="ignore", invalid="ignore"):
            u = np.where(use_w, (w - wa) / (wb - wa), (xs - a[:, None]) / (b - a)[:, None])
        return (2 * np.nan_to_num(u) - 1)[..., None]

    def edges(self, r, a, b, level):
        """Panels graded towards x = 0 (left) and the pole of 1/M beyond the end of the
        water (right), measured in the phase's own variable (x, or w) as in
        ``rocketbook.models.water``."""
        xp = r["length"] + r["dry_total"] / (r["rho"] * r["bottle_area"])
        left, right = singular_distances(a, b, r["x_e"], xp, r["use_w"])
        return refine(graded_edges(left, right, pieces=2), level)

    def rates(self, r, a, b, sig, V=None, pad=None, sign=1.0):
        """dt/dσ, the thrust and the mass at σ; with the inertial head they depend on the
        speed V (through the drag, sign·kV²), on the pad (``pad`` rows) on g sin θ0."""
        wj, ap, gj, dr, rj = _gen()
        x, jac, d = self.geometry(r, a, b, sig)
        e = {k: r[k][:, None, None] for k in ("p_atm", "nozzle_area", "bottle_area", "gamma",
                                              "rho", "P_w0", "x0", "length", "dry_total",
                                              "velocity_coefficient", "k", "sin0", "g")}
        finite = np.isfinite(r["x_e"])[:, None, None]
        m = e["dry_total"] + e["rho"] * e["bottle_area"] * (e["length"] - x)
        P = np.maximum(wj.air_pressure(e["P_w0"], e["x0"], x, e["gamma"]), e["p_atm"])
        # the paper's surface speed, rounding-free near the stop (into vacuum the plain
        # one: the jet never stops), times C_v
        with np.errstate(invalid="ignore", divide="ignore"):
            near = None if not finite.any() else wj.surface_speed_near_stop(
                e["p_atm"], e["nozzle_area"], e["bottle_area"], e["gamma"], e["rho"], x, d)
            plain = None if finite.all() else wj.surface_speed(
                e["P_w0"], e["p_atm"], e["nozzle_area"], e["bottle_area"], e["gamma"],
                e["rho"], x, e["x0"])
        speed = near if plain is None else plain if near is None else np.where(finite, near,
                                                                                 plain)
        xdot = e["velocity_coefficient"] * speed
        u2 = (xdot * e["bottle_area"] / e["nozzle_area"])**2
        head = r["inertial_head"][:, None, None]
        if head.any():
            Cv = e["velocity_coefficient"]
            D = 0.0 if V is None else sign * e["k"] * V * V
            fly = rj.jet_speed_squared_in_flight(Cv, D, e["length"], m, P, e["p_atm"],
                                                 e["nozzle_area"], e["rho"], x)
            rest = rj.jet_speed_squared_at_rest(Cv, e["length"], P, e["p_atm"],
                                                e["g"] * e["sin0"], e["rho"], x)
            on_pad = (np.zeros(x.shape, bool) if pad is None else pad[:, None, None])
            u2h = np.maximum(np.where(on_pad, rest, fly), 0.0)
            u2 = np.where(head, u2h, u2)
            xdot = np.where(head, np.sqrt(u2h) * e["nozzle_area"] / e["bottle_area"], xdot)
        thrust = e["rho"] * e["nozzle_area"] * u2
        with np.errstate(divide="ignore", invalid="ignore"):
            t_sig = np.where(jac != 0, jac / xdot, 0.0)
        return t_sig, thrust, m, dict(x=x, P=P, u=np.sqrt(u2))

    def depends_on_speed(self, r):
        return bool(r["inertial_head"].any())

    def gas(self, r, x):
        """Bottle pressure and temperature at x (rows, ...)."""
        wj = _gen()[0]
        e = {k: r[k].reshape((-1,) + (1,) * (x.ndim - 1)) for k in ("P_w0", "T_w0", "x0",
                                                                     "gamma", "p_atm")}
        return (np.maximum(wj.air_pressure(e["P_w0"], e["x0"], x, e["gamma"]), e["p_atm"]),
                wj.air_temperature(e["T_w0"], e["x0"], x, e["gamma"]))


class AirPhase:
    """Phase 3: the air pulse; natural variable ln ρ (choked) or w with ρ = ρ_b + w²."""

    def __init__(self, q, choked):
        self.q, self.choked = q, choked
        self.name = "air (choked)" if choked else "air (subsonic)"

    def geometry(self, r, a, b, sig):
        u = (sig + 1) / 2
        a3, b3 = a[:, None, None], b[:, None, None]
        if self.choked:
            la, lb = np.log(a3), np.log(b3)
            rho = np.exp(la + (lb - la) * u)
            return rho, rho * (lb - la) / 2, None
        rb = r["rho_b"][:, None, None]
        wa, wb = np.sqrt(np.maximum(a3 - rb, 0)), np.sqrt(np.maximum(b3 - rb, 0))
        w = wa + (wb - wa) * u
        return rb + w**2, w * (wb - wa), w**2

    def sigma(self, r, a, b, rhos):
        """σ of densities rhos (rows, samples) -> (rows, samples, 1): the inverse of
        :meth:`geometry`."""
        a2, b2 = a[:, None], b[:, None]
        with np.errstate(divide="ignore", invalid="ignore"):
            if self.choked:
                u = np.log(rhos / a2) / np.log(b2 / a2)
            else:
                rb = r["rho_b"][:, None]
                wa, wb = np.sqrt(np.maximum(a2 - rb, 0)), np.sqrt(np.maximum(b2 - rb, 0))
                u = (np.sqrt(np.maximum(rhos - rb, 0)) - wa) / (wb - wa)
        return (2 * np.nan_to_num(u) - 1)[..., None]

    def edges(self, r, a, b, level):
        rows = len(a)
        inf = np.full(rows, np.inf)
        if self.choked:
            with np.errstate(divide="ignore", invalid="ignore"):
                span = np.nan_to_num(np.log(a / b), nan=0.0)
            pieces = max(1, int(np.ceil(span.max(initial=0) / MAX_LOG_SPAN)))
        else:
            pieces = 2
        return refine(graded_edges(inf, inf, pieces=pieces), level)

    def rates(self, r, a, b, sig, V=None, pad=None, sign=1.0):
        wj, ap, gj, dr, rj = _gen()
        rho, jac, d = self.geometry(r, a, b, sig)
        e = {k: r[k][:, None, None] for k in ("p_atm", "nozzle_area", "gamma", "P_1", "rho_1",
                                              "V_b", "dry_mass", "rho_b")}
        P = e["P_1"] * (rho / e["rho_1"])**e["gamma"]
        if self.choked:
            rate = gj.density_rate_choked(P, e["nozzle_area"], e["V_b"], e["gamma"], rho)
            thrust = ap.thrust_choked(P, e["p_atm"], e["nozzle_area"], e["gamma"])
            u = gj.exit_velocity_choked(P, e["gamma"], rho)
        else:
            # the excess pressure from d = ρ - ρ_b without rounding (isentrope through ρ_b)
            excess = e["p_atm"] * np.expm1(e["gamma"] * np.log1p(d / e["rho_b"]))
            rate = gj.density_rate_subsonic_excess(e["p_atm"], e["nozzle_area"], e["V_b"],
                                                   e["gamma"], rho, excess)
            thrust = ap.thrust_subsonic(P, e["p_atm"], e["nozzle_area"], e["gamma"])
            u = gj.exit_velocity_subsonic_excess(e["p_atm"], e["gamma"], rho, excess)
        m = e["dry_mass"] + np.where(r["air_mass"][:, None, None], rho * e["V_b"], 0.0)
        with np.errstate(divide="ignore", invalid="ignore"):
            t_sig = np.where(jac != 0, jac / rate, 0.0)
        return t_sig, thrust, m, dict(rho=rho, P=P, u=u)

    def depends_on_speed(self, r):
        return False

    def gas(self, r, rho):
        e = {k: r[k].reshape((-1,) + (1,) * (rho.ndim - 1)) for k in ("P_1", "rho_1", "T_1",
                                                                       "gamma")}
        ratio = rho / e["rho_1"]
        return e["P_1"] * ratio**e["gamma"], e["T_1"] * ratio**(e["gamma"] - 1)


class TubePhase:
    """Phase 1: up the launch tube; natural variable s = L_t u², u = (σ + 1)/2; the speed
    enters as Q = V² (regular at the start, where V ∝ √s)."""

    name = "tube"

    def edges(self, r, a, b, level):
        inf = np.full(len(a), np.inf)
        return refine(graded_edges(inf, inf, pieces=2), level)

    def geometry(self, r, sig):
        Lt = r["launch_tube_length"][:, None, None]
        u = (sig + 1) / 2
        return Lt * u**2, Lt * u

    def force(self, r, s):
        rj = _gen()[4]
        e = {k: r[k][:, None, None] for k in ("launch_tube_area", "launch_tube_length", "p0",
                                              "bottle_area", "gamma", "x0", "p_atm")}
        Lt = np.where(e["launch_tube_length"] > 0, e["launch_tube_length"], 1.0)
        P = rj.tube_pressure(e["launch_tube_area"], Lt, e["p0"], e["bottle_area"],
                             e["gamma"], s, e["x0"])
        return rj.tube_force(e["launch_tube_area"], P, e["p_atm"]), P


# --- the solver ------------------------------------------------------------------------------

def _masses_full(r):
    return r["dry_total"] + r["rho"] * r["bottle_area"] * (r["length"] - r["x0"])


def _tube(r, level, grid, describe):
    """Phase 1 for the rows r (all with a tube): end state and node data."""
    ph = TubePhase()
    rows = len(r["p0"])
    edges = ph.edges(r, np.zeros(rows), np.ones(rows), level)
    sig, half = nodes(edges, grid)
    s, ds = ph.geometry(r, sig)
    F, P = ph.force(r, s)
    m = _masses_full(r)[:, None, None]
    g, k, sin0 = (r[n][:, None, None] for n in ("g", "k", "sin0"))

    def dQ(Y, p):
        sl = slice(None) if p is None else slice(p, p + 1)
        Fp, dsp = F[:, sl], ds[:, sl]
        return (2 * (Fp / m - g * sin0) - 2 * k * Y[..., 0] / m)[..., None] * dsp[..., None]

    floor = np.maximum(2 * (F / m).max(axis=(1, 2)) * r["launch_tube_length"], 1e-300)
    Y, _, end = picard(dQ, np.zeros((rows, 1)), half, grid, floor[:, None], describe,
                       tol=_FIXED_POINT[0])
    Q = Y[..., 0]
    if np.any(Q < 0) or np.any(end[:, 0] <= 0):
        raise ValueError("the rocket stalls on its launch tube: the air's push "
                         "(p0 - p_atm)·launch_tube_area does not keep it moving")
    V = np.sqrt(Q)
    with np.errstate(divide="ignore", invalid="ignore"):
        t_s = np.where(V > 0, ds / V, 0.0)
    rates = np.stack([t_s, F * ds, k * Q * ds], axis=-1)   # dt, thrust work, drag work
    P3, _, pend = accumulate(rates, np.zeros((rows, 3)), half, grid)
    y = np.zeros((rows, K_STATE))
    y[:, T_], y[:, V_], y[:, TH] = pend[:, 0], np.sqrt(end[:, 0]), r["theta0"]
    Lt = r["launch_tube_length"]
    y[:, X_] = np.where(r["vertical"], 0.0, Lt * np.cos(r["theta0"]))
    y[:, H_], y[:, S_] = Lt * r["sin0"], Lt
    y[:, WT], y[:, WD] = pend[:, 1], pend[:, 2]
    node_state = np.zeros(Y.shape[:3] + (K_STATE,))
    node_state[..., T_], node_state[..., V_] = P3[..., 0], V
    node_state[..., TH] = r["theta0"][:, None, None]
    node_state[..., X_] = np.where(r["vertical"][:, None, None], 0.0,
                                   s * np.cos(r["theta0"])[:, None, None])
    node_state[..., H_] = s * sin0
    node_state[..., S_] = s
    node_state[..., WT], node_state[..., WD] = P3[..., 1], P3[..., 2]
    seg = dict(phase="tube", edges=edges, Y=node_state, start=np.zeros((rows, K_STATE)),
               end=y.copy(), grid=grid, pad=np.zeros(rows, bool), sub=np.arange(rows))
    seg["start"][:, TH] = r["theta0"]
    return y, seg


def _motion(phase, r, a, b, y0, pad, free, level, grid, describe, sign=None):
    """One sub-phase from q = a to b (rows,) starting from y0 (rows, 8); ``pad`` rows stay
    at rest, ``free`` rows turn with their velocity.  ``sign`` (rows,) is the direction of
    the drag, held over the sub-phase: the drag is sign·kV², which is kV|V| as long as V
    keeps that sign and is analytic through V = 0, where kV|V| has a kink that would spoil
    the polynomial on its panel (the caller splits the sub-phase there).  Returns the end
    state and the segment."""
    rows = len(a)
    edges = phase.edges(r, a, b, level)
    sig, half = nodes(edges, grid)
    g, k, vertical = r["g"][:, None, None], r["k"][:, None, None], r["vertical"][:, None, None]
    pad3, free3 = pad[:, None, None], (free & ~r["vertical"])[:, None, None]
    t_sig, thrust, m, extra = phase.rates(r, a, b, sig, pad=pad)
    # panels short against the drag's time scale M/(kV) (a light bottle with a large
    # frontal area), so that the fixed point settles on each
    tau = quadrature(np.nan_to_num(t_sig), half, grid)
    with np.errstate(invalid="ignore", divide="ignore"):
        v_est = np.abs(y0[:, V_]) + np.nanmax(thrust / m, axis=(1, 2)) * tau
        stiff = np.nan_to_num(r["k"] * v_est / np.nanmin(m, axis=(1, 2)) * tau)
    per_panel = 2 * float(np.max(stiff, initial=0.0)) / edges.shape[1]
    extra_level = int(np.ceil(np.log2(max(per_panel, 1.0))))
    if extra_level:
        edges = refine(edges, min(extra_level, 9))
        sig, half = nodes(edges, grid)
        t_sig, thrust, m, extra = phase.rates(r, a, b, sig, pad=pad)
    dependent = phase.depends_on_speed(r)
    sgn = (np.ones(rows) if sign is None else sign)[:, None, None]

    # no row turns (vertical, on the rail or on the pad): the heading is each row's start
    # heading throughout, and only V is unknown
    upright = not bool((free3 & ~pad3).any())
    th_held = y0[:, TH][:, None, None]
    sin_held = np.where(vertical, 1.0, np.sin(th_held))
    cos_held = np.where(vertical, 0.0, np.cos(th_held))

    any_vertical, any_pad = bool(r["vertical"].any()), bool(pad.any())
    turning = free3 & ~pad3

    def kinematics(V, th):
        if upright:
            return sin_held, cos_held
        if not any_vertical:
            return np.sin(th), np.cos(th)
        sin = np.where(vertical, 1.0, np.sin(th))
        cos = np.where(vertical, 0.0, np.cos(th))
        return sin, cos

    def derivative(Y, p):
        V = Y[..., 0]
        th = None if upright else Y[..., 1]
        sl = slice(None) if p is None else slice(p, p + 1)
        if dependent:
            ts, T, _, _ = phase.rates(r, a, b, sig[:, sl], V=V, pad=pad, sign=sgn)
        else:
            ts, T = t_sig[:, sl], thrust[:, sl]
        mp = m[:, sl]
        sin, cos = kinematics(V, th)
        D = sgn * k * V * V
        dV = ((T - D) / mp - g * sin) * ts
        if any_pad:
            dV = np.where(pad3, 0.0, dV)
        if upright:
            return dV[..., None]
        with np.errstate(divide="ignore", invalid="ignore"):
            dth = np.where(turning, -g * cos / V * ts, 0.0)
        return np.stack([dV, dth], axis=-1)

    floor = np.stack([np.maximum(np.abs(y0[:, V_]), (r["g"] * 1e-3)), np.ones(rows)], axis=1)
    cols = [V_] if upright else [V_, TH]
    Y, _, end = picard(derivative, y0[:, cols], half, grid, floor[:, :len(cols)], describe,
                       tol=_FIXED_POINT[0])
    V = Y[..., 0]
    th = np.broadcast_to(th_held, V.shape) if upright else Y[..., 1]
    end = end if not upright else np.stack([end[:, 0], y0[:, TH]], axis=1)
    if dependent:
        t_sig, thrust, _, extra = phase.rates(r, a, b, sig, V=V, pad=pad, sign=sgn)
    sin, cos = kinematics(V, th)
    sin, cos = np.broadcast_to(sin, V.shape), np.broadcast_to(cos, V.shape)
    # S is the distance along the heading (signed: a rocket may slide back down its rail)
    passive = np.stack([t_sig, V * cos * t_sig, V * sin * t_sig, V * t_sig,
                        thrust * V * t_sig, sgn * k * V**3 * t_sig], axis=-1)
    cols = [T_, X_, H_, S_, WT, WD]
    Pn, _, pend = accumulate(passive, y0[:, cols], half, grid)
    y = y0.copy()
    y[:, V_], y[:, TH] = end[:, 0], end[:, 1]
    y[:, cols] = pend
    state = np.zeros(Y.shape[:3] + (K_STATE,))
    state[..., V_], state[..., TH] = V, th
    state[..., cols] = Pn
    seg = dict(phase=phase.name, edges=edges, Y=state, start=y0.copy(), end=y.copy(), grid=grid,
               a=a, b=b, pad=pad, free=free, thrust=thrust, mass=m, extra=extra,
               sign=sgn[:, 0, 0])
    return y, seg


def _motion_rows(mask, phase, r, a, b, y, pad, free, level, grid, describe, sign=None):
    """:func:`_motion` for the rows ``mask`` only (the others keep their state ``y``);
    no segment (None) when there are none."""
    idx = np.flatnonzero(mask)
    if len(idx) == 0:
        return y, None
    if len(idx) == len(mask):
        y2, seg = _motion(phase, r, a, b, y, pad, free, level, grid, describe, sign)
        seg["sub"] = idx
        return y2, seg
    sub = None if describe is None else (lambda i: describe(idx[i]))
    y_sub, seg = _motion(phase, _rows(r, idx), a[idx], b[idx], y[idx], pad[idx], free[idx],
                         level, subgrid(grid, idx), sub, None if sign is None else sign[idx])
    out = y.copy()
    out[idx] = y_sub
    seg["sub"] = idx
    return out, seg


def _root_rows(mask, seg, values, start, end, target, rising):
    """:func:`rocketbook.numerics.collocation.first_root` for the rows ``mask`` of a segment (NaN
    elsewhere)."""
    out = np.full(len(mask), np.nan)
    idx = np.flatnonzero(mask)
    if len(idx):
        tgt = np.broadcast_to(np.asarray(target, dtype=float), mask.shape)[idx]
        out[idx] = first_root(values[idx], start[idx], end[idx], seg["edges"][idx],
                              subgrid(seg["grid"], idx), tgt, rising)
    return out


def _interval_state(seg, sigma):
    """The state (rows, 8) at σ (rows,) of a segment (NaN σ: its start)."""
    s = np.where(np.isfinite(sigma), sigma, -1.0)
    out = interpolate(seg["Y"], seg["edges"], s, seg["grid"])
    return np.where(np.isfinite(sigma)[:, None], out, seg["start"])


def _powered(phase, r, a, b, y0, lifted, level, grid, describe):
    """A powered phase from q = a to b: a wait on the pad if the rocket has not lifted off
    and its net force is not upward, then the flight, held on the rail until the path length
    reaches the rail's, then free.  Returns the end state, which rows are off the pad, the
    segments, the time of lift-off and the state on leaving the rail in this phase (NaN:
    not in this phase)."""
    rows = len(a)
    segs = []
    # lift-off: the first q where the net force at rest is positive
    q_lift = a.copy()
    # (an empty phase lifts nobody: its formulas need not hold at its one point, e.g. the
    # choked thrust of a pulse that starts below the choking pressure)
    waiting = ~lifted & (a != b)
    if waiting.any():
        # most rockets lift off at once: only those whose net force at rest is not
        # positive at the start of the phase need the search
        _, T0_, m0_, _ = phase.rates(r, a, b, np.full((rows, 1, 1), -1.0),
                                     pad=np.ones(rows, bool))
        at_once = waiting & ((T0_ - m0_ * r["g"][:, None, None] * r["sin0"][:, None, None])
                             [:, 0, 0] > 0)
        lifted = lifted | at_once
        newly_at_once = at_once
        waiting = waiting & ~at_once
    else:
        newly_at_once = np.zeros(rows, bool)
    if waiting.any():
        w = np.flatnonzero(waiting)
        rw = _rows(r, w)

        def net(qs):
            # the net force at rest at the natural-variable values qs (rows, samples)
            sig = phase.sigma(rw, a[w], b[w], qs)
            _, T, m, _ = phase.rates(rw, a[w], b[w], sig, pad=np.ones(len(w), bool))
            return (T - m * rw["g"][:, None, None] * rw["sin0"][:, None, None])[:, :, 0]

        ql, found = first_crossing(net, a[w], b[w])
        q_lift[w] = ql
        lifted = lifted.copy()
        lifted[w] = found
    newly = (waiting & lifted) | newly_at_once
    pad_rows = q_lift != a                # (the air's density falls: q may decrease)
    y = y0
    if pad_rows.any():
        y, seg = _motion_rows(pad_rows, phase, r, a, q_lift, y, np.ones(rows, bool),
                              np.zeros(rows, bool), level, grid, describe)
        segs += [seg] if seg is not None else []
    lift_t = np.where(newly, y[:, T_], np.nan)
    free = y[:, S_] >= r["rail"]
    stay = ~lifted                                   # never leaves the pad in this phase
    y, seg = _motion(phase, r, q_lift, b, y, stay, free, level, grid, describe,
                     sign=np.where(y[:, V_] < 0, -1.0, 1.0))
    seg["sub"] = np.arange(rows)
    segs.append(seg)
    main = seg
    exit_state = np.full((rows, K_STATE), np.nan)
    exits = ~free & ~stay & ~r["vertical"] & (y[:, S_] > r["rail"])
    if exits.any():
        sig = _root_rows(exits, seg, seg["Y"][..., S_], seg["start"][:, S_],
                         seg["end"][:, S_], r["rail"], rising=True)
        exits &= np.isfinite(sig)
        sig = np.where(exits, sig, 1.0)
        seg["valid_to"] = sig
        y_r = _interval_state(seg, sig)
        q_r = np.where(exits, _from_sigma(phase, r, q_lift, b, sig), b)
        exit_state = np.where(exits[:, None], y_r, np.nan)
        y_start = np.where(exits[:, None], y_r, y)
        y, seg2 = _motion_rows(exits, phase, r, q_r, b, y_start, stay, exits | free, level,
                               grid, describe)
        segs += [seg2] if seg2 is not None else []
    # a rocket on a held heading (vertical, or still on its rail) whose speed changes sign
    # while the thrust lasts (up to down: the apex within the burn; down to up: a sinking
    # rocket caught again by its thrust): the drag turns round with it, so the sub-phase is
    # split at each V = 0 (beyond one, sign·kV² continues analytically, and may blow up)
    held = r["vertical"] | (~free & ~exits)
    cur, ix = main, np.arange(rows)
    for _ in range(MAX_TURNS):
        sg, Vn = cur["sign"], cur["Y"][..., V_]
        end_v = cur["end"][:, V_]
        crosses = (held[ix] & ~stay[ix] & (r["k"][ix] > 0)
                   & ((Vn * sg[:, None, None] < 0).any(axis=(1, 2))
                      | (sg * end_v < 0) | ~np.isfinite(end_v)))
        sig = np.fmin(
            _root_rows(crosses & (sg > 0), cur, Vn, cur["start"][:, V_], end_v, 0.0,
                       rising=False),
            _root_rows(crosses & (sg < 0), cur, Vn, cur["start"][:, V_], end_v, 0.0,
                       rising=True))
        crosses &= np.isfinite(sig)
        if not crosses.any():
            break
        sig = np.where(crosses, sig, 1.0)
        cur["valid_to"] = np.where(crosses, sig, cur.get("valid_to", 1.0))
        y_t = _interval_state(cur, sig)
        y_t[:, V_] = np.where(crosses, 0.0, y_t[:, V_])
        turn = ix[crosses]
        q_t, y_start, sign = b.copy(), y.copy(), np.ones(rows)
        q_t[turn] = _from_sigma(phase, _rows(r, ix), cur["a"], b[ix], sig)[crosses]
        y_start[turn] = y_t[crosses]
        sign[turn] = -sg[crosses]
        mask = np.zeros(rows, bool)
        mask[turn] = True
        y, cur = _motion_rows(mask, phase, r, q_t, b, y_start, stay, free, level, grid,
                              describe, sign=sign)
        segs.append(cur)
        ix = cur["sub"]
    return y, lifted, segs, lift_t, exit_state


def _from_sigma(phase, r, a, b, sigma):
    q, _, _ = phase.geometry(r, a, b, sigma[:, None, None])
    return q[:, 0, 0]


# --- the coast ---------------------------------------------------------------------------------

def _coast_mass(r):
    """The mass that coasts: the bottle, what air (and, if the jet stopped, water) is left."""
    pulse_air = np.where(r["air_mass"], r["rho_b"] * r["V_b"], 0.0)
    water_left = r["rho"] * r["bottle_area"] * (r["length"] - r["x_end"])
    return np.where(r["pulse"], r["dry_mass"] + pulse_air, r["dry_total"] + water_left)


def _terminal_speed(r, m):
    """The coasting rockets' terminal speed (chapter 9) and where the drag matters: rows
    without drag, or with a drag too weak to square, get 1e100, for which every closed form
    of the coast is the drag-free one to rounding."""
    dr = _gen()[3]
    drag = r["k"] > 0
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        vt = dr.terminal_speed(r["frontal_area"], np.where(drag, r["drag_coefficient"], 1.0),
                               m, r["g"], np.where(drag, r["air_density"], 1.0))
    drag &= vt < 1e100
    return drag, np.where(drag, vt, 1e100)


def _vertical_coast(r, yb, m):
    """Closed forms of chapter 9: apex and landing of a vertical coast from an upward speed."""
    dr = _gen()[3]
    g = r["g"]
    Vb, hb = yb[:, V_], yb[:, H_]
    drag, vts = _terminal_speed(r, m)
    t_up = np.where(drag, dr.time_to_apex(Vb, g, vts), Vb / g)
    rise = np.where(drag, dr.rise_height(Vb, g, vts), Vb**2 / (2 * g))
    H = hb + rise
    Hs = np.maximum(H, 0.0)
    t_down = np.where(drag, dr.fall_time(Hs, g, vts), np.sqrt(2 * Hs / g))
    w = np.where(drag, dr.impact_speed(Hs, g, vts), np.sqrt(2 * g * Hs))
    # the work of the drag on the way up and down, from the energy balance of chapter 9
    work = 0.5 * m * Vb**2 + m * g * hb - 0.5 * m * w**2
    return t_up, H, t_down, w, work


def _vertical_fall(r, yb, m):
    """Closed forms of chapter 9 for vertical coasts that start falling (the apex came in
    the thrust): the fall from rest joined at the time t_0 at which it reaches the burnout's
    downward speed w_b.  Returns the time to the ground, the impact speed, the drag's work
    and which rows these hold for (a fall from below the launch height, or at or above the
    terminal speed, is left to the coast in time)."""
    dr = _gen()[3]
    g = r["g"]
    wb, hb = -yb[:, V_], yb[:, H_]
    drag, vts = _terminal_speed(r, m)
    with np.errstate(invalid="ignore", divide="ignore"):
        t0 = np.where(drag, dr.fall_start_time(g, vts, wb), wb / g)
        H0 = np.where(drag, dr.fallen_distance(g, t0, vts), wb**2 / (2 * g))
        Hs = hb + H0
        t_down = np.where(drag, dr.fall_time(Hs, g, vts), np.sqrt(2 * Hs / g)) - t0
        w = np.where(drag, dr.impact_speed(Hs, g, vts), np.sqrt(2 * g * Hs))
    # the drag's work from the energy balance of chapter 9, as in _vertical_coast
    work = 0.5 * m * wb**2 + m * g * hb - 0.5 * m * w**2
    ok = (hb > 0) & (wb >= 0) & (~drag | (wb < vts)) & np.isfinite(t_down) & np.isfinite(w)
    return t_down, w, work, ok


def _coast(r, yb, m, level, grid, describe):
    """A coast by collocation in time, velocity components (vx, vz) as the unknowns
    (regular through a near-vertical apex, where the heading turns fast); spans of the
    drag-free flight time until every rocket is back below its launch height."""
    rows = len(m)
    g, k = r["g"], r["k"]
    y = yb.copy()
    sin = np.where(r["vertical"], 1.0, np.sin(yb[:, TH]))
    cos = np.where(r["vertical"], 0.0, np.cos(yb[:, TH]))
    vx, vz = yb[:, V_] * cos, yb[:, V_] * sin
    cart0 = np.stack([yb[:, T_], vx, vz, yb[:, X_], yb[:, H_], yb[:, WD]], axis=1)
    span = 1.25 * (np.maximum(vz, 0) + np.sqrt(vz**2 + 2 * g * np.maximum(yb[:, H_], 0))) / g
    span = np.maximum(span, np.sqrt(2 * np.maximum(np.abs(yb[:, H_]), 1e-3) / g))
    segs, start = [], cart0
    landed = np.zeros(rows, bool)
    # panels short against the drag's own time scale m/(k V), so that the fixed point
    # settles on each (a light bottle with a large frontal area slows within metres)
    # (2kV/M is the drag's rate of change with speed; V is at most the burnout speed going
    # up and below the terminal speed coming down)
    speed0 = np.maximum(np.hypot(vx, vz), _terminal_speed(r, m)[1])
    speed0 = np.minimum(speed0, np.hypot(vx, vz) + g * span)
    stiff = float(np.max(2 * k * speed0 / m * span, initial=0.0))
    pieces = int(min(max(COAST_PANELS, np.ceil(stiff)), 4096))
    for _ in range(40):
        edges = refine(graded_edges(np.full(rows, np.inf), np.full(rows, np.inf),
                                    pieces=pieces), level)
        sig, half = nodes(edges, grid)
        dt = (span / 2)[:, None, None]
        g3, k3, m3 = g[:, None, None], k[:, None, None], m[:, None, None]

        def derivative(Y, p):
            ux, uz = Y[..., 0], Y[..., 1]
            sp = np.hypot(ux, uz)
            return np.stack([-k3 / m3 * sp * ux * dt, (-g3 - k3 / m3 * sp * uz) * dt], -1)

        floor = np.maximum(np.abs(start[:, 1:3]), (g * span)[:, None])
        Y, _, end = picard(derivative, start[:, 1:3], half, grid, floor, describe,
                           tol=_FIXED_POINT[0])
        ux, uz = Y[..., 0], Y[..., 1]
        sp = np.hypot(ux, uz)
        passive = np.stack([np.ones_like(ux) * dt, ux * dt, uz * dt, k3 * sp**3 * dt], -1)
        Pn, _, pend = accumulate(passive, start[:, [0, 3, 4, 5]], half, grid)
        state = np.concatenate([Pn[..., :1], Y, Pn[..., 1:]], axis=-1)
        stop = np.concatenate([pend[:, :1], end, pend[:, 1:]], axis=1)
        segs.append(dict(edges=edges, Y=state, start=start, end=stop, grid=grid))
        landed |= ((stop[:, 4] < 0) & (stop[:, 2] < 0)) | ~np.isfinite(stop[:, 4])
        if landed.all():
            break
        start = np.where(landed[:, None], stop, stop)
    else:
        raise ConvergenceError("the coast did not come back to the ground")
    return segs


def _heading_quadrature(r, yb, u0, vt, lo, hi, level, grid):
    """Time, downrange, height and drag work gained over headings from ``hi`` down to
    ``lo`` (rows,) of slanted coasts that left burnout in state ``yb``: the hodograph
    u(θ) of chapter 9 in closed form, and

        dt = u dθ'/(g cos²θ),  dX = u dt,  dh = u tanθ dt,  dW = k (u/cosθ)³ dt

    (θ' = -θ, as the heading only falls), by Gauss-Legendre quadrature on panels graded
    towards θ = ±90°, where the integrands have their singular points; ``u0`` is the
    horizontal speed at burnout, ``vt`` the terminal speed (``_terminal_speed``)."""
    dr = _gen()[3]
    g, k = r["g"], r["k"]
    span = hi - lo
    th_b = yb[:, TH]
    # u has a branch point above the burnout heading, where 1/u² of the hodograph would
    # reach 0: F(θ*) = F(θ_b) + v_t²/(2u0²), some v_t²/(2 u0² sec³θ_b) beyond θ_b when the
    # drag is strong (F' = sec³ grows, so that is an upper bound: halved to be safe)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        branch = 0.5 * vt**2 * np.cos(th_b)**3 / (2 * u0**2) + (th_b - hi)
        near = np.minimum(np.pi / 2 - hi, branch)
        left = np.where(span > 0, (lo + np.pi / 2) / span, np.inf)
        right = np.where(span > 0, near / span, np.inf)
    edges = refine(graded_edges(left, right, pieces=2), level)     # (a NaN: no grading)
    sig, half = nodes(edges, grid)
    theta = lo[:, None, None] + (span / 2)[:, None, None] * (sig + 1)
    u = dr.horizontal_speed(g[:, None, None], theta, yb[:, TH][:, None, None],
                            u0[:, None, None], vt[:, None, None])
    c = np.cos(theta)
    dt = u / (g[:, None, None] * c**2) * (span / 2)[:, None, None]
    G = np.stack([dt, u * dt, u * np.tan(theta) * dt,
                  k[:, None, None] * (u / c)**3 * dt], axis=-1)
    w = quadrature(G, half, grid)
    return w                                  # (rows, 4): Δt, ΔX, Δh (>0 up), ΔW


GUESS_NODES = 12


def _landing_guess(r, th_b, u0, vt, top, h_top, z, z_min, z_max, iterations=6):
    """A better first guess of the landing's z = tan²θ than the parabola's (``z``): a few
    Newton steps as in ``_slanted_coast``, with the descent's height from one panel of
    ``GUESS_NODES`` Gauss-Legendre nodes over ψ = asinh(tanθ) = ln(secθ + tanθ).  In ψ the
    hodograph's F(θ) = secθ tanθ + ln(secθ + tanθ) is sinh ψ cosh ψ + ψ, an entire
    function, and dh/dψ = -(u²/g) sinh ψ cosh ψ tends to a constant as the fall turns
    vertical, so one panel does where θ needs panels graded towards -90°."""
    dr = _gen()[3]
    rule = gauss_grid(GUESS_NODES)
    x = np.append(rule.nodes, -1.0)                # and the lower end, for the slope
    w = np.append(rule.weights, 0.0)
    g = r["g"]
    psi_top = np.arcsinh(np.tan(top))
    for _ in range(iterations):
        psi = -np.arcsinh(np.sqrt(z))
        half = (psi_top - psi) / 2
        pn = psi[:, None] + half[:, None] * (x + 1)
        u = dr.horizontal_speed(g[:, None], np.arctan(np.sinh(pn)), th_b[:, None],
                                u0[:, None], vt[:, None])
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            dh = (u**2 * np.sinh(pn) * np.cosh(pn) / g[:, None]) @ w * half
            z = z + 2 * g * (h_top + dh) / u[:, -1]**2
        z = np.clip(np.nan_to_num(z, nan=z_max), z_min, z_max)
    return z


def _slanted_coast(r, yb, m, level, grid, iterations=60):
    """Apex and landing (rows, 8) of slanted coasts: the heading θ falls monotonically
    (V θ' = -g cos θ), so it is the coast's natural variable; the apex is θ = 0, the
    landing the heading where the height is back at 0, found by Newton's method on h as a
    function of z = tan²θ, in which it is nearly a straight line (see below)."""
    dr = _gen()[3]
    rows = len(m)
    g = r["g"]
    th_b = yb[:, TH]
    zero = np.zeros(rows)

    rising = th_b > 0
    # (an empty span for a coast that starts falling: above θ_b the hodograph is no path)
    u0 = yb[:, V_] * np.cos(th_b)
    _, vt = _terminal_speed(r, m)
    up = _heading_quadrature(r, yb, u0, vt, np.where(rising, zero, th_b), th_b, level, grid)
    apex = np.full((rows, K_STATE), np.nan)
    apex[:, T_] = yb[:, T_] + np.where(rising, up[:, 0], 0.0)
    apex[:, X_] = yb[:, X_] + np.where(rising, up[:, 1], 0.0)
    apex[:, H_] = yb[:, H_] + np.where(rising, up[:, 2], 0.0)
    apex[:, WD] = yb[:, WD] + np.where(rising, up[:, 3], 0.0)
    apex[:, TH] = 0.0
    apex[:, V_] = dr.horizontal_speed(g, np.where(rising, zero, th_b), th_b, u0, vt)
    apex[:, S_] = np.nan
    # the descent: from the top of the coast (the apex, or burnout if already falling)
    top = np.minimum(th_b, 0.0)
    h_top = np.where(rising, apex[:, H_], yb[:, H_])
    lands = h_top > 0
    base = np.where(rising[:, None], apex[:, [T_, X_, H_, WD]], yb[:, [T_, X_, H_, WD]])
    # In z = tan²θ the descent's height has dh/dz = -u²/(2g): a straight line without drag
    # (u constant: the parabola), and convex with it (u only falls), so Newton's method is
    # exact in one step without drag and otherwise approaches the landing from above ground
    # without overshooting.  The first guess is the parabola's landing; a bracket
    # [z_lo, z_hi] (h >= 0 at z_lo, h < 0 at z_hi) guards the steps against rounding.
    # (z stays below that of 1e-7 rad from the vertical, where the hodograph's
    # log(sec + tan) fails: a descent still above ground there is left to the coast in time.)
    z_top = np.tan(top)**2
    z_max = np.tan(np.pi / 2 - 1e-7)**2
    vz_top = np.where(rising, 0.0, yb[:, V_] * np.sin(th_b))
    u_top = np.where(rising, apex[:, V_], u0)
    with np.errstate(divide="ignore", invalid="ignore"):
        z = (vz_top**2 + 2 * g * np.maximum(h_top, 0)) / u_top**2
    z_min = z_top * (1 + 1e-12) + 1e-24
    z = np.where(lands, np.clip(np.nan_to_num(z, nan=z_max), z_min, z_max), z_top)
    z = np.where(lands, _landing_guess(r, th_b, u0, vt, top, h_top, z, z_min, z_max), z_top)
    z_lo, z_hi = z_top.copy(), np.full(rows, np.inf)
    tol = _FIXED_POINT[0] or PICARD_TOL     # (the fixed points' tolerance: see solve)
    done = ~lands
    for _ in range(iterations):
        th = -np.arctan(np.sqrt(z))
        dq = _heading_quadrature(r, yb, u0, vt, th, top, level, grid)
        h = h_top + dq[:, 2]
        z_lo = np.where(h >= 0, np.maximum(z_lo, z), z_lo)
        z_hi = np.where(h < 0, np.minimum(z_hi, z), z_hi)
        u = dr.horizontal_speed(g, th, th_b, u0, vt)
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            step = 2 * g * h / u**2
        done = done | ~np.isfinite(step) | (np.abs(step) <= tol * z) | (
            (z >= z_max) & (h > 0))
        if done.all():
            break
        new = z + step
        inside = (new > z_lo) & (new < z_hi)
        bisect = np.where(np.isfinite(z_hi), 0.5 * (z_lo + z_hi), 4 * (1 + z))
        z = np.where(done, z, np.minimum(np.where(inside, new, bisect), z_max))
    land = np.full((rows, K_STATE), np.nan)
    land[:, T_] = base[:, 0] + dq[:, 0]
    land[:, X_] = base[:, 1] + dq[:, 1]
    land[:, H_] = base[:, 2] + dq[:, 2]
    land[:, WD] = base[:, 3] + dq[:, 3]
    land[:, TH] = th
    land[:, V_] = u / np.cos(th)
    land[~lands] = np.nan
    # not found: no finite height or speed, still above ground 1e-7 rad from the vertical,
    # or no convergence within the iterations
    found = ~lands | (done & np.isfinite(step) & ~((z >= z_max) & (h > 0)))
    land[~found] = np.nan
    return apex, land, found


def _coast_events(segs, apex_needed):
    """Apex (vz falls through 0) and landing (h falls through 0 after the apex) in the
    coast segments: (rows, 6) states in the coast's layout (t, vx, vz, X, h, W_D)."""
    rows = segs[0]["start"].shape[0]
    apex = np.full((rows, 6), np.nan)
    land = np.full((rows, 6), np.nan)
    for seg in segs:
        for comp, out, cond in ((2, apex, apex_needed), (4, land, None)):
            todo = np.isnan(out[:, 0])
            if cond is not None:
                todo &= cond
            if comp == 4:
                todo &= ~apex_needed | ~np.isnan(apex[:, 0])
            if not todo.any():
                continue
            sig = first_root(seg["Y"][..., comp], seg["start"][:, comp], seg["end"][:, comp],
                             seg["edges"], seg["grid"], np.zeros(rows), rising=False)
            if comp == 4:
                # a landing must come after the apex found in this very segment
                sig = np.where(np.isfinite(sig) & (~apex_needed | (
                    _at(seg, sig)[:, 0] >= np.nan_to_num(apex[:, 0], nan=-np.inf))), sig,
                    np.nan)
            hit = todo & np.isfinite(sig)
            if hit.any():
                out[hit] = _at(seg, np.where(hit, sig, -1.0))[hit]
    return apex, land


def _at(seg, sig):
    s = np.where(np.isfinite(sig), sig, -1.0)
    return interpolate(seg["Y"], seg["edges"], s, seg["grid"])


# --- one flight of a batch, at one resolution -------------------------------------------------

def _event(y, sin=None):
    """An event's numbers from states (rows, 8): t, height, vertical velocity, speed, range."""
    return dict(t=y[:, T_], height=y[:, H_], velocity=y[:, V_] * sin, speed=np.abs(y[:, V_]),
                downrange=y[:, X_])


def _sin(vertical, y):
    """sin θ of states y (rows, 8); 1 for the ``vertical`` rows."""
    return np.where(vertical, 1.0, np.sin(y[:, TH]))


def _fly(q, level, grid, describe, keep=False):
    """Every event of every rocket of the batch q at one resolution; with ``keep`` also the
    segments (for sampling a single flight)."""
    rows = len(q["p0"])
    y = np.zeros((rows, K_STATE))
    y[:, TH] = q["theta0"]
    lifted = np.zeros(rows, bool)
    segs = []
    ev = {}
    # 1. the launch tube
    tube = q["tube"]
    ev["tube_exit"] = np.full((rows, K_STATE), np.nan)
    if tube.any():
        w = np.flatnonzero(tube)
        yt, seg = _tube(_rows(q, w), level, subgrid(grid, w), describe)
        y[w] = yt
        lifted[w] = True
        ev["tube_exit"][w] = yt
        seg["rows"] = w[seg["sub"]]
        segs.append(seg)
    lift_t = np.where(tube, 0.0, np.nan)
    # 2. the water
    water = WaterPhase(q)
    y, lifted, s, lt, rail = _powered(water, q, q["x0"], q["x_end"], y, lifted, level,
                                      grid, describe)
    for seg in s:
        seg["rows"] = seg["sub"]
    segs += s
    lift_t = np.where(np.isnan(lift_t), lt, lift_t)
    ev["water_out"] = y.copy()
    # 3. the air pulse
    pulse = q["pulse"]
    if pulse.any():
        w = np.flatnonzero(pulse)
        r = _rows(q, w)
        yp, lp = y[w], lifted[w]
        for choked, a, b in ((True, r["rho_1"], r["rho_c"]), (False, r["rho_c"], r["rho_b"])):
            yp, lp, s, lt, rt = _powered(AirPhase(q, choked), r, a, b, yp, lp, level,
                                         subgrid(grid, w), describe)
            for seg in s:
                seg["rows"] = w[seg["sub"]]
            segs += s
            lift_t[w] = np.where(np.isnan(lift_t[w]), lt, lift_t[w])
            rail[w] = np.where(np.isnan(rail[w]), rt, rail[w])
        y[w], lifted[w] = yp, lp
    ev["burnout"] = y.copy()
    # 4. the coast
    m = _coast_mass(q)
    sin_b = _sin(q["vertical"], y)
    vz_b = y[:, V_] * sin_b
    on_rail = lifted & ~q["vertical"] & (y[:, S_] < q["rail"])
    if on_rail.any():
        raise ValueError("rail_length is longer than the path of the powered flight: the "
                         "rocket would still be on its rail when the thrust ends; this model "
                         "needs a shorter rail")
    apex = np.full((rows, K_STATE), np.nan)
    land = np.full((rows, K_STATE), np.nan)
    closed = lifted & q["vertical"] & (vz_b > 0)
    if closed.any():
        w = np.flatnonzero(closed)
        r = _rows(q, w)
        t_up, H, t_down, wl, work = _vertical_coast(r, y[w], m[w])
        a_ = y[w].copy()
        a_[:, T_], a_[:, H_], a_[:, V_] = y[w, T_] + t_up, H, 0.0
        a_[:, WD] = np.nan                  # split between up and down: not reported
        l_ = a_.copy()
        l_[:, T_], l_[:, H_], l_[:, V_] = a_[:, T_] + t_down, 0.0, -wl
        l_[:, WD] = y[w, WD] + work
        l_[H <= 0] = np.nan                  # the coast never gets above the launch height
        apex[w], land[w] = a_, l_
    # vertical coasts that start falling: the fall of chapter 9 joined at the burnout's speed
    falling = lifted & q["vertical"] & ~closed
    if falling.any():
        w = np.flatnonzero(falling)
        t_down, wl, work, ok = _vertical_fall(_rows(q, w), y[w], m[w])
        l_ = y[w].copy()
        l_[:, T_], l_[:, H_], l_[:, V_] = y[w, T_] + t_down, 0.0, -wl
        l_[:, WD] = y[w, WD] + work
        land[w[ok]] = l_[ok]
        falling[w[~ok]] = False
    # slanted coasts by quadrature over the heading (chapter 9's hodograph); the falls the
    # closed forms cannot take, and the sampled path of a single flight, by collocation in
    # time
    slanted = lifted & ~closed & ~q["vertical"]
    lost = np.zeros(rows, bool)
    if slanted.any():
        w = np.flatnonzero(slanted)
        a_, l_, found_land = _slanted_coast(_rows(q, w), y[w], m[w], level,
                                            subgrid(grid, w))
        apex[w], land[w] = a_, l_
        # a descent that turns vertical before it lands (a light bottle, much drag): the
        # heading comes within 1e-7 rad of -90°, and the coast in time takes over
        lost[w] = ~found_land
    general = lifted & ~closed & ((q["vertical"] & ~falling) | keep | lost)
    coast_segs = []
    if general.any():
        w = np.flatnonzero(general)
        r = _rows(q, w)
        coast_segs = _coast(r, y[w], m[w], level, subgrid(grid, w), describe)
        need_apex = vz_b[w] > 0
        ca, cl = _coast_events(coast_segs, need_apex)
        # slanted rows keep their quadrature events, falls their closed forms
        fill = (q["vertical"][w] & ~falling[w]) | lost[w]
        for cart, out in ((ca, apex), (cl, land)):
            full = np.full((len(w), K_STATE), np.nan)
            full[:, T_], full[:, X_], full[:, H_], full[:, WD] = (cart[:, 0], cart[:, 3],
                                                                 cart[:, 4], cart[:, 5])
            speed = np.hypot(cart[:, 1], cart[:, 2])
            # (a vertical rocket's V is its vertical velocity: negative coming down)
            full[:, V_] = np.where(q["vertical"][w], cart[:, 2], speed)
            full[:, TH] = np.arctan2(cart[:, 2], cart[:, 1])
            out[w[fill]] = full[fill]
        for seg in coast_segs:
            seg["rows"] = w
    # an apex within the powered flight: the vertical velocity falls through zero there
    # (the rocket may then sink and be lifted again, by the air pulse: the apex is the
    # higher of that one and the coast's)
    found = np.zeros(rows, bool)
    powered_apex = np.full((rows, K_STATE), np.nan)
    for seg in segs:
        rws = seg["rows"]
        if seg["phase"] == "tube":
            continue
        Yv = seg["Y"]
        vz = Yv[..., V_] * np.where(q["vertical"][rws][:, None, None], 1.0,
                                    np.sin(Yv[..., TH]))
        vz1 = seg["end"][:, V_] * _sin(q["vertical"][rws], seg["end"])
        sel = lifted[rws] & ~found[rws] & ((vz < 0).any(axis=(1, 2)) | (vz1 < 0))
        if not sel.any():
            continue
        vz0 = seg["start"][:, V_] * _sin(q["vertical"][rws], seg["start"])
        sig = _root_rows(sel, seg, vz, vz0, vz1, 0.0, rising=False)
        if "valid_to" in seg:
            # a turn of the speed ends the segment's valid part
            sig = np.where(sig <= seg["valid_to"] + 1e-9,
                           np.minimum(sig, seg["valid_to"]), np.nan)
        hit = np.isfinite(sig)
        if hit.any():
            st = _interval_state(seg, sig)
            powered_apex[rws[hit]] = st[hit]
            found[rws[hit]] = True
    higher = found & ~(apex[:, H_] >= powered_apex[:, H_])
    apex[higher] = powered_apex[higher]
    # a rocket that lifts off and at once sinks (its net force turns down within the first
    # node): its vertical velocity is never positive at a node, and the apex is lift-off
    sinks = lifted & np.isnan(apex[:, T_])
    if sinks.any():
        for seg in segs:
            rws = seg["rows"]
            at_lift = sinks[rws] & ~seg["pad"] & (seg["start"][:, T_] == lift_t[rws])
            apex[rws[at_lift]] = seg["start"][at_lift]
            sinks[rws[at_lift]] = False
    # rockets that never leave the pad: everything stays at the start
    never = ~lifted
    if never.any():
        # as the paper's model reports it: the apex is where the rocket stayed, at the end
        # of the thrust; there is no landing
        apex[never] = ev["burnout"][never]
        land[never] = np.nan
    ev["apex"], ev["landing"] = apex, land
    out = {}
    # a rail no longer than the tube ends where the tube does
    at_tube = q["tube"] & ~q["vertical"] & (q["rail"] <= q["launch_tube_length"])
    rail = np.where(at_tube[:, None], ev["tube_exit"], rail)
    ev["rail_exit"] = rail
    for name in ("tube_exit", "rail_exit", "water_out", "burnout", "apex", "landing"):
        st = ev[name]
        sin = np.where(q["vertical"], 1.0, np.sin(st[:, TH]))
        for key, val in _event(st, sin).items():
            out[f"{name}_{key}"] = val
    out["apex_velocity"] = np.where(np.isfinite(out["apex_t"]), 0.0, np.nan)
    out["liftoff_t"] = np.where(lifted, lift_t, np.nan)
    out["lifts"] = lifted
    out["thrust_work"] = ev["burnout"][:, WT]
    out["drag_work"] = land[:, WD]
    out["powered_drag_work"] = ev["burnout"][:, WD]
    out["coast_mass"] = m
    out["jet_stopped"] = q["jet_stops"]
    # a NaN in a state that every flight has: a fixed point that did not settle (its panels
    # were too long), as against a NaN that says an event did not happen
    out["failed"] = ~(np.isfinite(ev["water_out"]).all(axis=1)
                      & np.isfinite(ev["burnout"]).all(axis=1)
                      & (np.isfinite(apex[:, T_]) | ~lifted))
    if keep:
        out["segments"], out["coast_segments"] = segs, coast_segs
    return out


REPORTED = ("water_out_t", "water_out_height", "water_out_speed", "burnout_t",
            "burnout_height", "burnout_speed", "burnout_downrange", "apex_t", "apex_height",
            "apex_downrange", "landing_t", "landing_speed", "landing_downrange")


def _scales(out, q):
    t = np.nanmax(np.stack([out["landing_t"], out["apex_t"], out["burnout_t"]]), axis=0)
    gt = q["g"] * out["burnout_t"]
    V = np.nanmax(np.stack([out["burnout_speed"], out["landing_speed"], gt]), axis=0)
    X = np.nanmax(np.stack([np.abs(out["apex_height"]), np.abs(out["landing_downrange"]),
                            gt * out["burnout_t"] / 2]), axis=0)
    kind = {"t": t, "height": X, "speed": V, "downrange": X}
    return {k: kind[k.rsplit("_", 1)[1]] for k in REPORTED}


def solve(p: dict, describe=None, keep=False, nodes_fixed=None,
          tolerance: float | None = None) -> dict:
    """Every event of a batch of rockets (dict of broadcast parameter arrays, options
    included), with the error estimate; ``ConvergenceError`` if the panels cannot resolve a
    rocket within ``MAX_LEVEL`` halvings."""
    tol = check_tolerance(tolerance, TOLERANCE)
    q = prepare(p)
    rows = len(q["p0"])
    _FIXED_POINT[0] = max(PICARD_TOL, tol * 1e-3)
    try:
        return _solve_levels(q, rows, describe, keep, nodes_fixed, tol)
    finally:
        _FIXED_POINT[0] = None


def _solve_levels(q, rows, describe, keep, nodes_fixed, tol):
    if nodes_fixed is not None:
        out = _fly(q, 0, gauss_grid(int(nodes_fixed)), describe, keep)
        out["error_estimate"] = np.full(rows, np.nan)
        out["level"] = np.zeros(rows, int)
        return out
    n, m = (NODES, COARSE) if tol < LOOSE else (10, 8)
    fine_grid, coarse_grid = gauss_grid(n), PaddedRule(m, n)
    result, todo = None, np.arange(rows)
    for level in range(MAX_LEVEL + 1):
        r = q if len(todo) == rows else _rows(q, todo)
        # both rules in one batch: the rows twice over, the fine rule's first
        count = len(todo)
        both = _rows(r, np.tile(np.arange(count), 2))
        sub = None if describe is None else (
            lambda i, todo=todo, count=count: describe(todo[i % count]))
        pair = _fly(both, level, PairedRule(fine_grid, coarse_grid, count), sub, keep)
        fine, coarse = _split_rules(pair, count)
        err = _estimate(fine, coarse, r)
        fine["error_estimate"] = err
        fine["level"] = np.full(len(todo), level)
        if result is None:
            result = fine
        else:
            for k, v in fine.items():
                if isinstance(v, np.ndarray) and v.shape[:1] == (len(todo),):
                    result[k][todo] = v
        bad = err > tol
        if not bad.any():
            return result
        todo = todo[bad]
    i = int(todo[0])
    who = describe(i) if describe else f"row {i}"
    raise ConvergenceError(f"the whole flight of {who} did not converge (error estimate "
                           f"{result['error_estimate'][i]:.2g} after {MAX_LEVEL} panel "
                           "halvings)")


def _split_rules(pair, count):
    """The results of a batch of 2·count rows, the fine rule's first: (fine, coarse); what
    is not per row (the segments of a single flight) stays with the fine results."""
    fine, coarse = {}, {}
    for k, v in pair.items():
        if isinstance(v, np.ndarray) and v.shape[:1] == (2 * count,):
            fine[k], coarse[k] = v[:count], v[count:]
        else:
            fine[k] = v
    return fine, coarse


def _estimate(fine, coarse, q):
    """The largest relative difference of the reported events between two rules."""
    sc = _scales(fine, q)
    err = np.zeros(len(q["p0"]))
    for k in REPORTED:
        with np.errstate(invalid="ignore", divide="ignore"):
            e = np.abs(fine[k] - coarse[k]) / sc[k]
        e = np.where(np.isnan(fine[k]) & np.isnan(coarse[k]), 0.0, e)
        err = np.maximum(err, np.where(np.isnan(e), np.inf, e))
    return np.where(fine["failed"] | coarse["failed"], np.inf, err)


# --- one rocket, sampled: rocketbook.Flight -------------------------------------------------

def _single(rocket) -> dict:
    params = rocket.params()
    paper = validate_paper({k: np.atleast_1d(float(params[k])) for k in PAPER})
    options = {k: (None if v is None else np.atleast_1d(np.asarray(v, dtype=float)))
               for k, v in params.items() if k not in PAPER}
    q = validate(dict(paper, **{k: v for k, v in options.items() if v is not None},
                      **{k: None for k, v in options.items() if v is None}))
    return {k: np.ravel(v) for k, v in q.items()}


def _segment_samples(seg, q, count):
    """``count`` states (count, 8) evenly spaced in σ over the valid part of a segment, with
    its σ values."""
    lo = seg["edges"][0, 0]
    hi = min(seg["edges"][0, -1], float(np.atleast_1d(seg.get("valid_to", 1.0))[0]))
    sig = np.linspace(lo, hi, count)
    rep = np.zeros(count, dtype=int)
    Y, edges = seg["Y"][rep], seg["edges"][rep]
    return interpolate(Y, edges, sig, first_rule(seg["grid"])), sig


def flight(rocket, samples: int = 401, nodes=None, tolerance=None):
    """``WaterRocket.fly()`` with the whole flight's options: a :class:`rocketbook.Flight`."""
    q0 = _single(rocket)
    sol = solve(q0, describe_rows({k: q0[k] for k in rocket.params()}), keep=True,
                nodes_fixed=nodes, tolerance=tolerance)
    q = prepare(q0)
    segs = sol["segments"]
    # the stretches this rocket really flies (a pulse that starts below the choking
    # pressure has an empty choked stretch, whose formulas do not apply)
    powered = [s for s in segs if len(s["rows"]) and s["rows"][0] == 0
               and s["end"][0, T_] > s["start"][0, T_]]
    durations = np.array([s["end"][0, T_] - s["start"][0, T_] for s in powered])
    total = max(durations.sum(), 1e-300)
    counts = np.maximum(2, np.round(samples * durations / total).astype(int))
    series = {k: [] for k in ("t", "pressure", "temperature", "exhaust_velocity", "thrust",
                              "mass", "acceleration", "velocity", "height", "downrange",
                              "speed", "heading", "drag", "phase", "water_position",
                              "density")}
    phase_code = {"tube": 0, "water": 1, "air (choked)": 2, "air (subsonic)": 2}
    r = _rows(q, np.array([0]))
    for seg, n in zip(powered, counts):
        st, sig = _segment_samples(seg, q, int(n))
        V, th = st[:, V_], st[:, TH]
        sin = np.ones_like(th) if r["vertical"][0] else np.sin(th)
        cos = np.zeros_like(th) if r["vertical"][0] else np.cos(th)
        D = np.atleast_1d(seg.get("sign", np.ones(1)))[0] * r["k"][0] * V * V
        sig3 = sig[None, :, None]
        nan = np.full(len(sig), np.nan)
        if seg["phase"] == "tube":
            s_ = st[:, S_][None, :, None]
            F, P = TubePhase().force(r, s_)
            F, P = F.ravel(), P.ravel()
            m = np.full(len(sig), _masses_full(r)[0])
            u, xw, rho_g = nan.copy(), nan.copy(), nan.copy()
            # the adiabatic law (chapter 1), with the air's volumes for its column lengths
            start = r["bottle_area"][0] * r["x0"][0] - (r["launch_tube_area"][0]
                                                        * r["launch_tube_length"][0])
            vol = start + r["launch_tube_area"][0] * st[:, S_]
            temp = _gen()[0].air_temperature(r["T0"][0], start, vol, r["gamma"][0])
        else:
            phase = (WaterPhase(q) if seg["phase"] == "water"
                     else AirPhase(q, seg["phase"] == "air (choked)"))
            a, b = seg["a"][:1], seg["b"][:1]
            pad = seg["pad"][:1]
            sgn = np.atleast_1d(seg.get("sign", np.ones(1)))[:1]
            t_sig, F, m, extra = phase.rates(r, a, b, sig3, V=V[None, :, None], pad=pad,
                                             sign=sgn[:, None, None])
            F, m = F.ravel(), m.ravel()
            u = extra["u"].ravel()
            if seg["phase"] == "water":
                xw = extra["x"].ravel()
                P, temp = phase.gas(r, xw)
                rho_g = nan.copy()
            else:
                rho_g = extra["rho"].ravel()
                P, temp = phase.gas(r, rho_g)
                xw = nan.copy()
            P, temp = np.ravel(P), np.ravel(temp)
        on_pad = bool(np.atleast_1d(seg["pad"])[0])
        acc = np.zeros(len(sig)) if on_pad else (F - D) / m - r["g"][0] * sin
        for key, val in (("t", st[:, T_]), ("pressure", P), ("temperature", temp),
                         ("exhaust_velocity", u), ("thrust", F), ("mass", m),
                         ("acceleration", acc), ("velocity", V * sin), ("height", st[:, H_]),
                         ("downrange", st[:, X_]), ("speed", np.abs(V)),
                         ("heading", np.rad2deg(th)), ("drag", np.abs(D)),
                         ("phase", np.full(len(sig), float(phase_code[seg["phase"]]))),
                         ("water_position", xw), ("density", rho_g)):
            series[key].append(np.asarray(val, dtype=float))
    arrays = {k: np.concatenate(v) for k, v in series.items()}
    order = np.argsort(arrays["t"], kind="stable")
    arrays = {k: v[order] for k, v in arrays.items()}

    def event(name, required=True):
        t = float(sol[f"{name}_t"][0])
        if not np.isfinite(t) and not required:
            return None
        return Event(t, float(sol[f"{name}_height"][0]), float(sol[f"{name}_velocity"][0]),
                     float(sol[f"{name}_downrange"][0]), float(sol[f"{name}_speed"][0]))

    lifts = bool(sol["lifts"][0])
    notes = []
    if not lifts:
        notes.append("the thrust never exceeded the weight: the rocket stayed on the pad")
    elif sol["liftoff_t"][0] > 0:
        notes.append(f"the rocket waited on the pad until t = {sol['liftoff_t'][0]:.4g} s")
    if q["jet_stops"][0]:
        left = q["rho"][0] * q["bottle_area"][0] * (q["length"][0] - q["x_end"][0])
        notes.append("the air reached p_atm before the water was gone: the jet stopped with "
                     f"{left:.4g} kg of water on board" + (
                         " and there is no air pulse" if q["air_pulse"][0] else ""))
    if lifts and sol["burnout_velocity"][0] < 0:
        notes.append("the rocket reached its apex before the thrust ended")
    if not np.isfinite(sol["landing_t"][0]) and lifts:
        notes.append("the apex is not above the launch height: no landing is reported")
    rail = event("rail_exit", required=False)
    est = float(sol["error_estimate"][0])
    n = NODES if tolerance is None or tolerance < LOOSE else 10
    coast_how = ("in closed form" if q["vertical"][0] else
                 "by quadrature over the heading")
    method = (f"collocation over the natural variable of each phase ({n} nodes per "
              f"panel), the coast {coast_how}")
    if np.isfinite(est):
        method += f", estimated relative error {est:.1e}"
    coast = _coast_path(q, sol)
    return Flight(
        t=arrays["t"], pressure=arrays["pressure"], temperature=arrays["temperature"],
        exhaust_velocity=arrays["exhaust_velocity"], thrust=arrays["thrust"],
        mass=arrays["mass"], acceleration=arrays["acceleration"],
        velocity=arrays["velocity"], height=arrays["height"],
        burnout=event("burnout"), apex=event("apex"), g=float(q["g"][0]),
        liftoff=Event(float(sol["liftoff_t"][0]), 0.0, 0.0) if lifts else None,
        rocket=rocket, method=method, error_estimate=est if np.isfinite(est) else None,
        water_position=arrays["water_position"], density=arrays["density"],
        downrange=arrays["downrange"], speed=arrays["speed"], heading=arrays["heading"],
        drag=arrays["drag"], phase=arrays["phase"],
        water_out=event("water_out"), landing=event("landing", required=False),
        rail_exit=rail, tube_exit=event("tube_exit", required=False), coast_path=coast,
        notes=tuple(notes))


def _coast_path(q, sol):
    """t -> (downrange, height, vertical velocity) over the coast of a single rocket."""
    dr = _gen()[3]
    b = {k: float(sol[f"burnout_{k}"][0]) for k in ("t", "height", "velocity", "downrange")}
    apex_t, land_t = float(sol["apex_t"][0]), float(sol["landing_t"][0])
    g = float(q["g"][0])
    m = float(sol["coast_mass"][0])
    segs = sol["coast_segments"]
    if not segs:                      # vertical, closed forms of chapter 9
        vt = float(_terminal_speed(_rows(q, np.array([0])), np.array([m]))[1][0])
        H = float(sol["apex_height"][0])

        def path(t):
            t = np.asarray(t, dtype=float)
            up = t <= apex_t
            tu = np.clip(t - b["t"], 0, None)
            td = np.clip(t - apex_t, 0, None)
            with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
                return _vertical_path(t, up, tu, td)

        def _vertical_path(t, up, tu, td):
            if vt < 1e100:
                h_up = b["height"] + dr.rising_height(b["velocity"], g, tu, vt)
                v_up = dr.rising_velocity(b["velocity"], g, tu, vt)
                h_dn = H - dr.fallen_distance(g, td, vt)
                v_dn = -dr.falling_speed(g, td, vt)
            else:
                h_up = b["height"] + b["velocity"] * tu - 0.5 * g * tu**2
                v_up = b["velocity"] - g * tu
                h_dn, v_dn = H - 0.5 * g * td**2, -g * td
            return (np.zeros_like(t), np.where(up, h_up, h_dn), np.where(up, v_up, v_dn))
        return path

    def path(t):
        t = np.atleast_1d(np.asarray(t, dtype=float))
        out = np.full((len(t), 6), np.nan)
        # the coast begins where the burn ended; rounding may place its first panel a few
        # ulps later, so times are clamped into the coast's span
        first, last = segs[0]["start"][0, 0], segs[-1]["end"][0, 0]
        t = np.clip(t, first, last)
        for seg in segs:
            t0, t1 = seg["start"][0, 0], seg["end"][0, 0]
            inside = (t >= t0) & (t <= t1) & np.isnan(out[:, 0])
            if not inside.any():
                continue
            sig = -1 + 2 * (t[inside] - t0) / (t1 - t0)
            rep = np.zeros(int(inside.sum()), dtype=int)
            out[inside] = interpolate(seg["Y"][rep], seg["edges"][rep], sig,
                                      first_rule(seg["grid"]))
        return out[:, 3], out[:, 4], out[:, 2]
    return path
