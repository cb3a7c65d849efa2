"""The chapters' kernel: ipykernel, started in an environment the build decides.

Every executor of a chapter runs it: Sphinx (MyST-NB) in `make book`, `make book-ja` and
`make pdf`, nbval in `make test`, `make codegen`, and JupyterLab in `make lab`.  The Makefile
registers it as the venv's `rocketbook` kernel (`python tools/kernel.py --install`), whose
kernel.json starts this file instead of ipykernel itself.

What a chapter computes and draws must not depend on the shell the build was started from.
A caller's `MPLBACKEND=Agg` (common on headless machines) leaves every figure undrawn, a
`PYTHONOPTIMIZE` skips every assert of a derivation, a `PYTHONPATH` can shadow the package,
a `PYTHONWARNINGS`, a user's matplotlibrc or IPython profile changes what a page shows.  So
the kernel is started afresh (exec: the same process, as Jupyter expects) with only the
variables of `PASSED` taken from the caller and those of `fixed_environment` set here.

    python tools/kernel.py -f CONNECTION_FILE     what kernel.json runs
    python tools/kernel.py --install              register the kernel in this venv
"""

from __future__ import annotations

import hashlib
import json
import os
import sys
from pathlib import Path

KERNEL_NAME = "rocketbook"
DISPLAY_NAME = "Python (rocketbook)"

PASSED = (
    "PATH", "HOME", "TMPDIR", "USER", "LOGNAME",
    # the machine's own workarounds (older OpenBLAS builds miscompute or crash on some
    # CPUs without them) and thread counts: resources, not results
    "OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE",
    "OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS",
    # `make codegen` asks the deriving chapters to write rocketbook/generated/
    "ROCKETBOOK_CODEGEN",
)
"""Variables taken from the caller; every other one is dropped."""

PASSED_PREFIXES = ("JPY_",)   # Jupyter's own (the session's name, the parent's pid)


def state_dir(prefix: str | Path = sys.prefix) -> Path:
    """Where the kernel keeps its configuration and caches: inside the venv, empty of any
    user's settings (no matplotlibrc, no IPython profile or startup files)."""
    return Path(prefix) / "var" / "rocketbook-kernel"


def fixed_environment(prefix: str | Path = sys.prefix) -> dict[str, str]:
    """The variables the build sets for every chapter, whatever the caller's shell says."""
    state = state_dir(prefix)
    return {
        # the figures a cell makes are displayed (PNG in the page), as in any notebook
        "MPLBACKEND": "module://matplotlib_inline.backend_inline",
        "MPLCONFIGDIR": str(state / "matplotlib"),     # and its font cache, built once
        "IPYTHONDIR": str(state / "ipython"),
        "JUPYTER_CONFIG_DIR": str(state / "jupyter"),
        "JUPYTER_PREFER_ENV_PATH": "1",
        "JUPYTER_PLATFORM_DIRS": "1",
        # SymPy's set iteration order, hence the generated code, is reproducible
        "PYTHONHASHSEED": "0",
        "PYTHONUTF8": "1",
    }


def kernel_environment(caller: dict[str, str] | None = None,
                       prefix: str | Path = sys.prefix) -> dict[str, str]:
    """The chapters' environment: the caller's `PASSED` variables and the fixed ones."""
    caller = os.environ if caller is None else caller
    env = {k: v for k, v in caller.items()
           if k in PASSED or k.startswith(PASSED_PREFIXES)}
    env.update(fixed_environment(prefix))
    return env


def fingerprint() -> str:
    """A short hash of what decides a chapter's outputs besides its own cells: this
    launcher and the environment it sets, the pinned packages, the Python, and the
    package the chapters import (its code, generated code and measured data).  The
    book's execution cache is kept under it (book/conf.py), so outputs made by other code
    or in another environment are never served: a changed package re-executes the book."""
    here = Path(__file__).resolve()
    repo = here.parent.parent
    files = [here, repo / "environment.txt"]
    package = repo / "rocketbook"
    files += sorted(p for p in package.rglob("*") if p.is_file() and (
        p.suffix == ".py" and "__pycache__" not in p.parts
        or p.relative_to(package).parts[0] == "measured"))
    h = hashlib.sha256()
    h.update(json.dumps(fixed_environment("<venv>"), sort_keys=True).encode())
    h.update(sys.version.encode())
    for path in files:
        h.update(path.relative_to(repo).as_posix().encode() + b"\0")
        h.update(path.read_bytes() if path.is_file() else b"")
    return h.hexdigest()[:16]


def _python_argv() -> list[str]:
    return [sys.executable, "-Xfrozen_modules=off"]


def install() -> Path:
    """Write this venv's kernel.json (share/jupyter/kernels/rocketbook) to start this file,
    create the kernel's state directory and build Matplotlib's font cache there (or its
    first-use notice would land on a notebook's stderr)."""
    from ipykernel.kernelspec import install as install_kernelspec

    where = Path(install_kernelspec(kernel_name=KERNEL_NAME, display_name=DISPLAY_NAME,
                                    prefix=sys.prefix))
    spec = json.loads((where / "kernel.json").read_text())
    spec["argv"] = [*_python_argv(), str(Path(__file__).resolve()), "-f",
                    "{connection_file}"]
    (where / "kernel.json").write_text(json.dumps(spec, indent=1) + "\n")
    for name in ("matplotlib", "ipython", "jupyter"):
        (state_dir() / name).mkdir(parents=True, exist_ok=True)
    run([sys.executable, "-c", "import matplotlib.pyplot"], replace=False)
    return where


def run(argv: list[str], replace: bool = True) -> int:
    """Run argv in the kernel's environment (replacing this process, by default)."""
    env = kernel_environment()
    if replace:
        os.execvpe(argv[0], argv, env)
    import subprocess
    return subprocess.run(argv, env=env, check=True).returncode


def main(argv: list[str]) -> int:
    if argv[:1] == ["--install"]:
        print(f"installed kernel {KERNEL_NAME!r}: {install()}")
        return 0
    # IPython's input history in memory, not in the profile's SQLite file: every kernel
    # shares the state directory, and kernels started at the same moment (the two pytest
    # workers, Sphinx) would otherwise open and create that one database together
    return run([*_python_argv(), "-m", "ipykernel_launcher",
                "--HistoryManager.hist_file=:memory:", *argv])


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
