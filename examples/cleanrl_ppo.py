#!/usr/bin/env python3
"""PPO on docksim, CleanRL style (one file, top to bottom, after cleanrl/ppo_continuous_action.py),
on docksim's vector environment: N environments stepped in C++ threads, Gymnasium 1.x semantics.

Needs torch (Debian: python3-torch); not Gymnasium. Run:

    PYTHONPATH=build/python /usr/bin/python3 examples/cleanrl_ppo.py --total-timesteps 200000

The easy-to-miss step: docksim.make_vec autoresets in NEXT_STEP mode (Gymnasium's default). The
step after an episode ended is a reset step: its action is ignored and its "transition" (last
observation -> first observation of the new episode, reward 0) is not one. It is masked out of
the loss and cuts the advantage chain; a truncated episode bootstraps from the value of its real
last observation, which NEXT_STEP returns at the step that ended it.
"""

import argparse
import time
from dataclasses import dataclass

import numpy as np
import torch
import torch.nn as nn
from torch.distributions.normal import Normal

import docksim


@dataclass
class Args:
    scenario: str = "docksim/Paper2D-v0"  # scenario file, shipped name or id
    seed: int = 1  # seeds numpy, torch and the environments
    total_timesteps: int = 200_000  # environment steps in total
    num_envs: int = 8  # environments in the vector env
    threads: int = 2  # C++ threads stepping them
    num_steps: int = 256  # steps per environment per rollout
    learning_rate: float = 3e-4  # Adam (CleanRL default)
    anneal_lr: bool = True  # linear decay to 0
    gamma: float = 0.99
    gae_lambda: float = 0.95
    num_minibatches: int = 32
    update_epochs: int = 10
    clip_coef: float = 0.2
    ent_coef: float = 0.0
    vf_coef: float = 0.5
    max_grad_norm: float = 0.5
    reward_scale: float = 1e-3  # docksim's rewards are large (-30 per step, +15000 docked)
    hidden: int = 256  # width of the two hidden layers of actor and critic


def parse_args() -> Args:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    for name, default in vars(Args()).items():
        kind = (lambda s: s.lower() in ("1", "true", "yes")) if isinstance(default, bool) else type(default)
        p.add_argument("--" + name.replace("_", "-"), type=kind, default=default)
    return Args(**vars(p.parse_args()))


class RunningMeanStd:
    """Observation normalisation (CleanRL uses gym.wrappers.NormalizeObservation)."""

    def __init__(self, size: int):
        self.mean, self.var, self.count = np.zeros(size), np.ones(size), 1e-4

    def update(self, x: np.ndarray) -> None:
        m, v, n = x.mean(0), x.var(0), x.shape[0]
        delta, total = m - self.mean, self.count + n
        self.mean = self.mean + delta * n / total
        self.var = (self.var * self.count + v * n + delta**2 * self.count * n / total) / total
        self.count = total

    def __call__(self, x: np.ndarray) -> np.ndarray:
        return np.clip((x - self.mean) / np.sqrt(self.var + 1e-8), -10, 10).astype(np.float32)


def layer_init(layer: nn.Linear, std: float = np.sqrt(2), bias: float = 0.0) -> nn.Linear:
    torch.nn.init.orthogonal_(layer.weight, std)
    torch.nn.init.constant_(layer.bias, bias)
    return layer


class Agent(nn.Module):
    def __init__(self, obs_size: int, act_size: int, hidden: int):
        super().__init__()
        self.critic = nn.Sequential(
            layer_init(nn.Linear(obs_size, hidden)), nn.Tanh(),
            layer_init(nn.Linear(hidden, hidden)), nn.Tanh(),
            layer_init(nn.Linear(hidden, 1), std=1.0),
        )
        self.actor_mean = nn.Sequential(
            layer_init(nn.Linear(obs_size, hidden)), nn.Tanh(),
            layer_init(nn.Linear(hidden, hidden)), nn.Tanh(),
            layer_init(nn.Linear(hidden, act_size), std=0.01),
        )
        self.actor_logstd = nn.Parameter(torch.zeros(1, act_size))

    def get_value(self, x: torch.Tensor) -> torch.Tensor:
        return self.critic(x)

    def get_action_and_value(self, x: torch.Tensor, action: torch.Tensor | None = None):
        mean = self.actor_mean(x)
        dist = Normal(mean, self.actor_logstd.expand_as(mean).exp())
        if action is None:
            action = dist.sample()
        return action, dist.log_prob(action).sum(1), dist.entropy().sum(1), self.critic(x)


def main() -> None:
    args = parse_args()
    batch_size = args.num_envs * args.num_steps
    minibatch_size = batch_size // args.num_minibatches
    num_iterations = max(1, args.total_timesteps // batch_size)
    np.random.seed(args.seed)
    torch.manual_seed(args.seed)

    # ---- environment ---------------------------------------------------------------------------
    envs = docksim.make_vec(args.scenario, args.num_envs, threads=args.threads)
    assert envs.metadata["autoreset_mode"] == docksim.AutoresetMode.NEXT_STEP
    obs_size = envs.single_observation_space.shape[0]
    act_size = envs.single_action_space.shape[0]
    agent = Agent(obs_size, act_size, args.hidden)
    optimizer = torch.optim.Adam(agent.parameters(), lr=args.learning_rate, eps=1e-5)
    norm = RunningMeanStd(obs_size)

    # ---- storage -------------------------------------------------------------------------------
    obs = torch.zeros((args.num_steps, args.num_envs, obs_size))
    actions = torch.zeros((args.num_steps, args.num_envs, act_size))
    logprobs = torch.zeros((args.num_steps, args.num_envs))
    rewards = torch.zeros((args.num_steps, args.num_envs))
    terminated = torch.zeros((args.num_steps, args.num_envs))
    ended = torch.zeros((args.num_steps, args.num_envs))  # terminated or truncated
    valid = torch.zeros((args.num_steps, args.num_envs))  # not a NEXT_STEP reset step
    values = torch.zeros((args.num_steps + 1, args.num_envs))

    raw_obs, _ = envs.reset(seed=args.seed)
    norm.update(raw_obs)
    next_obs = torch.tensor(norm(raw_obs))
    resetting = np.zeros(args.num_envs, dtype=bool)  # the coming step is a reset step
    episode_return = np.zeros(args.num_envs)
    global_step, start = 0, time.time()

    for iteration in range(1, num_iterations + 1):
        if args.anneal_lr:
            optimizer.param_groups[0]["lr"] = (1.0 - (iteration - 1.0) / num_iterations) * args.learning_rate
        returns_done, docked_done = [], []

        # ---- rollout ---------------------------------------------------------------------------
        for step in range(args.num_steps):
            global_step += args.num_envs
            obs[step] = next_obs
            valid[step] = torch.tensor(~resetting, dtype=torch.float32)
            with torch.no_grad():
                action, logprob, _, value = agent.get_action_and_value(next_obs)
            values[step] = value.flatten()
            actions[step], logprobs[step] = action, logprob
            raw_obs, reward, term, trunc, infos = envs.step(np.clip(action.numpy(), -1.0, 1.0))
            rewards[step] = torch.tensor(reward * args.reward_scale, dtype=torch.float32)
            terminated[step] = torch.tensor(term, dtype=torch.float32)
            ended[step] = torch.tensor(term | trunc, dtype=torch.float32)
            episode_return += np.where(resetting, 0.0, reward)
            for i in np.flatnonzero(term | trunc):
                returns_done.append(episode_return[i])
                docked_done.append(bool(infos["success"][i]))
                episode_return[i] = 0.0
            resetting = term | trunc
            norm.update(raw_obs)
            next_obs = torch.tensor(norm(raw_obs))

        # ---- advantages (GAE), NEXT_STEP aware ------------------------------------------------
        with torch.no_grad():
            values[args.num_steps] = agent.get_value(next_obs).flatten()
            advantages = torch.zeros_like(rewards)
            lastgae = torch.zeros(args.num_envs)
            for t in reversed(range(args.num_steps)):
                # values[t + 1] is V of the observation step t returned: the real last one if the
                # episode ended at t (truncation bootstraps from it, termination does not).
                delta = rewards[t] + args.gamma * values[t + 1] * (1.0 - terminated[t]) - values[t]
                lastgae = delta + args.gamma * args.gae_lambda * (1.0 - ended[t]) * lastgae
                lastgae = lastgae * valid[t]  # a reset step is no transition: it cuts the chain
                advantages[t] = lastgae
            returns = advantages + values[:-1]

        b_obs, b_actions = obs.reshape(-1, obs_size), actions.reshape(-1, act_size)
        b_logprobs, b_advantages = logprobs.reshape(-1), advantages.reshape(-1)
        b_returns, b_values = returns.reshape(-1), values[:-1].reshape(-1)
        b_index = torch.nonzero(valid.reshape(-1)).flatten().numpy()  # only real transitions

        # ---- optimise the policy and the value function ----------------------------------------
        for _ in range(args.update_epochs):
            np.random.shuffle(b_index)
            mb_size = max(1, min(minibatch_size, len(b_index)))
            for start_i in range(0, len(b_index), mb_size):
                mb = b_index[start_i:start_i + mb_size]
                _, newlogprob, entropy, newvalue = agent.get_action_and_value(b_obs[mb], b_actions[mb])
                ratio = (newlogprob - b_logprobs[mb]).exp()
                mb_adv = b_advantages[mb]
                mb_adv = (mb_adv - mb_adv.mean()) / (mb_adv.std() + 1e-8)
                pg_loss = torch.max(-mb_adv * ratio, -mb_adv * torch.clamp(ratio, 1 - args.clip_coef, 1 + args.clip_coef)).mean()
                v_clipped = b_values[mb] + torch.clamp(newvalue.flatten() - b_values[mb], -args.clip_coef, args.clip_coef)
                v_loss = 0.5 * torch.max((newvalue.flatten() - b_returns[mb]) ** 2, (v_clipped - b_returns[mb]) ** 2).mean()
                loss = pg_loss - args.ent_coef * entropy.mean() + args.vf_coef * v_loss
                optimizer.zero_grad()
                loss.backward()
                nn.utils.clip_grad_norm_(agent.parameters(), args.max_grad_norm)
                optimizer.step()

        sps = int(global_step / (time.time() - start))
        ret = f"{np.mean(returns_done):.0f}" if returns_done else "-"
        rate = f"{np.mean(docked_done):.2f}" if docked_done else "-"
        print(f"iteration {iteration}/{num_iterations} step {global_step} charts/episodic_return {ret} "
              f"charts/success_rate {rate} losses/value_loss {v_loss.item():.4f} charts/SPS {sps}", flush=True)


if __name__ == "__main__":
    main()
