"""The one typed result of every integrator (each engine and :func:`kovrod.numeric.integrate`); their error
is :class:`kovrod.core.errors.NumericalError`.

>>> sol = Solution(s=[0.0, 1.0], x=[[1.0], [2.0]], local_error=0.0, drift={}, steps=1,
...                evaluations=15, method="taylor")
>>> sol.final, sol.global_error
([2.0], None)
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any


@dataclass(frozen=True)
class Solution:
    """States at the requested arc lengths, with the evidence of their accuracy.

    * ``s``: the output arc lengths (float64 array, or a list of ``mpmath.mpf``);
    * ``x``: the states, shape ``(len(s), n)``, or ``(batch, len(s), n)`` for a batch
      (float64), or a list of lists of ``mpmath.mpf``;
    * ``local_error``: the accumulated *local* error estimate (the sum of the per-step estimates, per
      trajectory for a batch; NaN where a backend gives none).  It is not a bound on the error of the
      state: on a chaotic orbit it stays at 1e-12 while the state is wrong by O(1);
    * ``global_error``: the measured global error, ``None`` unless ``integrate(..., verify=True)``:
      the largest difference over the outputs from a much more precise rerun (``info["verify"]``);
    * ``drift``: ``name -> max |I(x(s)) - I(x(0))|`` over the outputs (per trajectory for a batch);
    * ``steps``, ``evaluations``: work done (per trajectory for a batch); for the Taylor
      method one evaluation is one order of the coefficient recurrence;
    * ``method``: which integrator produced it; ``info``: method-specific details (order, ...).
    """

    s: Any
    x: Any
    local_error: Any
    drift: dict[str, Any]
    steps: Any
    evaluations: Any
    method: str
    info: dict[str, Any] = field(default_factory=dict)
    global_error: Any = None

    @property
    def final(self) -> Any:
        """The state at the last output arc length (for a batch: shape ``(batch, n)``)."""
        if hasattr(self.x, "ndim") and self.x.ndim == 3:
            return self.x[:, -1, :]
        return self.x[-1]


__all__ = ["Solution"]
