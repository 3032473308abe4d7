"""The printed model's trajectories are unchanged since before the one-engine refactor: bit for bit under
held actions; within 1e-12 of each quantity's scale under the continuous cosine, whose psi(t) the kernel
has evaluated with its own polynomial cosine since issue 20 (``dynamics.cosine``: within 2.3e-16 of libm's,
so that 32 swimmers' psi is one vectorized loop)."""

import numpy as np
import pytest

from tests.golden import GOLDEN, record

CONTINUOUS = "continuous_"  # the episodes under psi(t) = offset + amplitude cos(frequency t + phase)


@pytest.fixture(scope="module")
def now():
    return record()


def test_recorded_episodes_are_unchanged_bit_for_bit(now):
    before = np.load(GOLDEN)
    assert sorted(before.files) == sorted(now)
    assert any(key.startswith(CONTINUOUS) for key in before.files)
    for key in before.files:
        if key.startswith(CONTINUOUS):
            scale = np.max(np.abs(before[key].astype(float)))
            np.testing.assert_allclose(now[key], before[key], rtol=0, atol=1e-12 * scale, err_msg=key)
        else:
            np.testing.assert_array_equal(now[key], before[key], err_msg=key)
