"""The state vector of the whole flight: ``K_STATE`` numbers per rocket of a batch
(``rocketbook.models.batch``), indexed by the names below."""
from __future__ import annotations

# time, speed along the heading, heading, downrange, height, path length, work of the thrust,
# work against the drag
T_, V_, TH, X_, H_, S_, WT, WD = range(8)
K_STATE = 8
