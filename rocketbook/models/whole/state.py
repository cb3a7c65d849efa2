"""The state vector of the whole flight, and rows of a batch.

A batch is a dict of parameter arrays, one row per rocket (scalars shared by every row); the
state of each rocket is a vector of ``K_STATE`` numbers, indexed by the names below.
"""
from __future__ import annotations

import numpy as np

# time, speed along the heading, heading, downrange, height, path length, work of the thrust,
# work against the drag
T_, V_, TH, X_, H_, S_, WT, WD = range(8)
K_STATE = 8


def batch_rows(q: dict, idx) -> dict:
    """The rows ``idx`` of the batch ``q`` (its per-rocket arrays indexed, the rest shared)."""
    return {k: (v[idx] if isinstance(v, np.ndarray) and v.ndim == 1 else v)
            for k, v in q.items()}
