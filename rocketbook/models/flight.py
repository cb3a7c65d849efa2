"""The result of a flight: time series of the powered phase, and its key events.

Shared by every model (``WaterRocket``, ``GasRocket``) and by the faithful ports of the paper's
programs (``rocketbook.reference.basic``), so that a chapter can plot or tabulate any of them the same way.
"""
from __future__ import annotations

from dataclasses import dataclass, field, fields

import numpy as np

from rocketbook.numerics.integrate import contract_scales


@dataclass(frozen=True)
class Event:
    """A moment of the flight: time [s], height [m], upward (vertical) velocity [m/s],
    distance downrange [m] (0 for a vertical flight) and speed |velocity vector| [m/s]
    (``None`` given: the magnitude of ``velocity``, right for a vertical flight)."""

    t: float
    height: float
    velocity: float
    downrange: float = 0.0
    speed: float | None = None

    def __post_init__(self):
        if self.speed is None:
            object.__setattr__(self, "speed", abs(self.velocity))


_SERIES = ("t", "pressure", "temperature", "exhaust_velocity", "thrust", "mass", "acceleration",
           "velocity", "height")
_OPTIONAL = ("water_position", "density", "exit_density", "exit_temperature", "exit_pressure",
             "choked", "kinetic_power", "work_power", "internal_energy_power", "downrange",
             "speed", "heading", "drag", "phase")


@dataclass(frozen=True, eq=False, repr=False)
class Flight:
    """One flight: powered phase sampled at ``t`` (from 0 to burnout), then a ballistic coast.

    Series (arrays aligned with ``t``): vessel gas ``pressure`` [Pa] and ``temperature`` [K];
    jet ``exhaust_velocity`` relative to the rocket [m/s]; ``thrust`` [N]; rocket ``mass`` [kg]
    and ``acceleration`` [m/s^2]; rocket ``velocity`` [m/s] and ``height`` [m].
    Model-specific series are ``None`` where they do not apply: ``water_position`` (x, the
    air-column length [m]); gas ``density``, ``exit_density``, ``exit_temperature``,
    ``exit_pressure`` and ``choked``; energy rates [J/s] ``kinetic_power`` (K, jet kinetic
    energy), ``work_power`` (W, work pushing the atmosphere) and ``internal_energy_power`` (U,
    internal energy carried out by the jet).

    ``error_estimate``: the solver's estimate of the largest relative error of the burnout and
    apex values (``None`` where there is none: fixed-rule runs, the faithful BASIC ports).

    Events: ``liftoff`` (when the net force first lifts the rocket off the pad; t = 0 unless the
    initial thrust is below the weight), ``water_out`` (the water is gone or the jet stopped;
    ``burnout`` when there is no air pulse), ``burnout`` (end of all thrust), ``apex`` and
    ``landing`` (back at the launch height); with the whole flight's options also
    ``tube_exit`` (the bottle leaves its launch tube) and ``rail_exit`` (the heading is
    free from then on).  Without a ``coast_path`` the coast is the
    paper's, without drag.

    The whole flight (``rocketbook.models.whole``) adds the series ``downrange`` [m], ``speed``
    [m/s] (along the heading), ``heading`` [degrees above the horizontal], ``drag`` [N] and
    ``phase`` (0 tube, 1 water, 2 air pulse); there ``velocity`` is the vertical component
    and ``acceleration`` the rate of change of the speed along the heading.
    """

    t: np.ndarray
    pressure: np.ndarray
    temperature: np.ndarray
    exhaust_velocity: np.ndarray
    thrust: np.ndarray
    mass: np.ndarray
    acceleration: np.ndarray
    velocity: np.ndarray
    height: np.ndarray
    burnout: Event
    apex: Event
    g: float = 9.8
    liftoff: Event | None = None
    rocket: object = None
    method: str = ""
    water_position: np.ndarray | None = None
    density: np.ndarray | None = None
    exit_density: np.ndarray | None = None
    exit_temperature: np.ndarray | None = None
    exit_pressure: np.ndarray | None = None
    choked: np.ndarray | None = None
    kinetic_power: np.ndarray | None = None
    work_power: np.ndarray | None = None
    internal_energy_power: np.ndarray | None = None
    notes: tuple = field(default=())
    error_estimate: float | None = None
    water_out: Event | None = None
    landing: Event | None = None
    rail_exit: Event | None = None
    tube_exit: Event | None = None
    coast_path: object = None
    downrange: np.ndarray | None = None
    speed: np.ndarray | None = None
    heading: np.ndarray | None = None
    drag: np.ndarray | None = None
    phase: np.ndarray | None = None

    def __post_init__(self):
        n = len(self.t)
        for name in _SERIES + _OPTIONAL:
            value = getattr(self, name)
            if value is None:
                continue
            arr = np.asarray(value)
            if arr.shape != (n,):
                raise ValueError(f"Flight.{name} has shape {arr.shape}, expected ({n},)")
            arr = arr.copy()
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)
        if self.water_out is None:
            object.__setattr__(self, "water_out", self.burnout)
        if self.landing is None and self.coast_path is None:
            b = self.burnout
            # the paper's coast: a parabola from burnout back to the launch height, its
            # later root; none when that lies before burnout (a rocket that burns out below
            # the pad on its way down, as the whole flight's coast has it)
            disc = b.velocity**2 + 2 * self.g * b.height
            dt = (b.velocity + np.sqrt(disc)) / self.g if disc >= 0 else np.nan
            if np.isfinite(dt) and dt > 0:
                object.__setattr__(self, "landing", Event(
                    b.t + float(dt), 0.0, float(b.velocity - self.g * dt)))

    def __repr__(self) -> str:
        """A short summary, as a notebook cell shows it: the key events, how the flight was
        integrated and its error estimate (the series are attributes: ``flight.height``)."""
        rocket = (type(self.rocket).__name__ if hasattr(self.rocket, "params")
                  else "a rocket")
        lines = [f"Flight of {rocket}: {len(self.t)} samples of the powered phase"]
        events = [(name, getattr(self, name)) for name in (
            "liftoff", "tube_exit", "water_out", "rail_exit", "burnout", "apex", "landing")]
        events = [(n, e) for n, e in events
                  if e is not None and not (n == "water_out" and e is self.burnout)]
        for name, e in sorted(events, key=lambda ne: ne[1].t):
            lines.append(f"  {name:9s} t = {e.t:.4g} s, height {e.height:.4g} m, "
                         f"velocity {e.velocity:.4g} m/s"
                         + (f", downrange {e.downrange:.4g} m" if e.downrange else ""))
        if self.method:
            lines.append(f"  method: {self.method}")
        if self.error_estimate is None:
            lines.append("  error estimate: none (a fixed rule, or a port of the paper's "
                         "program)")
        elif "estimated relative error" not in self.method:
            lines.append(f"  error estimate: {self.error_estimate:.1e}")
        lines += [f"  note: {n}" for n in self.notes]
        return "\n".join(lines)

    def coast(self, t) -> tuple[np.ndarray, np.ndarray]:
        """Height and (vertical) velocity at times ``t`` >= burnout: the paper's free flight
        under g, or with the whole flight's options the coast with drag (to the landing)."""
        dt = np.asarray(t, dtype=float) - self.burnout.t
        if np.any(dt < -1e-12):
            raise ValueError("coast(t) needs times at or after burnout")
        if self.coast_path is not None:
            _, h, vz = self.coast_path(np.asarray(t, dtype=float))
            return h, vz
        b = self.burnout
        return b.height + b.velocity * dt - 0.5 * self.g * dt**2, b.velocity - self.g * dt

    def trajectory(self, until: str = "apex", n: int = 200):
        """(t, height, velocity) over the powered phase and then the coast, up to the apex.

        ``until="apex"`` stops at the apex, ``until="ground"`` when the rocket is back at
        height 0.  The coast is sampled at ``n`` points.
        """
        b = self.burnout
        if until == "apex":
            t_end = self.apex.t
        elif until == "ground":
            t_end = self.landing.t if self.landing is not None else np.nan
            if not np.isfinite(t_end):
                raise ValueError("this flight does not come back to its launch height")
        else:
            raise ValueError("until must be 'apex' or 'ground'")
        tc = np.linspace(b.t, max(t_end, b.t), n)[1:]
        hc, vc = self.coast(tc)
        return (np.concatenate([self.t, tc]), np.concatenate([self.height, hc]),
                np.concatenate([self.velocity, vc]))

    def scales(self) -> dict:
        """The scale each burnout and apex value's error is measured against in the accuracy
        contract (rocketbook.numerics.integrate.CONTRACT): times against the longer of burnout and
        apex time; velocities against the largest speed reached, at least g·t_b; heights
        against the largest height reached, at least g·t_b²/2 (what gravity alone gives over
        the burn, so that a rocket that barely moves is not judged on meaningless digits)."""
        t, V, X = (float(s) for s in contract_scales(
            [self.burnout.t, self.apex.t, 1e-300],
            [np.max(np.abs(self.velocity)), self.burnout.velocity, 1e-300],
            [np.max(np.abs(self.height)), self.apex.height, 1e-300],
            self.g, self.burnout.t))
        return dict(burnout_t=t, apex_t=t, burnout_velocity=V, burnout_height=X,
                    apex_height=X)

    def series(self) -> dict:
        """All available series as a dict of name -> array (for tables and plots)."""
        return {f.name: getattr(self, f.name) for f in fields(self)
                if f.name in _SERIES + _OPTIONAL and getattr(self, f.name) is not None}

