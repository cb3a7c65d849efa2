"""Layer 4, references: independent solutions the models are checked against (``solve_ivp``,
QUADPACK), the ASEN 2012 port, and the faithful ports of the paper's BASIC programs.

ARCHITECTURE.md says what each layer may import."""
from rocketbook.lazy import submodules

__getattr__, __dir__ = submodules(__name__, __path__)
