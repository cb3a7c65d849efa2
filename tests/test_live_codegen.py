"""The generated JavaScript (rocketbook/generated/*.js, the live book's physics) against the
generated NumPy code: every function evaluated in headless Chromium at random points, to
1e-12 relative."""
from __future__ import annotations

import importlib
import inspect
from pathlib import Path

import numpy as np
import pytest

GENERATED = Path(__file__).resolve().parent.parent / "rocketbook" / "generated"
MODULES = sorted(p.stem for p in GENERATED.glob("*.js"))
DRAWS = 300          # random points per function
ENOUGH = 40          # of them with a finite NumPy value, or the check compared too little
RTOL = 1e-12

EVALUATE = """
async ([src, name, rows]) => {
  const mod = await import(src);
  return rows.map(row => mod[name](row));
}
"""


@pytest.fixture(scope="module")
def generated_page(browser):
    from chromium import serve  # tools/chromium.py

    with serve(GENERATED) as url:
        page = browser.new_page()
        errors = []
        page.on("pageerror", lambda e: errors.append(str(e)))
        page.goto(url + "/")
        yield page, url, errors
        page.close()


def _draw(names, rng):
    # gamma above 1 (the functions divide by gamma - 1); every other argument positive
    # and of order one, in any order, so that both sides of each square root are drawn
    return {n: (rng.uniform(1.05, 1.8, DRAWS) if n == "gamma" else
                rng.uniform(0.05, 3.0, DRAWS)) for n in names}


@pytest.mark.parametrize("module", MODULES)
def test_javascript_agrees_with_numpy(generated_page, module):
    page, url, errors = generated_page
    mod = importlib.import_module(f"rocketbook.generated.{module}")
    rng = np.random.default_rng(sum(map(ord, module)))
    for name in mod.__all__:
        fn = getattr(mod, name)
        names = list(inspect.signature(fn).parameters)
        cols = _draw(names, rng)
        with np.errstate(all="ignore"):
            want = np.broadcast_to(np.asarray(fn(**cols), dtype=float), (DRAWS,))
        rows = [{n: float(cols[n][i]) for n in names} for i in range(DRAWS)]
        got = np.array(page.evaluate(EVALUATE, [f"{url}/{module}.js", name, rows]),
                       dtype=float)
        finite = np.isfinite(want)
        assert finite.sum() >= ENOUGH, f"{module}.{name}: only {finite.sum()} finite draws"
        assert np.array_equal(np.isnan(got), np.isnan(want)), f"{module}.{name}: NaN differs"
        rel = np.abs(got[finite] - want[finite]) / np.maximum(np.abs(want[finite]), 1e-300)
        worst = int(np.argmax(rel))
        assert rel[worst] <= RTOL, (f"{module}.{name}: JS {got[finite][worst]!r} against "
                                    f"NumPy {want[finite][worst]!r}")
    assert not errors
