"""The live book's scripts, put together for a build or a test: the flight engine and the
page scripts (book/_static/live/), the generated JavaScript of every deriving chapter
(rocketbook/generated/*.js) and the paper's defaults, written from the package
(defaults.js), all under one folder ``live/`` that a page loads as ES modules."""
from __future__ import annotations

import dataclasses
import json
import shutil
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
SOURCE = REPO / "book" / "_static" / "live"
GENERATED = REPO / "rocketbook" / "generated"


def defaults_js() -> str:
    """``defaults.js``: WaterRocket's defaults (the paper's case) and the air's constants,
    from the package, so the page flies the same rocket as ``rb.WaterRocket()``."""
    from rocketbook import paper
    from rocketbook.models.water_rocket import WaterRocket

    paper_fields = {f.name: float(f.default) for f in dataclasses.fields(WaterRocket)
                    if f.name in ("p0", "fill", "p_atm", "bottle_area", "length",
                                  "nozzle_area", "dry_mass", "T0", "gamma", "rho", "g")}
    gas = {k: float(paper.GAS[k]) for k in ("R", "molar_mass")}
    return ("// Written by tools/live.py from rocketbook (WaterRocket's defaults, the\n"
            "// paper's case, and the air's constants). Do not edit.\n"
            f"export const DEFAULTS = {json.dumps(paper_fields, indent=2)};\n"
            f"export const GAS = {json.dumps(gas, indent=2)};\n")


def assemble(target: Path) -> Path:
    """Write ``target/live/`` (flight engine, page scripts, generated/, defaults.js) and
    return it.  Only the generated modules, never a hand-kept copy of them."""
    live = Path(target) / "live"
    if live.exists():
        shutil.rmtree(live)
    (live / "generated").mkdir(parents=True)
    for path in sorted(GENERATED.glob("*.js")):
        shutil.copy2(path, live / "generated" / path.name)
    (live / "defaults.js").write_text(defaults_js(), encoding="utf-8")
    return live
