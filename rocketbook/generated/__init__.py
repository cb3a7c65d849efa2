"""Layer 1, generated code: written from the chapter notebooks by
``rocketbook.symbolic.codegen``. Do not edit.

Each module here names the notebook it was generated from; ``make codegen`` rewrites them,
and executing a chapter in the default check mode fails if its module has drifted.
"""
from rocketbook.lazy import submodules

__getattr__, __dir__ = submodules(__name__, __path__)
