"""The V&V catalogue's registry: areas and verdicts, the rows, the checks, evaluating
them, the table, and the links to where the book shows each comparison."""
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

BOOK_DIR = Path(__file__).resolve().parents[3] / "book"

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
def slug(title: str) -> str:
    """MyST's heading anchor (myst_heading_anchors; mdit_py_plugins.anchors' slugify)."""
    return re.sub(r"[^\w\u4e00-\u9fff\- ]", "", title.lower().replace(" ", "-"))


@functools.lru_cache(maxsize=None)
def headings(stem: str) -> tuple[str, ...]:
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
    heads = headings(stem)
    m = re.match(r"^(\d+)-", stem)
    label = f"ch. {int(m.group(1))}" if m else f"app. {stem.split('-')[0]}"
    if heading is None:
        return f"[{label}]({stem}.ipynb)"
    if heading not in heads:
        raise KeyError(f"{stem}.ipynb has no heading {heading!r}")
    short = heading if len(heading) <= 40 else heading[:38].rstrip() + "…"
    return f"[{label}, {short}]({stem}.ipynb#{slug(heading)})"


def row(compared, tolerance, result, verdict, link, note="") -> Row:
    """A row of the calling check (area, group and name are filled in by ``evaluate``)."""
    return Row(area=READINGS, group="", check="", compared=compared, tolerance=tolerance,
               result=result, verdict=verdict, link=link, note=note)


def within(error: float, tol: float) -> str:
    """AGREES when ``error <= tol`` (and is a number), else UNEXPLAINED."""
    return AGREES if np.isfinite(error) and error <= tol else UNEXPLAINED


def relative_error(a, b) -> float:
    return float(abs(a - b) / abs(b))


