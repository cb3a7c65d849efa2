"""The HTML book: it builds with warnings as errors, every page is there, no page shows error
output, every image is present, and nothing is loaded from outside."""

from __future__ import annotations

import os
import re
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlsplit

import pytest

from conftest import BOOK_DIR, chapter_notebooks

LOCAL_HOSTS = {"localhost", "127.0.0.1", "::1", "[::1]"}
# Tags whose URL attributes the browser fetches by itself (anchors are followed only on click).
FETCHED = {
    "script": ("src",),
    "link": ("href",),
    "img": ("src", "srcset"),
    "iframe": ("src",),
    "source": ("src", "srcset"),
    "video": ("src", "poster"),
    "audio": ("src",),
    "embed": ("src",),
    "object": ("data",),
    "input": ("src",),
}


class _Page(HTMLParser):
    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.fetched: list[tuple[str, str]] = []  # (tag, url)
        self.imgs: list[str] = []
        self.anchors: list[str] = []
        self.error_blocks: list[str] = []
        self.scripts: list[str] = []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        for attr in FETCHED.get(tag, ()):
            val = a.get(attr)
            if not val:
                continue
            urls = [u.strip().split()[0] for u in val.split(",") if u.strip()] \
                if attr == "srcset" else [val]
            self.fetched += [(tag, u) for u in urls]
        if tag == "img" and a.get("src"):
            self.imgs.append(a["src"])
        if tag == "script" and a.get("src"):
            self.scripts.append(a["src"])
        if tag == "a" and a.get("href"):
            self.anchors.append(a["href"])
        classes = set((a.get("class") or "").split())
        # myst-nb marks a cell's error output "output traceback", its stderr "output stderr".
        if "output" in classes and classes & {"traceback", "stderr", "error"}:
            self.error_blocks.append(" ".join(sorted(classes)))


def _parse(path: Path) -> tuple[_Page, str]:
    text = path.read_text(encoding="utf-8")
    p = _Page()
    p.feed(text)
    return p, text


def _is_external(url: str) -> bool:
    parts = urlsplit(url)
    if url.startswith("//"):
        return True
    if parts.scheme in ("http", "https", "ws", "wss", "ftp"):
        return (parts.hostname or "") not in LOCAL_HOSTS
    return False


def _page_ids(built):
    return [p.relative_to(built.html).as_posix() for p in built.pages()]


def test_build_succeeds_with_warnings_as_errors(built_book):
    problems = [ln for ln in built_book.log.splitlines()
                if re.search(r"WARNING|ERROR|CRITICAL|Exception|Error:", ln)
                and "[IPKernelApp]" not in ln]
    assert built_book.returncode == 0, (
        f"sphinx -W --keep-going failed (exit {built_book.returncode}); problems:\n"
        + "\n".join(problems[-60:]) + "\n--- log tail ---\n"
        + "\n".join(built_book.log.splitlines()[-30:]))


@pytest.mark.parametrize(
    "source",
    ["index.md"] + [p.name for p in chapter_notebooks()],
)
def test_every_source_has_a_page(built_html, source):
    page = built_html.page(Path(source).stem)
    assert page.is_file(), f"no HTML page for book/{source} (expected {page})"


def test_every_chapter_is_in_the_navigation(built_html):
    index, _ = _parse(built_html.page("index"))
    linked = {urlsplit(h).path for h in index.anchors}
    missing = [nb.name for nb in chapter_notebooks(built_html.source)
               if f"{nb.stem}.html" not in linked]
    assert not missing, f"not linked from the book's index/navigation: {missing}"


def test_no_page_shows_error_output(built_html):
    bad = {}
    for page in built_html.pages():
        parsed, text = _parse(page)
        found = list(parsed.error_blocks)
        for marker in ("Traceback (most recent call last)", "CellExecutionError"):
            if marker in text:
                found.append(marker)
        if found:
            bad[page.name] = found
    assert not bad, f"pages with error or stderr output: {bad}"


def test_no_link_is_empty(built_html):
    """Every cross-reference shows its text (MyST-Parser 5.2.0 dropped the text of the V&V
    page's 89 links to chapter headings: book/conf.py, _explicit_link_text)."""
    empty = {}
    for page in built_html.pages():
        n = len(re.findall(r'<span class="std std-(?:ref|doc)">\s*</span>',
                           page.read_text(encoding="utf-8")))
        if n:
            empty[page.name] = n
    assert not empty, f"links with no text: {empty}"


def test_every_image_resolves(built_html):
    missing = []
    for page in built_html.pages():
        parsed, _ = _parse(page)
        for src in parsed.imgs:
            if src.startswith("data:"):
                continue
            if _is_external(src):
                missing.append(f"{page.name}: external image {src}")
                continue
            target = (page.parent / unquote(urlsplit(src).path)).resolve()
            if not target.is_file() or target.stat().st_size == 0:
                missing.append(f"{page.name}: {src}")
    assert not missing, "images that do not resolve to a file:\n" + "\n".join(missing)


def test_no_outside_resources(built_html):
    outside = []
    for page in built_html.pages():
        parsed, text = _parse(page)
        outside += [f"{page.name}: <{tag}> {url}" for tag, url in parsed.fetched
                    if _is_external(url)]
        for m in re.finditer(r"@import\s+(?:url\()?\s*['\"]?((?:https?:)?//[^'\")\s]+)", text):
            if _is_external(m.group(1)):
                outside.append(f"{page.name}: @import {m.group(1)}")
    css_url = re.compile(r"""(?:url\(\s*['"]?|@import\s+['"])((?:https?:)?//[^'")\s]+)""")
    for css in (built_html.html / "_static").rglob("*.css"):
        for m in css_url.finditer(css.read_text(encoding="utf-8", errors="replace")):
            if _is_external(m.group(1)):
                outside.append(f"_static/{css.relative_to(built_html.html / '_static')}: "
                               f"{m.group(1)}")
    assert not outside, "resources loaded from outside the build:\n" + "\n".join(outside)


def test_mathjax_is_served_from_the_build(built_html):
    pages_with_math = 0
    for page in built_html.pages():
        parsed, text = _parse(page)
        mathjax = [s for s in parsed.scripts if "mathjax" in s.lower()]
        if 'class="math' not in text and not mathjax:
            continue
        pages_with_math += 1
        assert mathjax, f"{page.name} has math but loads no MathJax"
        for src in mathjax:
            assert not _is_external(src), f"{page.name} loads MathJax from outside: {src}"
            target = (page.parent / unquote(urlsplit(src).path)).resolve()
            assert target.is_file(), f"{page.name}: MathJax {src} missing from the build"
    assert pages_with_math or not chapter_notebooks(BOOK_DIR), "no page has any math"


def _drawn_figures(cell) -> int:
    """Images a cell shows on the page (glued values are shown by their glue figure)."""
    return sum(1 for out in cell.get("outputs", [])
               if out.get("output_type") in ("display_data", "execute_result")
               and "scrapbook" not in out.get("metadata", {})
               and {"image/png", "image/svg+xml", "image/jpeg"} & set(out.get("data", {})))


def test_every_figure_has_a_caption(built_html):
    """A student reads a figure by its caption: every image a chapter's cell shows carries
    one (MyST-NB's `mystnb.figure` cell metadata), and a captioned cell shows one image."""
    import nbformat

    executed = built_html.html.parent / "jupyter_execute" / built_html.html.name
    notebooks = sorted(executed.glob("*.ipynb"))
    assert notebooks, f"no executed notebooks in {executed}"
    missing, crowded = [], []
    for path in notebooks:
        nb = nbformat.read(path, as_version=4)
        for i, cell in enumerate(nb.cells):
            tags = set(cell.metadata.get("tags", []))
            if cell.cell_type != "code" or tags & {"remove-output", "remove-cell"}:
                continue
            n = _drawn_figures(cell)
            figure = cell.metadata.get("mystnb", {}).get("figure", {})
            if n and not figure.get("caption"):
                missing.append(f"{path.stem} cell {i}")
            if n > 1 and figure:
                crowded.append(f"{path.stem} cell {i} ({n} images)")
    assert not missing, f"figures without a caption: {missing}"
    assert not crowded, f"captioned cells showing more than one image: {crowded}"


def _expected_figures(nb) -> tuple[list[str], int]:
    """What a chapter's source asks to be drawn: the labels of its figures (a code cell's
    `mystnb.figure.name`, a `{glue:figure}`'s `:name:`), and how many figures in all (every
    captioned code cell and every glue figure)."""
    labels, count = [], 0
    for cell in nb.cells:
        if cell.cell_type == "code":
            if set(cell.metadata.get("tags", [])) & {"remove-output", "remove-cell"}:
                continue
            figure = cell.metadata.get("mystnb", {}).get("figure", {})
            if figure:
                count += 1
                labels += [figure["name"]] if figure.get("name") else []
        elif cell.cell_type == "markdown":
            for m in re.finditer(r"```\{glue:figure\}\s*(\S+)((?:\n:[^\n]*)*)", cell.source):
                count += 1
                labels += re.findall(r":name:\s*(\S+)", m.group(2))
    return labels, count


def test_every_figure_is_drawn_whatever_the_shell_asks(built_html):
    """The run started every kernel and build with MPLBACKEND=Agg (tests/conftest.py), which
    used to leave the chapters' figures undrawn: every figure a chapter asks for is an
    image on its page, and no executed chapter shows a figure as text."""
    import nbformat
    from docutils.nodes import make_id

    import execution  # tools/

    assert os.environ.get("MPLBACKEND") == "Agg", "the hostile shell of this test is gone"
    problems = []
    for source in chapter_notebooks(built_html.source):
        labels, count = _expected_figures(nbformat.read(source, as_version=4))
        page = built_html.page(source.stem).read_text(encoding="utf-8")
        figures = re.findall(r"<figure\b.*?</figure>", page, re.S)
        drawn = [f for f in figures if re.search(r"<img\b|<svg\b", f)]
        for label in labels:
            anchor = make_id(label)     # as docutils writes it: lower case
            match = [f for f in figures if re.search(rf'\bid="{re.escape(anchor)}"', f)]
            if not match or not re.search(r"<img\b|<svg\b", match[0]):
                problems.append(f"{source.name}: figure {label!r} not drawn")
        if len(drawn) < count:
            problems.append(f"{source.name}: {len(drawn)} figures drawn of {count}")
        if "&lt;Figure size" in page:
            problems.append(f"{source.name}: a figure shown as text")
        executed = (built_html.html.parent / "jupyter_execute" / built_html.html.name
                    / source.name)
        problems += [f"{source.name}: {p}" for p in
                     execution.undrawn_figures(nbformat.read(executed, as_version=4))]
    assert not problems, "\n".join(problems)


def test_the_build_ran_no_chapter_this_run_had_executed(built_book, request):
    """`make test` executes each chapter once: nbval's run of it fills the execution cache
    (tests/execution_cache.py), and the build, scheduled after every chapter, renders from
    it.  A chapter the build executes again is one nbval's run did not cache."""
    ran = {Path(str(item.fspath)).name for item in request.session.items
           if str(item.fspath).endswith(".ipynb")}
    if not ran:
        pytest.skip("this run executed no chapter under nbval")
    again = sorted(name for name in ran if re.search(
        rf"{re.escape(name)}: Executing notebook", built_book.log))
    assert not again, f"chapters executed twice (by nbval, then by the build): {again}"


def test_no_page_shows_where_the_book_was_built(built_html, repo_root):
    """A cell's stray output (a returned path) would print the build machine's own paths
    on the reader's page, and make the page differ from one checkout to the next."""
    shown = [page.name for page in built_html.pages()
             if str(repo_root) in page.read_text(encoding="utf-8")]
    assert not shown, f"pages that print the checkout's path ({repo_root}): {shown}"
