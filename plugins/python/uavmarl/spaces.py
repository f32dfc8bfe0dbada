"""uavmarl.Box and uavmarl.Discrete, the observation, state and action spaces.

With gymnasium importable (see _compat.py) they subclass gymnasium.spaces.Box and
gymnasium.spaces.Discrete, so every isinstance check of gymnasium, PettingZoo, RLlib or
SuperSuit accepts them. Without it they are stand-ins that keep gymnasium 1.1's protocol:
`shape`, `dtype`, `seed(seed) -> seed`, `np_random` (the space's own generator, seeded
by seed() or lazily), `sample(mask=None, probability=None)` drawing from it, `contains`
and `in`, equality, and Box's `low`, `high`, `bounded_below`, `bounded_above`,
`is_bounded()`, Discrete's `n`, `start`.

Both paths add one thing to sample(): `sample(rng)` with a numpy Generator or an int seed
draws from that generator instead of the space's own (the API of the module before
gymnasium compatibility); any other first argument is gymnasium's `mask`.
"""

import numbers

import numpy as np

from ._compat import gymnasium


def _generator(rng):
    if isinstance(rng, np.random.Generator):
        return rng
    return np.random.default_rng(rng)  # a seed


def _is_generator_argument(value):
    return isinstance(value, np.random.Generator) or (
        isinstance(value, numbers.Integral) and not isinstance(value, (bool, np.bool_)))


def _draw_box(box, g):
    """Uniform within finite bounds, normal where both are infinite, exponential from a
    single finite one (gymnasium's rule for real Boxes)."""
    low, high = np.asarray(box.low, dtype=np.float64), np.asarray(box.high, dtype=np.float64)
    low_finite, high_finite = np.isfinite(low), np.isfinite(high)
    out = g.standard_normal(box.shape)
    both = low_finite & high_finite
    out[both] = g.uniform(low[both], high[both])
    only_low = low_finite & ~high_finite
    out[only_low] = low[only_low] + g.exponential(size=int(only_low.sum()))
    only_high = ~low_finite & high_finite
    out[only_high] = high[only_high] - g.exponential(size=int(only_high.sum()))
    # Uniform draws are in [low, high) in float64; rounding to float32 may reach high, never
    # pass it, but clip so that a cast never leaves the box.
    return np.clip(out.astype(box.dtype), box.low, box.high)


def _draw_discrete(space, g, mask=None, probability=None):
    if mask is not None:
        mask = np.asarray(mask)
        if mask.shape != (space.n,):
            raise ValueError(f"Discrete.sample: mask of shape {mask.shape}; expected ({space.n},)")
        allowed = np.flatnonzero(mask)
        if allowed.size == 0:
            return np.int64(space.start)
        return np.int64(space.start + g.choice(allowed))
    if probability is not None:
        probability = np.asarray(probability, dtype=np.float64)
        if probability.shape != (space.n,) or not np.isclose(probability.sum(), 1.0):
            raise ValueError(f"Discrete.sample: probability must be {space.n} values summing to 1")
        return np.int64(space.start + g.choice(space.n, p=probability))
    return np.int64(space.start + g.integers(space.n))


class _Space:
    """gymnasium.spaces.Space's protocol, for when gymnasium is not importable."""

    def __init__(self, shape=None, dtype=None, seed=None):
        self._shape = None if shape is None else tuple(int(d) for d in shape)
        self.dtype = None if dtype is None else np.dtype(dtype)
        self._np_random = None
        if isinstance(seed, np.random.Generator):
            self._np_random = seed
        elif seed is not None:
            self.seed(seed)

    @property
    def shape(self):
        return self._shape

    @property
    def np_random(self):
        """The space's own generator, seeded from fresh entropy on first use unless seed()
        was called."""
        if self._np_random is None:
            self.seed()
        return self._np_random

    @property
    def is_np_flattenable(self):
        return True

    def seed(self, seed=None):
        """Seeds the space's generator as gymnasium does (a SeedSequence of SEED into PCG64);
        returns the seed used (fresh entropy for None)."""
        if seed is not None and (not isinstance(seed, numbers.Integral) or seed < 0):
            raise ValueError(f"seed: {seed!r}; expected an integer >= 0 or None")
        sequence = np.random.SeedSequence(None if seed is None else int(seed))
        self._np_random = np.random.Generator(np.random.PCG64(sequence))
        return sequence.entropy

    def __contains__(self, x):
        return self.contains(x)


class _FallbackBox(_Space):
    """Real arrays of SHAPE, each entry within [low, high] (infinite bounds allowed)."""

    def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
        if shape is None:
            shape = np.shape(low) if np.shape(low) != () else np.shape(high)
        super().__init__(shape, dtype, seed)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()
        if np.any(self.low > self.high):
            raise ValueError("Box: some low bound is above its high bound")
        self.bounded_below = -np.inf < self.low
        self.bounded_above = np.inf > self.high

    def is_bounded(self, manner="both"):
        below, above = bool(np.all(self.bounded_below)), bool(np.all(self.bounded_above))
        if manner == "both":
            return below and above
        if manner == "below":
            return below
        if manner == "above":
            return above
        raise ValueError(f"manner: {manner!r}; allowed: both, below, above")

    def sample(self, mask=None, probability=None):
        if mask is not None or probability is not None:
            raise ValueError("Box.sample takes neither a mask nor a probability")
        return _draw_box(self, self.np_random)

    def contains(self, x):
        if not isinstance(x, np.ndarray):
            try:
                x = np.asarray(x, dtype=self.dtype)
            except (ValueError, TypeError):
                return False
        return bool(np.can_cast(x.dtype, self.dtype) and x.shape == self.shape
                    and np.all(x >= self.low) and np.all(x <= self.high))

    def __eq__(self, other):
        return (isinstance(other, _FallbackBox) and self.shape == other.shape
                and self.dtype == other.dtype and np.allclose(self.low, other.low)
                and np.allclose(self.high, other.high))

    def __repr__(self):
        def text(a):
            return str(a.flat[0]) if a.size and np.all(a == a.flat[0]) else str(a)
        return f"Box({text(self.low)}, {text(self.high)}, {self.shape}, {self.dtype})"


class _FallbackDiscrete(_Space):
    """The integers start, ..., start + n - 1, as np.int64."""

    def __init__(self, n, seed=None, start=0):
        super().__init__((), np.int64, seed)
        self.n = np.int64(n)
        self.start = np.int64(start)
        if self.n <= 0:
            raise ValueError(f"Discrete: n = {n}; expected n > 0")

    def sample(self, mask=None, probability=None):
        return _draw_discrete(self, self.np_random, mask, probability)

    def contains(self, x):
        if isinstance(x, (bool, np.bool_)):
            return False
        if isinstance(x, int):
            value = np.int64(x)
        elif (isinstance(x, (np.generic, np.ndarray)) and np.issubdtype(x.dtype, np.integer)
              and x.shape == ()):
            value = np.int64(x)
        else:
            return False
        return bool(self.start <= value < self.start + self.n)

    def __eq__(self, other):
        return (isinstance(other, _FallbackDiscrete) and self.n == other.n
                and self.start == other.start)

    def __repr__(self):
        if self.start == 0:
            return f"Discrete({self.n})"
        return f"Discrete({self.n}, start={self.start})"


if gymnasium is not None:
    _BoxBase, _DiscreteBase = gymnasium.spaces.Box, gymnasium.spaces.Discrete
else:
    _BoxBase, _DiscreteBase = _FallbackBox, _FallbackDiscrete


class Box(_BoxBase):
    __doc__ = _FallbackBox.__doc__

    def sample(self, rng=None, *args, **kwargs):
        """A draw from the space's generator (gymnasium's sample(mask=None, ...)), or, given
        a numpy Generator or an int seed, from that."""
        if _is_generator_argument(rng):
            return _draw_box(self, _generator(rng))
        return super().sample(rng, *args, **kwargs)


class Discrete(_DiscreteBase):
    __doc__ = _FallbackDiscrete.__doc__

    def sample(self, rng=None, *args, **kwargs):
        """A draw from the space's generator (gymnasium's sample(mask=None, ...)), or, given
        a numpy Generator or an int seed, from that."""
        if _is_generator_argument(rng):
            return _draw_discrete(self, _generator(rng))
        return super().sample(rng, *args, **kwargs)
