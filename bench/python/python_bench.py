#!/usr/bin/env python3
"""Speed of the Python package, as ratios measured in the same run (issue 15's targets):

  step overhead   the same episodes (scenario, seed, random actions) stepped by a C++ loop inside
                  the extension (Env.time_steps: DockingEnv::step and nothing else) and by a
                  Python loop over DockingEnv.step (action check, numpy observation, info dict);
                  overhead = t_python / t_cpp - 1. Target: <= 20 % on paper-2d.
  vector scaling  DockingVecEnv.step from Python with the same N environments on 1 and on 2 C++
                  threads; speedup = t_1 / t_2. Target: >= 1.8 on 2 threads.

Blocks alternate (C++, Python, C++, ...) and the median block is kept, so background load hits
both sides alike; on a loaded machine the thread speedup cannot reach 2 (it needs a free core).
A synchronous batch waits for its slowest environment, so few environments cannot reach 2 on an
idle machine either: bench/env_bench.cpp's BM_SyncBound measures that ceiling (sync_bound_2threads)
and BM_Env/paper2d_free_2threads what two unsynchronised loops reach.

    PYTHONPATH=build/python /usr/bin/python3 bench/python/python_bench.py [--out FILE.csv]

The CSV (one row per figure: name, value, unit, detail) is for bench/results/<machine>/; commit
it only when measured on an idle machine.
"""

import argparse
import csv
import os
import statistics
import sys
import time
from pathlib import Path

import numpy as np

try:
    import docksim
except ImportError:
    sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "build" / "python"))
    import docksim


def step_overhead(scenario: str, steps: int, blocks: int, seed: int) -> dict:
    env = docksim.make(scenario)
    rng = np.random.default_rng(seed)
    actions = rng.uniform(-1, 1, size=(steps, env.action_space.shape[0]))
    core = env.unwrapped._core
    t_cpp, t_py = [], []
    for _ in range(blocks):
        env.reset(seed=seed)
        t_cpp.append(core.time_steps(actions))
        env.reset(seed=seed)
        ended = False
        step = env.step
        t0 = time.perf_counter()
        for a in actions:
            if ended:
                env.reset()
            _, _, terminated, truncated, _ = step(a)
            ended = terminated or truncated
        t_py.append(time.perf_counter() - t0)
    cpp, py = statistics.median(t_cpp), statistics.median(t_py)
    return {"cpp_us": 1e6 * cpp / steps, "python_us": 1e6 * py / steps, "overhead": py / cpp - 1.0}


def vector_scaling(scenario: str, num_envs: int, steps: int, blocks: int, seed: int) -> dict:
    vecs = {t: docksim.make_vec(scenario, num_envs, threads=t) for t in (1, 2)}
    a_size = vecs[1].single_action_space.shape[0]
    actions = np.random.default_rng(seed).uniform(-1, 1, size=(steps, num_envs, a_size))
    times = {1: [], 2: []}
    for _ in range(blocks):
        for t, envs in vecs.items():
            envs.reset(seed=seed)
            t0 = time.perf_counter()
            for a in actions:
                envs.step(a)
            times[t].append(time.perf_counter() - t0)
    t1, t2 = statistics.median(times[1]), statistics.median(times[2])
    return {"steps_per_s_1": num_envs * steps / t1, "steps_per_s_2": num_envs * steps / t2, "speedup": t1 / t2}


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--scenario", default="paper-2d")
    p.add_argument("--steps", type=int, default=3000, help="environment steps per block")
    p.add_argument("--blocks", type=int, default=7)
    p.add_argument("--envs", type=int, nargs="+", default=[2, 8, 32, 64, 128, 256], help="vector sizes to measure")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", type=Path, help="CSV file to write")
    args = p.parse_args()

    rows = []
    o = step_overhead(args.scenario, args.steps, args.blocks, args.seed)
    print(f"{args.scenario}: C++ step {o['cpp_us']:.1f} us, Python step {o['python_us']:.1f} us, "
          f"overhead {100 * o['overhead']:.1f} % (target <= 20 %)")
    rows += [("cpp_step", o["cpp_us"], "us", args.scenario), ("python_step", o["python_us"], "us", args.scenario),
             ("python_step_overhead", o["overhead"], "ratio", "t_python / t_cpp - 1")]
    for n in args.envs:
        v = vector_scaling(args.scenario, n, max(1, args.steps // n), args.blocks, args.seed)
        print(f"{args.scenario}: vector env of {n}: {v['steps_per_s_1']:.0f} steps/s on 1 thread, "
              f"{v['steps_per_s_2']:.0f} on 2, speedup {v['speedup']:.2f}x (target >= 1.8x)")
        rows += [(f"vec{n}_threads1", v["steps_per_s_1"], "steps/s", args.scenario),
                 (f"vec{n}_threads2", v["steps_per_s_2"], "steps/s", args.scenario),
                 (f"vec{n}_speedup", v["speedup"], "ratio", "t_1thread / t_2threads")]
    load = os.getloadavg()[0]
    print(f"load average {load:.2f} on {os.cpu_count()} CPUs (the figures mean something on an idle machine only)")
    if args.out:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        with open(args.out, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["name", "value", "unit", "detail"])
            w.writerows(rows)
            w.writerow(["load_average", f"{load:.2f}", "", f"{os.cpu_count()} CPUs"])
        print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
