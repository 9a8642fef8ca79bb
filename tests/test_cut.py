"""cut_to_disk: every component becomes a disk, along a short cut of mesh edges."""

import os
from pathlib import Path

import numpy as np
import pytest

import nt_toolbox as nt
from _meshes import grid_disk, punctured_torus, tetrahedron, tori
from nt_toolbox.cut import _components


def dataset(name):
    return nt.load_mesh(name)


def tetra_mesh():
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    return V, tetrahedron()


def torus_grid(n=24, m=12, R=2.0, r=1.0):
    """A closed torus of revolution: n vertices around the axis, m around the tube."""
    u, v = np.meshgrid(2 * np.pi * np.arange(n) / n, 2 * np.pi * np.arange(m) / m, indexing="ij")
    V = np.column_stack([((R + r * np.cos(v)) * np.cos(u)).ravel(), ((R + r * np.cos(v)) * np.sin(u)).ravel(),
                         (r * np.sin(v)).ravel()])
    i, j = np.meshgrid(np.arange(n), np.arange(m), indexing="ij")
    a, b = (i * m + j).ravel(), (((i + 1) % n) * m + j).ravel()
    c, d = (((i + 1) % n) * m + (j + 1) % m).ravel(), (i * m + (j + 1) % m).ravel()
    return V, np.concatenate([np.column_stack([a, b, c]), np.column_stack([a, c, d])])


def several_components():
    """A punctured torus, a tetrahedron and a grid with a hole, side by side."""
    V1, F1 = punctured_torus()
    V2, F2 = tetra_mesh()
    V3, F3 = grid_disk(6)
    # remove the two faces of the middle cell: a hole
    cx = V3[F3].mean(axis=1)
    F3 = F3[~((np.abs(cx[:, 0] - 0.5) < 0.1) & (np.abs(cx[:, 1] - 0.5) < 0.1))]
    V = np.vstack([V1, V2 + [10, 0, 0], V3 + [20, 0, 0]])
    F = np.vstack([F1, F2 + len(V1), F3 + len(V1) + len(V2)])
    return V, F


def assert_disks(V, F, Vc, Fc, J):
    """Vc = V[J], the same faces, and each component a disk (chi 1, one loop)."""
    assert np.array_equal(Vc, V[J])
    assert np.array_equal(J[Fc], F)
    assert np.array_equal(J[: len(V)], np.arange(len(V)))
    comp = _components(len(Vc), Fc)
    labels = np.unique(comp[Fc[:, 0]])
    assert len(labels) == len(np.unique(_components(len(V), F)[F[:, 0]]))
    for c in labels:
        Fk = Fc[comp[Fc[:, 0]] == c]
        assert nt.euler_characteristic(Fk) == 1
        assert len(nt.boundary_loops(Fk)) == 1
    return len(labels)


def cut_length(V, C):
    return float(np.linalg.norm(V[C[:, 0]] - V[C[:, 1]], axis=1).sum())


def test_cut_edges_are_the_seams():
    """Each cut edge becomes two boundary edges, each boundary edge of the
    input stays one; every vertex duplicated lies on the cut."""
    V, F = torus_grid()
    Vc, Fc, J = nt.cut_to_disk(V, F)
    C = nt.cut_graph(V, F)
    (B,) = nt.boundary_loops(Fc)
    Eb = np.sort(np.column_stack([J[B], J[np.roll(B, -1)]]), axis=1)
    uniq, counts = np.unique(Eb, axis=0, return_counts=True)
    assert np.array_equal(uniq, C)
    assert np.all(counts == 2)
    dup = np.flatnonzero(np.bincount(J) > 1)
    assert np.isin(dup, C.ravel()).all()
    # the boundary has no more vertices than the seams' two sides
    assert len(B) == 2 * len(C)


@pytest.mark.parametrize("make", [tetra_mesh, punctured_torus, torus_grid, lambda: tori(2), lambda: tori(3)],
                         ids=["tetrahedron", "punctured-torus", "torus", "genus-2", "genus-3"])
def test_cut_is_a_disk(make):
    V, F = make()
    Vc, Fc, J = nt.cut_to_disk(V, F)
    assert assert_disks(V, F, Vc, Fc, J) == 1


@pytest.mark.parametrize("name", ["mushroom", "bunny-closed", "torus", "pig"])
def test_cut_is_a_disk_on_datasets(name):
    V, F = dataset(name)
    Vc, Fc, J = nt.cut_to_disk(V, F)
    assert_disks(V, F, Vc, Fc, J)


def test_genus_of_the_test_surfaces():
    """The marching-cubes surfaces are closed, of the genus asked for."""
    for g in (2, 3):
        V, F = tori(g)
        assert nt.boundary_loops(F) == []
        assert nt.euler_characteristic(F) == 2 - 2 * g


def test_several_components_each_its_own_disk():
    V, F = several_components()
    Vc, Fc, J = nt.cut_to_disk(V, F)
    assert assert_disks(V, F, Vc, Fc, J) == 3


def test_a_disk_is_left_alone():
    V, F = grid_disk(5)
    Vc, Fc, J = nt.cut_to_disk(V, F)
    assert np.array_equal(J, np.arange(len(V)))
    assert np.array_equal(Fc, F)
    assert nt.cut_graph(V, F).shape == (0, 2)


def test_sphere_cut_between_far_apart_points():
    """A closed genus-0 surface is cut along one simple shortest edge path,
    between two vertices nearly as far apart (along the edges) as any two:
    within 10% of the graph diameter, from all-pairs Dijkstra."""
    from scipy.sparse import csr_array
    from scipy.sparse.csgraph import dijkstra

    V, F = dataset("mushroom")
    C = nt.cut_graph(V, F)
    deg = np.bincount(C.ravel(), minlength=len(V))
    ends = np.flatnonzero(deg == 1)
    assert len(ends) == 2 and set(np.unique(deg[C.ravel()])) <= {1, 2}
    assert len(C) == np.count_nonzero(deg) - 1  # a path: a tree with two leaves
    E = nt.edges(F)
    w = np.linalg.norm(V[E[:, 0]] - V[E[:, 1]], axis=1)
    D = dijkstra(csr_array((w, (E[:, 0], E[:, 1])), shape=(len(V),) * 2), directed=False)
    assert cut_length(V, C) == pytest.approx(D[ends[0], ends[1]], rel=1e-12)  # a shortest path
    assert D[ends[0], ends[1]] > 0.9 * D.max()


def test_torus_cut_is_two_short_loops():
    """On a torus of revolution (R = 2, r = 1) the shortest system of loops
    is a meridian (2 pi r) and the inner equator (2 pi (R - r)): the cut is
    within the polygons' lengths and their edge paths' slack."""
    n, m = 48, 24
    V, F = torus_grid(n, m)
    C = nt.cut_graph(V, F)
    meridian = m * 2 * np.sin(np.pi / m)
    inner = n * 2 * np.sin(np.pi / n)
    length = cut_length(V, C)
    assert meridian + inner - 1e-9 <= length <= 1.05 * (meridian + inner)
    # and a vertex of degree 4 where the two loops cross
    deg = np.bincount(C.ravel())
    assert sorted(set(deg[deg > 0].tolist())) == [2, 4]


@pytest.mark.parametrize("name", ["torus", "genus-2", "pig"])
def test_cut_shorter_than_libigl(name):
    """libigl's cut (Gu et al.'s triangle deletion) cuts along its
    boundaries too: ours, with the boundary added, is shorter."""
    igl = pytest.importorskip("igl")
    V, F = tori(2) if name == "genus-2" else dataset(name)
    ours = cut_length(V, nt.cut_graph(V, F))
    ours += sum(np.linalg.norm(V[np.roll(B, -1)] - V[B], axis=1).sum() for B in nt.boundary_loops(F))
    theirs = sum(np.linalg.norm(np.diff(V[np.array(c)], axis=0), axis=1).sum() for c in igl.cut_to_disk(F))
    assert ours < theirs


def test_non_manifold_input_named():
    V = np.zeros((7, 3))
    V[:, 0] = np.arange(7)
    V[:, 1] = [0, 1, 0, 1, 0, 1, 2]
    bowtie = np.array([[0, 1, 2], [2, 3, 4]])
    with pytest.raises(ValueError, match="non-manifold vertex 2"):
        nt.cut_to_disk(V, bowtie)
    fin = np.array([[0, 1, 2], [1, 0, 3], [0, 1, 4]])
    with pytest.raises(ValueError, match=r"non-manifold edge \(0, 1\)"):
        nt.cut_to_disk(V, fin)
    flipped = np.array([[0, 1, 2], [0, 1, 3]])
    with pytest.raises(ValueError, match="not consistently oriented"):
        nt.cut_graph(V, flipped)
    with pytest.raises(ValueError, match="oriented manifold"):
        nt.cut_to_disk(V, bowtie)


def test_bad_arrays():
    with pytest.raises(ValueError, match="shape"):
        nt.cut_to_disk(np.zeros((4, 2)), tetrahedron())
    with pytest.raises(TypeError, match="F"):
        nt.cut_to_disk(np.zeros((4, 3)), tetrahedron().astype(float) + 0.5)
