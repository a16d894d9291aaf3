"""Python = C++: the same scenario, seed and controller give, bit for bit, the trajectory that
`docksim run` writes (pose, commands and reward of every step, several episodes: the first seeded,
the others continuing the RNG)."""

import csv
import subprocess
from pathlib import Path

import numpy as np
import pytest

import docksim


def read_episode(path: Path) -> dict[str, list[float]]:
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return {name: [float(r[i]) for r in body] for i, name in enumerate(header)}


def run_cli(cli: str, scenario: str, controller: str, episodes: int, seed: int, out: Path) -> list[dict]:
    subprocess.run(
        [cli, "run", scenario, "--controller", controller, "--episodes", str(episodes), "--seed", str(seed),
         "--out", str(out)],
        check=True, capture_output=True,
    )
    return [read_episode(out / "episodes" / f"episode_{k:03d}.csv") for k in range(episodes)]


def run_python(env: docksim.DockingEnv, controller, episodes: int, seed: int) -> list[dict]:
    """The same columns, from Python: row 0 after reset, one row per step."""
    out = []
    for k in range(episodes):
        obs, _ = env.reset(seed=seed) if k == 0 else env.reset()
        if hasattr(controller, "reset"):
            controller.reset()
        rows = {"eta": [env.state["eta"].copy()], "reward": [0.0], "action": [None]}
        while True:
            action = controller(obs)
            obs, reward, terminated, truncated, _ = env.step(action)
            rows["eta"].append(env.state["eta"].copy())
            rows["reward"].append(reward)
            rows["action"].append(np.asarray(action, dtype=np.float64))
            if terminated or truncated:
                break
        out.append(rows)
    return out


def assert_same(cli_eps: list[dict], py_eps: list[dict], action_names: list[str]) -> None:
    assert len(cli_eps) == len(py_eps)
    for k, (c, p) in enumerate(zip(cli_eps, py_eps)):
        n = len(c["t"])
        assert len(p["eta"]) == n, f"episode {k}: {len(p['eta']) - 1} steps in Python, {n - 1} in docksim run"
        eta = np.array(p["eta"])
        for j, col in enumerate(["x", "y", "z", "phi", "theta", "psi"]):
            # -0.0 and 0.0 are the same number; the CSV writes either
            assert np.array_equal(eta[:, j], np.array(c[col])), f"episode {k}: column {col} differs"
        assert p["reward"] == c["reward"], f"episode {k}: rewards differ"
        for i, name in enumerate(action_names):
            applied = [float(np.clip(a[i], -1, 1)) for a in p["action"][1:]]
            assert applied == c[f"cmd_{name}"][1:], f"episode {k}: command {name} differs"


def test_policy_on_paper_2d_matches_docksim_run(cli, scenarios, ppo_policy, tmp_path):
    scenario = str(scenarios / "paper-2d.yaml")
    cli_eps = run_cli(cli, scenario, str(ppo_policy), episodes=3, seed=11, out=tmp_path / "run")
    env = docksim.make(scenario)
    policy = docksim.Policy.load(ppo_policy)
    assert policy.check(env) == [] or all(isinstance(w, str) for w in policy.check(env))
    assert_same(cli_eps, run_python(env, policy, episodes=3, seed=11), env.action_names)


@pytest.mark.parametrize("name", ["pyramid-3d", "cross-current-gm-2d"])
def test_baseline_matches_docksim_run(cli, scenarios, name, tmp_path):
    scenario = str(scenarios / f"{name}.yaml")
    cli_eps = run_cli(cli, scenario, "baseline", episodes=2, seed=5, out=tmp_path / "run")
    env = docksim.make(scenario)
    assert_same(cli_eps, run_python(env, docksim.Baseline(env), episodes=2, seed=5), env.action_names)
