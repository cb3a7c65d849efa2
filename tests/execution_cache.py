"""`make test` executes each chapter once: nbval runs it, and the book build is served the
outputs nbval's kernel produced, from the book's execution cache (tools/execution.py).

nbval checks a notebook by running its cells one by one in the `rocketbook` kernel (the
project's promised notebook check).  It keeps no executed notebook, so this plugin records
every message the kernel publishes for each cell and turns them into the cell's outputs with
nbclient's own message handling (`NotebookClient.process_message`: streams, displays,
display updates, clear_output, widget state), exactly as MyST-NB's executor (nbclient,
through jupyter-cache) would have made them.  When every cell of a chapter has passed, the
executed chapter goes into the cache under the same key MyST-NB looks up (its code cells
and kernelspec), so the build renders it without running it again.

A cell whose output shows a figure as text instead of an image fails here, naming the
chapter and the cell, and its chapter is not cached: the cache never holds what the build
would refuse.  A chapter nbval did not run to the end (a failure, `-k`, an interrupted run)
is not cached either, and the build executes it itself: nothing depends on this plugin
having run.

pytest.ini loads it (`-p execution_cache`, tests/ on `pythonpath`), so it records whatever
chapters a run executes, `pytest book/04-gas-jet.ipynb` as much as `make test`.
"""

from __future__ import annotations

import copy
import dataclasses
import os
import time
from pathlib import Path

import execution  # tools/


class _NoKernel:
    """What nbclient's widget mimic (OutputWidget) sends back to the kernel is dropped: the
    kernel here is nbval's, which has already run the cell."""

    class session:
        @staticmethod
        def msg(*args, **kwargs):
            return {}

    class shell_channel:
        @staticmethod
        def send(msg):
            pass


@dataclasses.dataclass
class _Recording:
    nb: object            # the chapter, its outputs filled in cell by cell
    client: object        # nbclient.NotebookClient over nb, never started
    code: list            # nb's code cells, in order (nbval's cell_num indexes them)
    index: list           # their positions in nb.cells
    started: float
    passed: int = 0
    failed: bool = False


def pytest_configure(config) -> None:
    install(Path(os.environ.get("ROCKETBOOK_BOOK_DIR", Path(config.rootpath) / "book")))


def install(book_dir: Path) -> None:
    """Patch nbval's notebook and cell items to record the chapters in book_dir."""
    from nbclient import NotebookClient
    from nbclient.exceptions import CellExecutionComplete
    from nbval.kernel import RunningKernel
    from nbval.plugin import IPyNbCell, IPyNbFile

    if getattr(IPyNbFile, "_rocketbook_records", False):
        return
    IPyNbFile._rocketbook_records = True
    book_dir = Path(book_dir).resolve()

    execute = RunningKernel.execute_cell_input

    def execute_recorded(self, cell_input, allow_stdin=None):
        self.last_msg_id = execute(self, cell_input, allow_stdin=allow_stdin)
        return self.last_msg_id

    RunningKernel.execute_cell_input = execute_recorded

    get_message = IPyNbFile.get_kernel_message

    def get_message_recorded(self, timeout=None, stream="iopub"):
        msg = get_message(self, timeout=timeout, stream=stream)
        if stream == "iopub" and getattr(self, "_recording", None) is not None:
            self._messages.append(msg)
        return msg

    IPyNbFile.get_kernel_message = get_message_recorded

    setup = IPyNbFile.setup

    def setup_recorded(self):
        setup(self)
        self._recording, self._messages = None, []
        if Path(str(self.fspath)).resolve().parent != book_dir:
            return
        nb = copy.deepcopy(self.nb)
        index = [i for i, cell in enumerate(nb.cells) if cell.cell_type == "code"]
        client = NotebookClient(nb, record_timing=False)   # as jupyter-cache runs it
        client.reset_execution_trackers()
        client.kc = _NoKernel()
        self._recording = _Recording(nb, client, [nb.cells[i] for i in index], index,
                                     time.monotonic())

    IPyNbFile.setup = setup_recorded

    runtest = IPyNbCell.runtest

    def runtest_recorded(self):
        chapter = self.parent
        rec = getattr(chapter, "_recording", None)
        if rec is None:
            return runtest(self)
        chapter._messages = []
        try:
            runtest(self)
        except BaseException:
            rec.failed = True
            raise
        cell, msg_id = rec.code[self.cell_num], chapter.kernel.last_msg_id
        cell.outputs = []                       # as NotebookClient.async_execute_cell
        rec.client.clear_before_next_output = False
        for msg in chapter._messages:
            if msg["parent_header"].get("msg_id") != msg_id:
                continue
            try:
                rec.client.process_message(msg, cell, rec.index[self.cell_num])
            except CellExecutionComplete:
                break
        chapter._messages = []
        problems = [execution.describe(self.cell_num + 1, cell, text)
                    for text in execution.figure_texts(cell)]
        if problems:
            rec.failed = True
            self.raise_cell_error(execution.refusal(Path(str(chapter.fspath)).name,
                                                    problems))
        rec.passed += 1
        if rec.passed == len(rec.code) and not rec.failed:
            _store(chapter, rec, book_dir)

    IPyNbCell.runtest = runtest_recorded


def _store(chapter, rec: _Recording, book_dir: Path) -> None:
    """The chapter as nbclient leaves it (language_info from the kernel, widget state),
    into the cache the build reads."""
    kc = chapter.kernel.kc
    msg_id = kc.kernel_info()
    while True:
        reply = kc.get_shell_msg(timeout=30)
        if reply["parent_header"].get("msg_id") == msg_id:
            break
    rec.nb.metadata["language_info"] = reply["content"]["language_info"]
    rec.client.set_widgets_metadata()
    execution.store(execution.cache_dir(book_dir), rec.nb, Path(str(chapter.fspath)),
                    time.monotonic() - rec.started)
