"""Measured data shipped with the package (``rocketbook/measured/``), and readers for it.

The data are package data: ``DATA_DIR`` is the ``measured`` folder beside this module, the
one path to them whether the package runs from this repository (the editable install of
the Makefile) or is installed from a wheel (pyproject.toml ships the folder).

- ``measured/cu-static-thrust/``: six static-thrust tests of a 2-litre water rocket (University
  of Colorado Boulder aerospace course lab, 2018-03-12): ``static_tests()``.
- ``measured/cu-static-thrust-multiyear/``: 27 more tests of the same set-up, 2016–2020, gzipped,
  with ``sources.csv`` (all 105 tests found and where): ``multiyear_static_tests()``.
- ``measured/cu-windtunnel-drag/``: seven wind-tunnel runs of finned 2 L rockets:
  ``wind_tunnel_runs()``.

Each static file: ``%`` header lines (water mass, gauge pressure, temperature, comment,
group, date), then three tab-separated columns — load cell 1, load cell 2 and their sum, in
pounds-force — sampled at 1.652 kHz.  The READMEs beside the data say where each file comes
from and what to know before comparing a model with it.
"""
from __future__ import annotations

import csv
import gzip
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from rocketbook.units import LBF, PSI  # noqa: F401  (PSI re-exported: chapter 7 reads data.PSI)

DATA_DIR = Path(__file__).resolve().parent.parent / "measured"
SAMPLE_RATE = 1652.0    # Hz


def moving_average(y, window: float = 0.010, rate: float = SAMPLE_RATE) -> np.ndarray:
    """y averaged over a centred moving window [s], for samples at ``rate`` [Hz]."""
    n = max(1, int(round(window * rate)))
    return np.convolve(y, np.ones(n) / n, mode="same")


def run_around(above: np.ndarray, peak: int) -> slice:
    """The contiguous run of True in ``above`` that contains index ``peak``."""
    start = peak - int(np.argmin(above[peak::-1])) + 1 if not above[:peak + 1].all() else 0
    end = peak + int(np.argmin(above[peak:])) if not above[peak:].all() else len(above)
    return slice(start, end)


@dataclass(frozen=True)
class StaticTest:
    """One static-thrust test: time [s] from the first sample, summed thrust [N]."""

    name: str
    t: np.ndarray
    thrust: np.ndarray
    water_mass: float        # [kg]
    gauge_pressure: float    # [Pa]
    temperature: float       # [K]; NaN where the header's value is unreadable
    year: int | None = None
    date: str = ""           # as typed in the header, e.g. "3/8/2016 3:08 PM"

    def smoothed(self, window: float = 0.010) -> np.ndarray:
        """Thrust averaged over a moving window [s] (the load cell rings)."""
        return moving_average(self.thrust, window)

    def burn(self, threshold: float = 2.0) -> slice:
        """Samples of the burn: the contiguous run around the peak where the 10 ms average
        thrust exceeds ``threshold`` N (later ringing of the stand is not counted)."""
        smooth = self.smoothed()
        return run_around(smooth > threshold, int(np.argmax(smooth)))

    def impulse(self, threshold: float = 2.0) -> float:
        """Total impulse [N s] over the burn (trapezoidal rule on the raw samples)."""
        b = self.burn(threshold)
        return float(np.trapezoid(self.thrust[b], self.t[b]))


def _header_number(text: str, key: str) -> float:
    m = re.search(rf"%\s*{key}:\s*([^\t\r\n]+)", text)
    if not m:
        raise ValueError(f"header field {key!r} not found")
    try:
        return float(m.group(1))
    except ValueError:
        return float("nan")


_DATE = re.compile(r"(\d{1,2})/(\d{1,2})/(\d{4})\s*(\d{1,2}:\d{2}\s*[AP]M)?")


def _read_text(path: Path) -> str:
    raw = path.read_bytes()
    if path.suffix == ".gz":
        raw = gzip.decompress(raw)
    return raw.decode("utf-8", errors="replace")


def load_static_test(path) -> StaticTest:
    """Read one CU static-thrust file (plain or ``.gz``); thrust converted to newtons.

    The name is the file's name without ``.txt.gz``; the year comes from the header's date.
    """
    path = Path(path)
    lines = _read_text(path).splitlines()
    header = "\n".join(l for l in lines if "%" in l)
    rows = [l.split("\t") for l in lines if l.strip() and "%" not in l]
    values = np.array([[float(c) for c in r[:3]] for r in rows])
    t = np.arange(len(values)) / SAMPLE_RATE
    m = _DATE.search(header)
    date = f"{m.group(1)}/{m.group(2)}/{m.group(3)} {m.group(4) or ''}".strip() if m else ""
    name = path.name.removesuffix(".gz").removesuffix(".txt")
    return StaticTest(name=name, t=t, thrust=values[:, 2] * LBF,
                      water_mass=_header_number(header, "Water") / 1000.0,
                      gauge_pressure=_header_number(header, "Pressure") * PSI,
                      temperature=_header_number(header, "Temperature") + 273.15,
                      year=int(m.group(3)) if m else None, date=date)


def static_tests(directory=None) -> list[StaticTest]:
    """All six tests, sorted by name."""
    directory = DATA_DIR / "cu-static-thrust" if directory is None else Path(directory)
    return [load_static_test(p) for p in sorted(directory.glob("LA8am_test*"))]


def multiyear_static_tests(directory=None) -> list[StaticTest]:
    """The 27 tests of 2016–2020 (``measured/cu-static-thrust-multiyear/raw``), by year then name."""
    directory = (DATA_DIR / "cu-static-thrust-multiyear" if directory is None
                 else Path(directory))
    tests = [load_static_test(p) for p in sorted((directory / "raw").glob("*.txt.gz"))]
    return sorted(tests, key=lambda s: (s.year, s.name))


def static_test_sources(directory=None) -> list[dict]:
    """The rows of ``sources.csv``: every distinct test found (105), copied or not."""
    directory = (DATA_DIR / "cu-static-thrust-multiyear" if directory is None
                 else Path(directory))
    with open(directory / "sources.csv", newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


TUNNEL_REFERENCE_AREA = np.pi * 0.105**2 / 4
"""The runs' reference area [m²]: the 10.5 cm bottle's frontal area (the README)."""
TUNNEL_STEP = 20
"""Samples per speed step in every tunnel file (the README)."""


@dataclass(frozen=True)
class TunnelRun:
    """One wind-tunnel run: per-sample columns in SI units, in file order.

    ``step_means()`` averages the 20-sample speed steps.
    """

    name: str
    pressure: np.ndarray          # atmospheric [Pa]
    temperature: np.ndarray       # [K]
    density: np.ndarray           # [kg/m³], as the tunnel's software reports it
    airspeed: np.ndarray          # [m/s]
    dynamic_pressure: np.ndarray  # Pitot [Pa]
    angle_of_attack: np.ndarray   # [deg]
    normal_force: np.ndarray      # sting [N]
    axial_force: np.ndarray       # sting [N], positive downstream (drag)
    reference_area: float = TUNNEL_REFERENCE_AREA
    year: int | None = None
    columns: tuple = field(default=(), repr=False)

    def steps(self) -> list[slice]:
        n = len(self.airspeed)
        if n % TUNNEL_STEP:
            raise ValueError(f"{self.name}: {n} samples is not a whole number of "
                             f"{TUNNEL_STEP}-sample steps")
        return [slice(i, i + TUNNEL_STEP) for i in range(0, n, TUNNEL_STEP)]

    def step_means(self) -> dict:
        """Mean and standard deviation of every column over each speed step, in file order:
        ``{"airspeed": array, "airspeed_sd": array, ...}``."""
        out = {}
        for key in ("pressure", "temperature", "density", "airspeed", "dynamic_pressure",
                    "angle_of_attack", "normal_force", "axial_force"):
            v = getattr(self, key)
            out[key] = np.array([v[s].mean() for s in self.steps()])
            out[key + "_sd"] = np.array([v[s].std(ddof=1) for s in self.steps()])
        return out


_TUNNEL_COLUMNS = {"pressure": 0, "temperature": 1, "density": 2, "airspeed": 3,
                   "dynamic_pressure": 4, "angle_of_attack": 22, "normal_force": 23,
                   "axial_force": 24}


def load_tunnel_run(path) -> TunnelRun:
    """Read one wind-tunnel file: a ``%`` header line of 28 column names, then CSV rows."""
    path = Path(path)
    lines = _read_text(path).splitlines()
    names = tuple(c.strip() for c in lines[0].lstrip("%").split(","))
    if len(names) != 28 or "Sting Axial Force" not in names[24]:
        raise ValueError(f"{path.name}: not the 28-column tunnel format")
    rows = np.array([[float(c) for c in l.split(",")] for l in lines[1:] if l.strip()])
    cols = {k: rows[:, i] for k, i in _TUNNEL_COLUMNS.items()}
    year = int(path.name[:4]) if path.name[:4].isdigit() else None
    return TunnelRun(name=path.stem, year=year, columns=names, **cols)


def wind_tunnel_runs(directory=None) -> list[TunnelRun]:
    """The seven runs of ``measured/cu-windtunnel-drag/raw``, by name."""
    directory = DATA_DIR / "cu-windtunnel-drag" if directory is None else Path(directory)
    return [load_tunnel_run(p) for p in sorted((directory / "raw").iterdir())
            if p.suffix in (".txt", ".csv")]
