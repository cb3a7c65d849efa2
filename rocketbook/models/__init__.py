"""Layer 3, models: parameters and their validation, the ``Flight`` result, the paper's water
and gas solvers, the whole flight (``models.whole``), the ``WaterRocket`` facade, batches.

ARCHITECTURE.md says what each layer may import."""
from rocketbook.lazy import submodules

__getattr__, __dir__ = submodules(__name__, __path__)
