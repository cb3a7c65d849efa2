"""Layer 6, validation: the book's value of every number the paper prints, and the V&V
registry of chapter 15.

ARCHITECTURE.md says what each layer may import."""
from rocketbook.lazy import submodules

__getattr__, __dir__ = submodules(__name__, __path__)
