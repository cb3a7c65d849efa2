"""Shared fixtures.

- `repo_root`, `book_dir`: paths.
- `notebooks`: the book's chapter notebooks (`book/*.ipynb`, sorted).
- `built_book`: builds the HTML book once per test session, exactly as `make book` does
  (`sphinx -W --keep-going -b html -d book/_build/doctrees book book/_build/html`, so a later
  `make book` reuses the execution cache and the parsed pages), and returns a `BuiltBook` (html dir, exit code, log). The build itself is
  asserted by tests/test_book.py; other tests that only need the pages use `built_html`,
  which fails at once if the build failed.

`ROCKETBOOK_BOOK_DIR` points all of this at another Sphinx source dir (used to test the
infrastructure on a throwaway copy of the book).
"""

from __future__ import annotations

import dataclasses
import fcntl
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

# Every kernel and build of this run is started from a shell that asks Matplotlib for a
# non-inline backend, as headless machines often do: the chapters must draw every figure
# all the same (tools/kernel.py decides their environment), and tests/test_book.py checks
# that they did.
os.environ["MPLBACKEND"] = "Agg"

REPO_ROOT = Path(__file__).resolve().parent.parent
# tools/ (the notebook runner, the catalogue checker, headless Chromium) for the tests
sys.path.insert(0, str(REPO_ROOT / "tools"))
BOOK_DIR = Path(os.environ.get("ROCKETBOOK_BOOK_DIR", REPO_ROOT / "book")).resolve()
HTML_DIR = BOOK_DIR / "_build" / "html"
DOCTREES = BOOK_DIR / "_build" / "doctrees"     # the Makefile's DOCTREES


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


BUILT, JAPANESE, PRINTED = "the built book", "the Japanese edition", "the printed book"
UNITS = {"test_book.py": BUILT, "test_browser.py": BUILT, "test_japanese.py": JAPANESE,
         "test_pdf.py": PRINTED}
"""Test files that build the book, as units of work: they start once every chapter has been
executed (by nbval, into the execution cache), so no build runs a chapter again."""
HELD = (BUILT, JAPANESE, PRINTED)
SLOWEST = ("test_properties.py", "test_pcbasic.py", "test_validation.py", "test_kernel.py",
           "test_vv.py")
"""The test files that take longest (about 32, 13-28, 14, 14 and 10 s of one worker here;
test_pcbasic.py is the shorter when chapter 15 has already run WROCKET in the emulator),
handed out first of the others, so that none is left running alone at the end of the run."""


def _unit(nodeid: str) -> str:
    path = nodeid.split("::", 1)[0]
    return UNITS.get(path.rsplit("/", 1)[-1], path)


def _rank(nodeid: str) -> int:
    unit = _unit(nodeid)
    if unit.endswith(".ipynb"):
        return 0
    return 2 + HELD.index(unit) if unit in HELD else 1


BUILDS = set(UNITS) | {"test_kernel.py"}
"""Test files that run Sphinx (the book, its editions, a throwaway book): marker `build`."""
SLOW = {"test_properties.py", "test_pcbasic.py", "test_validation.py", "test_vv.py"}
"""With the chapters (nbval), the test files that take a worker more than about 10 s:
marker `slow`.  `make test-fast` runs everything else (pytest.ini registers the markers)."""


def pytest_collection_modifyitems(session, config, items):
    """Without xdist too: the chapters first, then the other tests, then the builds.  And
    the markers: `slow` (the chapters and SLOW), `build` (BUILDS), `browser` (a test that
    opens Chromium)."""
    for item in items:
        name = item.nodeid.split("::", 1)[0].rsplit("/", 1)[-1]
        if name.endswith(".ipynb") or name in SLOW:
            item.add_marker(pytest.mark.slow)
        if name in BUILDS:
            item.add_marker(pytest.mark.build)
        if "browser" in getattr(item, "fixturenames", ()):
            item.add_marker(pytest.mark.browser)
    items.sort(key=lambda item: _rank(item.nodeid))


@pytest.hookimpl(optionalhook=True)
def pytest_xdist_make_scheduler(config, log):
    """`pytest -n 2 --dist loadfile` (as `make test` runs it), each chapter executed once.

    Each file is one unit of work, so all cells of a notebook run in one worker, in order, in
    one kernel.  The chapters go first: nbval executes each, and tests/execution_cache.py
    puts it into the book's execution cache.  The builds (`UNITS`) wait until every chapter
    is done, then render from the cache, side by side: the HTML book with the browser tests,
    the Japanese edition, the PDF (each builder with its own environment and output folder,
    book/conf.py).  The other test files fill whatever a worker would otherwise wait for.
    (xdist's own `loadgroup` cannot be used: it rewrites `item._nodeid`, which pytest 9.2
    no longer reads.)
    """
    if config.getoption("dist", None) != "loadfile":
        return None
    from xdist.scheduler import LoadFileScheduling

    class BookScheduling(LoadFileScheduling):
        def _split_scope(self, nodeid: str) -> str:
            return _unit(nodeid)

        def _done(self, scope: str) -> bool:
            """Every test of scope has run (a scope not collected counts as done)."""
            if scope in self.workqueue:
                return False
            return all(all(work[scope].values()) for work in self.assigned_work.values()
                       if scope in work)

        def _next_scope(self) -> str | None:
            queued = list(self.workqueue)
            for scope in queued:
                if scope.endswith(".ipynb"):
                    return scope
            chapters = [s for s in self.collection_scopes if s.endswith(".ipynb")]
            others = [s for s in queued if s not in HELD]
            # Only builds left while chapters still run (a run of some chapters and a
            # build): a worker holds its chapter's last cell until it is given more work,
            # so waiting for every chapter would wait forever.  The build renders what is
            # cached by then and executes the rest itself.
            if all(self._done(s) for s in chapters) or not others:
                for scope in HELD:
                    if scope in self.workqueue:
                        return scope
            slow = sorted((s for s in others if s.rsplit("/", 1)[-1] in SLOWEST),
                          key=lambda s: SLOWEST.index(s.rsplit("/", 1)[-1]))
            return (slow + others or [None])[0]

        @property
        def collection_scopes(self) -> set[str]:
            if getattr(self, "_scopes", None) is None:
                self._scopes = {self._split_scope(nodeid) for nodeid in self.collection}
            return self._scopes

        def _assign_work_unit(self, node) -> None:
            scope = self._next_scope()
            if scope is None:
                return                      # idle until another node's test completes
            work_unit = self.workqueue.pop(scope)
            self.assigned_work.setdefault(node, {})[scope] = work_unit
            collection = self.registered_collections[node]
            node.send_runtest_some([collection.index(nodeid)
                                    for nodeid, done in work_unit.items() if not done])

        def _reschedule(self, node) -> None:
            """More work for a node only when its last test is left: xdist's own rule
            (two tests left) hands a second unit to a node that starts a unit of two long
            tests (the PDF: 90 s), and that unit then waits at the end while the other
            worker has nothing.  (A worker runs a test only once it knows the next one, or
            is told to stop: so one test left, not none.)"""
            if node.shutting_down:
                return
            if not self.workqueue:
                node.shutdown()
                return
            if self._pending_of(self.assigned_work.get(node, {})) <= 1:
                self._assign_work_unit(node)

        def mark_test_complete(self, node, item_index: int, duration: float = 0) -> None:
            super().mark_test_complete(node, item_index, duration)
            for other in self.nodes:
                if other is not node and self._pending_of(
                        self.assigned_work.get(other, {})) <= 1:
                    self._reschedule(other)

    return BookScheduling(config, log)


def _start_kernels_again_when_one_dies() -> None:
    """nbval starts each chapter's kernel once and sends its stderr to /dev/null: a kernel
    that dies while starting (seen once, on a fresh venv, with nothing on record to say
    why) errors every cell of its chapter.  Here the kernel's stderr is kept, and a kernel
    that dies is started again, up to twice, with a warning that quotes what it printed
    (in the run's warnings summary); a third death fails the chapter as before."""
    import tempfile
    import warnings

    from nbval import kernel as nbval_kernel

    start = nbval_kernel.start_new_kernel

    def start_with_retries(startup_timeout=60, kernel_name="python", **kwargs):
        for attempt in range(1, 4):
            # the kernel writes to its own copy of the descriptor: this one can be closed
            with tempfile.TemporaryFile("w+") as log:
                try:
                    return start(startup_timeout=startup_timeout, kernel_name=kernel_name,
                                 **dict(kwargs, stderr=log))
                except RuntimeError:
                    if attempt == 3:
                        raise
                    log.seek(0)
                    said = log.read()[-3000:].strip() or "(nothing on its stderr)"
            warnings.warn(f"kernel {kernel_name!r} died while starting (attempt "
                          f"{attempt} of 3), started again; it printed:\n{said}")

    nbval_kernel.start_new_kernel = start_with_retries


_start_kernels_again_when_one_dies()


@pytest.fixture(scope="session")
def repo_root() -> Path:
    return REPO_ROOT


@pytest.fixture(scope="session")
def book_dir() -> Path:
    return BOOK_DIR


@pytest.fixture(scope="session")
def notebooks() -> list[Path]:
    return chapter_notebooks()


def sphinx(*args) -> subprocess.CompletedProcess:
    """`sphinx -W --keep-going ARGS`, as the Makefile runs it, from the repository; the
    log (stdout and stderr together) in `.stdout`."""
    env = dict(os.environ, PYTHONHASHSEED="0")
    return subprocess.run([sys.executable, "-m", "sphinx", "-W", "--keep-going", *args],
                          cwd=REPO_ROOT, env=env, stdin=subprocess.DEVNULL, text=True,
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT)


def english_build(builder: str, out: Path) -> subprocess.CompletedProcess:
    """`make book`'s or `make pdf`'s Sphinx build (``html``, ``singlehtml``) into ``out``,
    with the parsed pages they share (the Makefile's DOCTREES); one build at a time, even
    across pytest-xdist workers, as two builds must not write the shared pages at once."""
    out.parent.mkdir(parents=True, exist_ok=True)
    with open(BOOK_DIR / "_build" / ".build.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        return sphinx("-b", builder, "-d", str(DOCTREES), str(BOOK_DIR), str(out))


def _build_book() -> BuiltBook:
    """The HTML build, as `make book` runs it (the chapters' outputs from the execution
    cache: in `make test`, every chapter is in it by now)."""
    start = time.monotonic()
    proc = english_build("html", HTML_DIR)
    seconds = time.monotonic() - start
    return BuiltBook(BOOK_DIR, HTML_DIR, proc.returncode, proc.stdout, seconds)


@pytest.fixture(scope="session")
def built_book() -> BuiltBook:
    return _build_book()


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
