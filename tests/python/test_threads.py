"""The GIL is released while an environment steps: two Python threads stepping two environments
run at the same time. Shown without timing thresholds: with the interpreter's switch interval
raised to 10 s, a thread only lets another run when it releases the GIL itself, so if step() held
the GIL the two threads' steps could neither interleave nor overlap."""

import sys
import threading
import time

import numpy as np
import pytest

import docksim

STEPS = 1500  # ~0.1 s per thread: many scheduler time slices, even on a busy machine


@pytest.fixture
def long_switch_interval():
    old = sys.getswitchinterval()
    sys.setswitchinterval(10.0)
    yield
    sys.setswitchinterval(old)


def stepper(step, steps: int, name: str, log: list, start: threading.Barrier) -> None:
    start.wait()
    for _ in range(steps):
        t0 = time.perf_counter()
        step()
        t1 = time.perf_counter()
        log.append((name, t0, t1))


def run_two_threads(step_a, step_b, steps: int) -> tuple[int, int]:
    """Runs step_a and step_b `steps` times each on two threads; returns how often the order of
    finished steps switched between the threads and how many of A's steps overlapped one of B's."""
    log: list = []
    start = threading.Barrier(2)
    threads = [threading.Thread(target=stepper, args=(f, steps, n, log, start)) for f, n in [(step_a, "A"), (step_b, "B")]]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(log) == 2 * steps
    order = [name for name, _, _ in log]
    switches = sum(x != y for x, y in zip(order, order[1:]))
    a = np.array([(t0, t1) for n, t0, t1 in log if n == "A"])
    b = np.array([(t0, t1) for n, t0, t1 in log if n == "B"])
    # B's steps follow one another: starts and ends are sorted. A step of A overlaps the steps of B
    # that start before it ends, less those that ended before it started.
    per_step = np.searchsorted(b[:, 0], a[:, 1]) - np.searchsorted(b[:, 1], a[:, 0], side="right")
    return switches, int(np.count_nonzero(per_step > 0))


def single_stepper(env):
    env.reset(seed=0)
    action = np.array([1.0, 0.2, -0.2])

    def step():
        *_, terminated, truncated, _ = env.step(action)
        if terminated or truncated:
            env.reset()

    return step


def test_two_threads_step_two_environments_concurrently(long_switch_interval):
    envs = [docksim.make("paper-2d", time__max_steps=400) for _ in range(2)]
    switches, overlaps = run_two_threads(single_stepper(envs[0]), single_stepper(envs[1]), STEPS)
    assert switches >= 10, f"the threads took turns only {switches} times: step() keeps the GIL"
    assert overlaps >= 10, f"only {overlaps} of A's steps overlapped one of B's: they did not run concurrently"


def test_two_threads_step_two_vector_envs_concurrently(long_switch_interval):
    vecs = [docksim.make_vec("paper-2d", 4, threads=1) for _ in range(2)]
    for v in vecs:
        v.reset(seed=0)
    actions = np.zeros((4, 3))
    switches, overlaps = run_two_threads(lambda: vecs[0].step(actions), lambda: vecs[1].step(actions), STEPS // 4)
    assert switches >= 10, f"the threads took turns only {switches} times: VecEnv.step keeps the GIL"
    assert overlaps >= 10, f"only {overlaps} of A's vector steps overlapped one of B's"


def test_one_environment_used_by_two_threads_is_refused_not_corrupted():
    env = docksim.make("paper-2d", render_mode="rgb_array", render_size=(320, 240), time__max_steps=10**6)
    twin = docksim.make("paper-2d", time__max_steps=10**6)
    env.reset(seed=0)
    twin.reset(seed=0)
    refused: list = []
    done = threading.Event()

    def render():
        while True:  # the first frame makes the OSMesa context: ~0.1 s in C++ without the GIL
            try:
                env.render()
                break
            except RuntimeError:  # the main thread was stepping: try again
                time.sleep(0.0005)
        done.set()

    t = threading.Thread(target=render)
    t.start()
    stepped = 0
    while not done.is_set():
        try:
            env.step(np.zeros(3))
            stepped += 1
        except RuntimeError as e:
            refused.append(str(e))
        time.sleep(0.001)
    t.join()
    assert refused, "a step during the render was refused"
    assert all("in use by another thread (give each thread its own)" in e for e in refused)
    for _ in range(stepped):
        twin.step(np.zeros(3))
    a, *_ = env.step(np.zeros(3))
    b, *_ = twin.step(np.zeros(3))
    np.testing.assert_array_equal(a, b)  # the refused calls changed nothing
