"""Install environment.txt's pinned packages into a fresh virtual environment.

    python tools/bootstrap.py VENV_PYTHON environment.txt

The Makefile runs it once, right after `python3 -m venv`, with the system's Python (only
the standard library is used).  pip takes about a minute for the ~160 pinned packages on a
2-core machine, most of it its own CPU time, a fifth of `make test` from a fresh clone; uv
(pinned in environment.txt like every other package, and installed by pip) installs the same
pins in seconds.

uv does not read pip's configuration, and that configuration is how a machine says where its
packages come from (a mirror, local wheel directories, constraints, a certificate): its
settings are handed to uv as the matching options, with pip's rule that every index counts
alike (`--index-strategy unsafe-best-match`), so both install from the same places.  If uv
cannot be installed or fails (no wheel for this platform, a setting uv does not know), pip
installs environment.txt as it always did: the result is the same set of pins either way.
"""
from __future__ import annotations

import os
import shlex
import subprocess
import sys
from pathlib import Path


def pinned(requirements: Path, name: str) -> str | None:
    """The ``name==version`` line of ``requirements``, or None."""
    for line in requirements.read_text().splitlines():
        if line.split("==")[0].strip().lower() == name:
            return line.split("#")[0].strip()
    return None


def pip_settings(python: str) -> dict[str, list[str]]:
    """pip's effective settings (files and ``PIP_*`` variables, as ``pip config list``
    reports them), by key without its scope: ``index-url``, ``find-links``, ..."""
    out = subprocess.run([python, "-m", "pip", "config", "list"], capture_output=True,
                         text=True, check=True).stdout
    files: dict[str, list[str]] = {}
    variables: dict[str, list[str]] = {}
    for line in out.splitlines():
        scoped, _, value = line.partition("=")
        scope, _, key = scoped.strip().rpartition(".")
        value = value.strip().strip("'\"")
        if key and value:                       # pip's lists are whitespace-separated
            (variables if scope == ":env:" else files)[key] = shlex.split(value)
    return {**files, **variables}               # a PIP_* variable wins, as in pip


def uv_arguments(settings: dict[str, list[str]]) -> tuple[list[str], dict[str, str]]:
    """uv's options and environment for pip's ``settings``."""
    args = ["--index-strategy", "unsafe-best-match"]
    flags = {"index-url": "--index-url", "extra-index-url": "--extra-index-url",
             "find-links": "--find-links", "constraint": "--constraint"}
    for key, flag in flags.items():
        for value in settings.get(key, []):
            args += [flag, value]
    if settings.get("no-index"):
        args.append("--no-index")
    env = {}
    if settings.get("cert"):
        env["SSL_CERT_FILE"] = settings["cert"][0]
    if settings.get("timeout") or settings.get("default-timeout"):
        env["UV_HTTP_TIMEOUT"] = (settings.get("timeout") or settings["default-timeout"])[0]
    return args, env


def with_uv(python: str, requirements: Path) -> bool:
    pin = pinned(requirements, "uv")
    if pin is None:
        return False
    run = subprocess.run([python, "-m", "pip", "install", "--quiet", pin])
    uv = Path(python).parent / "uv"
    if run.returncode != 0 or not uv.exists():
        return False
    args, env = uv_arguments(pip_settings(python))
    run = subprocess.run([str(uv), "pip", "install", "--python", python, *args,
                          "-r", str(requirements)], env={**os.environ, **env})
    return run.returncode == 0


def with_pip(python: str, requirements: Path) -> None:
    subprocess.run([python, "-m", "pip", "install", "--upgrade", "pip"], check=True)
    subprocess.run([python, "-m", "pip", "install", "-r", str(requirements)], check=True)


def main(python: str, requirements: str) -> None:
    requirements_path = Path(requirements)
    if not with_uv(python, requirements_path):
        print("bootstrap: uv could not install environment.txt; pip does it instead",
              file=sys.stderr)
        with_pip(python, requirements_path)


if __name__ == "__main__":
    main(*sys.argv[1:])
