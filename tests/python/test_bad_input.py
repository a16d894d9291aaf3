"""Bad input raises ValueError with one clear message naming the problem, and never crashes the
interpreter (the battery also runs in a fresh interpreter that must exit cleanly)."""

import subprocess
import sys
import textwrap

import numpy as np
import pytest

import docksim


@pytest.fixture
def env():
    e = docksim.make("paper-2d")
    e.reset(seed=0)
    return e


@pytest.mark.parametrize(
    "action, message",
    [
        (np.array([0.0, np.nan, 0.0]), r"action\[1\] is nan \(actions must be finite numbers"),
        (np.array([np.inf, 0.0, 0.0]), r"action\[0\] is inf"),
        ([0.0, 0.0, -np.inf], r"action\[2\] is -inf"),
        (np.zeros(2), r"the action has shape \(2,\) \(expected \(3,\): one value in \[-1, 1\] per actuated "
                      r"thruster: surge, lat_rear, lat_front\)"),
        (np.zeros((1, 3)), r"the action has shape \(1, 3\) \(expected \(3,\)"),
        (np.float32(0.5), r"the action has shape \(\) \(expected \(3,\)"),
        (["a", "b", "c"], r"the action must be an array of numbers \(got list\)"),
        (None, r"the action has shape \(\)"),
    ],
)
def test_bad_actions_raise_value_error(env, action, message):
    with pytest.raises(ValueError, match=message):
        env.step(action)
    obs, *_ = env.step(np.zeros(3))  # the environment is unharmed and steps on
    assert obs.shape == (9,)


def test_out_of_range_actions_are_clipped_not_rejected(env):
    twin = docksim.make("paper-2d")
    twin.reset(seed=0)
    a, *_ = env.step(np.array([7.0, -3.0, 1.5]))
    b, *_ = twin.step(np.array([1.0, -1.0, 1.0]))
    np.testing.assert_array_equal(a, b)


@pytest.mark.parametrize(
    "actions, message",
    [
        (np.zeros((3, 3)), r"the actions have shape \(3, 3\) \(expected \(2, 3\): one row per environment"),
        (np.zeros(6), r"the actions have shape \(6,\) \(expected \(2, 3\)"),
        (np.array([[0, 0, 0], [0, np.nan, 0]], float), r"actions\[1, 1\] is nan"),
    ],
)
def test_bad_vector_actions_raise_value_error_and_step_no_environment(actions, message):
    envs = docksim.make_vec("paper-2d", 2)
    ref = docksim.make_vec("paper-2d", 2)
    envs.reset(seed=0)
    ref.reset(seed=0)
    with pytest.raises(ValueError, match=message):
        envs.step(actions)
    a, *_ = envs.step(np.zeros((2, 3)))
    b, *_ = ref.step(np.zeros((2, 3)))
    np.testing.assert_array_equal(a, b)  # the rejected call stepped nothing


def test_bad_seeds_options_and_order():
    env = docksim.make("paper-2d")
    with pytest.raises(RuntimeError, match=r"call reset\(\) before step\(\)"):
        env.step(np.zeros(3))
    for seed in [-1, 2**64, 1.5, "3", True]:
        with pytest.raises(ValueError, match="a seed must be an int"):
            env.reset(seed=seed)
    env.reset(seed=0, options=None)
    env2 = docksim.make("paper-2d", time__max_steps=1)
    env2.reset(seed=0)
    assert env2.step(np.zeros(3))[3] is True
    with pytest.raises(RuntimeError, match="the episode has ended"):
        env2.step(np.zeros(3))
    with pytest.raises(ValueError, match="num_envs must be an int >= 1"):
        docksim.make_vec("paper-2d", 0)
    with pytest.raises(ValueError, match="threads must be an int >= 1"):
        docksim.make_vec("paper-2d", 2, threads=0)
    with pytest.raises(ValueError, match="autoreset_mode must be next_step or same_step"):
        docksim.make_vec("paper-2d", 2, autoreset_mode="sometimes")


def test_bad_files_raise_load_error_with_location(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: bad\nvehicle: nowhere.yaml\n")
    with pytest.raises(docksim.LoadError, match=r"bad\.yaml:2:\d+: vehicle: vehicle file not found"):
        docksim.make(bad)
    with pytest.raises(docksim.LoadError):
        docksim.Policy.load(tmp_path / "missing.npz")


def test_a_policy_rejects_bad_observations(ppo_policy):
    policy = docksim.Policy.load(ppo_policy)
    with pytest.raises(ValueError, match=r"the observation has shape \(4,\) \(expected \(9,\) or \(batch, 9\)\)"):
        policy(np.zeros(4))
    with pytest.raises(ValueError, match="non-finite value at flat index 2"):
        policy(np.array([0, 0, np.nan, 0, 0, 0, 0, 0, 0], np.float32))


def test_the_interpreter_survives_every_bad_call(root):
    script = textwrap.dedent(
        """
        import numpy as np, docksim
        env = docksim.make("paper-2d"); env.reset(seed=0)
        envs = docksim.make_vec("paper-2d", 2)
        envs.reset(seed=0)
        bad = [np.nan, [np.nan] * 3, np.zeros(0), np.zeros((3, 3, 3)), "x", object(), [[1, 2], [3]],
               np.array([1e308, -1e308, 0]) * 10, np.zeros(10**6)]
        errors = 0
        for a in bad:
            for target in (env.step, envs.step):
                try:
                    target(a)
                except (ValueError, TypeError):
                    errors += 1
        env.step(np.zeros(3)); envs.step(np.zeros((2, 3)))
        print("survived", errors)
        """
    )
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                          env={**__import__("os").environ, "PYTHONPATH": ":".join(sys.path)})
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.split() == ["survived", str(2 * 9)]
