"""Checks of the arrays passed to public functions.

Every public entry point validates its inputs here, so that a wrong shape or
dtype gives one clear message naming the argument, what was expected and what
was found, instead of an unrelated exception deep inside numpy or scipy.
"""

import os
import sys

import numpy as np
import scipy.sparse as sp

__all__ = []


def _user_stacklevel():
    """The stacklevel of the first frame outside the package, for a warning
    issued by the caller of this function (HarmonicSolver, harmonic_map,
    parameterize: the warning points at the user's line)."""
    package = os.path.dirname(os.path.abspath(__file__))
    frame, level = sys._getframe(1), 1
    while frame is not None and os.path.dirname(os.path.abspath(frame.f_code.co_filename)) == package:
        frame, level = frame.f_back, level + 1
    return level


def _shape(a):
    return str(tuple(int(s) for s in a.shape))


def as_vertices(V, name="V", *, dim=3, finite=True):
    """Return V as a C-contiguous (n, dim) float64 array (of finite values,
    unless ``finite=False``)."""
    if sp.issparse(V):
        raise TypeError(f"{name} must be a dense array; got a sparse matrix")
    try:
        A = np.asarray(V)
    except Exception as exc:  # ragged lists and the like
        raise TypeError(f"{name} must be an array of shape (n, {dim}); {exc}") from None
    if A.dtype == object or not (
        np.issubdtype(A.dtype, np.floating) or np.issubdtype(A.dtype, np.integer)
    ):
        raise TypeError(f"{name} must hold real numbers; got dtype {A.dtype}")
    if A.ndim != 2 or A.shape[1] != dim:
        hint = ""
        if A.ndim == 2 and A.shape[0] == dim and A.shape[1] != dim:
            hint = " — transpose it"
        elif dim == 3 and A.ndim == 2 and A.shape[1] == 2:
            hint = " (a planar mesh? add a zero z column)"
        raise ValueError(
            f"pass {name} with shape (n, {dim}); got {_shape(A)}{hint}"
        )
    A = np.ascontiguousarray(A, dtype=np.float64)
    if finite and not np.all(np.isfinite(A)):
        bad = np.flatnonzero(~np.all(np.isfinite(A), axis=1))
        raise ValueError(
            f"{name} must be finite; rows {bad[:5].tolist()} hold NaN or inf"
        )
    return A


def as_faces(F, n=None, name="F", *, check_range=True):
    """Return F as a C-contiguous (m, 3) int64 array of indices in [0, n)
    (any integers with ``check_range=False``)."""
    if sp.issparse(F):
        raise TypeError(f"{name} must be a dense array; got a sparse matrix")
    try:
        A = np.asarray(F)
    except Exception as exc:  # ragged lists and the like
        raise TypeError(f"{name} must be an array of shape (m, 3); {exc}") from None
    if A.dtype == bool or not (
        np.issubdtype(A.dtype, np.integer) or np.issubdtype(A.dtype, np.floating)
    ):
        raise TypeError(f"{name} must hold integer vertex indices; got dtype {A.dtype}")
    if np.issubdtype(A.dtype, np.floating):
        if A.size and not np.all(np.isfinite(A) & (A == np.round(A))):
            raise TypeError(
                f"{name} must hold integer vertex indices; got dtype {A.dtype} "
                "with non-integer values"
            )
        raise TypeError(
            f"{name} must hold integer vertex indices; got dtype {A.dtype} "
            f"(convert with {name}.astype(np.int64))"
        )
    if A.ndim != 2 or A.shape[1] != 3:
        hint = ""
        if A.ndim == 2 and A.shape[0] == 3:
            hint = " — transpose it"
        elif A.ndim == 2 and A.shape[1] == 4:
            hint = " (quads? split each into two triangles)"
        raise ValueError(f"pass {name} with shape (m, 3); got {_shape(A)}{hint}")
    if A.shape[0] == 0:
        raise ValueError(f"{name} must hold at least one face; got shape {_shape(A)}")
    if A.dtype.kind == "u" and A.size and int(A.max()) > np.iinfo(np.int64).max:
        # (any byte order: '>u8' too, which casting would wrap to negatives)
        raise ValueError(f"{name} holds vertex index {int(A.max())}, out of range")
    A = np.ascontiguousarray(A, dtype=np.int64)
    if not check_range:
        return A
    lo, hi = int(A.min()), int(A.max())
    if lo < 0:
        raise ValueError(
            f"{name} holds negative vertex index {lo}; indices are 0-based"
        )
    if n is not None and hi >= n:
        raise ValueError(
            f"{name} holds vertex index {hi}, out of range for {n} vertices "
            "(indices are 0-based)"
        )
    return A


def as_index_array(B, n=None, name="B"):
    """Return B as a 1-D int64 array of distinct indices in [0, n)."""
    A = np.asarray(B)
    if A.size == 0 and A.dtype == np.float64 and not isinstance(B, np.ndarray):
        A = A.astype(np.int64)  # [] or (): no dtype to check
    if A.dtype == bool or not np.issubdtype(A.dtype, np.integer):
        raise TypeError(f"{name} must be an integer index array; got dtype {A.dtype}")
    if A.ndim != 1:
        raise ValueError(f"{name} must be 1-D; got shape {_shape(A)}")
    if A.size:
        # The range is checked before the cast to int64, which would wrap
        # unsigned indices past 2**63 to negative numbers in the message.
        lo, hi = int(A.min()), int(A.max())
        if lo < 0 or (n is not None and hi >= n) or hi > np.iinfo(np.int64).max:
            raise ValueError(
                f"{name} holds indices in [{lo}, {hi}], out of range "
                f"for {n} vertices"
            )
    A = A.astype(np.int64, copy=False)
    if A.size:
        if np.unique(A).size != A.size:
            raise ValueError(f"{name} must not repeat a vertex")
    return A


def read_only(a):
    """A read-only view of ``a`` (C-contiguous, copied first if it is not):
    what the package hands out of the state it keeps; ``a`` stays writable."""
    view = np.ascontiguousarray(a).view()
    view.flags.writeable = False
    return view


def check_bool(value, name):
    """Raise TypeError unless ``value`` is a bool (or numpy bool): a string
    such as ``"False"`` is truthy and would do the opposite of what it says."""
    if not isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name} must be True or False; got {type(value).__name__} {value!r}")
    return bool(value)


def as_square_sparse(M, name):
    """Return M as a square CSR sparse matrix of finite float64."""
    if not sp.issparse(M):
        raise TypeError(
            f"{name} must be a scipy.sparse matrix or array; got {type(M).__name__}"
        )
    if M.ndim != 2 or M.shape[0] != M.shape[1]:
        raise ValueError(f"{name} must be square; got shape {M.shape}")
    if np.issubdtype(M.dtype, np.complexfloating):
        raise TypeError(f"{name} must be real; got dtype {M.dtype}")
    M = sp.csr_array(M, dtype=np.float64)
    if not np.all(np.isfinite(M.data)):
        raise ValueError(f"{name} holds NaN or inf entries")
    if not M.has_canonical_format:
        # Repeated (i, j) entries mean their sum in SciPy, but CHOLMOD keeps
        # one of them; sum them here, on a copy (the arrays may be the caller's).
        M = M.copy()
        M.sum_duplicates()
    return M


def check_real(value, name, *, allow_none=False):
    """Return ``value`` as a finite float; TypeError unless it is a real
    number (not a bool, nor a string), ValueError if NaN or inf. ``None``
    passes through when ``allow_none``."""
    if value is None and allow_none:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        expected = "a number or None" if allow_none else "a number"
        raise TypeError(f"{name} must be {expected}; got {type(value).__name__}")
    if not np.isfinite(value):
        raise ValueError(f"{name} must be finite; got {value}")
    return float(value)
