# motionpyramid.VectorEnv on the tracking task: shapes and dtypes, the zero-copy contract (views of
# the env's buffers, actions read in place), autoreset with final observations, determinism, and
# bad input raised as Python exceptions.
import numpy as np
import pytest

import motionpyramid as mp
from conftest import address, random_actions

ENVS = 4
EPISODE = 6  # control steps before truncation, so the rollout sees an autoreset


@pytest.fixture(scope="module")
def env():
    return mp.VectorEnv(task="tracking", num_envs=ENVS, episode_steps=EPISODE)


def test_attributes(env):
    assert (env.num_envs, env.obs_dim, env.action_dim) == (ENVS, 934, 69)
    assert env.observation_shape == (ENVS, 934) and env.action_shape == (ENVS, 69)
    assert env.single_observation_shape == (934,) and env.single_action_shape == (69,)
    assert (env.task, env.interface, env.pyramid) == ("tracking", "raw", None)
    assert env.decision_horizon == 1 and env.max_episode_steps == EPISODE
    assert env.control_dt == pytest.approx(1.0 / 30.0)
    assert "tracking" in repr(env)


def test_reset_and_step_shapes_and_dtypes(env):
    obs, info = env.reset(seed=3)
    assert obs.shape == (ENVS, 934) and obs.dtype == np.float32
    assert info["decision_mask"].dtype == np.bool_ and info["decision_mask"].all()
    assert info["guide_actions"].shape == (ENVS, 69)
    obs, reward, terminated, truncated, info = env.step(np.zeros(env.action_shape, np.float32))
    assert obs.shape == (ENVS, 934) and obs.dtype == np.float32
    assert reward.shape == (ENVS,) and reward.dtype == np.float32
    assert terminated.dtype == np.bool_ and truncated.dtype == np.bool_
    assert terminated.shape == truncated.shape == (ENVS,)
    assert info["final_observation"].shape == (ENVS, 934)
    assert info["_final_observation"].dtype == np.bool_
    assert np.isfinite(obs).all() and np.isfinite(reward).all()
    assert env.qpos.shape[0] == ENVS and env.qvel.shape[0] == ENVS


def test_views_are_the_env_buffers(env):
    obs, info = env.reset(seed=3)
    kept = obs.copy()
    assert not obs.flags.writeable and not obs.flags.owndata
    assert obs.base is env  # the view keeps the env alive
    with pytest.raises(ValueError):
        obs[0, 0] = 1.0
    step_obs, reward, terminated, truncated, info = env.step(np.zeros(env.action_shape, np.float32))
    assert address(step_obs) == address(obs) and np.shares_memory(step_obs, obs)
    assert not np.array_equal(obs, kept)  # overwritten by the step, as documented
    again = env.step(np.zeros(env.action_shape, np.float32))
    assert address(again[1]) == address(reward) and address(again[2]) == address(terminated)
    assert address(again[4]["final_observation"]) == address(info["final_observation"])
    assert not reward.flags.writeable and not terminated.flags.writeable


def test_views_outlive_the_name():
    local = mp.VectorEnv(task="tracking", num_envs=2)
    obs, _ = local.reset(seed=1)
    del local  # obs.base holds the env
    assert np.isfinite(obs).all()


def test_actions_are_read_in_place(env):
    env.reset(seed=5)
    actions = np.zeros(env.action_shape, np.float32)
    env.step(actions)
    assert env.last_actions_address == address(actions)
    actions.setflags(write=False)  # read-only arrays are fine: the env only reads them
    env.step(actions)
    assert env.last_actions_address == address(actions)


def test_autoreset_reports_final_observations(env):
    obs, _ = env.reset(seed=11)
    rng = np.random.default_rng(0)
    ended_any = np.zeros(ENVS, bool)
    for _ in range(EPISODE):
        obs, reward, terminated, truncated, info = env.step(random_actions(env, rng, 0.3))
        ended = info["_final_observation"]
        assert np.array_equal(ended, terminated | truncated)
        assert not (terminated & truncated).any()
        if ended.any():
            final = info["final_observation"][ended]
            assert np.isfinite(final).all()
            # the row holds the ended episode's last observation, obs the new episode's first
            assert not np.array_equal(final, obs[ended])
            assert info["decision_mask"][ended].all()
        ended_any |= ended
    assert ended_any.all()  # every episode ends by step EPISODE at the latest
    assert env.episode_stats()["episodes"] >= ENVS


def test_same_seed_same_arrays_any_thread_count():
    rng = np.random.default_rng(7)
    actions = [np.clip(rng.standard_normal((3, 69)), -1, 1).astype(np.float32) for _ in range(5)]
    runs = []
    for threads in (1, 2):
        env = mp.VectorEnv(task="tracking", num_envs=3, threads=threads, seed=4)
        obs, _ = env.reset()  # the env's seed
        rewards = []
        for a in actions:
            obs, reward, *_ = env.step(a)
            rewards.append(reward.copy())
        runs.append((obs.copy(), np.stack(rewards), env.state_hash()))
    assert np.array_equal(runs[0][0], runs[1][0])
    assert np.array_equal(runs[0][1], runs[1][1])
    assert runs[0][2] == runs[1][2] and len(runs[0][2]) == 16


def test_bad_actions_raise(env):
    env.reset(seed=1)
    with pytest.raises(TypeError, match=r"float32.*float64"):
        env.step(np.zeros((ENVS, 69)))
    with pytest.raises(TypeError, match=r"numpy.ndarray.*got list"):
        env.step([[0.0] * 69] * ENVS)
    with pytest.raises(ValueError, match=r"expected shape \(4, 69\), got \(4, 68\)"):
        env.step(np.zeros((ENVS, 68), np.float32))
    with pytest.raises(ValueError, match=r"expected shape \(4, 69\), got \(3, 69\)"):
        env.step(np.zeros((3, 69), np.float32))
    with pytest.raises(ValueError, match=r"got \(276,\)"):
        env.step(np.zeros(ENVS * 69, np.float32))
    with pytest.raises(ValueError, match="C-contiguous"):
        env.step(np.zeros((69, ENVS), np.float32).T)
    with pytest.raises(TypeError, match="float32"):
        env.step(np.zeros((ENVS, 69), np.float32).astype(">f4"))
    env.step(np.zeros((ENVS, 69), np.float32))  # the env still steps


def test_bad_construction_raises():
    with pytest.raises(ValueError, match="tracking|speed|reach|strike"):
        mp.VectorEnv(task="walk")
    with pytest.raises(mp.UsageError, match="--interface expects one of"):
        mp.VectorEnv(task="speed", interface="z9")
    with pytest.raises(ValueError, match="num_envs expects an integer >= 1, got 0"):
        mp.VectorEnv(num_envs=0)
    with pytest.raises(ValueError, match="unknown option --no-such-option"):
        mp.VectorEnv(num_envs=1, no_such_option=3)
    with pytest.raises(ValueError, match="--episode-steps expects an integer"):
        mp.VectorEnv(num_envs=1, episode_steps=0)
    with pytest.raises(RuntimeError):
        mp.VectorEnv(num_envs=1, motions="/no/such.motionset")
    with pytest.raises(RuntimeError, match="reset"):
        mp.VectorEnv(num_envs=1).step(np.zeros((1, 69), np.float32))
    with pytest.raises(ValueError, match="seed"):
        mp.VectorEnv(num_envs=1).reset(seed=-1)
