"""Layer 8, ``make bench`` (``python -m rocketbook.bench``): speed against baselines measured
in the same run.

ARCHITECTURE.md says what each layer may import."""
from rocketbook.lazy import submodules

__getattr__, __dir__ = submodules(__name__, __path__)
