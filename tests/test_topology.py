"""Edges, boundary loops, Euler characteristic: disks, and every way not to be one."""

import os
import re
from pathlib import Path

import igl
import numpy as np
import pytest

import nt_toolbox as nt
from conftest import grid_mesh
from _meshes import fan, grid_disk, tetrahedron

DATA = os.environ.get("NT_TOOLBOX_DATA")
needs_data = pytest.mark.skipif(not DATA, reason="NT_TOOLBOX_DATA is not set")

SQUARE_F = np.array([[0, 1, 2], [0, 2, 3]])


def load(name):
    return nt.read_mesh(Path(DATA) / f"{name}.off")


def same_cycle(a, b):
    """a and b are the same cyclic sequence (same direction)."""
    a, b = list(a), list(b)
    if sorted(a) != sorted(b):
        return False
    k = b.index(a[0])
    return b[k:] + b[:k] == a


# --- good meshes -----------------------------------------------------------------


def test_edges_of_a_square():
    assert nt.edges(SQUARE_F).tolist() == [[0, 1], [0, 2], [0, 3], [1, 2], [2, 3]]
    assert nt.edges(SQUARE_F).dtype == np.int64


def test_boundary_loop_of_a_square_follows_the_faces():
    assert nt.boundary_loop(SQUARE_F).tolist() == [0, 1, 2, 3]
    assert nt.boundary_loop(SQUARE_F[:, ::-1]).tolist() == [0, 3, 2, 1]


def test_grid_is_a_disk():
    V, F = grid_disk(5)
    B = nt.boundary_loop(F)
    assert len(B) == 16 and nt.euler_characteristic(F) == 1


@needs_data
@pytest.mark.parametrize("name, p", [("nefertiti", 34), ("nefertiti-dense", 136), ("mannequin", 15)])
def test_reference_disks_match_libigl(name, p):
    V, F = load(name)
    B = nt.boundary_loop(F)
    assert len(B) == p
    assert same_cycle(B, igl.boundary_loop(F)) or same_cycle(B, igl.boundary_loop(F)[::-1])
    E = np.unique(np.sort(igl.edges(F), axis=1), axis=0)
    np.testing.assert_array_equal(nt.edges(F), E)
    # B[k] -> B[k+1] is a directed edge of a face
    H = {tuple(e) for e in np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]).tolist()}
    assert all((int(a), int(b)) in H for a, b in zip(B, np.roll(B, -1)))


@needs_data
def test_closed_mesh_mushroom():
    V, F = load("mushroom")
    assert nt.boundary_loops(F) == []
    assert nt.euler_characteristic(F) == 2
    with pytest.raises(ValueError, match="not a disk: it has 0 boundary loops"):
        nt.boundary_loop(F)


@needs_data
def test_several_loops_pig():
    V, F = load("pig")
    loops = nt.boundary_loops(F)
    assert len(loops) == 7
    assert nt.euler_characteristic(F) == -5
    assert [L[0] for L in loops] == sorted(L[0] for L in loops)
    assert all(L[0] == L.min() for L in loops)
    assert sum(len(L) for L in loops) == len(np.unique(np.concatenate(loops)))
    with pytest.raises(ValueError, match="7 boundary loops and Euler characteristic -5"):
        nt.boundary_loop(F)


def test_annulus_has_two_loops():
    V, F = grid_disk(4)
    F = np.delete(F, [4, 13], axis=0)  # the two triangles of the middle cell
    loops = nt.boundary_loops(F)
    assert len(loops) == 2 and nt.euler_characteristic(F) == 0
    with pytest.raises(ValueError, match="2 boundary loops and Euler characteristic 0"):
        nt.boundary_loop(F)


def test_unreferenced_vertices_do_not_change_the_topology():
    F = SQUARE_F + 2  # vertices 0 and 1 unused
    assert nt.boundary_loop(F).tolist() == [2, 3, 4, 5]
    assert nt.euler_characteristic(F) == 1


def test_several_components():
    F = np.array([[0, 1, 2], [3, 4, 5]])
    assert [L.tolist() for L in nt.boundary_loops(F)] == [[0, 1, 2], [3, 4, 5]]
    with pytest.raises(ValueError, match="2 boundary loops and Euler characteristic 2"):
        nt.boundary_loop(F)


def test_disk_plus_closed_surface():
    F = np.concatenate([SQUARE_F, tetrahedron(4)])
    assert len(nt.boundary_loops(F)) == 1
    with pytest.raises(ValueError, match="1 boundary loop and Euler characteristic 3"):
        nt.boundary_loop(F)


def test_opposite_pair_is_a_closed_surface():
    # the same triangle both ways round: a valid (if degenerate) sphere
    F = np.array([[0, 1, 2], [0, 2, 1]])
    assert nt.boundary_loops(F) == []
    assert nt.euler_characteristic(F) == 2


# --- bad meshes ------------------------------------------------------------------


def test_non_manifold_edge():
    F = np.array([[0, 1, 2], [1, 0, 3], [0, 1, 4]])  # edge (0, 1) in three faces
    with pytest.raises(ValueError, match="non-manifold edge \\(0, 1\\) shared by 3 faces"):
        nt.boundary_loops(F)


def test_four_faces_on_one_edge():
    F = np.array([[0, 1, 2], [1, 0, 3], [0, 1, 4], [1, 0, 5]])
    with pytest.raises(ValueError, match="non-manifold edge \\(0, 1\\) shared by 4 faces"):
        nt.boundary_loop(F)


def test_bowtie_on_the_boundary():
    F = np.array([[0, 1, 2], [0, 3, 4]])  # two triangles sharing only vertex 0
    with pytest.raises(ValueError, match="non-manifold vertex 0: 2 fans"):
        nt.boundary_loops(F)


def test_bowtie_inside_a_disk():
    # vertex 0 is inside the hexagon fan and the tip of one more triangle:
    # only one boundary edge leaves it, so counting boundary edges misses it
    F = np.concatenate([fan(6), [[0, 7, 8]]])
    with pytest.raises(ValueError, match="non-manifold vertex 0: 2 fans"):
        nt.boundary_loops(F)


def test_two_closed_surfaces_touching_at_a_vertex():
    F = np.concatenate([tetrahedron(0), tetrahedron(3)])  # share vertex 3
    with pytest.raises(ValueError, match="non-manifold vertex 3"):
        nt.boundary_loops(F)


def test_three_fans_at_a_vertex():
    F = np.array([[0, 1, 2], [0, 3, 4], [0, 5, 6]])
    with pytest.raises(ValueError, match="non-manifold vertex 0: 3 fans"):
        nt.boundary_loop(F)


def test_inconsistent_orientation():
    F = np.array([[0, 1, 2], [0, 3, 2]])  # the second face is flipped
    with pytest.raises(ValueError, match=r"not consistently oriented: edge \((0, 2|2, 0)\)"):
        nt.boundary_loops(F)


def test_inconsistent_orientation_in_a_grid():
    V, F = grid_disk(4)
    F = F.copy()
    F[4] = F[4, ::-1]
    with pytest.raises(ValueError, match="not consistently oriented"):
        nt.boundary_loop(F)


@pytest.mark.parametrize("F2", [[[0, 1, 2]], [[1, 2, 0]]], ids=["same", "rotated"])
def test_duplicate_faces(F2):
    F = np.concatenate([SQUARE_F, F2])
    with pytest.raises(ValueError, match="1 duplicate face: faces 0 and 2"):
        nt.boundary_loops(F)


@pytest.mark.parametrize("face", [[0, 0, 1], [2, 3, 3], [1, 1, 1]])
def test_face_repeating_a_vertex(face):
    F = np.concatenate([SQUARE_F, [face]])
    with pytest.raises(ValueError, match="1 degenerate face .*" + re.escape(f"face 2 = {face}")):
        nt.boundary_loops(F)


# --- arrays passed directly -------------------------------------------------------


@pytest.mark.parametrize("fn", [nt.edges, nt.boundary_loops, nt.boundary_loop, nt.euler_characteristic])
@pytest.mark.parametrize(
    "F, error, message",
    [
        (np.zeros((3, 562), dtype=np.int64), ValueError, "F with shape .* — transpose it"),
        (np.zeros((5, 4), dtype=np.int64), ValueError, "got \\(5, 4\\) \\(quads\\? split each"),
        (np.zeros(3, dtype=np.int64), ValueError, "pass F with shape \\(m, 3\\); got \\(3,\\)"),
        (np.zeros((0, 3), dtype=np.int64), ValueError, "at least one face"),
        (SQUARE_F * 1.0, TypeError, "integer vertex indices; got dtype float64"),
        (SQUARE_F + 0.5, TypeError, "non-integer values"),
        (SQUARE_F - 1, ValueError, "negative vertex index -1"),
        (SQUARE_F.astype(bool), TypeError, "got dtype bool"),
        ([[0, 1, 2], [0, 2]], TypeError, "F must be an array of shape \\(m, 3\\)"),
        ("faces", TypeError, "integer vertex indices"),
    ],
)
def test_bad_face_arrays(fn, F, error, message):
    with pytest.raises(error, match=message):
        fn(F)


def test_faces_as_lists_and_other_int_types_are_accepted():
    assert nt.boundary_loop([[0, 1, 2], [0, 2, 3]]).tolist() == [0, 1, 2, 3]
    assert nt.boundary_loop(SQUARE_F.astype(np.uint16)).tolist() == [0, 1, 2, 3]


# --- the one-sort fast path against a plain Python reference ----------------


def _reference(F):
    """boundary_loops and euler_characteristic in plain Python: sets of
    directed edges, the faces around each vertex joined across their edges
    through it (the fans), and a walk along the boundary edges."""
    directed = [(int(f[k]), int(f[(k + 1) % 3])) for f in F for k in range(3)]
    if len(set(directed)) < len(directed):  # a duplicate face, or too many faces on an edge
        raise ValueError("an edge traversed twice the same way")
    at = {}  # vertex -> the faces around it
    for i, f in enumerate(F.tolist()):
        for v in f:
            at.setdefault(v, []).append(i)
    for v, faces in at.items():
        fan, todo = set(), [faces[0]]
        while todo:  # the faces reached from the first across edges through v
            i = todo.pop()
            if i not in fan:
                fan.add(i)
                todo += [j for j in faces if len(set(F[i]) & set(F[j])) >= 2]
        if len(fan) < len(faces):
            raise ValueError("non-manifold vertex")
    edges = set(directed)
    nxt = {a: b for a, b in directed if (b, a) not in edges}
    loops = []
    for start in sorted(nxt):
        if any(start in L for L in loops):
            continue
        loop = [start]
        while nxt[loop[-1]] != start:
            loop.append(nxt[loop[-1]])
        loops.append(np.array(loop))
    n_edges = len({tuple(sorted(e)) for e in directed})
    return loops, len(at) - n_edges + len(F)


@pytest.mark.parametrize("seed", range(40))
def test_fast_path_agrees_with_a_plain_python_reference(seed):
    from nt_toolbox import topology as T

    rng = np.random.default_rng(seed)
    _, F = grid_disk(6)
    F = F.copy()
    kind = seed % 4
    if kind == 1:  # drop faces: holes, bowties, several components
        F = F[rng.random(len(F)) > 0.3]
    elif kind == 2:  # relabel vertices so that some faces meet only at a vertex
        F = np.concatenate([F, F[rng.integers(len(F), size=3)] + F.max() + 1])
        F[F == F.max()] = rng.integers(F.max())
    elif kind == 3:  # flip or glue faces
        F[rng.integers(len(F))] = F[rng.integers(len(F)), ::-1]
    F = F[(F[:, 0] != F[:, 1]) & (F[:, 1] != F[:, 2]) & (F[:, 2] != F[:, 0])]
    try:
        expected = _reference(F)
    except ValueError:
        with pytest.raises(ValueError):
            nt.boundary_loops(F)
        return
    loops, chi = T._loops_and_euler(F)
    assert chi == expected[1]
    assert len(loops) == len(expected[0])
    # the pieces from the twins, as from the vertex graph (no bowtie is left)
    again, chi_again, pieces = T._loops_and_euler(F, pieces=True)
    assert chi_again == chi and len(again) == len(loops)
    assert pieces == T._pieces(F)
    # unchained (trace=False): the boundary half-edges, one leaving each
    # vertex of the loops, each a half-edge k -> k+1 of a face
    half, chi_half, pieces_half = T._loops_and_euler(F, pieces=True, trace=False)
    assert chi_half == chi and pieces_half == pieces
    want = np.sort(np.concatenate(loops)) if loops else np.zeros(0, dtype=np.int64)
    np.testing.assert_array_equal(np.sort(F.reshape(-1)[half]), want)
    for got, want in zip(loops, expected[0]):
        np.testing.assert_array_equal(got, want)


def test_edge_groups_without_packing():
    # n * n * 3m >= 2**64: the argsort path, same groups as the packed sort
    from nt_toolbox import topology as T

    _, F = grid_disk(4)
    a, b = F.ravel(), F[:, [1, 2, 0]].ravel()
    key = np.minimum(a, b) * (int(F.max()) + 1) + np.maximum(a, b)
    for n in (int(F.max()) + 1, 2**31, 2**33):  # 2**33: n * n overflows int64, a lexsort
        h, first = T._edge_groups(F, n)
        np.testing.assert_array_equal(np.sort(h), np.arange(len(a)))
        assert first[0] and first[-1] and len(first) == len(a) + 1
        k = key[h]
        assert np.all(np.diff(k) >= 0)  # sorted by edge ...
        np.testing.assert_array_equal(first[1:-1], k[1:] != k[:-1])  # ... and split by edge


def test_edges_of_vertex_indices_past_3e9():
    """min * n + max overflowed int64: negative indices, silently."""
    F = np.array([[3_000_000_000, 3_000_000_001, 4_000_000_000]])
    E = nt.edges(F)
    assert E.tolist() == [[3_000_000_000, 3_000_000_001], [3_000_000_000, 4_000_000_000],
                          [3_000_000_001, 4_000_000_000]]


def test_euler_characteristic_of_vertex_indices_past_3e9():
    """It counted used vertices with a bincount of F.max() + 1 entries (24 GB here)."""
    assert nt.euler_characteristic(np.array([[3_000_000_000, 3_000_000_001, 4_000_000_000]])) == 1


def test_edges_skip_the_self_loop_of_a_repeated_vertex():
    """E[:, 0] < E[:, 1] as documented: a face [0, 1, 1] has the one edge (0, 1)."""
    F = np.array([[0, 1, 2], [1, 3, 3]])
    assert nt.edges(F).tolist() == [[0, 1], [0, 2], [1, 2], [1, 3]]
    assert nt.euler_characteristic(np.array([[0, 1, 1]])) == 2 - 1 + 1


@pytest.mark.parametrize("other, message", [
    ([[3, 4, 5], [4, 5, 6]], r"oriented: edge \(4, 5\)"),
    ([[3, 4, 5], [4, 3, 6], [3, 4, 7]], "non-manifold edge \\(3, 4\\) shared by 3 faces"),
])
def test_a_reversed_pair_is_not_blamed_for_a_problem_elsewhere(other, message):
    """A face and its reverse are valid (a closed surface of two faces); the
    error named them as duplicates whatever the real problem was."""
    F = np.vstack([[[0, 1, 2], [0, 2, 1]], other])
    with pytest.raises(ValueError, match=message):
        nt.boundary_loops(F)


def test_boundary_loop_does_not_check_connectivity_as_documented():
    """A disk plus a torus has one loop and characteristic 1: the disk's
    loop comes back (connectivity would cost half the rest); check_mesh
    and parameterize say it is not a disk."""
    V, F = grid_mesh(4)
    from _meshes import punctured_torus

    T, G = punctured_torus(6, 6)
    G = np.vstack([G, [[0, 6, 7]]])  # the removed face back: a closed torus
    V2, F2 = np.vstack([V, T + 20]), np.vstack([F, G + len(V)])
    np.testing.assert_array_equal(nt.boundary_loop(F2), nt.boundary_loop(F))
    assert nt.check_mesh(V2, F2)["several_components"].count == 2
    with pytest.raises(ValueError, match="got 2 connected pieces"):
        nt.parameterize(V2, F2)


# -- the vectorised loop against the dictionary walk -----------------------------

def _disks():
    from _meshes import fan

    meshes = {"grid": grid_disk(6), "fan": (None, fan(7)), "open fan": (None, fan(7, closed=False))}
    if DATA:
        for name in ("nefertiti", "mannequin", "nefertiti-dense"):
            meshes[name] = load(name)
    return meshes


@pytest.mark.parametrize("name", list(_disks()))
def test_boundary_loop_equals_the_dictionary_walk(name):
    from nt_toolbox.topology import _boundary_loop_reference

    F = _disks()[name][1]
    np.testing.assert_array_equal(nt.boundary_loop(F), _boundary_loop_reference(F))


@pytest.mark.parametrize("name", ["grid", "fan"])
def test_half_edge_table_pairs_each_half_edge_with_its_reverse(name):
    from nt_toolbox.topology import _half_edge_table

    F = _disks()[name][1]
    twin, boundary, n_edges, tail = _half_edge_table(F)
    h = np.arange(3 * len(F))
    head = tail[h - h % 3 + (h % 3 + 1) % 3]
    inner = twin >= 0
    np.testing.assert_array_equal(tail[twin[inner]], head[inner])
    np.testing.assert_array_equal(head[twin[inner]], tail[inner])
    np.testing.assert_array_equal(twin[twin[inner]], h[inner])
    assert set(boundary.tolist()) == set(h[~inner].tolist())
    assert n_edges == len(nt.edges(F))


# -- documented promises found by a mutation audit (were test_promises_topology.py) --

@pytest.mark.parametrize("offset", [0, 2_000_000])  # 2M: _duplicate_faces' lexsort branch
def test_duplicate_face_is_named_past_two_million_vertices(offset):
    # guards against a change the suite missed: the branch for n >= 2,000,000 is never run; with a
    # sort on two columns the duplicate went unseen and the error blamed a
    # non-manifold edge
    F = np.array([[0, 1, 2], [1, 0, 3], [2, 0, 1]]) + offset
    with pytest.raises(ValueError, match="1 duplicate face: faces 0 and 2"):
        nt.boundary_loops(F)


def test_face_pieces_counts_pieces_joined_by_edges():
    from nt_toolbox import topology as T

    _, F = grid_disk(3)
    two = np.concatenate([F, F + F.max() + 1])
    three = np.concatenate([two, tetrahedron(offset=int(two.max()) + 1)])
    for faces, want in ((F, 1), (two, 2), (three, 3)):
        assert T._face_pieces(T._half_edge_table(faces)[0]) == want
        assert T._loops_and_euler(faces, pieces=True)[2] == want == T._pieces(faces)
