"""The schematics (rocketbook.teaching.schematics): each labels every symbol its figure needs, written
as the equations write it, is a self-contained SVG, and is shown in the chapter where its
symbols are introduced, with the text referring to it."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET

import nbformat
import pytest
import sympy as sp

from conftest import BOOK_DIR
from rocketbook.teaching import schematics
from rocketbook.symbolic import symbols as s

# What each figure must label: the paper's figure captions and the equations they serve.
REQUIRED = {
    "fig-1": [s.S1, s.L, s.x, s.S, s.P, s.T, s.P_A, s.v, s.rho],
    "fig-2": [s.X, s.V, s.v, s.M, s.g, s.rho, s.S],
    "fig-9": ["S_A", "S_B", "v_A", "v_B", "P_A", "P_B", r"\rho_A", r"\rho_B", "E_A", "E_B"],
    "fig-10": [s.V0, s.P, s.rho, s.T, s.n, s.S, s.v, s.P_e, s.rho_e, s.T_e, s.P_A],
    "flight-phases": [s.L_t, s.X, s.theta],
    "forces-in-flight": [s.F, s.D, s.V, s.M, s.g, s.theta, s.C_D, s.A, s.rho_a],
}
CHAPTER = {"fig-1": "01-water-jet", "fig-2": "02-water-flight",
           "fig-9": "03-compressible-bernoulli", "fig-10": "04-gas-jet",
           "flight-phases": "08-air-pulse", "forces-in-flight": "09-drag-coast"}


def test_every_schematic_is_checked():
    assert set(schematics.ALL) == set(REQUIRED) == set(CHAPTER)


@pytest.mark.parametrize("name", sorted(REQUIRED))
def test_labels_every_symbol(name):
    drawn = schematics.ALL[name]()
    missing = [schematics.tex(x) for x in REQUIRED[name]
               if schematics.tex(x) not in drawn.labels]
    assert not missing, f"{name} does not label {missing} (it labels {drawn.labels})"


def test_labels_are_the_equations_tex():
    assert schematics.tex(s.S1) == sp.latex(s.S1) == "S_{1}"
    assert schematics.tex(s.rho_e) == r"\rho_{e}"


@pytest.mark.parametrize("name", sorted(REQUIRED))
def test_is_a_self_contained_svg(name):
    text = schematics.svg_text(schematics.ALL[name]())
    root = ET.fromstring(text.encode())
    assert root.tag.endswith("svg")
    assert not re.search(r"(href|src)=\"(https?:)?//", text), "external reference"
    assert "<image" not in text, "raster image inside a schematic"
    assert text == schematics.svg_text(schematics.ALL[name]()), "not reproducible"


def test_bad_angles_are_refused():
    for fn in (schematics.flight_phases, schematics.forces_in_flight):
        for bad in (0.0, -10.0, 95.0):
            with pytest.raises(ValueError, match="angle_deg"):
                fn(bad)


@pytest.mark.parametrize("name", sorted(CHAPTER))
def test_shown_and_referred_to_in_its_chapter(name):
    nb = nbformat.read(BOOK_DIR / f"{CHAPTER[name]}.ipynb", as_version=4)
    code = "\n".join(c.source for c in nb.cells if c.cell_type == "code")
    text = "\n".join(c.source for c in nb.cells if c.cell_type == "markdown")
    fn = schematics.ALL[name].__name__
    assert f"schematics.{fn}(" in code, f"{CHAPTER[name]} does not draw {fn}"
    assert re.search(rf":name:\s*schematic-{name}\b", text), (
        f"{CHAPTER[name]} has no figure named schematic-{name}")
    assert re.search(rf"\{{(ref|numref)\}}`[^`]*schematic-{name}>?`", text), (
        f"{CHAPTER[name]}'s text never refers to schematic-{name}")
