"""Layer 2, numerics: Gauss-Legendre rules and panels, the error estimate and its refinement
(one loop, one definition of the error scales), collocation with Picard iteration.

ARCHITECTURE.md says what each layer may import."""
from rocketbook.lazy import submodules

__getattr__, __dir__ = submodules(__name__, __path__)
