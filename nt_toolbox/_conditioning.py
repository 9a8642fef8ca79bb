"""How many digits a sparse factorization keeps: the probe shared by every solve.

A pivot ratio is no test of singularity (one valid sliver face, cotangent
1e12, makes it look singular). Instead, after factoring ``A``, a random
``x`` is recovered from ``A x`` with the factorization (one extra solve):

- relative error up to ``PROBE_TOL`` (1e-6): the solution keeps six digits
  or more; accepted;
- up to ``ILL_TOL`` (1e-2), with a lower bound on the condition number
  ``|A|_inf |A^-1 b|_inf / |b|_inf`` of at most ``COND_MAX``:
  ill-conditioned but regular, solved with an :class:`IllConditionedWarning`
  (a sliver of relative height 2e-12 has a condition number of about 2e12
  and a probe error of 1e-4, while the smooth map itself is off by 1e-7);
- beyond: numerically singular, a ValueError.

A block singular by cancellation (negative weights) can pass the probe to
1e-2, since ``A x`` is a consistent right-hand side; a random ``b`` is not,
and ``A^-1 b`` grows like 1 / eps: the condition bound tells the two apart
(slivers bound it at 3e11, singular blocks at 4e13 or more).
"""

import functools
import warnings

import numpy as np

from ._validate import _user_stacklevel

__all__ = ["IllConditionedWarning", "probe_error", "probe_pair", "recovery_error",
           "condition_bound", "check_probe"]

PROBE_TOL = 1e-6
ILL_TOL = 1e-2
COND_MAX = 1e13


class IllConditionedWarning(UserWarning):
    """The interior block is ill-conditioned: the map may be less accurate
    than the solver's rounding (see :class:`HarmonicSolver`, Notes)."""


# Below this many unknowns the random vectors are kept (a few sizes, at
# most 2 MB each) and copied: 0.015 ms for 18k values where drawing them
# takes 0.3 ms, and the matrices of one mesh are probed again and again.
_KEEP_MAX = 1 << 17


def _draw(n, seed, complex_):
    """The seeded (n, 1) normal vector of :func:`_random`, drawn."""
    rng = np.random.default_rng(seed)
    x = rng.standard_normal((n, 1))
    if complex_:
        x = x + 1j * rng.standard_normal((n, 1))
    return x


_kept = functools.lru_cache(maxsize=8)(_draw)


def _random(A, seed):
    """A seeded random (n, 1) vector, complex (both parts random) when ``A``
    is: a complex solve is probed in its real and imaginary parts. A fresh
    array each call, the same values for the same size and seed (the drawn
    ones copied, below ``_KEEP_MAX`` unknowns)."""
    n, complex_ = A.shape[0], A.dtype.kind == "c"
    if n >= _KEEP_MAX:
        return _draw(n, seed, complex_)
    return _kept(n, seed, complex_).copy()


def probe_error(A, solve):
    """``|solve(A x) - x|_inf / |x|_inf`` for a random ``x`` (seeded; complex
    for a complex ``A``)."""
    if A.shape[0] == 0:
        return 0.0
    x, b = probe_pair(A)
    return recovery_error(solve(b), x)


def probe_pair(A):
    """The probe's ``x`` and ``b = A x``, (n, 1) each (n > 0): for a caller
    that solves ``b`` together with other columns, then measures
    :func:`recovery_error` as :func:`probe_error` does."""
    x = _random(A, 0)
    return x, A @ x


def recovery_error(y, x):
    """``|y - x|_inf / |x|_inf``: how far the solve of the probe's ``A x``
    landed from ``x``."""
    y = np.asarray(y).reshape(x.shape)
    return float(np.abs(y - x).max() / np.abs(x).max())


def condition_bound(A, solve):
    """``|A|_inf |A^-1 b|_inf / |b|_inf`` for a random ``b``: a lower bound
    on the condition number (inf when the solve is not finite)."""
    b = _random(A, 1)
    y = np.asarray(solve(b))
    bound = float(np.abs(A).sum(axis=1).max() * np.abs(y).max() / np.abs(b).max())
    return bound if np.isfinite(bound) else np.inf


def check_probe(err, what, causes, *, A=None, solve=None):
    """Accept, warn about or refuse a factorization by its probe error ``err``.

    ``what`` names the system in the messages, ``causes`` lists what makes
    it ill-conditioned. With ``A`` and ``solve``, a probe error between
    ``PROBE_TOL`` and ``ILL_TOL`` is taken for ill-conditioning only when
    :func:`condition_bound` is at most ``COND_MAX`` (see the module
    docstring).
    """
    if err <= PROBE_TOL:
        return
    if err <= ILL_TOL and (A is None or condition_bound(A, solve) <= COND_MAX):
        warnings.warn(
            f"the {what} is ill-conditioned: a probe solve is {err:.1e} off (relative), "
            f"and the result may be up to that far off; {causes} cause this",
            IllConditionedWarning,
            stacklevel=_user_stacklevel(),
        )
        return
    raise ValueError(
        f"the {what} is numerically singular (a probe solve is {err:.1e} off, relative): "
        f"{causes}?"
    )
