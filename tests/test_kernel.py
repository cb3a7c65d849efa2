"""The chapters' kernel (tools/kernel.py) and the book's execution cache (tools/execution.py):
what a chapter computes and draws does not depend on the caller's shell, and the cache never
serves what the build would refuse."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import nbformat
import pytest

import execution  # tools/
import kernel     # tools/
from conftest import BOOK_DIR, REPO_ROOT, sphinx

HOSTILE = {
    "MPLBACKEND": "Agg",                 # no figure would be displayed
    "PYTHONOPTIMIZE": "1",               # every assert of a derivation skipped
    "PYTHONPATH": "/nonexistent-shadow",  # another rocketbook could come first
    "PYTHONWARNINGS": "error",
    "MATPLOTLIBRC": "/nonexistent-rc",
    "IPYTHONDIR": "/nonexistent-ipython",
    "PYTHONHASHSEED": "123",
}

PROBE = textwrap.dedent("""\
    import json, os, sys
    import matplotlib
    print(json.dumps(dict(backend=matplotlib.get_backend(), optimize=sys.flags.optimize,
                          path=sys.path, hashseed=os.environ.get("PYTHONHASHSEED"),
                          env=sorted(os.environ))))
    """)


def _probe_kernel(env: dict[str, str]) -> dict:
    """Run PROBE in the venv's `rocketbook` kernel, started as nbval and MyST-NB start it
    (jupyter_client, by kernel name), from a process with the environment env."""
    from jupyter_client.manager import start_new_kernel

    saved = dict(os.environ)
    os.environ.update(env)
    try:
        km, kc = start_new_kernel(kernel_name=kernel.KERNEL_NAME, cwd=str(BOOK_DIR))
    finally:
        os.environ.clear()
        os.environ.update(saved)
    try:
        out = []
        kc.execute_interactive(PROBE, output_hook=lambda msg: out.append(msg), timeout=60)
        text = "".join(m["content"].get("text", "") for m in out
                       if m["msg_type"] == "stream")
        return json.loads(text)
    finally:
        kc.stop_channels()
        km.shutdown_kernel(now=True)


def test_the_kernel_ignores_the_callers_environment():
    seen = _probe_kernel(HOSTILE)
    assert seen["backend"] == "module://matplotlib_inline.backend_inline"
    assert seen["optimize"] == 0
    assert "/nonexistent-shadow" not in seen["path"]
    assert seen["hashseed"] == "0"
    leaked = set(seen["env"]) & (set(HOSTILE) - set(kernel.fixed_environment()))
    assert not leaked, f"variables of the caller's shell reached the kernel: {leaked}"


def test_the_kernel_environment_keeps_what_it_passes():
    env = kernel.kernel_environment({"PATH": "/bin", "ROCKETBOOK_CODEGEN": "write",
                                     "JPY_SESSION_NAME": "x", "MPLBACKEND": "Agg",
                                     "LD_PRELOAD": "/evil.so"}, prefix="/venv")
    assert env["ROCKETBOOK_CODEGEN"] == "write" and env["JPY_SESSION_NAME"] == "x"
    assert env["MPLBACKEND"].endswith("backend_inline") and "LD_PRELOAD" not in env
    assert env["MPLCONFIGDIR"].startswith("/venv/")


def test_the_installed_kernel_starts_the_launcher():
    from jupyter_client.kernelspec import KernelSpecManager

    spec = KernelSpecManager().get_kernel_spec(kernel.KERNEL_NAME)
    assert Path(spec.argv[2]) == REPO_ROOT / "tools" / "kernel.py", spec.argv
    assert Path(spec.argv[0]).resolve() == Path(sys.executable).resolve()


def _cell(outputs) -> nbformat.NotebookNode:
    cell = nbformat.v4.new_code_cell("fig, ax = plt.subplots()")
    cell.outputs = [nbformat.from_dict(o) for o in outputs]
    return cell


FIGURE_TEXT = {"text/plain": "<Figure size 640x480 with 1 Axes>"}


def test_a_figure_shown_as_text_is_found_and_a_drawn_one_is_not():
    drawn = _cell([{"output_type": "display_data", "metadata": {},
                    "data": {**FIGURE_TEXT, "image/png": "iVBORw0KGgo="}}])
    undrawn = _cell([{"output_type": "display_data", "metadata": {}, "data": FIGURE_TEXT}])
    result = _cell([{"output_type": "execute_result", "metadata": {}, "execution_count": 1,
                     "data": {"text/plain": "<Figure size 1040.5x320 with 3 Axes>"}}])
    printed = _cell([{"output_type": "stream", "name": "stdout",
                      "text": "<Figure size 640x480 with 1 Axes>\n"}])
    assert execution.figure_texts(drawn) == [] and execution.figure_texts(printed) == []
    assert execution.figure_texts(undrawn) == [FIGURE_TEXT["text/plain"]]
    assert execution.figure_texts(result) == ["<Figure size 1040.5x320 with 3 Axes>"]
    prefix = "application/papermill.record/"           # glued with display=False
    glued = _cell([{"output_type": "display_data", "data": {
        prefix + "text/plain": FIGURE_TEXT["text/plain"]},
        "metadata": {"scrapbook": {"name": "fig", "mime_prefix": prefix}}}])
    glued_drawn = _cell([{"output_type": "display_data", "data": {
        prefix + "text/plain": FIGURE_TEXT["text/plain"], prefix + "image/png": "iVBO"},
        "metadata": {"scrapbook": {"name": "fig", "mime_prefix": prefix}}}])
    assert execution.figure_texts(glued) == [FIGURE_TEXT["text/plain"]]
    assert execution.figure_texts(glued_drawn) == []
    nb = nbformat.v4.new_notebook(cells=[drawn, nbformat.v4.new_markdown_cell("x"), undrawn])
    assert execution.undrawn_figures(nb) == [
        "code cell 2 ('fig, ax = plt.subplots()'): <Figure size 640x480 with 1 Axes>"]


def test_the_cache_is_keyed_on_the_package_and_environment(tmp_path, monkeypatch):
    before = kernel.fingerprint()
    assert kernel.fingerprint() == before
    monkeypatch.setattr(kernel, "fixed_environment",
                        lambda prefix=sys.prefix: {"MPLBACKEND": "Agg"})
    assert kernel.fingerprint() != before


# -- the build refuses a chapter whose figure did not appear ------------------------------

_CONF = """\
import runpy
_book = runpy.run_path({conf!r})
globals().update({{k: v for k, v in _book.items() if not k.startswith("__")}})
nb_execution_cache_path = {cache!r}
html_static_path = []
html_favicon = None
"""


def _throwaway_book(tmp_path: Path, backend_line: str) -> Path:
    src = tmp_path / "book"
    src.mkdir(exist_ok=True)
    (src / "conf.py").write_text(_CONF.format(conf=str(BOOK_DIR / "conf.py"),
                                              cache=str(tmp_path / "cache")))
    (src / "references.bib").write_text((BOOK_DIR / "references.bib").read_text())
    (src / "index.md").write_text("# Throwaway\n\n```{toctree}\nchapter\n```\n")
    code = (f"{backend_line}import matplotlib.pyplot as plt\nfrom myst_nb import glue\n"
            "fig, ax = plt.subplots()\nax.plot([0, 1])\nglue('fig-line', fig, display=False)"
            "\nplt.close(fig)")
    nb = nbformat.v4.new_notebook(cells=[
        nbformat.v4.new_markdown_cell("# Chapter\n\n```{glue:figure} fig-line\n:name: "
                                      "fig-line\n\nA line.\n```"),
        nbformat.v4.new_code_cell("x = 1"),
        nbformat.v4.new_code_cell(code)])
    nb.metadata["kernelspec"] = {"name": "rocketbook", "display_name": "Python (rocketbook)",
                                 "language": "python"}
    nbformat.write(nb, src / "chapter.ipynb")
    return src


def _build(src: Path, out: Path) -> subprocess.CompletedProcess:
    return sphinx("-q", "-b", "html", str(src), str(out))


def _cached(cache: Path) -> int:
    from jupyter_cache import get_cache

    return len(get_cache(str(cache)).list_cache_records()) if cache.is_dir() else 0


def test_a_chapter_whose_figure_is_text_is_refused_and_not_cached(tmp_path):
    src = _throwaway_book(tmp_path, "import matplotlib\nmatplotlib.use('agg')\n")
    bad = _build(src, tmp_path / "html")
    report = bad.stdout
    assert bad.returncode != 0
    assert "Figure not drawn" in report and "chapter.ipynb" in report, report[-2000:]
    assert "code cell 2" in report and "<Figure size" in report, report[-2000:]
    assert _cached(tmp_path / "cache") == 0, "the refused execution stayed in the cache"
    # the same chapter drawn (the kernel's own backend): built, and cached
    _throwaway_book(tmp_path, "")
    good = _build(src, tmp_path / "html")
    assert good.returncode == 0, good.stdout[-2000:]
    assert _cached(tmp_path / "cache") == 1
    page = (tmp_path / "html" / "chapter.html").read_text(encoding="utf-8")
    assert "<img" in page and "&lt;Figure size" not in page


def test_a_kernel_that_dies_while_starting_is_started_again(monkeypatch):
    """conftest's wrapper around nbval's kernel start: a death is retried with a warning
    that quotes the kernel's stderr; a third death is an error."""
    import conftest
    from nbval import kernel as nbval_kernel

    attempts = []

    def dies_twice(startup_timeout=60, kernel_name="python", stderr=None, **kwargs):
        attempts.append(kernel_name)
        if len(attempts) <= 2:
            stderr.write(f"port in use ({len(attempts)})\n")
            stderr.flush()
            raise RuntimeError("Kernel died before replying to kernel_info")
        return "km", "kc"

    monkeypatch.setattr(nbval_kernel, "start_new_kernel", dies_twice)
    conftest._start_kernels_again_when_one_dies()
    with pytest.warns(UserWarning) as said:
        assert nbval_kernel.start_new_kernel(kernel_name="rocketbook") == ("km", "kc")
    assert attempts == ["rocketbook"] * 3
    assert [str(w.message).splitlines() for w in said] == [
        [f"kernel 'rocketbook' died while starting (attempt {k} of 3), started again; "
         "it printed:", f"port in use ({k})"] for k in (1, 2)]

    def always_dies(startup_timeout=60, kernel_name="python", stderr=None, **kwargs):
        attempts.append(kernel_name)
        raise RuntimeError("Kernel died before replying to kernel_info")

    attempts.clear()
    monkeypatch.setattr(nbval_kernel, "start_new_kernel", always_dies)
    conftest._start_kernels_again_when_one_dies()
    with pytest.warns(UserWarning) as said, pytest.raises(RuntimeError, match="Kernel died"):
        nbval_kernel.start_new_kernel(kernel_name="rocketbook")
    assert len(attempts) == 3 and len(said) == 2
    assert all("(nothing on its stderr)" in str(w.message) for w in said)
