"""Submodules as attributes, loaded on first use (``rb.models.whole``, ``rb.reference.ivp``).

Each package's ``__init__`` takes its ``__getattr__`` and ``__dir__`` from here, so a reader
can reach any module from ``import rocketbook as rb`` without importing it first, and
importing the package still loads nothing heavy (a broken generated module can never block
the chapter that regenerates it).
"""
from importlib import import_module
from pkgutil import iter_modules


def submodules(package: str, path) -> tuple:
    """``(__getattr__, __dir__)`` for ``package``: its submodules, imported on first access."""
    names = frozenset(m.name for m in iter_modules(path) if not m.name.startswith("_"))

    def __getattr__(name):
        if name not in names:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        return import_module(f"{package}.{name}")

    def __dir__():
        return sorted(names)

    return __getattr__, __dir__
