"""The Japanese edition (issue 11; ARCHITECTURE.md, "The reader's edition"), built as `make book-ja`
builds it: the catalogues are complete and in step with the English text, the edition builds
with warnings as errors, its pages declare lang="ja", and its mathematics typesets offline in
headless Chromium."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

import check_catalogues  # tools/check_catalogues.py (conftest puts tools/ on the path)
from conftest import BOOK_DIR, sphinx
from test_browser import VIEWPORT, _math_problems, _outside, _visit

LOCALE_DIR = BOOK_DIR / "locales" / "ja" / "LC_MESSAGES"
BUILD = BOOK_DIR / "_build"
CATALOGUES = sorted(LOCALE_DIR.glob("*.po"))


def test_every_page_has_a_catalogue():
    pages = {p.stem for p in BOOK_DIR.glob("*.ipynb")} | {
        p.stem for p in BOOK_DIR.glob("*.md")}
    assert pages == {p.stem for p in CATALOGUES}, (
        "pages without a catalogue, or catalogues without a page: "
        f"{sorted(pages ^ {p.stem for p in CATALOGUES})}; run `make book-ja`")


@pytest.mark.parametrize("path", CATALOGUES, ids=[p.name for p in CATALOGUES])
def test_catalogue_is_translated_with_its_markup(path):
    count, found = check_catalogues.problems(path)
    assert count > 0, f"{path.name} has no messages"
    assert not found, f"{len(found)} of {count} messages:\n" + "\n".join(found[:20])


def test_the_checker_finds_what_it_checks():
    en = "The jet leaves at {glue:text}`v0:.1f` m/s, see {ref}`Fig. 1 <schematic-fig-1>` and $v^2$."
    good = "噴流は {glue:text}`v0:.1f` m/s で出る（{ref}`図1 <schematic-fig-1>`、$v^2$）。"
    assert check_catalogues.markup(en) == check_catalogues.markup(good)
    for bad in ("噴流は 14.1 m/s で出る（{ref}`図1 <schematic-fig-1>`、$v^2$）。",
                "噴流は {glue:text}`v0:.1f` m/s（{ref}`図1 <fig-3>`、$v^2$）。",
                "噴流は {glue:text}`v0:.1f` m/s（{ref}`図1 <schematic-fig-1>`、$v^3$）。"):
        assert check_catalogues.markup(en) != check_catalogues.markup(bad), bad


@pytest.fixture(scope="module")
def gettext_build():
    """The English text's messages now, read afresh (-E), the chapters' outputs from the
    book's one execution cache (tools/execution.py; in `make test`, filled by nbval). The
    gettext builder cannot share the HTML build's environment (Sphinx refuses: another
    versioning method)."""
    proc = sphinx("-E", "-b", "gettext", str(BOOK_DIR), str(BUILD / "gettext"))
    assert proc.returncode == 0, proc.stdout[-3000:]
    return BUILD / "gettext"


def test_catalogues_are_in_step_with_the_english_text(gettext_build):
    """Every message of the English book has its entry: a changed English sentence is a new
    msgid, and `make book-ja` (sphinx-intl update) is how it reaches the catalogue."""
    from babel.messages import pofile

    stale = []
    for pot in sorted(gettext_build.glob("*.pot")):
        with open(pot, "rb") as f:
            wanted = {m.id for m in pofile.read_po(f) if m.id}
        po = LOCALE_DIR / f"{pot.stem}.po"
        if not po.exists():
            stale.append(f"{pot.stem}: no catalogue")
            continue
        with open(po, "rb") as f:
            have = {m.id for m in pofile.read_po(f) if m.id and not m.fuzzy}
        missing = wanted - have
        if missing:
            stale.append(f"{pot.stem}: {len(missing)} messages not in the catalogue, e.g. "
                         f"{sorted(missing)[0][:80]!r}")
    assert not stale, ("catalogues behind the English text (run `make book-ja`, then "
                       "translate):\n" + "\n".join(stale))


@pytest.fixture(scope="module")
def built_ja():
    proc = sphinx("-b", "html", "-D", "language=ja", str(BOOK_DIR), str(BUILD / "html-ja"))
    return proc, BUILD / "html-ja"


def test_japanese_edition_builds_with_warnings_as_errors(built_ja):
    proc, html = built_ja
    assert proc.returncode == 0, proc.stdout[-4000:]
    assert (html / "index.html").is_file()


def _pages(html: Path) -> list[Path]:
    return sorted(p for p in html.glob("*.html") if p.name not in ("genindex.html",
                                                                    "search.html"))


def test_pages_declare_japanese(built_ja):
    proc, html = built_ja
    assert proc.returncode == 0, proc.stdout[-2000:]
    pages = _pages(html)
    assert len(pages) >= len(CATALOGUES)
    wrong = [p.name for p in pages if '<html lang="ja"' not in p.read_text(encoding="utf-8")]
    assert not wrong, f"pages without lang=\"ja\": {wrong}"
    index = (html / "index.html").read_text(encoding="utf-8")
    assert "学習目標" in (html / "01-water-jet.html").read_text(encoding="utf-8")
    assert "断熱膨張" in index


def test_japanese_math_typesets_offline(built_ja, browser):
    proc, html = built_ja
    assert proc.returncode == 0, proc.stdout[-2000:]
    problems = []
    context = browser.new_context(viewport=VIEWPORT)
    for name in ("index.html", "01-water-jet.html", "04-gas-jet.html", "16-launch-day.html"):
        requests, failed, math, images, console = _visit(browser, (html / name).as_uri(),
                                                         context)
        outside = _outside(requests, "file://")
        if outside:
            problems.append(f"{name}: requests outside the build: {outside}")
        problems += _math_problems(name, math)
        if name != "index.html" and not math["containers"]:
            problems.append(f"{name}: no typeset formula")
    context.close()
    assert not problems, "\n".join(problems)


def test_search_finds_japanese_and_english_words(built_ja):
    """The edition's search index (tools/japanese_search.py): Japanese words as
    TinySegmenter cuts them, the names in the code whole, and no run of text glued into
    one term."""
    proc, html = built_ja
    assert proc.returncode == 0, proc.stdout[-2000:]
    text = (html / "searchindex.js").read_text(encoding="utf-8")
    terms = json.loads(text[text.index("(") + 1:text.rindex(")")])["terms"]
    for word in ("断熱", "膨張", "ロケット", "ペットボトル", "exhaust_velocity", "pressure"):
        assert word in terms, f"{word!r} not in the Japanese edition's search index"
    glued = [t for t in terms if len(t) > 40]
    assert not glued, f"index terms that are not words: {glued[:5]}"


@pytest.mark.parametrize("name", ("02-water-flight", "09-drag-coast", "11-distance",
                                  "17-rocket-designer"))
def test_japanese_live_figures_fly_the_model(built_ja, browser, name):
    """The live figures of the Japanese edition, opened from disk as a reader opens the
    built book: the same checks as the English pages (tests/test_live.py), the words from
    the catalogues (the pressure is a ゲージ圧)."""
    from test_live import check_live_figures

    proc, html = built_ja
    assert proc.returncode == 0, proc.stdout[-2000:]
    page = (html / f"{name}.html").read_text(encoding="utf-8")
    assert "ライブの図の言葉" in page                   # the words list is translated
    check_live_figures(browser, (html / f"{name}.html").as_uri(), {"p0": "ゲージ"})
