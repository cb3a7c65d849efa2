"""Notebook hygiene: every book/*.ipynb is stored clean and valid, is in the table of contents,
runs in the `rocketbook` kernel, and (chapters) has a parameters cell, learning objectives
and things to try."""

from __future__ import annotations

import fnmatch
import re
from pathlib import Path

import nbformat
import pytest

from conftest import BOOK_DIR, chapter_notebooks

NOTEBOOKS = chapter_notebooks()
IDS = [p.name for p in NOTEBOOKS]


def _read(path: Path):
    return nbformat.read(path, as_version=nbformat.NO_CONVERT)


def _headings(nb) -> list[str]:
    out = []
    for cell in nb.cells:
        if cell.cell_type != "markdown":
            continue
        in_fence = False
        for line in cell.source.splitlines():
            if re.match(r"^\s*(```|~~~|:::)", line):
                in_fence = not in_fence
            if not in_fence and re.match(r"^#{1,6}\s", line):
                out.append(line.lstrip("#").strip())
    return out


def _is_appendix(path: Path) -> bool:
    return re.match(r"^[A-Z]-", path.name) is not None


def _toctree_globs() -> list[str]:
    """The entries of every toctree in book/index.md (one per part of the book)."""
    text = (BOOK_DIR / "index.md").read_text(encoding="utf-8")
    bodies = re.findall(r"```\{toctree\}\n(.*?)```", text, re.S)
    assert bodies, "book/index.md has no {toctree}"
    return [ln.strip() for body in bodies for ln in body.splitlines()
            if ln.strip() and not ln.startswith(":")]


def test_there_are_notebooks_or_nothing_to_check():
    if not NOTEBOOKS:
        pytest.skip("no book/*.ipynb yet")


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_nbformat_valid(path):
    nb = _read(path)
    nbformat.validate(nb)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_stored_without_outputs(path):
    nb = _read(path)
    dirty = [i for i, c in enumerate(nb.cells)
             if c.cell_type == "code" and (c.get("outputs") or c.get("execution_count") is not None)]
    assert not dirty, (f"{path.name}: code cells {dirty} have outputs or execution counts; "
                       "clear them before committing (Edit > Clear Outputs of All Cells, or "
                       "`jupyter nbconvert --clear-output --inplace`)")


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_kernelspec_is_rocketbook(path):
    ks = _read(path).metadata.get("kernelspec", {})
    assert ks.get("name") == "rocketbook", (
        f"{path.name}: kernelspec name is {ks.get('name')!r}, must be 'rocketbook'")


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_in_table_of_contents(path):
    globs = _toctree_globs()
    assert any(fnmatch.fnmatchcase(path.stem, g) or g == path.stem for g in globs), (
        f"{path.name} matches no toctree entry {globs} in book/index.md")


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_has_parameters_cell(path):
    cells = [c for c in _read(path).cells
             if c.cell_type == "code" and "parameters" in c.metadata.get("tags", [])]
    assert cells, f"{path.name}: no code cell tagged `parameters`"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_has_learning_objectives(path):
    heads = _headings(_read(path))
    assert any("learning objectives" in h.lower() for h in heads), (
        f"{path.name}: no markdown heading containing 'Learning objectives' (headings: {heads})")


@pytest.mark.parametrize("path", [p for p in NOTEBOOKS if not _is_appendix(p)],
                         ids=[p.name for p in NOTEBOOKS if not _is_appendix(p)])
def test_has_what_to_try(path):
    heads = _headings(_read(path))
    assert any("what to try" in h.lower() for h in heads), (
        f"{path.name}: no markdown heading containing 'What to try' (headings: {heads})")


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_one_title_first(path):
    """The first heading is the page title (one `#`), so the navigation shows it."""
    nb = _read(path)
    first = next((ln for c in nb.cells if c.cell_type == "markdown"
                  for ln in c.source.splitlines() if re.match(r"^#{1,6}\s", ln)), None)
    assert first is not None and re.match(r"^#\s", first), (
        f"{path.name}: the first heading must be a level-1 title, found {first!r}")
