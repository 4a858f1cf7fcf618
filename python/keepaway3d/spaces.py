"""Spaces: Gymnasium's when it is importable, else minimal ones with the same
attributes (n, shape, dtype, low, high, sample(), contains(), seed())."""
import numpy as np

try:  # pragma: no cover - only where Gymnasium is installed
    from gymnasium.spaces import Box, Discrete  # noqa: F401
    HAVE_GYMNASIUM = True
except ImportError:
    HAVE_GYMNASIUM = False

    class Discrete:
        """The integers 0 .. n-1."""

        def __init__(self, n, seed=None):
            if int(n) < 1:
                raise ValueError(f"Discrete needs n >= 1 (got {n})")
            self.n = int(n)
            self.shape = ()
            self.dtype = np.dtype(np.int64)
            self.low, self.high = 0, self.n - 1
            self.np_random = np.random.default_rng(seed)

        def seed(self, seed=None):
            self.np_random = np.random.default_rng(seed)
            return [seed]

        def sample(self):
            return int(self.np_random.integers(self.n))

        def contains(self, x):
            if isinstance(x, (bool, np.bool_)):
                return False
            if isinstance(x, (int, np.integer)):
                return 0 <= int(x) < self.n
            if isinstance(x, np.ndarray) and x.shape == () and np.issubdtype(x.dtype, np.integer):
                return 0 <= int(x) < self.n
            return False

        def __contains__(self, x):
            return self.contains(x)

        def __repr__(self):
            return f"Discrete({self.n})"

        def __eq__(self, other):
            return isinstance(other, Discrete) and other.n == self.n

    class Box:
        """A box in R^shape, [low, high] per component."""

        def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
            self.dtype = np.dtype(dtype)
            if shape is None:
                shape = np.shape(low) if np.ndim(low) else np.shape(high)
            self.shape = tuple(int(s) for s in shape)
            self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
            self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()
            if np.any(self.low > self.high):
                raise ValueError("Box needs low <= high")
            self.np_random = np.random.default_rng(seed)

        def seed(self, seed=None):
            self.np_random = np.random.default_rng(seed)
            return [seed]

        def sample(self):
            lo = np.where(np.isfinite(self.low), self.low, -1e3).astype(np.float64)
            hi = np.where(np.isfinite(self.high), self.high, 1e3).astype(np.float64)
            return self.np_random.uniform(lo, hi).astype(self.dtype)

        def contains(self, x):
            x = np.asarray(x)
            if x.shape != self.shape or not np.can_cast(x.dtype, self.dtype, casting="same_kind"):
                return False
            return bool(np.all(x >= self.low) and np.all(x <= self.high))

        def __contains__(self, x):
            return self.contains(x)

        def __repr__(self):
            return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"
