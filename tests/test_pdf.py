"""`make pdf`: the single-page HTML book printed to one PDF by headless Chromium, math
typeset by the build's own MathJax (runs where Chromium is installed, as .ci/run does)."""
from __future__ import annotations

import os
import re
import subprocess
import sys

import pytest

from conftest import BOOK_DIR, REPO_ROOT, chapter_notebooks, english_build

@pytest.fixture(scope="module")
def pdf(chromium_path, tmp_path_factory):
    """Exactly `make pdf`'s two steps: sphinx -b singlehtml (the pages parsed once for it
    and the HTML build; the chapters' outputs from the book's one execution cache), then
    tools/print_pdf.py."""
    single = BOOK_DIR / "_build" / "singlehtml"
    build = english_build("singlehtml", single)
    assert build.returncode == 0, build.stdout[-3000:]
    env = dict(os.environ, PYTHONHASHSEED="0")
    out = tmp_path_factory.mktemp("pdf") / "rocketbook.pdf"
    run = subprocess.run([sys.executable, str(REPO_ROOT / "tools" / "print_pdf.py"),
                          str(single), str(out)], cwd=REPO_ROOT, env=env,
                         capture_output=True, text=True, stdin=subprocess.DEVNULL)
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-3000:]
    return out, run.stdout


def test_pdf_is_written_with_every_chapter_and_its_math(pdf):
    path, report = pdf
    data = path.read_bytes()
    assert data.startswith(b"%PDF-")
    pages = len(re.findall(rb"/Type\s*/Page\b", data))
    assert pages > 2 * len(chapter_notebooks()), f"only {pages} pages"
    formulas = int(re.search(r"(\d+) formulas typeset", report).group(1))
    assert formulas > 100, report


def test_single_page_has_every_chapter(pdf):
    html = (BOOK_DIR / "_build" / "singlehtml" / "index.html").read_text(encoding="utf-8")
    for nb in chapter_notebooks():
        number = nb.stem.split("-")[0].lstrip("0")
        assert re.search(rf"<h[1-3][^>]*>(Appendix )?{re.escape(number)} ·", html), (
            f"{nb.name} not in the single page")


def test_the_only_pictures_printed_are_the_books_figures(pdf):
    """Every raster image in the PDF is one of the book's figures: a box drawn with a drop
    shadow was printed as a blurred JPEG mask per box (1,119 images for 61 figures, two
    thirds of the file; rocketbook.css removes shadows in print)."""
    path, _ = pdf
    html = (BOOK_DIR / "_build" / "singlehtml" / "index.html").read_text(encoding="utf-8")
    figures = len(re.findall(r"<img\b", html))
    rasters = len(re.findall(rb"/Subtype\s*/Image\b", path.read_bytes()))
    assert 0 < rasters <= figures, f"{rasters} raster images printed for {figures} figures"

