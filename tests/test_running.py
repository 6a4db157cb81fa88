"""running_median (stmid.running) against scipy.ndimage.median_filter (the truth)."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.ndimage

from stmid.errors import InputError
from stmid.running import running_median


@pytest.mark.parametrize("size", [1, 2, 3, 4, 5, 6, 11, 12])
@pytest.mark.parametrize("n", [1, 3, 7, 40])
def test_matches_ndimage_nearest(size, n):
    rng = np.random.default_rng(1000 * size + n)
    x = rng.standard_normal(n) * 10 ** rng.uniform(-3, 3, n)
    x[rng.random(n) < 0.2] = 0.5  # ties
    want = scipy.ndimage.median_filter(x, size=size, mode="nearest")
    np.testing.assert_array_equal(running_median(x, size), want)


def test_odd_window_by_hand():
    # window 3 with edges repeated: [1,1,5] [1,5,2] [5,2,8] [2,8,8]
    np.testing.assert_array_equal(running_median([1.0, 5.0, 2.0, 8.0], 3), [1.0, 2.0, 5.0, 8.0])


def test_input_not_modified_and_bad_arguments():
    x = np.array([3.0, 1.0, 2.0])
    running_median(x, 3)
    np.testing.assert_array_equal(x, [3.0, 1.0, 2.0])
    with pytest.raises(InputError, match="size >= 1"):
        running_median(x, 0)
    with pytest.raises(InputError, match="1-D"):
        running_median(np.ones((2, 2)), 3)
