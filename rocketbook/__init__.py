"""rocketbook: the physics of adiabatic expansion, after T. Sasagawa (1994-95).

The chapters in ``book/`` derive every equation in SymPy and generate the numerical code in
``rocketbook/generated/``; the models here run it.  Nothing heavy is imported at import time:
the models (and with them the generated modules) load on first use, so a stale or broken
generated module can never block the chapter that regenerates it.  Every submodule is
reachable as an attribute (``rb.whole``, ``rb.reference``, ``rb.safety``); ARCHITECTURE.md
says which layer each belongs to.
"""
from importlib import import_module as _import_module
from pkgutil import iter_modules as _iter_modules

# Eager, not lazy: the function shares its name with its module, and the first import of
# the submodule `rocketbook.sweep` (e.g. by rocketbook.bands) would set the package's
# `sweep` attribute to the module before the lazy lookup below ever ran.  sweep.py
# imports only NumPy at its top.
from .sweep import sweep

_LAZY = {
    "WaterRocket": ("rocketbook.water_rocket", "WaterRocket"),
    "GasRocket": ("rocketbook.gas", "GasRocket"),
    "Flight": ("rocketbook.flight", "Flight"),
    "Event": ("rocketbook.flight", "Event"),
    "ConvergenceError": ("rocketbook.integrate", "ConvergenceError"),
    "bottle_geometry": ("rocketbook.water", "bottle_geometry"),
}
_SUBMODULES = frozenset(m.name for m in _iter_modules(__path__)) - {"sweep"}

__all__ = sorted(_LAZY) + ["sweep"]


def __getattr__(name):
    if name in _LAZY:
        module, attr = _LAZY[name]
        value = getattr(_import_module(module), attr)
    elif name in _SUBMODULES:
        value = _import_module(f"rocketbook.{name}")
    else:
        raise AttributeError(f"module 'rocketbook' has no attribute {name!r}")
    globals()[name] = value
    return value


def __dir__():
    return sorted(set(globals()) | set(__all__) | _SUBMODULES)
