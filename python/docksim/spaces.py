"""Gymnasium when it is importable, else a small numpy-only stand-in with the same behaviour for
what docksim uses: ``Box`` (float32, bounds, ``sample``, ``contains``, ``seed``), the
``np_random`` seeding of ``gymnasium.utils.seeding``, and the ``Env`` / ``VectorEnv`` bases.

``GYMNASIUM`` says which one is in use.
"""

from enum import Enum
from typing import Any

import numpy as np

try:  # pragma: no cover - depends on the machine
    import gymnasium as _gym
    from gymnasium.spaces import Box as _GymBox
    from gymnasium.vector import AutoresetMode as _GymAutoresetMode
    from gymnasium.vector import VectorEnv as _GymVectorEnv

    GYMNASIUM = True
except ImportError:
    _gym = None
    GYMNASIUM = False


def np_random(seed: int | None = None) -> tuple[np.random.Generator, int]:
    """A generator and the seed it came from, as ``gymnasium.utils.seeding.np_random`` makes them:
    PCG64 on ``SeedSequence(seed)``; without a seed, fresh OS entropy."""
    if seed is not None and not (isinstance(seed, (int, np.integer)) and not isinstance(seed, bool) and seed >= 0):
        raise ValueError(f"docksim: a seed must be a non-negative int (got {seed!r})")
    seq = np.random.SeedSequence(None if seed is None else int(seed))
    return np.random.Generator(np.random.PCG64(seq)), int(seq.entropy)


class ShimBox:
    """A float32 box (numpy only), behaving like ``gymnasium.spaces.Box`` for finite bounds."""

    def __init__(self, low: np.ndarray, high: np.ndarray, seed: int | None = None):
        self.low = np.asarray(low, dtype=np.float32)
        self.high = np.asarray(high, dtype=np.float32)
        if self.low.shape != self.high.shape:
            raise ValueError(f"docksim: low and high have different shapes ({self.low.shape}, {self.high.shape})")
        self.shape = self.low.shape
        self.dtype = np.dtype(np.float32)
        self._np_random: np.random.Generator | None = None
        if seed is not None:
            self.seed(seed)

    @property
    def np_random(self) -> np.random.Generator:
        if self._np_random is None:
            self._np_random, _ = np_random()
        return self._np_random

    def seed(self, seed: int | None = None) -> list[int]:
        self._np_random, used = np_random(seed)
        return [used]

    def sample(self) -> np.ndarray:
        """Uniform in the box (every docksim bound is finite)."""
        return self.np_random.uniform(self.low, self.high).astype(np.float32)

    def contains(self, x: Any) -> bool:
        if not isinstance(x, np.ndarray):
            try:
                x = np.asarray(x, dtype=self.dtype)
            except (ValueError, TypeError):
                return False
        return bool(
            np.can_cast(x.dtype, self.dtype)
            and x.shape == self.shape
            and np.all(x >= self.low)
            and np.all(x <= self.high)
        )

    def __contains__(self, x: Any) -> bool:
        return self.contains(x)

    def is_bounded(self, manner: str = "both") -> bool:
        return bool(np.all(np.isfinite(self.low)) and np.all(np.isfinite(self.high)))

    def __eq__(self, other: Any) -> bool:
        return (
            isinstance(other, ShimBox)
            and self.shape == other.shape
            and np.array_equal(self.low, other.low)
            and np.array_equal(self.high, other.high)
        )

    def __repr__(self) -> str:
        return f"Box({self.low}, {self.high}, {self.shape}, float32)"


def make_box(low: np.ndarray, high: np.ndarray):
    """A float32 Box with these bounds: gymnasium.spaces.Box, or the stand-in."""
    if GYMNASIUM:
        return _GymBox(low=np.asarray(low, np.float32), high=np.asarray(high, np.float32), dtype=np.float32)
    return ShimBox(low, high)


def batch_box(low: np.ndarray, high: np.ndarray, n: int):
    """The Box of n stacked samples, shape (n, *shape), as Gymnasium's batch_space makes it."""
    return make_box(np.tile(np.asarray(low, np.float32), (n, 1)), np.tile(np.asarray(high, np.float32), (n, 1)))


class ShimAutoresetMode(Enum):
    """gymnasium.vector.AutoresetMode's values."""

    NEXT_STEP = "NextStep"
    SAME_STEP = "SameStep"
    DISABLED = "Disabled"


class ShimEnv:
    """The parts of gymnasium.Env that docksim relies on."""

    metadata: dict[str, Any] = {"render_modes": []}
    render_mode: str | None = None
    spec = None
    _np_random: np.random.Generator | None = None
    _np_random_seed: int | None = None

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        if seed is not None:
            self._np_random, self._np_random_seed = np_random(seed)

    @property
    def np_random(self) -> np.random.Generator:
        if self._np_random is None:
            self._np_random, self._np_random_seed = np_random()
        return self._np_random

    @np_random.setter
    def np_random(self, value: np.random.Generator) -> None:
        self._np_random = value
        self._np_random_seed = -1

    @property
    def np_random_seed(self) -> int:
        if self._np_random_seed is None:
            self._np_random, self._np_random_seed = np_random()
        return self._np_random_seed

    @property
    def unwrapped(self):
        return self

    def close(self) -> None:
        pass

    def __enter__(self):
        return self

    def __exit__(self, *args: Any) -> bool:
        self.close()
        return False

    def __str__(self) -> str:
        return f"<{type(self).__name__} instance>"


class ShimVectorEnv(ShimEnv):
    """The parts of gymnasium.vector.VectorEnv that docksim relies on."""

    closed = False

    def close(self, **kwargs: Any) -> None:
        if self.closed:
            return
        self.close_extras(**kwargs)
        self.closed = True

    def close_extras(self, **kwargs: Any) -> None:
        pass


if GYMNASIUM:  # pragma: no cover - depends on the machine
    EnvBase = _gym.Env
    VectorEnvBase = _GymVectorEnv
    AutoresetMode = _GymAutoresetMode
else:
    EnvBase = ShimEnv
    VectorEnvBase = ShimVectorEnv
    AutoresetMode = ShimAutoresetMode
