"""Shared fixtures.

- `repo_root`, `book_dir`: paths.
- `notebooks`: the book's chapter notebooks (`book/*.ipynb`, sorted).
- `built_book`: builds the HTML book once per test session, exactly as `make book` does
  (`sphinx -W --keep-going -b html book book/_build/html`, so a later `make book` reuses the
  execution cache), and returns a `BuiltBook` (html dir, exit code, log). The build itself is
  asserted by tests/test_book.py; other tests that only need the pages use `built_html`,
  which fails at once if the build failed.

`ROCKETBOOK_BOOK_DIR` points all of this at another Sphinx source dir (used to test the
infrastructure on a throwaway copy of the book).
"""

from __future__ import annotations

import dataclasses
import fcntl
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest
from hypothesis import settings as _hypothesis_settings

# Property tests (tests/test_properties.py): `ci`, the default, is what `make test` runs, a
# fixed derandomized set of examples (a red run reproduces); `fuzz` (`make fuzz`) many more,
# random, with hypothesis' example database in .hypothesis/ to replay what it finds.
_hypothesis_settings.register_profile("ci", max_examples=200, derandomize=True, database=None,
                                      print_blob=True)
_hypothesis_settings.register_profile("fuzz", max_examples=5000, print_blob=True)
_hypothesis_settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))

# As the Makefile does, for runs of plain `pytest` too (kernels started by nbval inherit these).
os.environ.setdefault("PYTHONHASHSEED", "0")
os.environ.setdefault("JUPYTER_PREFER_ENV_PATH", "1")

REPO_ROOT = Path(__file__).resolve().parent.parent
# tools/ (the notebook runner, the catalogue checker, headless Chromium) for the tests
sys.path.insert(0, str(REPO_ROOT / "tools"))
BOOK_DIR = Path(os.environ.get("ROCKETBOOK_BOOK_DIR", REPO_ROOT / "book")).resolve()
HTML_DIR = BOOK_DIR / "_build" / "html"


@dataclasses.dataclass(frozen=True)
class BuiltBook:
    source: Path
    html: Path
    returncode: int
    log: str
    seconds: float

    def page(self, docname: str) -> Path:
        return self.html / f"{docname}.html"

    def pages(self) -> list[Path]:
        """Every HTML page of the book, Sphinx's genindex and search pages included."""
        return sorted(
            p
            for p in self.html.rglob("*.html")
            if not {"_static", "_sources", "_images"} & set(p.relative_to(self.html).parts)
        )


def chapter_notebooks(book_dir: Path = BOOK_DIR) -> list[Path]:
    return sorted(book_dir.glob("*.ipynb"))


BOOK_TEST_FILES = ("test_book.py", "test_browser.py", "test_pdf.py", "test_japanese.py")
PRINTED_TEST_FILES = ("test_pdf.py",)
BUILT, PRINTED = "the built book", "the printed book"


@pytest.hookimpl(optionalhook=True)
def pytest_xdist_make_scheduler(config, log):
    """`pytest -n 2 --dist loadfile` (as `make test` runs it), with the book tests together.

    Each file is one unit of work, so all cells of a notebook run in one worker, in order, in
    one kernel; test_book.py, test_browser.py and test_japanese.py form a single unit so the
    book is built once and no second worker sits waiting on the build lock.  test_pdf.py,
    which only reads the build, is a unit of its own handed out last: by then the build is
    done, and the worker that is free first prints the book while the other one is still
    in the browser (`_build_book` hands it the run's build).  (xdist's own `loadgroup`
    cannot be used: it rewrites `item._nodeid`, which pytest 9.2 no longer reads.)
    """
    if config.getoption("dist", None) != "loadfile":
        return None
    from xdist.scheduler import LoadFileScheduling

    class BookScheduling(LoadFileScheduling):
        def _split_scope(self, nodeid: str) -> str:
            path = nodeid.split("::", 1)[0]
            if path.endswith(PRINTED_TEST_FILES):
                return PRINTED
            if path.endswith(BOOK_TEST_FILES):
                return BUILT
            return path

        def _assign_work_unit(self, node) -> None:
            if len(self.workqueue) > 1 and next(iter(self.workqueue)) == PRINTED:
                self.workqueue.move_to_end(PRINTED)
            super()._assign_work_unit(node)

    return BookScheduling(config, log)


@pytest.fixture(scope="session")
def repo_root() -> Path:
    return REPO_ROOT


@pytest.fixture(scope="session")
def book_dir() -> Path:
    return BOOK_DIR


@pytest.fixture(scope="session")
def notebooks() -> list[Path]:
    return chapter_notebooks()


def _build_book(run: str | None = None) -> BuiltBook:
    """The HTML build, once per run: ``run`` (the xdist run's id) lets a second worker take
    the build another worker of the same run made, instead of building again over the pages
    the first one's tests are reading."""
    env = dict(os.environ, PYTHONHASHSEED="0")
    HTML_DIR.parent.mkdir(parents=True, exist_ok=True)
    result = HTML_DIR.parent / ".build-result.json"
    # One build at a time, even across pytest-xdist workers.
    with open(HTML_DIR.parent / ".build.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if run is not None and result.is_file():
            done = json.loads(result.read_text())
            if done["run"] == run:
                return BuiltBook(BOOK_DIR, HTML_DIR, done["returncode"], done["log"],
                                 done["seconds"])
        result.unlink(missing_ok=True)
        start = time.monotonic()
        proc = subprocess.run(
            [sys.executable, "-m", "sphinx", "-W", "--keep-going", "-b", "html",
             str(BOOK_DIR), str(HTML_DIR)],
            cwd=REPO_ROOT,
            env=env,
            stdin=subprocess.DEVNULL,
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            text=True,
        )
        seconds = time.monotonic() - start
        if run is not None:
            result.write_text(json.dumps(dict(run=run, returncode=proc.returncode,
                                              log=proc.stdout, seconds=seconds)))
    return BuiltBook(BOOK_DIR, HTML_DIR, proc.returncode, proc.stdout, seconds)


@pytest.fixture(scope="session")
def built_book(request) -> BuiltBook:
    workerinput = getattr(request.config, "workerinput", None)
    return _build_book(workerinput["testrunuid"] if workerinput else None)


@pytest.fixture(scope="session")
def built_html(built_book: BuiltBook) -> BuiltBook:
    if built_book.returncode != 0 or not (built_book.html / "index.html").is_file():
        tail = "\n".join(built_book.log.splitlines()[-40:])
        pytest.fail(f"the book did not build (exit {built_book.returncode}):\n{tail}",
                    pytrace=False)
    return built_book


@pytest.fixture(scope="module")
def chromium_path() -> str:
    from chromium import CHROMIUM

    if not CHROMIUM.exists():
        pytest.skip(f"chromium not found at {CHROMIUM}: .ci/run installs it with apt-get")
    return str(CHROMIUM)


@pytest.fixture(scope="module")
def browser(chromium_path):
    """Headless Chromium with the flags of tools/chromium.py (shared with make pdf)."""
    from chromium import ARGS
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        b = pw.chromium.launch(executable_path=chromium_path, args=ARGS, headless=True)
        try:
            yield b
        finally:
            b.close()
