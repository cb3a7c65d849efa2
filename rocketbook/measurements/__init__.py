"""Layer 5, measurements: readers of the measured data (``rocketbook/measured/``), the thrust
stand, the wind tunnel, prediction bands.

ARCHITECTURE.md says what each layer may import."""
from rocketbook.lazy import submodules

__getattr__, __dir__ = submodules(__name__, __path__)
