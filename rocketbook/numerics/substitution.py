"""The change of variable that cancels a square-root end of a jet: q = end + sign·w², with w
linear in σ ∈ [-1, 1].

The water jet's speed vanishes like √(x_e - x) where the air is back at P_A (chapter 1), the
gas jet's like √(ρ - ρ_b) (chapter 4).  In w the integrands are smooth: x = x_e - w²
(``sign`` -1) for the water, ρ = ρ_b + w² (``sign`` +1) for the air, and dq = 2·sign·w dw
cancels the zero.  Every model that meets such an end uses these three functions: the
paper's water and gas solvers (``models.water``, ``models.gas``) and the whole flight's
phases (``models.whole.phases``).
"""
from __future__ import annotations

import numpy as np


def square_root_ends(end, a, b, sign):
    """w at the two ends of a phase from q = a to q = b: √(sign·(a - end)) and
    √(sign·(b - end)), 0 where the end is reached or passed."""
    return (np.sqrt(np.maximum(sign * (a - end), 0.0)),
            np.sqrt(np.maximum(sign * (b - end), 0.0)))


def square_root_map(end, w_a, w_b, sign, sigma):
    """(q, dq/dσ, w²) at σ, with w = w_a + (w_b - w_a)(σ + 1)/2 and q = end + sign·w²;
    w² is sign·(q - end) without the rounding of q."""
    # (w_b - w_a)/2 · (σ + 1) rounds as (w_b - w_a) · (σ + 1)/2 does (halving is exact):
    # the same w, one pass over the nodes fewer
    w = w_a + ((w_b - w_a) / 2) * (sigma + 1)
    w2 = w * w
    if sign < 0:
        return end - w2, w * (w_a - w_b), w2
    return end + w2, w * (w_b - w_a), w2


class SquareRootMap:
    """:func:`square_root_map` bound to its ends: ``map(σ)`` gives (q, dq/dσ) and keeps the
    w² of that σ, which ``map.w2(σ)`` hands back when asked at the same σ (a model's state
    is evaluated at the σ its base map was just called with, and needs q - end without the
    rounding of q), else computes."""

    def __init__(self, end, w_a, w_b, sign):
        self.end, self.w_a, self.w_b, self.sign = end, w_a, w_b, sign
        self._last = (None, None)

    def __call__(self, sigma):
        q, dq, w2 = square_root_map(self.end, self.w_a, self.w_b, self.sign, sigma)
        self._last = (sigma, w2)
        return q, dq

    def w2(self, sigma):
        if self._last[0] is sigma:
            return self._last[1]
        return square_root_map(self.end, self.w_a, self.w_b, self.sign, sigma)[2]


def square_root_fraction(end, w_a, w_b, sign, q):
    """The inverse of :func:`square_root_map`: (σ + 1)/2 of q (NaN where w_a = w_b)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return (np.sqrt(np.maximum(sign * (q - end), 0.0)) - w_a) / (w_b - w_a)
