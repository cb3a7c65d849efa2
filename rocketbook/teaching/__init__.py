"""Layer 7, teaching: what the chapters use to show things (glue, figures, schematics, the
safety warning); no physics.

ARCHITECTURE.md says what each layer may import."""
from rocketbook.lazy import submodules

__getattr__, __dir__ = submodules(__name__, __path__)
