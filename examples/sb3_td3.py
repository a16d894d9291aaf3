#!/usr/bin/env python3
"""Train Stable-Baselines3's TD3 on docksim's planar docking task, then evaluate it.

Needs stable-baselines3 (>= 2.4, which speaks Gymnasium 1.x), gymnasium and torch, which are not
Debian packages: run it where they are installed, e.g. a venv with --system-site-packages:

    PYTHONPATH=build/python python examples/sb3_td3.py --steps 100000 --out runs/sb3-td3

The hyperparameters follow the paper's TD3 (docksim configs/td3.yaml): [400, 300, 200, 100]
ReLU networks, Gaussian action noise 0.1, learning rate 1e-3, batch 100. SB3 sees a plain
Gymnasium Env: docksim.make() (or gymnasium.make("docksim/Paper2D-v0")).
"""

import argparse
import importlib.util
from pathlib import Path

import numpy as np

import docksim


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--scenario", default="docksim/Paper2D-v0")
    p.add_argument("--steps", type=int, default=100_000)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--eval-episodes", type=int, default=10)
    p.add_argument("--out", type=Path, default=Path("runs/sb3-td3"))
    args = p.parse_args()

    from stable_baselines3 import TD3
    from stable_baselines3.common.env_checker import check_env
    from stable_baselines3.common.monitor import Monitor
    from stable_baselines3.common.noise import NormalActionNoise

    env = docksim.make(args.scenario)
    check_env(env)  # SB3's own checker
    env = Monitor(env, str(args.out / "monitor"))  # episode returns and lengths for SB3's logger
    n_actions = env.action_space.shape[0]
    model = TD3(
        "MlpPolicy",
        env,
        learning_rate=1e-3,
        buffer_size=1_000_000,
        learning_starts=1_000,
        batch_size=100,
        gamma=0.99,
        tau=0.005,
        action_noise=NormalActionNoise(np.zeros(n_actions), 0.1 * np.ones(n_actions)),
        policy_kwargs=dict(net_arch=[400, 300, 200, 100]),
        seed=args.seed,
        verbose=1,
        tensorboard_log=str(args.out / "tb") if importlib.util.find_spec("tensorboard") else None,
    )
    model.learn(total_timesteps=args.steps)
    args.out.mkdir(parents=True, exist_ok=True)
    model.save(args.out / "td3_docksim")

    # Deterministic evaluation on fresh starts (seeds the training never used).
    eval_env = docksim.make(args.scenario)
    docked = 0
    for k in range(args.eval_episodes):
        obs, _ = eval_env.reset(seed=10_000 + k)
        while True:
            action, _ = model.predict(obs, deterministic=True)
            obs, _, terminated, truncated, info = eval_env.step(action)
            if terminated or truncated:
                break
        docked += info["success"]
        print(f"episode {k}: {info['reason']}, {info['steps']} steps, nose {info['distance']:.2f} m from the goal")
    print(f"docked {docked}/{args.eval_episodes}")


if __name__ == "__main__":
    main()
