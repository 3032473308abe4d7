"""The printed model's trajectories are unchanged bit for bit since before the one-engine refactor."""

import numpy as np
import pytest

from tests.golden import GOLDEN, record


@pytest.fixture(scope="module")
def now():
    return record()


def test_recorded_episodes_are_unchanged_bit_for_bit(now):
    before = np.load(GOLDEN)
    assert sorted(before.files) == sorted(now)
    for key in before.files:
        np.testing.assert_array_equal(now[key], before[key], err_msg=key)
