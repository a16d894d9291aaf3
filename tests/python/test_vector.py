"""The vector environment: Gymnasium 1.x VectorEnv semantics (NEXT_STEP autoreset, infos as dicts
of arrays with masks), bit-identical to stepping the environments one after another, for any
thread count."""

import numpy as np
import pytest

import docksim

N = 3
SHORT = {"time.max_steps": 5}  # episodes end often: autoreset is exercised


def random_actions(rng: np.random.Generator, steps: int, n: int, a: int) -> np.ndarray:
    return rng.uniform(-1.2, 1.2, size=(steps, n, a))  # some outside [-1, 1]: clipped


def sequential_next_step(scenario: str, seed: int, actions: np.ndarray, overrides: dict):
    """Gymnasium's NEXT_STEP autoreset over single DockingEnvs, one after another."""
    envs = [docksim.make(scenario, overrides=overrides) for _ in range(actions.shape[1])]
    first = [e.reset(seed=seed + i) for i, e in enumerate(envs)]
    ended = [False] * len(envs)
    steps = []
    for t in range(actions.shape[0]):
        row = []
        for i, e in enumerate(envs):
            if ended[i]:
                obs, info = e.reset()
                row.append((obs, 0.0, False, False, info))
            else:
                row.append(e.step(actions[t, i]))
            ended[i] = row[-1][2] or row[-1][3]
        steps.append(row)
    return first, steps


def assert_batch_equals(batch_info: dict, infos: list[dict], path: str = "info") -> None:
    """batch_info is Gymnasium's vector info of the single infos: key, "_key" mask, nested dicts."""
    for key in set().union(*[set(i) for i in infos]):
        mask = batch_info[f"_{key}"]
        assert mask.dtype == np.bool_ and mask.shape == (len(infos),), f"{path}._{key}"
        np.testing.assert_array_equal(mask, [key in i for i in infos], err_msg=f"{path}._{key}")
        present = [i[key] for i in infos if key in i]
        if isinstance(present[0], dict):
            assert_batch_equals(batch_info[key], [i.get(key, {}) for i in infos], f"{path}.{key}")
            continue
        for n, info in enumerate(infos):
            if key in info:
                assert batch_info[key][n] == info[key], f"{path}.{key}[{n}]"


@pytest.mark.parametrize("threads", [1, 2, 3])
def test_vector_equals_sequential_with_next_step_autoreset(scenarios, threads):
    scenario = str(scenarios / "paper-2d.yaml")
    actions = random_actions(np.random.default_rng(0), 14, N, 3)
    (first, steps) = sequential_next_step(scenario, 7, actions, SHORT)
    envs = docksim.make_vec(scenario, N, threads=threads, overrides=SHORT)
    assert envs.threads == threads
    obs, infos = envs.reset(seed=7)
    np.testing.assert_array_equal(obs, np.stack([o for o, _ in first]))
    assert_batch_equals(infos, [i for _, i in first])
    resets = 0
    for t, row in enumerate(steps):
        obs, rewards, terminated, truncated, infos = envs.step(actions[t])
        assert obs.dtype == np.float32 and obs.shape == (N, 9)
        assert rewards.dtype == np.float64 and terminated.dtype == np.bool_ and truncated.dtype == np.bool_
        np.testing.assert_array_equal(obs, np.stack([r[0] for r in row]), err_msg=f"step {t}")
        np.testing.assert_array_equal(rewards, [r[1] for r in row])
        np.testing.assert_array_equal(terminated, [r[2] for r in row])
        np.testing.assert_array_equal(truncated, [r[3] for r in row])
        assert_batch_equals(infos, [r[4] for r in row])
        resets += sum(r[4]["steps"] == 0 for r in row)
    assert resets >= N, "every environment was autoreset at least once"


def test_next_step_autoreset_ignores_the_action_and_returns_the_first_observation(scenarios):
    envs = docksim.make_vec("paper-2d", 2, threads=2, overrides=SHORT)
    assert envs.metadata["autoreset_mode"] == docksim.AutoresetMode.NEXT_STEP
    envs.reset(seed=0)
    for _ in range(5):
        _, rewards, terminated, truncated, infos = envs.step(np.zeros((2, 3)))
    assert truncated.all() and not terminated.any(), "the step limit of 5 ends both episodes at step 5"
    obs, rewards, terminated, truncated, infos = envs.step(np.full((2, 3), 5.0))  # ignored
    np.testing.assert_array_equal(rewards, [0.0, 0.0])
    assert not terminated.any() and not truncated.any()
    np.testing.assert_array_equal(infos["steps"], [0, 0])
    assert infos["_steps"].all()


def test_same_step_autoreset_keeps_the_final_observation_and_info(scenarios):
    envs = docksim.make_vec("paper-2d", 2, threads=1, overrides=SHORT, autoreset_mode="same_step")
    assert envs.metadata["autoreset_mode"] == docksim.AutoresetMode.SAME_STEP
    ref = docksim.make("paper-2d", overrides=SHORT)
    ref.reset(seed=3)
    envs.reset(seed=3)
    for t in range(5):
        obs, rewards, terminated, truncated, infos = envs.step(np.full((2, 3), 0.5))
        last, r, _, _, info = ref.step(np.full(3, 0.5))
    assert truncated.all()
    assert infos["_final_obs"].all() and infos["_final_info"].all()
    np.testing.assert_array_equal(infos["final_obs"][0], last)
    assert infos["final_info"]["steps"][0] == 5 and infos["steps"][0] == 0, "obs and info of the new episode"
    assert rewards[0] == r
    new_first, _ = ref.reset()
    np.testing.assert_array_equal(obs[0], new_first)


def test_infos_are_dicts_of_arrays_with_masks():
    envs = docksim.make_vec("paper-2d", 4)
    _, infos = envs.reset(seed=0)
    _, _, _, _, infos = envs.step(np.zeros((4, 3)))
    for key in ["success", "steps", "distance", "thrust_impulse", "thrust_energy", "held_steps", "inside_capture"]:
        assert isinstance(infos[key], np.ndarray) and infos[key].shape == (4,), key
        assert infos[f"_{key}"].dtype == np.bool_ and infos[f"_{key}"].all(), key
    assert infos["steps"].dtype == np.int64 and infos["distance"].dtype == np.float64
    assert infos["success"].dtype == np.bool_ and infos["reason"].dtype == object
    assert list(infos["reason"]) == ["none"] * 4
    assert not infos["_arrival_speed"].any(), "not in the success pose: masked off"
    assert not infos["_steps"].flags.writeable, "the all-True mask is shared, read-only"
    terms = [k for k in infos["reward_terms"] if not k.startswith("_")]
    assert len(terms) >= 2 and all(infos["reward_terms"][f"_{k}"].all() for k in terms)
    assert infos["contact"]["by_zone"]["cone"].shape == (4,)


def test_reset_without_seed_continues_each_rng(scenarios):
    envs = docksim.make_vec("paper-2d", 2)
    singles = [docksim.make("paper-2d") for _ in range(2)]
    envs.reset(seed=10)
    for i, s in enumerate(singles):
        s.reset(seed=10 + i)
    obs, _ = envs.reset()
    np.testing.assert_array_equal(obs, np.stack([s.reset()[0] for s in singles]))
    with pytest.raises(ValueError, match="one int seed"):
        envs.reset(seed=[1, 2])


def test_spaces_and_copy_semantics():
    envs = docksim.make_vec("pyramid-3d", 2, copy=True)
    assert envs.single_observation_space.shape == (17,) and envs.observation_space.shape == (2, 17)
    assert envs.single_action_space.shape == (5,) and envs.action_space.shape == (2, 5)
    assert envs.observation_space.dtype == np.float32 and envs.num_envs == 2
    first, _ = envs.reset(seed=0)
    kept = first.copy()
    second, *_ = envs.step(np.zeros((2, 5)))
    assert second is not first
    np.testing.assert_array_equal(first, kept)  # copy=True: earlier observations stay as they were
    shared = docksim.make_vec("pyramid-3d", 2, copy=False)
    a, _ = shared.reset(seed=0)
    b, *_ = shared.step(np.zeros((2, 5)))
    assert a is b, "copy=False: one buffer, overwritten by every call (Gymnasium's copy=False)"
    np.testing.assert_array_equal(b, second)
    envs.close()
    envs.close()
