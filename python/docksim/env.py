"""docksim.DockingEnv: the C++ docking environment with Gymnasium's Env API (Gymnasium >= 1.0).

    env = docksim.make("paper-2d")             # or a path, or "docksim/Paper2D-v0"
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

Seeding (Gymnasium's rules): ``reset(seed=S)`` re-seeds both ``np_random`` and the episode RNG
of the C++ environment with S, so the episode is the one ``docksim run SCENARIO --seed S`` runs
first; ``reset()`` continues the RNG (episode k of a run); the first ``reset()`` without any seed
draws the C++ seed from ``np_random`` (fresh entropy). The same scenario and seeds give the same
trajectory, bit for bit.
"""

import warnings
from pathlib import Path
from typing import Any

import numpy as np

from . import _docksim
from ._paths import scenario_dir
from .overrides import to_pairs
from .spaces import EnvBase, make_box

RENDER_MODES = ["rgb_array"]


def scenario_path(scenario: str | Path) -> str:
    """A scenario file from a path, a shipped scenario's name ("paper-2d") or a registered id
    ("docksim/Paper2D-v0")."""
    from .registration import registry  # registration imports this module

    text = str(scenario)
    if text in registry:
        return str(registry[text])
    p = Path(text)
    if p.is_file():
        return str(p)
    shipped = scenario_dir() / (text if text.endswith(".yaml") else text + ".yaml")
    if "/" not in text and shipped.is_file():
        return str(shipped)
    names = ", ".join(sorted(f.stem for f in scenario_dir().glob("*.yaml")))
    raise ValueError(
        f"docksim: no scenario '{text}' (expected a scenario file, a registered id such as "
        f"docksim/Paper2D-v0, or a shipped scenario: {names})"
    )


def _check_seed(seed: Any) -> None:
    if seed is None:
        return
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or not 0 <= seed < 2**64:
        raise ValueError(f"docksim: a seed must be an int in [0, 2**64) (got {seed!r})")


class DockingEnv(EnvBase):
    """The docking task of a scenario file. Observation and action spaces are float32 Boxes with
    the C++ bounds (``observation_names`` / ``action_names`` name each entry); actions outside
    [-1, 1] are clipped, NaN or wrongly shaped ones raise ValueError. ``info`` is a dict: success,
    reason, steps, distance, inside_region, inside_capture, held_steps, arrival_speed (in the
    success pose only), thrust_impulse [N s], thrust_energy [J], contact {...} and reward_terms
    {name: value} (docs/outputs.md)."""

    metadata = {"render_modes": RENDER_MODES, "render_fps": 2.0}

    def __init__(
        self,
        scenario: str | Path,
        render_mode: str | None = None,
        *,
        overrides: dict[str, Any] | None = None,
        render_size: tuple[int, int] = (640, 480),
        camera: str = "top",
        render_samples: int = 2,
        docking_view: bool = False,
        **override_keywords: Any,
    ):
        if render_mode is not None and render_mode not in RENDER_MODES:
            raise ValueError(f"docksim: render_mode must be None or 'rgb_array' (got {render_mode!r})")
        self._core = _docksim.Env(
            scenario_path(scenario), to_pairs(overrides, override_keywords), record=render_mode is not None
        )
        for w in self._core.warnings:
            warnings.warn(f"docksim: {w}", stacklevel=2)
        low, high, self.observation_names = self._core.observation_space
        self.observation_space = make_box(low, high)
        low, high, self.action_names = self._core.action_space
        self.action_space = make_box(low, high)
        self.render_mode = render_mode
        self.metadata = {"render_modes": RENDER_MODES, "render_fps": 1.0 / self._core.control_step}
        self._render = dict(width=int(render_size[0]), height=int(render_size[1]), camera=camera,
                            samples=int(render_samples), docking_view=bool(docking_view))
        self._seeded = False

    # ---- Gymnasium API -----------------------------------------------------------------------

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        _check_seed(seed)
        super().reset(seed=seed)
        if options:
            raise ValueError(f"docksim: reset() takes no options (got {sorted(options)})")
        if seed is None and not self._seeded:
            seed = int(self.np_random.integers(0, 2**63))  # unseeded: random, from np_random
        self._seeded = True
        return self._core.reset(None if seed is None else int(seed))

    def step(self, action):
        return self._core.step(action)

    def render(self):
        """H x W x 3 uint8: the episode so far (OSMesa, off screen). None without a render_mode."""
        if self.render_mode is None:
            warnings.warn("docksim: render() without render_mode='rgb_array' draws nothing", stacklevel=2)
            return None
        return self._core.render(**self._render)

    def close(self) -> None:
        self._core.close()

    # ---- docksim extras ----------------------------------------------------------------------

    @property
    def state(self) -> dict[str, Any]:
        """t [s], eta = [x y z phi theta psi] (NED), nu = [u v w p q r] (body), nose (relative to
        the goal, station frame), rpm, the commands held in the last step, and coefficients: the
        episode's scale factors {added_mass, damping} on the vehicle's (a scenario's
        `coefficients:`, drawn per episode for domain randomisation; 1 and 1 without it)."""
        return self._core.state()

    @property
    def scenario_file(self) -> str:
        return self._core.scenario_file

    @property
    def max_steps(self) -> int:
        return self._core.max_steps

    def __repr__(self) -> str:
        return f"DockingEnv({self._core.scenario_name!r}, {self._core.mode})"


def make(scenario: str | Path, render_mode: str | None = None, **kwargs: Any) -> DockingEnv:
    """A DockingEnv. ``scenario``: a file, a shipped scenario's name or a registered id.
    Keywords: ``overrides={"time.max_steps": 200}`` or ``time__max_steps=200`` change the
    scenario before it is checked (a bad value raises docksim.LoadError naming file, line, key);
    ``render_size=(W, H)``, ``camera`` (top, side, iso, chase), ``render_samples``,
    ``docking_view`` set up render()."""
    return DockingEnv(scenario, render_mode, **kwargs)
