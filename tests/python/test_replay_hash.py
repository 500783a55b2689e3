# motionpyramid.replay_hash against `mpyr replay-hash`: the same options give the line the command
# prints, whatever the thread count.
import os
import subprocess

import pytest

import motionpyramid as mp

CASES = [
    dict(envs=5, steps=120, seed=1, threads=1, precision="float"),
    dict(envs=3, steps=60, seed=9, threads=2, precision="double"),
    dict(envs=4, steps=40, seed=2, threads=1, precision="float", no_contacts=True),
]


def command_line(case):
    words = [os.environ["MPYR_BINARY"], "replay-hash"]
    for key, value in case.items():
        words.append("--" + key.replace("_", "-"))
        if value is not True:
            words.append(str(value))
    return words


@pytest.mark.parametrize("case", CASES)
def test_same_hash_as_the_command(case):
    printed = subprocess.run(command_line(case), check=True, capture_output=True, text=True)
    assert mp.replay_hash(**case) == printed.stdout.strip()


def test_thread_count_does_not_change_the_hash():
    assert mp.replay_hash(envs=6, steps=50, threads=1) == mp.replay_hash(envs=6, steps=50, threads=2)


def test_bad_options_raise():
    with pytest.raises(ValueError, match="unknown option --colour"):
        mp.replay_hash(envs=2, steps=1, colour="red")
    with pytest.raises(ValueError, match="--precision expects one of float|double"):
        mp.replay_hash(envs=2, steps=1, precision="half")
    with pytest.raises(ValueError, match="envs expects an integer >= 1"):
        mp.replay_hash(envs=0)
