"""docksim's C++ agents from Python.

    policy = docksim.Policy.load("assets/policies/paper-2d-ppo.npz")
    action = policy(obs)                       # (A,) float64; a (B, obs) batch gives (B, A)
    baseline = docksim.Baseline(env)           # the LOS + PID controller; baseline.reset() per episode
    run = docksim.train("paper-2d", algo="ppo", steps=20000, seed=0, out="runs/p")
    result = docksim.evaluate(run.run_dir)     # eval.json as a dict

Policy and Baseline run the same C++ code as ``docksim run --controller``, so their commands are
the CLI's, bit for bit. train() and evaluate() run the ``docksim`` CLI (``docksim train`` /
``docksim eval``; its path: docksim._paths.cli_path(), ``DOCKSIM_CLI`` overrides it) and read
the files it writes; a bad scenario, config or policy raises LoadError with the CLI's message.
"""

import csv
import json
import subprocess
import sys
import tempfile
import threading
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from . import _docksim
from ._paths import cli_path
from .env import DockingEnv, scenario_path
from .spaces import make_box


class Policy:
    """A trained policy file (.npz from ``docksim train``), run in C++ (float32, deterministic)."""

    def __init__(self, path: str | Path):
        self._core = _docksim.Policy(str(path))
        low, high, self.observation_names = self._core.observation_space
        self.observation_space = make_box(low, high)
        low, high, self.action_names = self._core.action_space
        self.action_space = make_box(low, high)

    @classmethod
    def load(cls, path: str | Path) -> "Policy":
        return cls(path)

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        return self._core(obs)

    def check(self, env: DockingEnv) -> list[str]:
        """Raises LoadError if the policy does not fit env's spaces; returns warnings (other
        bounds, another scenario file)."""
        return self._core.check(env.unwrapped._core)

    @property
    def algorithm(self) -> str:
        return self._core.algorithm

    @property
    def path(self) -> str:
        return self._core.path

    @property
    def scenario_file(self) -> str:
        return self._core.scenario_file

    def __repr__(self) -> str:
        return f"Policy({self.path!r}, {self.algorithm})"


class Baseline:
    """The classical baseline of ``docksim run --controller baseline`` for one environment (it
    keeps state: call reset() at the start of every episode)."""

    def __init__(self, env: DockingEnv):
        self._core = _docksim.Baseline(env.unwrapped._core)

    def reset(self) -> None:
        self._core.reset()

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        return self._core(obs)


# ---- the CLI's training and evaluation ---------------------------------------------------------


def _run_cli(args: list[str], quiet: bool) -> str:
    """Runs the CLI; returns its stdout. Its stderr (progress lines, warnings) is passed through
    unless quiet; exit status 2 (bad input) raises LoadError with the CLI's message."""
    cmd = [cli_path(), *args]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    err = []

    def pump() -> None:
        for chunk in iter(lambda: proc.stderr.read1(4096), b""):
            err.append(chunk)
            if not quiet:
                sys.stderr.write(chunk.decode(errors="replace"))
                sys.stderr.flush()

    reader = threading.Thread(target=pump, daemon=True)
    reader.start()
    stdout = proc.stdout.read().decode(errors="replace")
    proc.wait()
    reader.join()
    stderr = b"".join(err).decode(errors="replace")
    if proc.returncode == 2:
        lines = [ln for ln in stderr.replace("\r", "\n").splitlines() if ln.startswith("error: ")]
        raise _docksim.LoadError(lines[-1][len("error: "):] if lines else f"exit status 2 from {' '.join(cmd)}")
    if proc.returncode != 0:
        raise RuntimeError(f"docksim: {' '.join(cmd)} failed with exit status {proc.returncode}: {stderr.strip()[-2000:]}")
    if not quiet:
        print(stdout, end="")
    return stdout


def _read_csv(path: Path) -> list[dict[str, float]]:
    if not path.is_file():
        return []
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    if not rows:
        return []
    header, out = rows[0], []
    for r in rows[1:]:
        rec = {}
        for k, v in zip(header, r):
            try:
                rec[k] = float(v)
            except ValueError:
                rec[k] = v
        out.append(rec)
    return out


@dataclass
class TrainResult:
    """What ``docksim train`` left in its run directory."""

    run_dir: Path
    policy: Path                                   # policy.npz (the last one)
    best_policy: Path | None                       # policy_best.npz (best periodic evaluation)
    train_log: list[dict[str, float]] = field(default_factory=list)  # train_log.csv rows
    eval_log: list[dict[str, float]] = field(default_factory=list)   # eval_log.csv rows
    config: dict[str, Any] = field(default_factory=dict)             # config.json

    def load_policy(self, best: bool = False) -> Policy:
        return Policy(self.best_policy if best and self.best_policy else self.policy)


def train(
    scenario: str | Path,
    algo: str = "td3",
    steps: int | None = None,
    seed: int = 0,
    out: str | Path | None = None,
    config: str | Path | None = None,
    set: dict[str, Any] | None = None,
    resume: bool = False,
    force: bool = False,
    quiet: bool = True,
) -> TrainResult:
    """``docksim train SCENARIO --algo ALGO [--steps N] --seed S [--out DIR] [--config FILE]
    [--set key=value ...] [--resume | --force]``; returns the run directory's files, parsed. An
    existing run directory is continued with ``resume=True`` or replaced with ``force=True``
    (else the CLI refuses it: docs/outputs.md)."""
    args = ["train", scenario_path(scenario), "--algo", algo, "--seed", str(int(seed))]
    if steps is not None:
        args += ["--steps", str(int(steps))]
    if out is not None:
        args += ["--out", str(out)]
    if config is not None:
        args += ["--config", str(config)]
    for k, v in (set or {}).items():
        args += ["--set", f"{k}={str(v).lower() if isinstance(v, bool) else v}"]
    if resume:
        args.append("--resume")
    if force:
        args.append("--force")
    stdout = _run_cli(args, quiet)
    run_dir = Path(out) if out is not None else None
    for line in stdout.splitlines():  # "wrote DIR/{policy.npz,...}"
        if line.startswith("wrote ") and "/{policy.npz" in line:
            run_dir = Path(line[len("wrote "):line.index("/{policy.npz")])
    if run_dir is None:
        raise RuntimeError("docksim: could not find the run directory in docksim train's output")
    config_file = run_dir / "config.json"
    best = run_dir / "policy_best.npz"
    return TrainResult(
        run_dir=run_dir,
        policy=run_dir / "policy.npz",
        best_policy=best if best.is_file() else None,
        train_log=_read_csv(run_dir / "train_log.csv"),
        eval_log=_read_csv(run_dir / "eval_log.csv"),
        config=json.loads(config_file.read_text()) if config_file.is_file() else {},
    )


def evaluate(
    runs: str | Path | list[str | Path],
    scenario: str | Path | None = None,
    protocol: str = "paper",
    episodes: int | None = None,
    seed: int | None = None,
    policy: str = "last",
    out: str | Path | None = None,
    force: bool = False,
    quiet: bool = True,
) -> dict[str, Any]:
    """``docksim eval RUNS... [--scenario S] [--protocol paper|full] [--episodes N] [--seed S]
    [--policy last|best] --out DIR [--force]``: run directories, policy files or "baseline".
    Returns the eval JSON (``runs``: one summary per policy, ``aggregate``: IQM and 95% CI over
    several; records as docs/outputs.md). An earlier evaluation's files are replaced only with
    ``force=True``."""
    items = [runs] if isinstance(runs, (str, Path)) else list(runs)
    with tempfile.TemporaryDirectory(prefix="docksim-eval-") as tmp:
        out_dir = Path(out) if out is not None else Path(tmp)
        args = ["eval", *map(str, items), "--protocol", protocol, "--policy", policy, "--out", str(out_dir)]
        if scenario is not None:
            args += ["--scenario", scenario_path(scenario)]
        if episodes is not None:
            args += ["--episodes", str(int(episodes))]
        if seed is not None:
            args += ["--seed", str(int(seed))]
        if force:
            args.append("--force")
        _run_cli(args, quiet)
        stem = ("eval" if protocol == "paper" else "eval_full") + ("_best" if policy == "best" else "")
        # One run directory: the CLI writes into it; anything else: the aggregate in out_dir.
        policy_file = "policy_best.npz" if policy == "best" else "policy.npz"
        single_run = len(items) == 1 and (Path(str(items[0])) / policy_file).is_file()
        result = (Path(str(items[0])) if single_run else out_dir) / f"{stem}.json"
        if not result.is_file():
            raise RuntimeError(f"docksim: docksim eval wrote no {result}")
        return json.loads(result.read_text())
