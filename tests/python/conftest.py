# Shared helpers of the motionpyramid tests: the module from the build tree (PYTHONPATH, set by
# tests/python/CMakeLists.txt) and the address of an array's first element.
import numpy as np
import pytest

import motionpyramid as mp


def address(array):
    return array.__array_interface__["data"][0]


def random_actions(env, rng, scale=1.0):
    """float32 [num_envs, action_dim]; for moi, a valid level index in the choice column."""
    actions = (scale * rng.standard_normal(env.action_shape)).astype(np.float32)
    if env.interface == "raw":
        np.clip(actions, -1.0, 1.0, out=actions)
    if env.interface == "moi":
        actions[:, -1] = rng.integers(0, 3, env.num_envs)
    return actions


@pytest.fixture(scope="module")
def pyramid():
    return mp.Pyramid()
