"""The package's API: signatures, spaces, dtypes and shapes, ids, overrides, render."""

import inspect
import re

import numpy as np
import pytest

import docksim


def test_make_signature_and_reset_step_signatures():
    params = inspect.signature(docksim.make).parameters
    assert list(params)[:2] == ["scenario", "render_mode"]
    assert params["render_mode"].default is None
    reset = inspect.signature(docksim.DockingEnv.reset).parameters
    assert reset["seed"].kind is inspect.Parameter.KEYWORD_ONLY and reset["seed"].default is None
    assert reset["options"].kind is inspect.Parameter.KEYWORD_ONLY and reset["options"].default is None
    assert list(inspect.signature(docksim.DockingEnv.step).parameters) == ["self", "action"]
    vec = inspect.signature(docksim.make_vec).parameters
    assert list(vec)[:3] == ["scenario", "num_envs", "threads"] and vec["threads"].default is None


@pytest.mark.parametrize("name, obs_size, act_size", [("paper-2d", 9, 3), ("pyramid-3d", 17, 5)])
def test_spaces_are_float32_boxes_with_the_cpp_bounds(name, obs_size, act_size):
    env = docksim.make(name)
    low, high, names = env.unwrapped._core.observation_space
    assert env.observation_space.shape == (obs_size,) and env.observation_space.dtype == np.float32
    np.testing.assert_array_equal(env.observation_space.low, low)
    np.testing.assert_array_equal(env.observation_space.high, high)
    assert len(env.observation_names) == obs_size and env.observation_names == names
    assert env.action_space.shape == (act_size,) and env.action_space.dtype == np.float32
    np.testing.assert_array_equal(env.action_space.low, -np.ones(act_size, np.float32))
    np.testing.assert_array_equal(env.action_space.high, np.ones(act_size, np.float32))
    if docksim.GYMNASIUM:
        import gymnasium

        assert isinstance(env, gymnasium.Env) and isinstance(env.observation_space, gymnasium.spaces.Box)


def test_reset_and_step_types_dtypes_and_shapes():
    env = docksim.make("paper-2d")
    obs, info = env.reset(seed=3)
    assert isinstance(obs, np.ndarray) and obs.dtype == np.float32 and obs.shape == (9,)
    assert isinstance(info, dict) and info["steps"] == 0 and info["reason"] == "none"
    obs, reward, terminated, truncated, info = env.step(np.zeros(3, np.float32))
    assert obs.dtype == np.float32 and obs.shape == (9,) and obs in env.observation_space
    assert type(reward) is float and type(terminated) is bool and type(truncated) is bool
    assert info["steps"] == 1
    assert set(info) >= {"success", "reason", "distance", "inside_region", "inside_capture", "held_steps",
                         "thrust_impulse", "thrust_energy", "contact", "reward_terms"}
    assert set(info["contact"]["by_zone"]) == {"outside", "mouth", "cone", "bore", "map"}
    assert sum(info["reward_terms"].values()) == pytest.approx(reward, abs=1e-9)
    state = env.state
    assert state["eta"].shape == (6,) and state["nu"].shape == (6,) and state["t"] == pytest.approx(0.5)


def test_metadata_render_modes_and_fps():
    env = docksim.make("paper-2d")
    assert env.metadata["render_modes"] == ["rgb_array"]
    assert env.metadata["render_fps"] == pytest.approx(2.0)  # control step 0.5 s
    assert env.render_mode is None


def test_render_gives_an_rgb_picture_of_the_episode():
    env = docksim.make("paper-2d", render_mode="rgb_array", render_size=(160, 120), render_samples=1)
    env.reset(seed=0)
    first = env.render()
    assert isinstance(first, np.ndarray) and first.dtype == np.uint8 and first.shape == (120, 160, 3)
    for _ in range(5):
        env.step(np.array([1.0, 0.0, 0.0]))
    later = env.render()
    assert later.shape == (120, 160, 3)
    assert first.std() > 5, "a picture, not a flat colour"
    assert np.any(first != later), "the vehicle moved and its path is drawn"
    env.close()
    env.close()  # closing twice is allowed
    assert env.render().shape == (120, 160, 3), "render after close makes a new context"


def test_render_without_render_mode_warns_and_returns_none():
    env = docksim.make("paper-2d")
    env.reset(seed=0)
    with pytest.warns(UserWarning, match="render_mode"):
        assert env.render() is None
    with pytest.raises(ValueError, match="render_mode must be None or 'rgb_array'"):
        docksim.make("paper-2d", render_mode="human")


def test_ids_one_per_shipped_scenario(scenarios):
    files = sorted(scenarios.glob("*.yaml"))
    assert {str(p) for p in docksim.registry.values()} == {str(p) for p in files}
    assert "docksim/Paper2D-v0" in docksim.registry and "docksim/Pyramid3D-v0" in docksim.registry
    assert docksim.env_id("cross-current-gm-2d.yaml") == "docksim/CrossCurrentGm2D-v0"
    for eid in docksim.registry:
        assert re.fullmatch(r"docksim/[A-Z][A-Za-z0-9]*-v0", eid)
    a, b = docksim.make("docksim/Pyramid3D-v0"), docksim.make(scenarios / "pyramid-3d.yaml")
    assert a.scenario_file == b.scenario_file
    with pytest.raises(ValueError, match="no scenario 'nope'.*paper-2d"):
        docksim.make("nope")


def test_gymnasium_registration_when_gymnasium_is_present():
    if not docksim.GYMNASIUM:
        assert docksim.register_gymnasium() == []
        pytest.skip("Gymnasium is not installed (not a Debian package); the shim is in use")
    import gymnasium

    env = gymnasium.make("docksim/Paper2D-v0")
    assert env.unwrapped.scenario_file.endswith("paper-2d.yaml")
    envs = gymnasium.make_vec("docksim/Paper2D-v0", num_envs=2)
    assert envs.num_envs == 2


def test_overrides_as_keywords_and_as_a_dict():
    env = docksim.make("paper-2d", time__max_steps=4)
    assert env.max_steps == 4
    env.reset(seed=0)
    ends = [env.step(np.zeros(3))[3] for _ in range(4)]
    assert ends == [False, False, False, True], "truncated at the overridden step limit"
    fixed = {"time.max_steps": 7, "task.spawn.type": "fixed", "task.spawn.position": [-8.0, 0.5, 0.0],
             "task.spawn.yaw_noise": 0}
    env2 = docksim.make("paper-2d", overrides=fixed)
    assert env2.max_steps == 7
    a, _ = env2.reset(seed=1)
    b, _ = env2.reset(seed=2)
    np.testing.assert_array_equal(a, b)  # a fixed spawn does not depend on the seed
    assert a[1] == pytest.approx(0.5, abs=1e-6)  # nose y in the station frame: the list-valued override


def test_state_reports_the_episodes_coefficients():
    plain = docksim.make("paper-2d")
    plain.reset(seed=0)
    assert plain.state["coefficients"] == {"added_mass": 1.0, "damping": 1.0}
    dr = docksim.make("paper-2d-shaped-dr")
    drawn = set()
    for seed in range(5):
        dr.reset(seed=seed)
        c = dr.state["coefficients"]
        assert 0.8 <= c["added_mass"] < 1.2 and 0.8 <= c["damping"] < 1.2
        drawn.add(c["added_mass"])
    assert len(drawn) == 5, "one draw per episode"
    fixed = docksim.make("paper-2d", coefficients__added_mass=1.2)
    fixed.reset(seed=0)
    assert fixed.state["coefficients"] == {"added_mass": 1.2, "damping": 1.0}


def test_a_bad_override_names_the_file_line_key_and_override(scenarios):
    with pytest.raises(docksim.LoadError) as e:
        docksim.make("paper-2d", time__max_steps=0)
    msg = str(e.value)
    assert re.match(r".*paper-2d\.yaml:\d+:\d+: time\.max_steps: out of range .*got 0.*override time\.max_steps=0", msg), msg
    assert isinstance(e.value, ValueError)
    with pytest.raises(docksim.LoadError, match=r"time\.max_stepz: unknown key \(did you mean 'max_steps'\?\)"):
        docksim.make("paper-2d", time__max_stepz=10)
    with pytest.raises(docksim.LoadError, match=r"task\.spawn\.type: unknown spawn type|task\.spawn\.type: .*got 'nowhere'"):
        docksim.make("paper-2d", overrides={"task.spawn.type": "nowhere"})
    with pytest.raises(ValueError, match="cannot write"):
        docksim.make("paper-2d", time__max_steps=float("nan"))
