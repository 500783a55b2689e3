# motionpyramid.Pyramid: the committed pyramid's levels, each network against a NumPy evaluation
# of its own weights and statistics, and the fused runtime against the levels' decoders called one
# by one (bit for bit: the same GEMMs over the same rows).
import numpy as np
import pytest

import motionpyramid as mp

ROWS = 5


@pytest.fixture(scope="module")
def observations():
    """Tracking observations [ROWS, 934]: s^p (358) then the next frame's reference (576)."""
    env = mp.VectorEnv(task="tracking", num_envs=ROWS, seed=6)
    obs, _ = env.reset()
    for _ in range(3):
        obs, *_ = env.step(np.zeros(env.action_shape, np.float32))
    return obs.copy()


def numpy_mlp(layers, x):
    """SiLU hidden layers, a linear output, in float64."""
    for i, (weight, bias) in enumerate(layers):
        x = x @ weight.astype(np.float64) + bias
        if i + 1 < len(layers):
            x = x / (1.0 + np.exp(-x))
    return x


def numpy_normalize(stats, x, columns):
    mean, variance = stats["mean"][:columns], stats["variance"][:columns]
    if stats["count"] == 0:
        return x.astype(np.float64)
    scaled = (x - mean) / np.sqrt(variance + stats["epsilon"])
    return np.clip(scaled, -stats["clip"], stats["clip"])


def numpy_head(level, heads):
    d = level.latent_dim
    low, high = level.logvar_range
    return heads[:, :d], 0.5 * np.clip(heads[:, d:], low, high)


def test_levels(pyramid):
    assert pyramid.num_levels == len(pyramid) == 3
    specs = [(pyramid.level(l).horizon, pyramid.level(l).phases) for l in (1, 2, 3)]
    assert specs == [(1, 0), (5, 5), (10, 2)]
    assert pyramid.level(1).output_dim == 69
    for l in (2, 3):
        assert pyramid.level(l).output_dim == pyramid.level(l - 1).latent_dim
    assert all(pyramid.level(l).proprio_dim == 358 for l in (1, 2, 3))
    assert pyramid.level(1).goal_offsets == [1]


@pytest.mark.parametrize("level_index", [1, 2, 3])
def test_prior_against_numpy(pyramid, observations, level_index):
    level = pyramid.level(level_index)
    proprio = observations[:, :358]  # a strided slice: the level copies it
    mean, log_std = level.prior(proprio)
    assert mean.shape == log_std.shape == (ROWS, level.latent_dim)
    assert mean.dtype == np.float32
    again = level.prior(np.ascontiguousarray(proprio))
    assert np.array_equal(again[0], mean) and np.array_equal(again[1], log_std)
    x = numpy_normalize(level.normalizer(), proprio, 358)
    ref_mean, ref_log_std = numpy_head(level, numpy_mlp(level.parameters("prior"), x))
    np.testing.assert_allclose(mean, ref_mean, rtol=1e-3, atol=1e-4)
    np.testing.assert_allclose(log_std, ref_log_std, rtol=1e-3, atol=1e-4)


def test_encoder_against_numpy(pyramid, observations):
    level = pyramid.level(1)
    proprio, goal = observations[:, :358], observations[:, 358:]
    mean, log_std = level.encoder(proprio, goal)
    assert mean.shape == (ROWS, level.latent_dim)
    x = numpy_normalize(level.normalizer(), observations, 934)
    ref_mean, ref_log_std = numpy_head(level, numpy_mlp(level.parameters("encoder"), x))
    np.testing.assert_allclose(mean, ref_mean, rtol=1e-3, atol=1e-4)
    np.testing.assert_allclose(log_std, ref_log_std, rtol=1e-3, atol=1e-4)


@pytest.mark.parametrize("level_index", [1, 2])
def test_decoder_against_numpy(pyramid, observations, level_index):
    level = pyramid.level(level_index)
    proprio = observations[:, :358]
    latent = np.random.default_rng(level_index).standard_normal((ROWS, level.latent_dim))
    latent = latent.astype(np.float32)
    phase = None if level.phases == 0 else np.arange(ROWS) % level.phases
    out = level.decoder(latent, proprio, phase)
    assert out.shape == (ROWS, level.output_dim) and out.dtype == np.float32
    parts = [latent.astype(np.float64), numpy_normalize(level.normalizer(), proprio, 358)]
    if level.phases:
        parts.append(np.eye(level.phases)[phase])
    reference = numpy_mlp(level.parameters("decoder"), np.concatenate(parts, axis=1))
    np.testing.assert_allclose(out, reference, rtol=1e-3, atol=1e-4)


def test_runtime_level1_equals_decoder(pyramid, observations):
    runtime = pyramid.runtime(1, ROWS)
    proprio = np.ascontiguousarray(observations[:, :358])
    assert runtime.top_boundary.all() and runtime.top_horizon == 1
    z = np.random.default_rng(1).standard_normal((ROWS, 32)).astype(np.float32)
    runtime.top_latents[:] = z
    actions = runtime.step(proprio)
    assert actions.shape == (ROWS, 69) and not actions.flags.writeable
    assert np.array_equal(actions, pyramid.level(1).decoder(z, proprio))
    assert np.array_equal(runtime.latents(1), z)


def test_runtime_unfolds_like_the_decoders(pyramid, observations):
    """Top level 3: D3 at its phase boundaries (every 5 steps), D2 every step, D1 every step."""
    runtime = pyramid.runtime(3, ROWS)
    levels = [pyramid.level(l) for l in (1, 2, 3)]
    rng = np.random.default_rng(2)
    z3 = rng.standard_normal((ROWS, 32)).astype(np.float32)
    assert runtime.top_boundary.all()
    runtime.top_latents[:] = z3
    z2 = None
    for t in range(7):
        proprio = (observations[:, :358] + 0.01 * t).astype(np.float32)
        assert np.array_equal(runtime.block_steps(), np.full(ROWS, t))
        actions = runtime.step(proprio)
        if t % 5 == 0:
            assert len(runtime.decoded_envs(3)) == ROWS
            z2 = levels[2].decoder(z3, proprio, np.full(ROWS, t // 5))
        else:
            assert len(runtime.decoded_envs(3)) == 0
        z1 = levels[1].decoder(z2, proprio, np.full(ROWS, t % 5))
        assert np.array_equal(runtime.latents(2), z2)
        assert np.array_equal(runtime.latents(1), z1)
        assert np.array_equal(actions, levels[0].decoder(z1, proprio))
        assert not runtime.top_boundary.any()
    runtime.begin_episodes(np.array([True] + [False] * (ROWS - 1)))
    assert runtime.top_boundary[0] and not runtime.top_boundary[1:].any()


def test_bad_input_raises(pyramid):
    level = pyramid.level(1)
    with pytest.raises(ValueError, match="level expects 1 .. 3"):
        pyramid.level(4)
    with pytest.raises(TypeError, match="float32.*float64"):
        level.prior(np.zeros((2, 358)))
    with pytest.raises(ValueError, match=r"expected shape \(N, 358\)"):
        level.prior(np.zeros((2, 357), np.float32))
    with pytest.raises(ValueError, match=r"expected shape \(2, 576\), got \(3, 576\)"):
        level.encoder(np.zeros((2, 358), np.float32), np.zeros((3, 576), np.float32))
    with pytest.raises(ValueError, match="takes no phase"):
        level.decoder(np.zeros((2, 32), np.float32), np.zeros((2, 358), np.float32), np.zeros(2))
    level2 = pyramid.level(2)
    with pytest.raises(TypeError, match="phases"):
        level2.decoder(np.zeros((2, 32), np.float32), np.zeros((2, 358), np.float32))
    with pytest.raises(ValueError, match=r"phase expects values in \[0, 5\)"):
        level2.decoder(np.zeros((2, 32), np.float32), np.zeros((2, 358), np.float32),
                       np.array([0, 5]))
    with pytest.raises(TypeError, match="integer or bool"):
        level2.decoder(np.zeros((2, 32), np.float32), np.zeros((2, 358), np.float32),
                       np.zeros(2, np.float32))
    with pytest.raises(ValueError, match="network expects"):
        level.parameters("critic")
    with pytest.raises(ValueError):
        pyramid.runtime(0, 4)
    with pytest.raises(ValueError, match=r"expected shape \(4, 358\)"):
        pyramid.runtime(1, 4).step(np.zeros((3, 358), np.float32))
    with pytest.raises(RuntimeError):
        mp.Pyramid("/no/such/pyramid.ckpt")
