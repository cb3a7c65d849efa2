"""Layer 1, symbolic: the paper's symbols, SymPy helpers, and the code generation that turns
a chapter's verified expressions into ``rocketbook.generated``.

ARCHITECTURE.md says what each layer may import."""
from rocketbook.lazy import submodules

__getattr__, __dir__ = submodules(__name__, __path__)
