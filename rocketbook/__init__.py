"""rocketbook: the physics of adiabatic expansion, after T. Sasagawa (1994-95).

The chapters in ``book/`` derive every equation in SymPy and generate the numerical code in
``rocketbook/generated/``; the models here run it.  Nothing heavy is imported at import time:
the models (and with them the generated modules) load on first use, so a stale or broken
generated module can never block the chapter that regenerates it.
"""
from importlib import import_module

# Eager, not lazy: the function shares its name with its module, and the first import of
# the submodule `rocketbook.sweep` (e.g. by rocketbook.bands) would set the package's
# `sweep` attribute to the module before the lazy lookup below ever ran.  sweep.py
# imports only NumPy at its top.
from .sweep import sweep

__all__ = ["WaterRocket", "GasRocket", "Flight", "Event", "sweep", "basic", "paper",
           "codegen", "symbols", "plots"]

_LAZY = {
    "WaterRocket": ("rocketbook.water", "WaterRocket"),
    "GasRocket": ("rocketbook.gas", "GasRocket"),
    "Flight": ("rocketbook.flight", "Flight"),
    "Event": ("rocketbook.flight", "Event"),
}
_SUBMODULES = {"basic", "paper", "codegen", "symbols", "plots", "integrate", "water", "gas",
               "flight", "generated"}


def __getattr__(name):
    if name in _LAZY:
        module, attr = _LAZY[name]
        value = getattr(import_module(module), attr)
    elif name in _SUBMODULES:
        value = import_module(f"rocketbook.{name}")
    else:
        raise AttributeError(f"module 'rocketbook' has no attribute {name!r}")
    globals()[name] = value
    return value


def __dir__():
    return sorted(set(globals()) | set(__all__))
