"""Where a point is along a route: windowed projection onto a route polyline.

The one projector of the package: the world session (route progress), the scenario actors,
the expert and the tests all use it. A step only searches a window around the last index
(cheap); a global search runs only when the windowed match is far off (the ego left the
route or jumped), or when there is no previous index yet (:meth:`RouteProjector.project_global`).
"""

from __future__ import annotations

import math

import numpy as np


class RouteProjector:
    """Project points onto a polyline (N, 2) [m] with cumulative distances s_m (N,) [m]."""

    def __init__(self, polyline_m: np.ndarray, s_m: np.ndarray, back: int = 15, ahead: int = 40):
        self.p = np.asarray(polyline_m, dtype=np.float64)
        self.s = np.asarray(s_m, dtype=np.float64)
        if self.p.ndim != 2 or self.p.shape[1] != 2 or len(self.p) < 2 or len(self.s) != len(self.p):
            raise ValueError(f"expected polyline (N>=2, 2) and s (N,), got {self.p.shape}, {self.s.shape}")
        self.d = np.diff(self.p, axis=0)
        self.l2 = np.maximum((self.d ** 2).sum(axis=1), 1e-12)
        # x and y as separate contiguous columns: the per-step search then needs no (N, 2)
        # temporaries or axis reductions (same arithmetic, bitwise the same result)
        self._ax, self._ay = self.p[:-1, 0].copy(), self.p[:-1, 1].copy()
        self._dx, self._dy = self.d[:, 0].copy(), self.d[:, 1].copy()
        self.back, self.ahead = back, ahead

    def _search(self, x: float, y: float, lo: int, hi: int) -> tuple[float, float, int]:
        ax, ay, dx, dy = self._ax[lo:hi], self._ay[lo:hi], self._dx[lo:hi], self._dy[lo:hi]
        t = np.clip(((x - ax) * dx + (y - ay) * dy) / self.l2[lo:hi], 0.0, 1.0)
        dist2 = (ax + t * dx - x) ** 2 + (ay + t * dy - y) ** 2
        k = int(dist2.argmin())
        i = lo + k
        s = self.s[i] + t[k] * (self.s[i + 1] - self.s[i])
        return float(s), math.sqrt(dist2[k]), i

    def project_global(self, xy_m) -> tuple[float, float, int]:
        """-> (s [m], distance to the polyline [m], segment index), searching every segment."""
        return self._search(float(xy_m[0]), float(xy_m[1]), 0, len(self.d))

    def project(self, xy_m, index_hint: int) -> tuple[float, float, int]:
        """-> (s [m], distance to the polyline [m], segment index) near ``index_hint``."""
        x, y = float(xy_m[0]), float(xy_m[1])
        n = len(self.d)
        lo, hi = max(0, index_hint - self.back), min(n, index_hint + self.ahead)
        s, dist, i = self._search(x, y, lo, hi)
        if dist > 8.0 and (lo > 0 or hi < n):
            s2, dist2, i2 = self._search(x, y, 0, n)
            if dist2 < dist - 1.0:
                return s2, dist2, i2
        return s, dist, i
