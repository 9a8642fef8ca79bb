"""Small meshes built in code, shared by the tests (not a test module)."""

import numpy as np


def grid_disk(k=4, *, z=None):
    """A k x k grid of the unit square, two counter-clockwise triangles per cell.

    Returns V (k*k, 3), F (2 (k-1)^2, 3): a disk whose boundary loop has
    4 (k - 1) vertices. ``z`` (a function of x and y) lifts it off the plane.
    """
    x, y = np.meshgrid(np.linspace(0, 1, k), np.linspace(0, 1, k))
    x, y = x.ravel(), y.ravel()
    V = np.column_stack([x, y, np.zeros_like(x) if z is None else z(x, y)])
    i = (np.arange(k - 1)[:, None] * k + np.arange(k - 1)[None, :]).ravel()
    F = np.concatenate([np.column_stack([i, i + 1, i + k + 1]), np.column_stack([i, i + k + 1, i + k])])
    return V, F


def fan(p=6, *, center=0, start=1, closed=True):
    """Triangles around ``center`` with rim vertices start .. start+p-1.

    ``closed`` joins the last rim vertex back to the first (a disk with
    ``center`` inside); otherwise an open fan (``center`` on the boundary).
    """
    rim = np.arange(start, start + p)
    nxt = np.roll(rim, -1)
    F = np.column_stack([np.full(p, center), rim, nxt])
    return F if closed else F[:-1]


def fan_vertices(p=6, center=(0.0, 0.0, 0.0)):
    t = 2 * np.pi * np.arange(p) / p
    rim = np.column_stack([np.cos(t), np.sin(t), np.zeros(p)]) + center
    return np.vstack([center, rim])


def tetrahedron(offset=0):
    """A closed, outward-oriented tetrahedron on vertices offset .. offset+3."""
    F = np.array([[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]])
    return F + offset


def punctured_torus(n=8, m=6):
    """A torus with one face removed: one boundary loop, Euler characteristic -1."""
    u, v = np.meshgrid(2 * np.pi * np.arange(n) / n, 2 * np.pi * np.arange(m) / m, indexing="ij")
    V = np.column_stack([((2 + np.cos(v)) * np.cos(u)).ravel(), ((2 + np.cos(v)) * np.sin(u)).ravel(),
                         np.sin(v).ravel()])
    i, j = np.meshgrid(np.arange(n), np.arange(m), indexing="ij")
    a, b = (i * m + j).ravel(), (((i + 1) % n) * m + j).ravel()
    c, d = (((i + 1) % n) * m + (j + 1) % m).ravel(), (i * m + (j + 1) % m).ravel()
    F = np.concatenate([np.column_stack([a, b, c]), np.column_stack([a, c, d])])
    return V, F[1:]  # one face removed: one boundary loop, Euler characteristic -1


def capped_tube(n=12, rings=120, length=80.0):
    """A closed tube of radius 1 and the given length, capped by two fans,
    with one triangle of a cap removed: a disk whose boundary is 3 edges
    long, for a surface of area about 2 pi length."""
    t = 2 * np.pi * np.arange(n) / n
    V = np.column_stack([np.tile(np.cos(t), rings), np.tile(np.sin(t), rings),
                         np.repeat(np.linspace(0, length, rings), n)])
    V = np.vstack([V, [0, 0, -0.5], [0, 0, length + 0.5]])
    i, j = np.meshgrid(np.arange(rings - 1), np.arange(n), indexing="ij")
    a, b = (i * n + j).ravel(), (i * n + (j + 1) % n).ravel()
    F = np.concatenate([np.column_stack([a, b, b + n]), np.column_stack([a, b + n, a + n])])
    ring = np.arange(n)
    bottom = np.column_stack([np.full(n, len(V) - 2), (ring + 1) % n, ring])
    top = np.column_stack([np.full(n, len(V) - 1), (rings - 1) * n + ring,
                           (rings - 1) * n + (ring + 1) % n])
    return V, np.concatenate([F, bottom[1:], top])


def tori(genus=2, resolution=0.08):
    """A closed surface of the given genus: the union of ``genus`` tori in a
    row (major radius 1, minor 0.35, centres 2 apart so that neighbours
    overlap), meshed by marching cubes of its signed distance.

    Returns V (n, 3), F (m, 3), oriented with outward normals.
    """
    from skimage.measure import marching_cubes

    h = resolution
    x = np.arange(-1.6, 2 * (genus - 1) + 1.6 + h, h)
    y = np.arange(-1.6, 1.6 + h, h)
    z = np.arange(-0.6, 0.6 + h, h)
    X, Y, Z = np.meshgrid(x, y, z, indexing="ij")
    d = np.full(X.shape, np.inf)
    for k in range(genus):
        ring = np.hypot(X - 2.0 * k, Y) - 1.0
        d = np.minimum(d, np.hypot(ring, Z) - 0.35)
    V, F, _, _ = marching_cubes(d, 0.0, spacing=(h, h, h))
    V = V + [x[0], y[0], z[0]]
    # marching_cubes orients its faces towards increasing d (inwards here)
    return V.astype(np.float64), F[:, ::-1].astype(np.int64)


def double_torus(n=30):
    """A closed surface of genus 2: marching cubes of an implicit double
    torus, ``(x (x-1)^2 (x-2) + y^2)^2 + z^2 = 0.03``."""
    from skimage.measure import marching_cubes

    x = np.linspace(-0.6, 2.6, 2 * n)
    y = np.linspace(-1.1, 1.1, n)
    z = np.linspace(-0.4, 0.4, n // 2)
    X, Y, Z = np.meshgrid(x, y, z, indexing="ij")
    f = (X * (X - 1) ** 2 * (X - 2) + Y**2) ** 2 + Z**2 - 0.03
    V, F, _, _ = marching_cubes(f, 0.0, spacing=(x[1] - x[0], y[1] - y[0], z[1] - z[0]))
    return V.astype(np.float64), F.astype(np.int64)
