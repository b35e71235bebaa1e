"""Where the ego is along its route: windowed projection onto the 1 m route polyline.

A step only searches a window around the last index (cheap); a global search runs only when
the windowed match is far off (the ego left the route or jumped).
"""

from __future__ import annotations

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
        self.back, self.ahead = back, ahead

    def _search(self, xy: np.ndarray, lo: int, hi: int) -> tuple[float, float, int]:
        a, d, l2 = self.p[lo:hi], self.d[lo:hi], self.l2[lo:hi]
        t = np.clip(((xy - a) * d).sum(axis=1) / l2, 0.0, 1.0)
        q = a + t[:, None] * d
        dist2 = ((q - xy) ** 2).sum(axis=1)
        k = int(np.argmin(dist2))
        i = lo + k
        s = self.s[i] + t[k] * (self.s[i + 1] - self.s[i])
        return float(s), float(np.sqrt(dist2[k])), i

    def project(self, xy_m, index_hint: int) -> tuple[float, float, int]:
        """-> (s [m], distance to the polyline [m], segment index) near ``index_hint``."""
        xy = np.asarray(xy_m, dtype=np.float64)
        n = len(self.d)
        lo, hi = max(0, index_hint - self.back), min(n, index_hint + self.ahead)
        s, dist, i = self._search(xy, lo, hi)
        if dist > 8.0 and (lo > 0 or hi < n):
            s2, dist2, i2 = self._search(xy, 0, n)
            if dist2 < dist - 1.0:
                return s2, dist2, i2
        return s, dist, i
