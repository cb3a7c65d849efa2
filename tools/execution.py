"""The book's one execution cache, and what may go into it.

Every builder (`make book`, `make book-ja`, `make pdf`) and `make test` share one cache of
executed chapters (jupyter-cache, as MyST-NB's `nb_execution_mode = "cache"` uses it):
`book/_build/.jupyter_cache/<fingerprint>/`.  The fingerprint (tools/kernel.py) hashes what
decides a chapter's outputs besides its cells (the kernel's environment, the pinned
packages, the package's code and data), so outputs made by other code or in another
environment are never served: they sit under another fingerprint, and are pruned.

Nothing enters the cache that the build would refuse.  `undrawn_figures` names each output
that shows a Matplotlib figure as text ("<Figure size 640x480 with 1 Axes>") instead of an
image, which is what a kernel under a non-inline backend (a caller's `MPLBACKEND=Agg`) makes
of a displayed or glued figure.  book/conf.py refuses such a chapter and evicts it from the
cache; tests/execution_cache.py fails the nbval cell that made it and does not cache it.
"""

from __future__ import annotations

import contextlib
import fcntl
import re
import shutil
import sys
from pathlib import Path

# jsonschema, which nbformat imports in every process that reads a notebook (each pytest
# worker, each Sphinx build), imports rfc3987_syntax for the "iri" string format, and that
# import compiles an Earley grammar: 1.9 s per process here.  No notebook schema uses the
# format; without the module jsonschema leaves it unchecked, as when it is not installed.
# (pytest imports this module, through tests/execution_cache.py, before nbval; book/conf.py
# before MyST-NB.)
sys.modules.setdefault("rfc3987_syntax", None)

from kernel import fingerprint

CACHE_ROOT = Path("_build") / ".jupyter_cache"   # relative to the book's source directory

_FIGURE_TEXT = re.compile(r"^<(Sub)?Figure size [\d.]+x[\d.]+ with \d+ Axes>$")
_IMAGES = ("image/png", "image/svg+xml", "image/jpeg", "application/pdf")


def cache_dir(book_dir: Path) -> Path:
    """This environment's execution cache for the book in book_dir; other fingerprints'
    caches beside it are removed (never served, so only taking space)."""
    root = Path(book_dir).resolve() / CACHE_ROOT
    here = root / fingerprint()
    if root.is_dir():
        for other in root.iterdir():
            if other.name.split(".")[0] == here.name:
                continue
            if other.is_dir():
                shutil.rmtree(other, ignore_errors=True)
            else:
                other.unlink(missing_ok=True)
    return here


def figure_texts(cell) -> list[str]:
    """The outputs of one executed code cell that show a figure as text, not an image."""
    found = []
    for out in cell.get("outputs", []):
        # a figure glued with display=False has its types prefixed (MyST-NB's GLUE_PREFIX)
        prefix = out.get("metadata", {}).get("scrapbook", {}).get("mime_prefix", "")
        data = {key.removeprefix(prefix): value for key, value in out.get("data", {}).items()}
        text = data.get("text/plain", "")
        text = ("".join(text) if isinstance(text, list) else text).strip()
        if _FIGURE_TEXT.match(text) and not any(m in data for m in _IMAGES):
            found.append(text)
    return found


def describe(number: int, cell, text: str) -> str:
    """'code cell N ('first line of its source'): <Figure size ...>'."""
    first = cell.source.strip().splitlines()[:1]
    return f"code cell {number} ({(first[0][:60] if first else '')!r}): {text}"


def undrawn_figures(nb) -> list[str]:
    """Each output of the executed notebook nb that shows a figure as text, not an image,
    described by `describe` (N counts code cells from 1, as nbval's 'Cell N-1' does)."""
    code = [c for c in nb.cells if c.cell_type == "code"]
    return [describe(number, cell, text)
            for number, cell in enumerate(code, 1) for text in figure_texts(cell)]


def refusal(chapter: str, problems: list[str]) -> str:
    """The error message for a chapter whose figures did not appear."""
    return (f"{chapter}: {len(problems)} figure(s) not drawn, shown as text instead of an "
            "image; the kernel did not use the inline backend (is MPLBACKEND set by "
            "something other than tools/kernel.py?):\n  " + "\n  ".join(problems))


def store(cache_path: Path, nb, uri: Path, seconds: float) -> int:
    """Put an executed notebook into the cache, as MyST-NB itself would after executing
    it; returns the record's id.  The caller has checked it with `undrawn_figures`."""
    from jupyter_cache import get_cache
    from jupyter_cache.base import CacheBundleIn

    with _locked(cache_path):
        cache = get_cache(str(cache_path))
        record = cache.cache_notebook_bundle(
            CacheBundleIn(nb, str(uri), data={"execution_seconds": seconds}),
            check_validity=False, overwrite=True)
        return record.pk


def evict(cache_path: Path, nb) -> bool:
    """Remove the cached execution matching nb's code, if any (True if one was removed)."""
    from jupyter_cache import get_cache

    with _locked(cache_path):
        cache = get_cache(str(cache_path))
        try:
            record = cache.match_cache_notebook(nb)
        except KeyError:
            return False
        cache.remove_cache(record.pk)
        return True


@contextlib.contextmanager
def _locked(cache_path: Path):
    """One writer at a time (the two workers of `make test` store chapters concurrently)."""
    cache_path = Path(cache_path)
    cache_path.parent.mkdir(parents=True, exist_ok=True)
    with open(cache_path.parent / f"{cache_path.name}.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        yield
