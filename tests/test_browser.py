"""The built book in a real headless Chromium (Debian's, driven by Playwright's Python package;
never `playwright install`): math is typeset offline, images load, and no page makes a single
request outside 127.0.0.1."""

from __future__ import annotations

import os
import time
from pathlib import Path
from urllib.parse import urlsplit

import pytest

SCREENSHOT_DIR = os.environ.get("ROCKETBOOK_SCREENSHOTS")  # optional: save a PNG per page

# Wait for MathJax (if the page loads it) to finish typesetting; report what it produced.
MATH_STATE_JS = """
async () => {
  const hasScript = [...document.scripts].some(s => /mathjax/i.test(s.src));
  if (hasScript) {
    const t0 = Date.now();
    while (!(window.MathJax && window.MathJax.startup && window.MathJax.startup.promise)) {
      if (Date.now() - t0 > 30000) break;
      await new Promise(r => setTimeout(r, 50));
    }
    if (window.MathJax && window.MathJax.startup && window.MathJax.startup.promise) {
      await window.MathJax.startup.promise;
      if (MathJax.typesetPromise) await MathJax.typesetPromise();
    }
  }
  return {
    hasScript,
    loaded: !!(window.MathJax && window.MathJax.version),
    version: window.MathJax && window.MathJax.version || null,
    mathSources: document.querySelectorAll('.math, .tex2jax_process, .text_latex').length,
    containers: document.querySelectorAll('mjx-container').length,
    errors: document.querySelectorAll('merror, mjx-merror, [data-mjx-error]').length,
    errorText: [...document.querySelectorAll('mjx-merror, merror, [data-mjx-error]')]
                 .slice(0, 3).map(e => e.getAttribute('data-mjx-error') || e.textContent),
  };
}
"""

IMAGES_JS = """
async () => {
  const imgs = [...document.images];
  await Promise.all(imgs.map(i => i.complete ? null :
      new Promise(r => { i.addEventListener('load', r); i.addEventListener('error', r); })));
  return imgs.map(i => ({src: i.currentSrc || i.src, w: i.naturalWidth}));
}
"""


@pytest.fixture(scope="module")
def server(built_html):
    from chromium import serve  # tools/chromium.py

    with serve(built_html.html) as url:
        yield url


VIEWPORT = {"width": 1280, "height": 900}
SETTLE_S = 0.3      # no request in flight for this long: the page is done loading
SETTLE_TIMEOUT_S = 30.0


def _settle(page, pending) -> list[str]:
    """Wait until no request is in flight for SETTLE_S; return those still pending.

    Our own count of requests (started minus finished or failed), not Playwright's
    "networkidle": that lifecycle event is documented as discouraged and timed out once in
    CI on a page whose every request had finished (stop 13).
    """
    deadline = time.monotonic() + SETTLE_TIMEOUT_S
    quiet_since = time.monotonic()
    while time.monotonic() < deadline:
        if pending:
            quiet_since = time.monotonic()
        elif time.monotonic() - quiet_since >= SETTLE_S:
            return []
        page.wait_for_timeout(50)
    return sorted(r.url for r in pending)


def _visit(browser, url, context=None):
    """Open url in a fresh context, or a new page of `context`; return (requests, failed,
    math state, images, console).

    `failed` also lists requests still in flight SETTLE_TIMEOUT_S after the page loaded.
    A shared context serves what an earlier page loaded from its cache, as a reader's
    browser does; nothing a check looks for is cached: a request that failed, or one
    outside the server, is never stored.
    """
    own = context is None
    if own:
        context = browser.new_context(viewport=VIEWPORT)
    page = context.new_page()
    requests, failed, console = [], [], []
    pending = set()

    def started(r):
        requests.append(r.url)
        pending.add(r)

    def failed_(r):
        pending.discard(r)
        failed.append(f"{r.url} ({r.failure})")

    page.on("request", started)
    page.on("requestfinished", lambda r: pending.discard(r))
    page.on("requestfailed", failed_)
    page.on("console", lambda m: console.append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: console.append(str(e)))
    try:
        page.goto(url, wait_until="load", timeout=60_000)
        math = page.evaluate(MATH_STATE_JS)
        images = page.evaluate(IMAGES_JS)
        failed += [f"{u} (still pending after {SETTLE_TIMEOUT_S:.0f} s)"
                   for u in _settle(page, pending)]
        if SCREENSHOT_DIR:
            Path(SCREENSHOT_DIR).mkdir(parents=True, exist_ok=True)
            name = Path(urlsplit(url).path).stem or "index"
            page.screenshot(path=str(Path(SCREENSHOT_DIR) / f"{name}.png"), full_page=True)
    finally:
        (context if own else page).close()
    return requests, failed, math, images, console


def _page_names(built):
    return [p.relative_to(built.html).as_posix() for p in built.pages()]


def _outside(requests, allowed_prefix):
    return [u for u in requests
            if not (u.startswith(allowed_prefix) or u.startswith("data:")
                    or u.startswith("blob:") or u.startswith("about:"))]


def _math_problems(name, math) -> list[str]:
    out = []
    if math["errors"]:
        out.append(f"{name}: MathJax errors {math['errorText']}")
    if math["mathSources"]:
        if not math["hasScript"]:
            out.append(f"{name}: has math but no MathJax script")
        elif not math["loaded"]:
            out.append(f"{name}: MathJax script did not load")
        elif not math["containers"]:
            out.append(f"{name}: math present but no mjx-container")
    return out


def _check_math(name, math):
    problems = _math_problems(name, math)
    assert not problems, "\n".join(problems)


def test_pages_in_chromium(built_html, server, browser):
    problems = []
    pages = _page_names(built_html)
    assert pages, "the build has no pages"
    from playwright.sync_api import Error as PlaywrightError

    context = browser.new_context(viewport=VIEWPORT)
    for name in pages:
        try:
            requests, failed, math, images, console = _visit(browser, f"{server}/{name}",
                                                             context)
        except PlaywrightError as e:  # name the page, and go on to check the others
            problems.append(f"{name}: {type(e).__name__}: {str(e).splitlines()[0]}")
            continue
        outside = _outside(requests, "http://127.0.0.1:")
        if outside:
            problems.append(f"{name}: requests outside 127.0.0.1: {outside}")
        local_failed = [f for f in failed if f.startswith("http://127.0.0.1:")]
        if local_failed:
            problems.append(f"{name}: failed requests: {local_failed}")
        problems += _math_problems(name, math)
        broken = [i["src"] for i in images if not i["w"]]
        if broken:
            problems.append(f"{name}: images that did not load (naturalWidth 0): {broken}")
    context.close()
    assert not problems, "\n".join(problems)


def test_index_over_file_url_typesets_math(built_html, browser):
    index = built_html.page("index").resolve()
    requests, failed, math, images, console = _visit(browser, index.as_uri())
    outside = _outside(requests, "file://")
    assert not outside, f"index.html over file:// made outside requests: {outside}"
    _check_math("index.html (file://)", math)
    # The preface itself may have no math; then typeset the first chapter that has some.
    if not math["mathSources"]:
        for p in built_html.pages():
            if 'class="math' in p.read_text(encoding="utf-8"):
                requests, failed, math, images, console = _visit(browser, p.resolve().as_uri())
                assert not _outside(requests, "file://")
                _check_math(f"{p.name} (file://)", math)
                assert math["containers"] > 0
                break


FONT_STATE_JS = """
async () => {
  await document.fonts.ready;
  const faces = [...document.fonts].filter(f => f.family.replace(/"/g, '') === 'IPAexGothic');
  return {declared: faces.length, loaded: faces.filter(f => f.status === 'loaded').length,
          text: document.body.innerText.includes('断熱膨張')};
}
"""


def test_japanese_text_uses_the_books_own_font(built_html, server, browser):
    """The preface quotes the paper's title in Japanese: the browser loads IPAexGothic from
    the build (conf.py, _static/rocketbook.css), not a system font that may be missing (it
    was: the headless Chromium here drew empty boxes)."""
    context = browser.new_context()
    page = context.new_page()
    fonts = []
    page.on("requestfinished", lambda r: fonts.append(r.url) if r.url.endswith(".ttf") else None)
    try:
        page.goto(f"{server}/index.html", wait_until="load", timeout=60_000)
        state = page.evaluate(FONT_STATE_JS)
    finally:
        context.close()
    assert state["text"], "the preface no longer quotes the paper's Japanese title"
    assert state["declared"] >= 1, "no @font-face for IPAexGothic on the page"
    assert state["loaded"] >= 1, f"IPAexGothic declared but not loaded: {state}"
    assert any(u.endswith("/_static/fonts/ipaexg.ttf") for u in fonts), fonts


LIVE_PAGES = ("02-water-flight", "09-drag-coast", "11-distance", "17-rocket-designer")


@pytest.mark.parametrize("name", LIVE_PAGES)
def test_live_figures_fly_the_model(built_html, server, browser, name):
    """Each chapter's live figure in the page: every control moved, every shown result
    to 1e-6 of the Python model (tests/test_live.py's check)."""
    from test_live import check_live_figures

    check_live_figures(browser, f"{server}/{name}.html", {"p0": "gauge"})
