"""The probe's random vectors (nt_toolbox._conditioning)."""

import numpy as np
import scipy.sparse as sp

from nt_toolbox import _conditioning


def test_kept_vectors_equal_the_drawn_ones_and_are_fresh_arrays():
    """_random's kept vectors are _draw's (the plain seeded draw), in a fresh
    array each call, below and at the size past which nothing is kept."""
    x = _conditioning._draw(5, 0, False)
    np.testing.assert_array_equal(x, np.random.default_rng(0).standard_normal((5, 1)))
    for n in (1, 7, 1000, _conditioning._KEEP_MAX - 1, _conditioning._KEEP_MAX):
        for dtype in (np.float64, np.complex128):
            A = sp.eye_array(n, dtype=dtype, format="csr")
            for seed in (0, 1):
                x = _conditioning._random(A, seed)
                assert x.dtype == dtype and x.shape == (n, 1)
                np.testing.assert_array_equal(x, _conditioning._draw(n, seed, dtype is np.complex128))
                x[:] = 0  # the caller's own array: the next one is unchanged
                np.testing.assert_array_equal(_conditioning._random(A, seed),
                                              _conditioning._draw(n, seed, dtype is np.complex128))
