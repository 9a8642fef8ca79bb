"""Checks of the arguments passed to public functions.

Every public entry point validates its inputs here, so that a wrong shape or
dtype gives one clear message naming the argument, what was expected and what
was found, instead of an unrelated exception deep inside numpy or scipy; the
private cores they call trust them. Arrays: :func:`as_vertices` (``(n, d)``
floats, with ``rows`` a given count), :func:`as_faces`, :func:`as_index_array`
(vertex ids, pins, corners), :func:`as_square_sparse`, :func:`as_image_shape`.
Options: :func:`check_choice` (one of a set of strings), :func:`check_real`
and :func:`check_int` (with a range), :func:`check_bool`; their rule: a
value of the wrong type is a TypeError, a value of the right type out of what
is allowed a ValueError.
"""

import numbers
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


def as_vertices(V, name="V", *, dim=3, rows=None, per="vertex", finite=True):
    """Return V as a C-contiguous (n, dim) float64 array (of finite values,
    unless ``finite=False``; any number of columns with ``dim=None``); with
    ``rows``, ``n`` must be ``rows``, one row per ``per`` (the message says
    "UV must have one row per vertex")."""
    shape = f"({'n' if rows is None else rows}, {'d' if dim is None else dim})"
    if sp.issparse(V):
        raise TypeError(f"{name} must be a dense array; got a sparse matrix")
    try:
        A = np.asarray(V)
    except Exception as exc:  # ragged lists and the like
        raise TypeError(f"{name} must be an array of shape {shape}; {exc}") from None
    if A.dtype == object or not (
        np.issubdtype(A.dtype, np.floating) or np.issubdtype(A.dtype, np.integer)
    ):
        raise TypeError(f"{name} must hold real numbers; got dtype {A.dtype}")
    if A.ndim != 2 or (dim is not None and A.shape[1] != dim):
        hint = ""
        if A.ndim == 2 and A.shape[0] == dim and A.shape[1] != dim:
            hint = " — transpose it"
        elif dim == 3 and A.ndim == 2 and A.shape[1] == 2:
            hint = " (a planar mesh? add a zero z column)"
        raise ValueError(f"pass {name} with shape {shape}; got {_shape(A)}{hint}")
    if rows is not None and len(A) != rows:
        raise ValueError(f"{name} must have one row per {per}, shape {shape}; got {_shape(A)}")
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


def as_index_array(B, n=None, name="B", *, at_least=0, of="vertices", distinct=True):
    """Return B as a 1-D int64 array of indices in [0, n): at least
    ``at_least`` of them, distinct unless ``distinct=False``. ``of`` names
    what they index, for the messages ("positions in B")."""
    A = np.asarray(B)
    if A.size == 0 and A.dtype == np.float64 and not isinstance(B, np.ndarray):
        A = A.astype(np.int64)  # [] or (): no dtype to check
    if A.dtype == bool or not np.issubdtype(A.dtype, np.integer):
        raise TypeError(f"{name} must be an integer index array; got dtype {A.dtype}")
    if A.ndim != 1:
        raise ValueError(f"{name} must be 1-D; got shape {_shape(A)}")
    if len(A) < at_least:
        if at_least == 1:
            raise ValueError(f"{name} must not be empty")
        raise ValueError(f"{name} must hold at least {at_least} {of}; got {len(A)}")
    if A.size:
        # The range is checked before the cast to int64, which would wrap
        # unsigned indices past 2**63 to negative numbers in the message.
        lo, hi = int(A.min()), int(A.max())
        top = np.iinfo(np.int64).max if n is None else n - 1
        if lo < 0 or hi > top:
            where = "(0-based, below 2**63)" if n is None else f"for {n} {of} (0 to {top})"
            raise ValueError(f"{name} holds indices in [{lo}, {hi}], out of range {where}")
    A = A.astype(np.int64, copy=False)
    if distinct and A.size:
        values, counts = np.unique(A, return_counts=True)
        if len(values) != len(A):
            k = int(np.argmax(counts > 1))
            raise ValueError(
                f"{name} must not repeat a vertex; {int(values[k])} appears {int(counts[k])} times"
            )
    return A


def as_image_shape(shape, name):
    """Return ``shape`` as ``(h, w)``, two positive integers; ValueError
    otherwise ((5.7, 6.2) must not be read as 5 x 6)."""
    try:
        ok = np.ndim(shape) == 1 and len(shape) == 2
    except ValueError:  # ragged: numpy cannot even count the dimensions
        ok = False
    if not ok or not all(isinstance(k, numbers.Integral) and not isinstance(k, (bool, np.bool_))
                         and k > 0 for k in shape):
        raise ValueError(f"{name} must be (h, w), two positive integers; got {shape!r}")
    return int(shape[0]), int(shape[1])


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
    # A CSR input's structure is the copy's: its canonical flag (which SciPy
    # keeps once known) carries over rather than be found again, entry by entry.
    canonical = M.format == "csr" and M.has_canonical_format
    M = sp.csr_array(M, dtype=np.float64)
    if canonical:
        M.has_canonical_format = True
    if not np.all(np.isfinite(M.data)):
        raise ValueError(f"{name} holds NaN or inf entries")
    if not M.has_canonical_format:
        # Repeated (i, j) entries mean their sum in SciPy, but CHOLMOD keeps
        # one of them; sum them here, on a copy (the arrays may be the caller's).
        M = M.copy()
        M.sum_duplicates()
    return M


def _interval(low, low_open, high, high_open):
    """" in [0, 1)", " > 0", " <= 5" or "": the range of an argument, for a message."""
    if low is not None and high is not None:
        return f" in {'(' if low_open else '['}{low:g}, {high:g}{')' if high_open else ']'}"
    if low is not None:
        return f" {'>' if low_open else '>='} {low:g}"
    if high is not None:
        return f" {'<' if high_open else '<='} {high:g}"
    return ""


def check_real(value, name, *, above=None, at_least=None, below=None, at_most=None,
               allow_none=False):
    """Return ``value`` as a finite float, ``> above``, ``>= at_least``,
    ``< below``, ``<= at_most`` (those given); TypeError unless it is a real
    number (not a bool, nor a string), ValueError if NaN, inf or out of the
    range. ``None`` passes through when ``allow_none``."""
    if value is None and allow_none:
        return None
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        expected = "a number or None" if allow_none else "a number"
        raise TypeError(f"{name} must be {expected}; got {type(value).__name__} {value!r:.60}")
    low, low_open = (above, True) if above is not None else (at_least, False)
    high, high_open = (below, True) if below is not None else (at_most, False)
    x = float(value)
    if not (np.isfinite(x)
            and (low is None or (x > low if low_open else x >= low))
            and (high is None or (x < high if high_open else x <= high))):
        raise ValueError(
            f"{name} must be a finite number{_interval(low, low_open, high, high_open)}; got {value}"
        )
    return x


def check_int(value, name, *, at_least=None, at_most=None, allow_none=False):
    """Return ``value`` as an int in ``[at_least, at_most]`` (the bounds
    given); TypeError unless it is an integer (not a bool, nor a float such
    as 2.0), ValueError out of the range. ``None`` passes through when
    ``allow_none``."""
    if value is None and allow_none:
        return None
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral):
        expected = "an integer or None" if allow_none else "an integer"
        raise TypeError(f"{name} must be {expected}; got {type(value).__name__} {value!r:.60}")
    if (at_least is not None and value < at_least) or (at_most is not None and value > at_most):
        raise ValueError(
            f"{name} must be an integer{_interval(at_least, False, at_most, False)}; got {value}"
        )
    return int(value)


def check_choice(value, name, choices, *, alternative=None):
    """Return ``value`` if it is one of the strings ``choices`` (a set is
    listed sorted); TypeError if it is not a string, ValueError if it is
    another one. ``alternative`` says what else the argument may be, for
    the message ("a (p, 2) array")."""
    shown = sorted(choices) if isinstance(choices, (set, frozenset)) else list(choices)
    expected = "one of {" + ", ".join(repr(c) for c in shown) + "}"
    if alternative is not None:
        expected += f" or {alternative}"
    if not isinstance(value, str):
        raise TypeError(f"{name} must be {expected}; got {type(value).__name__} {value!r:.60}")
    if value not in shown:
        raise ValueError(f"{name} must be {expected}; got {value!r}")
    return value
