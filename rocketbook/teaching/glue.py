"""Small helpers for the chapter notebooks (nothing physical here)."""
from __future__ import annotations

import numpy as np


def glue(name: str, value, display: bool = False):
    """``myst_nb.glue`` with NumPy scalars turned into Python numbers.

    myst-nb formats ``{glue:text}`name:.2f``` from the value's ``repr``; NumPy 2 reprs
    (``np.float64(1.5)``) cannot be formatted, so convert first.
    """
    from myst_nb import glue as _glue

    if isinstance(value, np.generic):
        value = value.item()
    elif isinstance(value, np.ndarray) and value.ndim == 0:
        value = value.item()
    return _glue(name, value, display=display)

