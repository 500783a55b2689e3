# A short random-action rollout of every task through the raw interface and of one task through
# every pyramid interface: shapes, finite values, and the decision mask of the temporally extended
# interfaces (a new decision every H_l control steps, and at every episode start).
import numpy as np
import pytest

import motionpyramid as mp
from conftest import random_actions

STEPS = 12


def rollout(env, seed, steps=STEPS, scale=0.3):
    rng = np.random.default_rng(seed)
    obs, info = env.reset(seed=seed)
    assert obs.shape == env.observation_shape and info["decision_mask"].all()
    masks = [info["decision_mask"].copy()]
    ends = []
    for _ in range(steps):
        obs, reward, terminated, truncated, info = env.step(random_actions(env, rng, scale))
        assert obs.shape == env.observation_shape and reward.shape == (env.num_envs,)
        assert np.isfinite(obs).all() and np.isfinite(reward).all()
        masks.append(info["decision_mask"].copy())
        ends.append(terminated | truncated)
    return np.array(masks), np.array(ends), info


@pytest.mark.parametrize("task, obs_dim", [("tracking", 934), ("speed", None), ("reach", None),
                                           ("strike", None)])
def test_raw_rollout(task, obs_dim):
    env = mp.VectorEnv(task=task, num_envs=3, seed=2)
    assert env.action_dim == 69 and env.task == task
    if obs_dim is not None:
        assert env.obs_dim == obs_dim
    assert env.obs_dim > 358  # s^p first, then the task's goal
    masks, _, _ = rollout(env, seed=2)
    assert masks.all()  # raw: a decision every step


@pytest.mark.parametrize("interface, level", [("z1", 1), ("z2", 2), ("z3", 3)])
def test_latent_rollout(interface, level, pyramid):
    env = mp.VectorEnv(task="speed", interface=interface, num_envs=2, seed=3)
    horizon = pyramid.level(level).horizon
    assert env.action_dim == pyramid.level(level).latent_dim
    assert env.decision_horizon == horizon and env.pyramid is not None
    masks, ends, _ = rollout(env, seed=3)
    for e in range(env.num_envs):
        since = 0  # control steps since env e's last decision
        for t in range(1, STEPS + 1):
            since += 1
            expected = since == horizon or ends[t - 1, e]
            assert masks[t, e] == expected, (interface, e, t)
            if expected:
                since = 0


def test_residual_rollout():
    env = mp.VectorEnv(task="reach", interface="residual", num_envs=2, seed=4)
    assert env.action_dim == 3 * 32 and env.decision_horizon == 1
    masks, _, info = rollout(env, seed=4, scale=0.1)
    assert masks.all()
    columns = info["decision_columns"]
    assert columns.shape == (2, env.action_dim) and columns.dtype == np.bool_
    assert columns[:, -32:].all()  # dz_1 refreshes every step


def test_moi_rollout():
    env = mp.VectorEnv(task="speed", interface="moi", num_envs=2, seed=5)
    assert env.action_dim == 3 * 32 + 1 and env.decision_horizon is None
    rollout(env, seed=5, scale=0.1)
    obs, _ = env.reset(seed=5)
    bad = np.zeros(env.action_shape, np.float32)
    bad[:, -1] = 7  # no such level: a Python exception, and the env still works
    with pytest.raises(ValueError, match="level index"):
        env.step(bad)
    env.step(np.zeros(env.action_shape, np.float32))
