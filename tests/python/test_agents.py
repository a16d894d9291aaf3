"""The C++ agents from Python: policy files, the baseline, and train()/evaluate() through the CLI."""

import json

import numpy as np
import pytest

import docksim

# Tiny networks and budgets, as tests/agents/test_rl_cli.cpp uses them.
TINY = {"td3.hidden_sizes": "[16]", "td3.batch_size": 16, "td3.learning_starts": 100,
        "train.eval_episodes": 1, "train.eval_every": 0}


def test_policy_load_and_call(ppo_policy):
    policy = docksim.Policy.load(ppo_policy)
    assert policy.algorithm == "ppo" and policy.observation_space.shape == (9,) and policy.action_space.shape == (3,)
    env = docksim.make("paper-2d")
    obs, _ = env.reset(seed=0)
    a = policy(obs)
    assert a.shape == (3,) and a.dtype == np.float64 and np.all(np.abs(a) <= 1)
    assert np.array_equal(a.astype(np.float32).astype(np.float64), a), "float32 network outputs"
    batch = np.stack([obs, env.step(a)[0], env.observation_space.sample()])
    out = policy(batch)
    assert out.shape == (3, 3)
    for i in range(3):
        np.testing.assert_array_equal(out[i], policy(batch[i]))
    assert policy.check(env) == []


def test_policy_that_does_not_fit_is_a_load_error(ppo_policy):
    policy = docksim.Policy.load(ppo_policy)
    with pytest.raises(docksim.LoadError, match="observation"):
        policy.check(docksim.make("pyramid-3d"))


def test_the_shipped_policy_docks_from_python(ppo_policy):
    env = docksim.make("paper-2d")
    policy = docksim.Policy.load(ppo_policy)
    obs, _ = env.reset(seed=0)
    while True:
        obs, _, terminated, truncated, info = env.step(policy(obs))
        if terminated or truncated:
            break
    assert info["success"] and info["reason"] == "docked" and info["inside_capture"]


def test_the_baseline_keeps_state_per_environment():
    env = docksim.make("paper-2d")
    baseline = docksim.Baseline(env)
    obs, _ = env.reset(seed=0)
    baseline.reset()
    a = baseline(obs)
    assert a.shape == (3,) and a.dtype == np.float64
    with pytest.raises(ValueError, match="one observation of shape"):
        baseline(np.stack([obs, obs]))


def test_train_and_evaluate_through_the_cli(tmp_path):
    run = docksim.train("paper-2d", algo="td3", steps=200, seed=1, out=tmp_path / "run", set=TINY)
    assert run.run_dir == tmp_path / "run" and run.policy.is_file()
    assert run.config and run.train_log, "config.json and train_log.csv are read"
    policy = run.load_policy()
    assert policy.algorithm == "td3" and policy(np.zeros(9, np.float32)).shape == (3,)
    result = docksim.evaluate(run.run_dir, protocol="full", episodes=2)
    assert (run.run_dir / "eval_full.json").is_file()
    assert result == json.loads((run.run_dir / "eval_full.json").read_text())
    assert len(result["runs"]) == 1 and len(result["runs"][0]["records"]) == 2 and result["runs"][0]["episodes"] == 2
    baseline = docksim.evaluate("baseline", scenario="paper-2d", protocol="full", episodes=2, out=tmp_path / "b")
    assert baseline["runs"][0]["algorithm"] == "baseline" and baseline["runs"][0]["success_rate"] == 1.0


def test_train_with_bad_input_raises_load_error(tmp_path):
    with pytest.raises(docksim.LoadError, match="td3.batchsize"):
        docksim.train("paper-2d", steps=10, out=tmp_path / "r", set={"td3.batchsize": 3})
    with pytest.raises(docksim.LoadError, match="no such policy file or run directory"):
        docksim.evaluate(tmp_path / "nothing")
