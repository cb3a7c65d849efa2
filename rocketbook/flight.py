"""The result of a flight: time series of the powered phase, and its key events.

Shared by every model (``WaterRocket``, ``GasRocket``) and by the faithful ports of the paper's
programs (``rocketbook.basic``), so that a chapter can plot or tabulate any of them the same way.
"""
from __future__ import annotations

from dataclasses import dataclass, field, fields

import numpy as np


@dataclass(frozen=True)
class Event:
    """A moment of the flight: time [s], height [m], upward velocity [m/s]."""

    t: float
    height: float
    velocity: float


_SERIES = ("t", "pressure", "temperature", "exhaust_velocity", "thrust", "mass", "acceleration",
           "velocity", "height")
_OPTIONAL = ("water_position", "density", "exit_density", "exit_temperature", "exit_pressure",
             "choked", "kinetic_power", "work_power", "internal_energy_power")


@dataclass(frozen=True, eq=False)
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
    initial thrust is below the weight), ``burnout`` (end of the powered phase) and ``apex``.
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

    def coast(self, t) -> tuple[np.ndarray, np.ndarray]:
        """Height and velocity at times ``t`` >= burnout (free flight under g, no drag)."""
        dt = np.asarray(t, dtype=float) - self.burnout.t
        if np.any(dt < -1e-12):
            raise ValueError("coast(t) needs times at or after burnout")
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
            t_end = b.t + (b.velocity + np.sqrt(b.velocity**2 + 2 * self.g * b.height)) / self.g
        else:
            raise ValueError("until must be 'apex' or 'ground'")
        tc = np.linspace(b.t, max(t_end, b.t), n)[1:]
        hc, vc = self.coast(tc)
        return (np.concatenate([self.t, tc]), np.concatenate([self.height, hc]),
                np.concatenate([self.velocity, vc]))

    def scales(self) -> dict:
        """The scale each burnout and apex value's error is measured against in the accuracy
        contract (rocketbook.integrate.CONTRACT): times against the longer of burnout and
        apex time; velocities against the largest speed reached, at least g·t_b; heights
        against the largest height reached, at least g·t_b²/2 (what gravity alone gives over
        the burn, so that a rocket that barely moves is not judged on meaningless digits)."""
        t = max(self.burnout.t, self.apex.t, 1e-300)
        gt = self.g * self.burnout.t
        V = max(float(np.max(np.abs(self.velocity))), abs(self.burnout.velocity), gt, 1e-300)
        X = max(float(np.max(np.abs(self.height))), abs(self.apex.height),
                gt * self.burnout.t / 2, 1e-300)
        return dict(burnout_t=t, apex_t=t, burnout_velocity=V, burnout_height=X,
                    apex_height=X)

    def series(self) -> dict:
        """All available series as a dict of name -> array (for tables and plots)."""
        return {f.name: getattr(self, f.name) for f in fields(self)
                if f.name in _SERIES + _OPTIONAL and getattr(self, f.name) is not None}

