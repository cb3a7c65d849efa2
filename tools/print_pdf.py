"""Print the single-page HTML book to one PDF with headless Chromium (``make pdf``).

    python tools/print_pdf.py book/_build/singlehtml book/_build/rocketbook.pdf

Serves the built pages on 127.0.0.1 (nothing is fetched from outside: MathJax is in the
build), waits until MathJax has typeset every formula, refuses to print if any formula
failed, then prints A4 with Chromium's own PDF writer; no TeX is needed.  Chromium is
Debian's (``/usr/bin/chromium``, or ``ROCKETBOOK_CHROMIUM``), driven by Playwright.
"""
from __future__ import annotations

import sys
from pathlib import Path

from chromium import ARGS, CHROMIUM, serve

TYPESET_JS = """
async () => {
  const t0 = Date.now();
  while (!(window.MathJax && MathJax.startup && MathJax.startup.promise)) {
    if (Date.now() - t0 > 60000) return {ok: false, why: "MathJax did not start"};
    await new Promise(r => setTimeout(r, 50));
  }
  await MathJax.startup.promise;
  if (MathJax.typesetPromise) await MathJax.typesetPromise();
  await Promise.all([...document.images].map(i => i.complete ? null :
      new Promise(r => { i.onload = r; i.onerror = r; })));
  // print every folded block open (solutions, hidden inputs stay hidden by their tags)
  document.querySelectorAll("details").forEach(d => d.open = true);
  return {ok: true,
          formulas: document.querySelectorAll("mjx-container").length,
          errors: document.querySelectorAll("mjx-merror, merror").length,
          broken: [...document.images].filter(i => !i.naturalWidth).map(i => i.src)};
}
"""


def print_pdf(html_dir: Path, out: Path) -> dict:
    from playwright.sync_api import sync_playwright

    html_dir = Path(html_dir).resolve()
    if not (html_dir / "index.html").is_file():
        raise SystemExit(f"{html_dir}/index.html not found: build it with sphinx -b singlehtml")
    outside = []
    with serve(html_dir) as url, sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=str(CHROMIUM), args=ARGS, headless=True)
        page = browser.new_page()
        base = url + "/"
        page.on("request", lambda r: outside.append(r.url)
                if not r.url.startswith((base, "data:", "blob:", "about:")) else None)
        page.goto(base + "index.html", wait_until="load", timeout=120_000)
        state = page.evaluate(TYPESET_JS)
        if not state["ok"] or state["errors"] or state["broken"] or outside:
            raise SystemExit(f"not printing: {state}, outside requests {outside}")
        page.emulate_media(media="print")
        out.parent.mkdir(parents=True, exist_ok=True)
        page.pdf(path=str(out), format="A4", print_background=True,
                 margin={"top": "15mm", "bottom": "15mm", "left": "12mm",
                         "right": "12mm"},
                 display_header_footer=True, header_template="<span></span>",
                 footer_template='<div style="font-size:8px;width:100%;'
                                 'text-align:center"><span class="pageNumber">'
                                 '</span> / <span class="totalPages"></span></div>')
        browser.close()
    return state


if __name__ == "__main__":
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    state = print_pdf(Path(sys.argv[1]), Path(sys.argv[2]))
    print(f"wrote {sys.argv[2]}: {state['formulas']} formulas typeset, "
          f"{Path(sys.argv[2]).stat().st_size / 1e6:.1f} MB")
