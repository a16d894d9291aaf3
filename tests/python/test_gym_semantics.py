"""Gymnasium semantics, checked by our own test of what Gymnasium 1.x's env checker
(gymnasium/utils/env_checker.py, passive_env_checker.py) checks: spaces, reset and its seeding
(np_random), options, the step's return types, step determinism, render and close. Gymnasium
is not a Debian package; where it is installed its own check_env runs too."""

import inspect
from copy import deepcopy

import numpy as np
import pytest

import docksim

SCENARIOS = ["paper-2d", "pyramid-3d", "cross-current-gm-2d", "sonar-2d"]


def equivalent(a, b) -> bool:
    """Exactly equal data: same types, same keys, same array shapes, dtypes and values."""
    if type(a) is not type(b):
        return False
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(equivalent(a[k], b[k]) for k in a)
    if isinstance(a, (list, tuple)):
        return len(a) == len(b) and all(equivalent(x, y) for x, y in zip(a, b))
    if isinstance(a, np.ndarray):
        return a.shape == b.shape and a.dtype == b.dtype and bool(np.all(a == b))
    return bool(a == b)


def finite_everywhere(x) -> bool:
    if isinstance(x, dict):
        return all(finite_everywhere(v) for v in x.values())
    if isinstance(x, float):
        return np.isfinite(x)
    return True


@pytest.fixture(params=SCENARIOS)
def env(request):
    e = docksim.make(request.param)
    yield e
    e.close()


def test_spaces(env):
    for space, kind in [(env.observation_space, "observation"), (env.action_space, "action")]:
        assert space.low.shape == space.shape and space.high.shape == space.shape, kind
        assert space.dtype == np.float32, kind
        assert np.all(space.low < space.high), f"{kind}: low < high everywhere"
        assert np.all(np.isfinite(space.low)) and np.all(np.isfinite(space.high)), f"{kind}: finite bounds"
    # A normalised, symmetric action space (the checker's recommendation).
    assert np.all(env.action_space.low == -1) and np.all(env.action_space.high == 1)
    if docksim.GYMNASIUM:
        import gymnasium

        assert isinstance(env, gymnasium.Env)
        assert isinstance(env.observation_space, gymnasium.spaces.Box)


def test_api_surface(env):
    sig = inspect.signature(env.reset)
    assert "seed" in sig.parameters and sig.parameters["seed"].default is None
    assert "options" in sig.parameters
    assert "return_info" not in sig.parameters  # dropped from the API
    assert not callable(getattr(env, "seed", None)), "Env.seed() is gone: seeding goes through reset(seed=...)"
    assert env.unwrapped is env


def test_reset_returns_obs_and_info(env):
    result = env.reset()
    assert isinstance(result, tuple) and len(result) == 2
    obs, info = result
    assert isinstance(obs, np.ndarray) and obs.dtype == env.observation_space.dtype
    assert obs in env.observation_space
    assert isinstance(info, dict)


def test_reset_seed_determinism_and_np_random(env):
    obs_1, _ = env.reset(seed=123)
    assert obs_1 in env.observation_space
    assert env.unwrapped._np_random is not None, "reset(seed=...) sets np_random (super().reset(seed=seed))"
    rng_1 = deepcopy(env.unwrapped._np_random)
    obs_2, _ = env.reset()
    obs_3, _ = env.reset(seed=123)
    rng_3 = deepcopy(env.unwrapped._np_random)
    obs_4, _ = env.reset()
    for o in (obs_2, obs_3, obs_4):
        assert o in env.observation_space
    assert equivalent(obs_1, obs_3), "reset(seed=123) twice gives the same observation"
    assert equivalent(obs_2, obs_4), "reset() after reset(seed=123) gives the same observation"
    assert not equivalent(obs_1, obs_2), "reset() starts a new, different episode"
    assert rng_1.bit_generator.state == rng_3.bit_generator.state, "equal seeds, equal np_random states"
    obs_5, _ = env.reset(seed=456)
    assert obs_5 in env.observation_space
    assert env.unwrapped._np_random.bit_generator.state != rng_1.bit_generator.state, "other seed, other RNG"
    # np_random is Gymnasium's: PCG64 on SeedSequence(seed) (gymnasium.utils.seeding.np_random).
    expected = np.random.Generator(np.random.PCG64(np.random.SeedSequence(456)))
    assert env.unwrapped._np_random.bit_generator.state == expected.bit_generator.state


def test_reset_options(env):
    obs, info = env.reset(options={})
    assert obs in env.observation_space and isinstance(info, dict)
    obs, info = env.reset(seed=1, options=None)
    assert obs in env.observation_space
    with pytest.raises(ValueError, match="takes no options"):
        env.reset(options={"low": 1})


def test_unseeded_first_reset_is_random_and_np_random_seeded_from_entropy():
    a, b = docksim.make("paper-2d"), docksim.make("paper-2d")
    obs_a, _ = a.reset()
    obs_b, _ = b.reset()
    assert not equivalent(obs_a, obs_b), "two unseeded environments start differently"


def test_step_return_types(env):
    env.reset(seed=0)
    result = env.step(env.action_space.sample())
    assert isinstance(result, tuple) and len(result) == 5
    obs, reward, terminated, truncated, info = result
    assert isinstance(obs, np.ndarray) and obs.dtype == env.observation_space.dtype and obs in env.observation_space
    assert isinstance(reward, float) and np.isfinite(reward)
    assert isinstance(terminated, bool) and isinstance(truncated, bool)
    assert isinstance(info, dict)
    assert finite_everywhere(info), "no NaN in info: an undefined value is left out"


def test_step_determinism(env):
    env.action_space.seed(123)
    action = env.action_space.sample()
    env.reset(seed=123)
    obs_0, rew_0, term_0, trunc_0, info_0 = env.step(action)
    orig_rng = env.unwrapped._np_random
    seeded_rng = deepcopy(orig_rng)
    env.reset(seed=123)
    obs_1, rew_1, term_1, trunc_1, info_1 = env.step(action)
    assert orig_rng.bit_generator.state == seeded_rng.bit_generator.state, "step() leaves np_random alone"
    assert equivalent(obs_0, obs_1)
    assert equivalent(rew_0, rew_1)
    assert equivalent(term_0, term_1)
    assert trunc_0 is False and trunc_1 is False, "no truncation after one step"
    assert equivalent(info_0, info_1)


def test_render_declared_and_returned(env):
    assert env.render_mode is None or env.render_mode in env.metadata["render_modes"]
    assert isinstance(env.metadata["render_modes"], list)
    assert all(isinstance(m, str) for m in env.metadata["render_modes"])
    fps = env.metadata["render_fps"]
    assert isinstance(fps, (int, float)) and fps > 0
    for mode in env.metadata["render_modes"]:
        e = docksim.make(env.scenario_file, render_mode=mode, render_size=(64, 48), render_samples=1)
        e.reset(seed=0)
        frame = e.render()
        assert isinstance(frame, np.ndarray) and frame.dtype == np.uint8 and frame.ndim == 3 and frame.shape[2] == 3
        e.close()


def test_close_twice(env):
    env.close()
    env.close()


def test_gymnasiums_own_checker_when_installed():
    if not docksim.GYMNASIUM:
        pytest.skip("Gymnasium is not installed (not a Debian package); checked by the tests above")
    import gymnasium
    from gymnasium.utils.env_checker import check_env

    check_env(gymnasium.make("docksim/Paper2D-v0", render_mode="rgb_array").unwrapped)
