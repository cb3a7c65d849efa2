"""`make bench`'s browser lines: chapter 17's live designer in headless Chromium.

The designer's page is put together as the book does it (tools/live.py, the chapter's
parameters cell, rocketbook.teaching.live), so no build of the book is needed; prints the
median of one redraw (the six controls' flight and the apex-against-fill curve, the charts
drawn) at the opening design and over random designs, and of one flight, against the
Python model's flight of the same design measured in the same run."""
from __future__ import annotations

import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import live  # noqa: E402
from chromium import ARGS, CHROMIUM, serve  # noqa: E402

REPO = Path(__file__).resolve().parent.parent
CHAPTER = REPO / "book" / "17-rocket-designer.ipynb"
REDRAWS = 21


def main() -> None:
    import rocketbook as rb
    from rocketbook.teaching import live as controls

    p = live.chapter_parameters(CHAPTER)
    base, opening = controls.designer_design(
        **{k: p[k] for k in controls.DESIGNER_PARAMETERS})
    html = controls.designer_html(base, opening, controls.designer_fills(p["n_fills"]))
    from playwright.sync_api import sync_playwright

    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        live.assemble(root / "_static")
        vendor = REPO / "book" / "_static" / "vendor"
        shutil.copytree(vendor, root / "_static" / "vendor")
        (root / "designer.html").write_text(
            '<!doctype html><meta charset="utf-8"><link rel="icon" href="data:,">'
            f"<body style='width:1000px'>{html}</body>", encoding="utf-8")
        with serve(root) as url, sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=str(CHROMIUM), args=ARGS,
                                         headless=True)
            page = browser.new_page(viewport={"width": 1280, "height": 900})
            page.goto(f"{url}/designer.html")
            page.wait_for_selector(".rb-live[data-redraws]")
            # one redraw timed to the end of the charts' drawing (uPlot commits its
            # drawing after the call, in a microtask: the timer waits past it), at the
            # opening design and at random designs across the controls
            redraw = page.evaluate("""async ([n, seed]) => {
                const root = document.querySelector('.rb-live');
                const inputs = [...root.querySelectorAll('input[data-option]')];
                let x = seed;
                const random = () => (x = (x * 16807) % 2147483647) / 2147483647;
                const time = async () => {
                  const t0 = performance.now();
                  root.rocketbookRedraw();
                  await new Promise(r => setTimeout(r, 0));
                  return performance.now() - t0;
                };
                const opening = [], random_designs = [];
                for (let i = 0; i < n; i++) opening.push(await time());
                for (let i = 0; i < n; i++) {
                  for (const input of inputs) {
                    const lo = Number(input.min), hi = Number(input.max);
                    const step = Number(input.step);
                    input.value = String(lo + Math.round(random() * (hi - lo) / step) * step);
                  }
                  random_designs.push(await time());
                }
                return { opening, random_designs };
            }""", [REDRAWS, 12345])
            one = page.evaluate("""([o, n]) => {
                const out = [];
                for (let i = 0; i < n; i++) {
                  const t0 = performance.now(); window.rocketbook.fly(o);
                  out.push(performance.now() - t0);
                }
                return out;
            }""", [{**base, **opening}, 200])
            browser.close()
    rocket = rb.WaterRocket(**base, **opening)
    py = []
    for _ in range(21):
        t0 = time.perf_counter()
        rocket.fly()
        py.append((time.perf_counter() - t0) * 1e3)
    med = statistics.median
    at_open, across = redraw["opening"], redraw["random_designs"]
    worst = max(at_open + across)
    print(f"live designer redraw, charts drawn (Chromium, {len(opening)} controls, "
          f"{p['n_fills']} fills): median {med(at_open):.1f} ms at the opening design, "
          f"{med(across):.1f} ms over {len(across)} random designs (slowest {worst:.1f} ms); "
          f"target < 50 ms median: {'met' if max(med(at_open), med(across)) < 50 else 'NOT MET'}")
    print(f"live fly() of the opening design: median {med(one):.2f} ms in the page; "
          f"rb.WaterRocket(...).fly() in this run {med(py):.2f} ms "
          f"(ratio {med(py) / med(one):.1f}x)")


if __name__ == "__main__":
    main()
