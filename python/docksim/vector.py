"""docksim.DockingVecEnv: N docking environments stepped in C++ threads (GIL released), with
Gymnasium 1.x's VectorEnv API.

    envs = docksim.make_vec("paper-2d", num_envs=8, threads=2)
    obs, infos = envs.reset(seed=0)                   # env i gets seed + i; obs (8, 9) float32
    obs, rewards, terminated, truncated, infos = envs.step(actions)   # actions (8, 3)

Autoreset: ``metadata["autoreset_mode"]`` is AutoresetMode.NEXT_STEP, Gymnasium's default: an
environment that terminated or truncated at step t is reset by step t+1, which ignores its
action and returns reward 0, terminated = truncated = False and the new episode's first
observation and info. ``autoreset_mode="same_step"`` resets inside step t instead (Gymnasium's
SAME_STEP: the new episode's observation, the last one in ``infos["final_obs"]`` and
``infos["final_info"]``).

Infos are Gymnasium vector infos: a dict of arrays of length N, each key with a boolean mask
``"_key"`` (nested dicts likewise); ``arrival_speed`` and ``contact.first_speed`` are masked off
(0) where not defined. A mask that is all True is one read-only array shared by the keys of a
call (fewer numpy allocations per step). Environments are stepped in C++ (environment i on thread i mod threads),
so results are bit-identical to stepping N DockingEnvs one after another, for any thread count.
With ``copy=False`` every call returns the same observation array, overwritten by the next call
(Gymnasium's ``copy=False``); the default gives a new array each time.
"""

import os
from pathlib import Path
from typing import Any

from . import _docksim
from .env import _check_seed, scenario_path
from .overrides import to_pairs
from .spaces import AutoresetMode, VectorEnvBase, batch_box, make_box, np_random

_MODES = {"next_step": "next_step", "same_step": "same_step"}


def _mode_name(mode: Any) -> str:
    if isinstance(mode, AutoresetMode) or type(mode).__name__ == "AutoresetMode":
        mode = {"NextStep": "next_step", "SameStep": "same_step"}.get(mode.value, mode.value)
    if mode not in _MODES:
        raise ValueError(f"docksim: autoreset_mode must be next_step or same_step (got {mode!r})")
    return _MODES[mode]


class DockingVecEnv(VectorEnvBase):
    """See the module documentation."""

    def __init__(
        self,
        scenario: str | Path,
        num_envs: int,
        threads: int | None = None,
        *,
        overrides: dict[str, Any] | None = None,
        autoreset_mode: Any = "next_step",
        copy: bool = True,
        **override_keywords: Any,
    ):
        if isinstance(num_envs, bool) or not isinstance(num_envs, int) or num_envs < 1:
            raise ValueError(f"docksim: num_envs must be an int >= 1 (got {num_envs!r})")
        if threads is None:
            threads = min(num_envs, os.cpu_count() or 1)
        if isinstance(threads, bool) or not isinstance(threads, int) or threads < 1:
            raise ValueError(f"docksim: threads must be an int >= 1 or None (got {threads!r})")
        mode = _mode_name(autoreset_mode)
        self._core = _docksim.VecEnv(
            scenario_path(scenario), to_pairs(overrides, override_keywords), num_envs, threads, mode, copy
        )
        self.num_envs = num_envs
        low, high, self.observation_names = self._core.observation_space
        self.single_observation_space = make_box(low, high)
        self.observation_space = batch_box(low, high, num_envs)
        alow, ahigh, self.action_names = self._core.action_space
        self.single_action_space = make_box(alow, ahigh)
        self.action_space = batch_box(alow, ahigh, num_envs)
        self.autoreset_mode = AutoresetMode.NEXT_STEP if mode == "next_step" else AutoresetMode.SAME_STEP
        self.metadata = {
            "autoreset_mode": self.autoreset_mode,
            "render_modes": [],
            "render_fps": 1.0 / self._core.control_step,
        }
        self.render_mode = None
        self.copy = copy

    @property
    def threads(self) -> int:
        """C++ worker threads (the calling thread is one of them)."""
        return self._core.threads

    def reset(self, *, seed: int | list | None = None, options: dict[str, Any] | None = None):
        """Environment i is reset with seed + i (an int), or continues its own RNG (None)."""
        if isinstance(seed, (list, tuple)):
            raise ValueError(
                "docksim: a vector env takes one int seed (environment i gets seed + i) or None, not a list"
            )
        _check_seed(seed)
        if seed is not None:
            self._np_random, self._np_random_seed = np_random(int(seed))
        if options:
            raise ValueError(f"docksim: reset() takes no options (got {sorted(options)})")
        return self._core.reset(None if seed is None else int(seed))

    def step(self, actions):
        return self._core.step(actions)

    def __repr__(self) -> str:
        return f"DockingVecEnv({Path(self._core.scenario_file).stem!r}, num_envs={self.num_envs}, threads={self.threads})"


def make_vec(scenario: str | Path, num_envs: int = 1, threads: int | None = None, **kwargs: Any) -> DockingVecEnv:
    """A DockingVecEnv of num_envs environments on ``threads`` C++ threads (default:
    min(num_envs, CPUs)). Keywords as for make() (overrides), plus ``autoreset_mode`` and
    ``copy``."""
    if kwargs.pop("render_mode", None) is not None:
        raise ValueError("docksim: the vector env does not render (render_mode must be None)")
    return DockingVecEnv(scenario, num_envs, threads, **kwargs)
