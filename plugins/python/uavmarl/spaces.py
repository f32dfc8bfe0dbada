"""Observation and action spaces without gymnasium (Debian 12 lacks it): the attributes of
gymnasium's Box and Discrete that learners read (shape, dtype, low/high, n) and sample()."""

import numpy as np


def _generator(rng):
    if rng is None:
        return np.random.default_rng()
    if isinstance(rng, np.random.Generator):
        return rng
    return np.random.default_rng(rng)  # a seed


class Box:
    """Real vectors of SHAPE, each entry within [low, high] (infinite bounds allowed)."""

    def __init__(self, low, high, shape, dtype=np.float32):
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()

    def sample(self, rng=None):
        """Uniform within finite bounds, normal where both are infinite, exponential from a
        finite one (gymnasium's rule). RNG: a numpy Generator, a seed, or None."""
        g = _generator(rng)
        low_finite, high_finite = np.isfinite(self.low), np.isfinite(self.high)
        out = g.standard_normal(self.shape)
        both = low_finite & high_finite
        out[both] = g.uniform(self.low[both], self.high[both])
        only_low = low_finite & ~high_finite
        out[only_low] = self.low[only_low] + g.exponential(size=int(only_low.sum()))
        only_high = ~low_finite & high_finite
        out[only_high] = self.high[only_high] - g.exponential(size=int(only_high.sum()))
        return out.astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return (x.shape == self.shape and np.can_cast(x.dtype, self.dtype, "same_kind")
                and bool(np.all(x >= self.low)) and bool(np.all(x <= self.high)))

    def __eq__(self, other):
        return (isinstance(other, Box) and self.shape == other.shape
                and self.dtype == other.dtype and np.array_equal(self.low, other.low)
                and np.array_equal(self.high, other.high))

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


class Discrete:
    """The integers start, ..., start + n - 1."""

    def __init__(self, n, start=0):
        self.n = int(n)
        self.start = int(start)
        self.shape = ()
        self.dtype = np.dtype(np.int64)

    def sample(self, rng=None):
        """Uniform over the n values. RNG: a numpy Generator, a seed, or None."""
        return np.int64(self.start + _generator(rng).integers(self.n))

    def contains(self, x):
        try:
            value = int(x)
        except (TypeError, ValueError):
            return False
        return value == x and self.start <= value < self.start + self.n

    def __eq__(self, other):
        return isinstance(other, Discrete) and (self.n, self.start) == (other.n, other.start)

    def __repr__(self):
        return f"Discrete({self.n})" if self.start == 0 else f"Discrete({self.n}, start={self.start})"
