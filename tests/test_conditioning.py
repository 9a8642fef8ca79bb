"""The probe's random vectors (nt_toolbox._conditioning)."""

import numpy as np
import scipy.sparse as sp

from nt_toolbox import _conditioning


def _drawn(n, seed, complex_):
    """The vector as drawn, without the kept copies (the plain reference)."""
    rng = np.random.default_rng(seed)
    x = rng.standard_normal((n, 1))
    if complex_:
        x = x + 1j * rng.standard_normal((n, 1))
    return x


def test_kept_vectors_equal_the_drawn_ones_and_are_fresh_arrays():
    for n in (1, 7, 1000, _conditioning._KEEP_MAX - 1, _conditioning._KEEP_MAX):
        for dtype in (np.float64, np.complex128):
            A = sp.eye_array(n, dtype=dtype, format="csr")
            for seed in (0, 1):
                x = _conditioning._random(A, seed)
                assert x.dtype == dtype and x.shape == (n, 1)
                np.testing.assert_array_equal(x, _drawn(n, seed, dtype is np.complex128))
                x[:] = 0  # the caller's own array: the next one is unchanged
                np.testing.assert_array_equal(_conditioning._random(A, seed),
                                              _drawn(n, seed, dtype is np.complex128))
