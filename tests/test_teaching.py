"""The reader's edition (ARCHITECTURE.md; issue 10): what a class needs from every chapter page.

- Every chapter outside the instructors' part (the lab included) has at least three exercises of
  at least three kinds, each with a folded solution, and closes with a summary.
- Plumbing cells (glue lists, table formatters, HTML helpers) are hidden, so a page shows the
  physics, the results and the figures; cells that assert a derivation stay visible.
- A chapter whose parameters reach a pressure says so on its page when a pressure is above
  the safe limit for a PET bottle (rocketbook.teaching.safety), whoever set the value.
- The instructors' part is marked on each of its pages; the university-level extension boxes
  of the gas chapters exist.
- Code lines stay within the narrow column a reader sees.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

import nbformat
import numpy as np
import pytest

from conftest import BOOK_DIR, chapter_notebooks
from rocketbook.teaching import safety

NOTEBOOKS = chapter_notebooks()

# The four kinds of exercise the issue names; an exercise's title starts with its kind.
KINDS = ("Pencil and paper", "Estimate", "Predict, then run", "Compute")
HIDDEN_TAGS = {"hide-input", "remove-input", "remove-cell", "hide-cell"}
MAX_CODE_LINE = 85
LAB = "17-rocket-designer"


def _read(path: Path):
    return nbformat.read(path, as_version=nbformat.NO_CONVERT)


def _toctrees() -> dict[str, list[str]]:
    """Caption -> entries of every toctree in book/index.md."""
    text = (BOOK_DIR / "index.md").read_text(encoding="utf-8")
    out = {}
    for body in re.findall(r"```\{toctree\}\n(.*?)```", text, re.S):
        caption = re.search(r"^:caption:\s*(.+)$", body, re.M)
        entries = [ln.strip() for ln in body.splitlines()
                   if ln.strip() and not ln.startswith(":")]
        out[caption.group(1).strip() if caption else ""] = entries
    return out


def _matches(path: Path, entries) -> bool:
    import fnmatch

    return any(fnmatch.fnmatchcase(path.stem, e) or e == path.stem for e in entries)


def _instructors_entries() -> list[str]:
    parts = [e for cap, es in _toctrees().items() if "instructor" in cap.lower() for e in es]
    return parts


INSTRUCTORS = [p for p in NOTEBOOKS if _matches(p, _instructors_entries())]
MAIN = [p for p in NOTEBOOKS if p not in INSTRUCTORS]


def _ids(paths):
    return [p.name for p in paths]


def _markdown(nb) -> str:
    return "\n\n".join(c.source for c in nb.cells if c.cell_type == "markdown")


_DIRECTIVE = re.compile(r"^(?P<fence>`{3,}|:{3,})\{(?P<name>exercise|solution)\}[ \t]*(?P<arg>.*)$",
                        re.M)


def _directives(nb) -> list[dict]:
    """Every exercise and solution directive: name, argument and its options."""
    out = []
    for cell in nb.cells:
        if cell.cell_type != "markdown":
            continue
        lines = cell.source.splitlines()
        for i, line in enumerate(lines):
            m = _DIRECTIVE.match(line.strip())
            if not m:
                continue
            options = {}
            for opt in lines[i + 1:]:
                o = re.match(r"^\s*:(\w[\w-]*):\s*(.*)$", opt)
                if not o:
                    break
                options[o.group(1)] = o.group(2).strip()
            out.append({"name": m.group("name"), "arg": m.group("arg").strip(),
                        "options": options})
    return out


def test_the_parts_of_a_class_text_exist():
    assert INSTRUCTORS, "book/index.md has no toctree captioned for instructors"
    stems = {p.stem for p in INSTRUCTORS}
    for audit in ("06-validation", "15-vv-summary", "A-basic-programs"):
        assert audit in stems, f"{audit} is not in the instructors' part ({sorted(stems)})"
    assert (BOOK_DIR / "16-launch-day.ipynb").is_file(), "no launch-day chapter"
    assert (BOOK_DIR / f"{LAB}.ipynb").is_file(), "no rocket designer notebook"


@pytest.mark.parametrize("path", MAIN, ids=_ids(MAIN))
def test_exercises_with_folded_solutions(path):
    found = _directives(_read(path))
    exercises = [d for d in found if d["name"] == "exercise"]
    solutions = {d["arg"]: d for d in found if d["name"] == "solution"}
    assert len(exercises) >= 3, f"{path.name}: {len(exercises)} exercises, at least 3 wanted"
    kinds = set()
    for ex in exercises:
        label = ex["options"].get("label", "")
        assert label.startswith(f"ex-{path.stem.split('-')[0]}-"), (
            f"{path.name}: exercise {ex['arg']!r} has label {label!r}; labels are "
            f"ex-{path.stem.split('-')[0]}-<name>")
        kind = next((k for k in KINDS if ex["arg"].startswith(k + ":")), None)
        assert kind, (f"{path.name}: exercise {ex['arg']!r} does not start with one of the "
                      f"kinds {KINDS} and a colon")
        kinds.add(kind)
        sol = solutions.get(label)
        assert sol is not None, f"{path.name}: exercise {label} has no solution"
        assert "dropdown" in sol["options"].get("class", "").split(), (
            f"{path.name}: the solution of {label} is not folded (`:class: dropdown`)")
    assert len(kinds) >= 3, f"{path.name}: exercises of the kinds {sorted(kinds)}; 3 wanted"


def test_exercise_labels_are_unique():
    seen = {}
    for path in NOTEBOOKS:
        for d in _directives(_read(path)):
            label = d["options"].get("label")
            if d["name"] == "exercise" and label:
                assert label not in seen, f"{label} in both {seen[label]} and {path.name}"
                seen[label] = path.name


def _level2(nb) -> list[str]:
    heads, fence = [], False
    for cell in nb.cells:
        if cell.cell_type != "markdown":
            continue
        for line in cell.source.splitlines():
            if re.match(r"^\s*(```|~~~|:::)", line):
                fence = not fence
            if not fence and re.match(r"^##\s", line):
                heads.append(line[3:].strip())
    return heads


@pytest.mark.parametrize("path", MAIN, ids=_ids(MAIN))
def test_a_summary_closes_the_chapter(path):
    heads = _level2(_read(path))
    assert heads and heads[-1] == "Summary", (
        f"{path.name}: the last section is {heads[-1:]!r}; a '## Summary' closes a chapter")


def _is_plumbing(source: str) -> bool:
    """Glue lists, Markdown/HTML tables built for the page: not the physics."""
    if "assert" in source:
        return False
    return bool(re.search(r"\bglue\(|\bMarkdown\(|\bHTML\(", source))


@pytest.mark.parametrize("path", NOTEBOOKS, ids=_ids(NOTEBOOKS))
def test_plumbing_cells_are_hidden(path):
    shown = []
    for i, cell in enumerate(_read(path).cells):
        if cell.cell_type != "code" or "parameters" in cell.metadata.get("tags", []):
            continue
        if _is_plumbing(cell.source) and not HIDDEN_TAGS & set(cell.metadata.get("tags", [])):
            shown.append(i)
    assert not shown, (f"{path.name}: cells {shown} glue or format results but are shown; "
                       "tag them hide-input (or split the physics out of them)")


def _parameters(nb) -> dict:
    cell = next(c for c in nb.cells
                if c.cell_type == "code" and "parameters" in c.metadata.get("tags", []))
    namespace: dict = {"np": np}
    exec(compile(cell.source, "<parameters>", "exec"), namespace)
    return namespace


_PRESSURE_NAME = re.compile(r"^p0|^p_max|pressure|gauge", re.I)


def _pressures(namespace: dict) -> list[float]:
    values = []
    for name, value in namespace.items():
        if name.startswith("_") or not _PRESSURE_NAME.search(name):
            continue
        if "ambient" in name or "atm" in name or "uncertainty" in name:
            continue
        try:
            arr = np.asarray(value, dtype=float).ravel()
        except (TypeError, ValueError):
            continue
        values.extend(float(v) for v in arr if 1e4 < v < 1e8)
    return values


PRESSURED = [p for p in NOTEBOOKS if _pressures(_parameters(_read(p)))]


def test_some_chapters_set_pressures():
    assert len(PRESSURED) >= 8, f"only {_ids(PRESSURED)} set a pressure; the rule reads nothing"


@pytest.mark.parametrize("path", PRESSURED, ids=_ids(PRESSURED))
def test_pressures_above_the_safe_limit_are_flagged(path):
    """The page shows rocketbook.teaching.safety's warning for its own pressures, so a student who raises
    one sees it too. The call must name the parameters (not a constant)."""
    nb = _read(path)
    names = [n for n in _parameters(nb) if _PRESSURE_NAME.search(n)]
    calls = [c.source for c in nb.cells if c.cell_type == "code"
             and "show_pressure_warning(" in c.source]
    assert calls, (f"{path.name}: its parameters set pressures ({names}) but no cell calls "
                   "safety.show_pressure_warning")
    used = set()
    for src in calls:
        for node in ast.walk(ast.parse(src)):
            if isinstance(node, ast.Call) and getattr(node.func, "attr",
                                                      getattr(node.func, "id", "")) \
                    == "show_pressure_warning":
                used |= {n.id for n in ast.walk(node.args[0]) if isinstance(n, ast.Name)}
    assert used & set(names), (f"{path.name}: show_pressure_warning is not given the "
                               f"parameters {names}")


def test_the_safe_limit_and_its_warning():
    low, high = safety.BURST_PRESSURE_RANGE
    assert low < high and safety.SAFE_PRESSURE < low
    assert safety.SAFE_GAUGE_PRESSURE == safety.SAFE_PRESSURE - safety.ATM
    assert safety.pressure_warning([2e5, safety.SAFE_PRESSURE]) == ""
    below = safety.pressure_warning(safety.SAFE_PRESSURE * 1.01, "p0")
    assert below.startswith(":::{admonition} Above the safe limit") and ":class: warning" in below
    assert "p0 reaches" in below and "burst" in below
    assert "inside or above" not in below
    assert "inside or above" in safety.pressure_warning([2e5, low], "the sweep")
    assert safety.above_safe_limit([1e5, 8e5]) and not safety.above_safe_limit(3e5)
    # the wall carries the gauge pressure: less air outside is no allowance
    mountain = 0.8e5
    assert safety.above_safe_limit(safety.SAFE_PRESSURE - 0.1e5, p_atm=mountain)
    assert not safety.above_safe_limit(mountain + safety.SAFE_GAUGE_PRESSURE, p_atm=mountain)
    pair = safety.pressure_warning([3.5e5, 4.0e5], p_atm=[0.4e5, 1e5])
    assert "3.5 atm (absolute), 3.1 atm above" in pair
    for bad in ([], [float("nan")], [2e5, float("inf")]):
        with pytest.raises(ValueError, match="pressures"):
            safety.pressure_warning(bad)
    for bad in (-1.0, [1e5, 1e5, 1e5], float("nan")):
        with pytest.raises(ValueError, match="p_atm"):
            safety.pressure_warning([2e5, 3e5], p_atm=bad)


def test_the_gas_chapters_mark_their_extensions():
    """Enthalpy, choking and entropy are university level: marked as extension boxes."""
    text = "\n".join(_markdown(_read(BOOK_DIR / f"{n}.ipynb"))
                     for n in ("03-compressible-bernoulli", "04-gas-jet", "05-gas-flight"))
    boxes = re.findall(r"^(?:`{3,}|:{3,})\{admonition\}\s*(.+)\n(?::[^\n]*\n)*?"
                       r":class:[^\n]*\bextension\b", text, re.M)
    joined = " ".join(boxes).lower()
    for topic in ("enthalpy", "chok", "entropy"):
        assert topic in joined, f"no extension box about {topic!r}; boxes: {boxes}"


@pytest.mark.parametrize("path", INSTRUCTORS, ids=_ids(INSTRUCTORS))
def test_instructors_pages_say_so(path):
    first = next(c.source for c in _read(path).cells if c.cell_type == "markdown")
    assert re.search(r"\{admonition\}[^\n]*\n(?::[^\n]*\n)*?:class:[^\n]*\binstructors\b",
                     first), f"{path.name}: its first cell has no `instructors` admonition"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=_ids(NOTEBOOKS))
def test_code_fits_the_column(path):
    long = [(i, len(line)) for i, c in enumerate(_read(path).cells) if c.cell_type == "code"
            for line in c.source.splitlines() if len(line) > MAX_CODE_LINE]
    assert not long, (f"{path.name}: code lines over {MAX_CODE_LINE} characters "
                      f"(cell, length): {long[:10]}")


_AXIS_LABEL = re.compile(
    r"(?:set_xlabel|set_ylabel|xlabel|ylabel)\s*[=(]\s*(f?r?\"[^\"]*\"|f?r?'[^']*')")


def _label_words(label: str) -> list[str]:
    """English words left in an axis label once its formulas, units and format fields go."""
    text = re.sub(r"\$[^$]*\$|\[[^\]]*\]|\{[^}]*\}|\\[a-zA-Z]+", " ", label)
    return re.findall(r"[A-Za-z]{3,}", text)


def test_axis_labels_are_symbols_and_units():
    """Issue 11: axis labels stay symbols and SI units, readable in both editions (the
    captions carry the words, and they are translated)."""
    sources = [(p.name, "\n".join(c.source for c in _read(p).cells if c.cell_type == "code"))
               for p in NOTEBOOKS]
    sources += [(p.name, p.read_text(encoding="utf-8"))
                for p in sorted((BOOK_DIR.parent / "rocketbook").glob("*.py"))]
    worded = [(name, label) for name, src in sources for label in _AXIS_LABEL.findall(src)
              if _label_words(label.strip("fr\"'"))]
    assert _label_words('"time [s]"') and not _label_words(r'r"$t$ [s]"')
    assert not worded, f"{len(worded)} axis labels with words: {worded[:12]}"
