"""Documented promises that no test checked (found by a mutation audit)."""
import numpy as np
import pytest

import nt_toolbox as nt


def test_image_similitude_modes_sample_outside_as_documented():
    # guards against a change the suite missed: no test passes mode='reflect' or 'edge'
    image = np.tile(np.arange(5.0) + 1, (5, 1))  # value = column + 1 (no 0 at the edge)
    src = [[0, 0], [0, 1], [1, 0]]
    dst = [[0, 2], [0, 3], [1, 2]]  # what was at column c appears at c + 2
    out = {m: nt.image_similitude(image, src, dst, mode=m, order=1)[0] for m in ("edge", "constant", "reflect")}
    np.testing.assert_allclose(out["edge"], [1, 1, 1, 2, 3], atol=1e-12)  # the nearest edge pixel
    np.testing.assert_allclose(out["constant"], [0, 0, 1, 2, 3], atol=1e-12)  # 0 outside
    np.testing.assert_allclose(out["reflect"], [3, 2, 1, 2, 3], atol=1e-12)  # a mirror image


def test_write_textured_obj_uses_the_material_name(tmp_path):
    # guards against a change the suite missed: only the default name is ever written
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])
    F = np.array([[0, 1, 2]])
    paths = nt.write_textured_obj(tmp_path / "m.obj", V, F, V[:, :2], np.zeros((2, 2)), material="skin_1")
    assert "usemtl skin_1\n" in paths["obj"].read_text()
    assert "newmtl skin_1\n" in paths["mtl"].read_text()
    assert "material0" not in paths["obj"].read_text() + paths["mtl"].read_text()


def test_read_mesh_path_of_wrong_type_names_path():
    # tests/test_mesh_io.py::test_path_of_wrong_type has no match=
    with pytest.raises(TypeError, match=r"path must be a str or os.PathLike; got int"):
        nt.read_mesh(42)


def test_image_similitude_refuses_collinear_dst():
    # the error "the fitted map is singular" has no test
    # (det compared with 0: rounding leaves det ~1e-17 for collinear dst)
    src = [[0.0, 0.0], [0.0, 1.0], [1.0, 0.0]]
    # three points of one line, not exactly representable: det(A) = 5.5e-17
    dst = np.array([0.3, 0.7]) + np.array([0.1, 0.45, 0.8])[:, None] * np.array([1 / 3, 2**0.5])
    with pytest.raises(ValueError, match=r"the fitted map is singular \(dst points collinear\)"):
        nt.image_similitude(np.zeros((5, 5)), src, dst)


def test_similarity_needs_two_distinct_src_points():
    # the two error paths of fit_affine(kind='similarity') have no test
    with pytest.raises(ValueError, match="a similarity needs at least 2 point pairs; got 1"):
        nt.fit_affine([[1.0, 2.0]], [[0.0, 0.0]], kind="similarity")
    with pytest.raises(ValueError, match="src points coincide: the similarity is not determined"):
        nt.fit_affine([[1.0, 2.0], [1.0, 2.0]], [[0.0, 0.0], [1.0, 1.0]], kind="similarity")


def test_image_similitude_of_a_boolean_mask():
    # image_similitude accepts bool images (texture.py:143) as 0 and 1; no
    # test passes one (bool then refused as "must hold numbers")
    mask = np.zeros((6, 6), dtype=bool)
    mask[2:4, 1:3] = True
    P = [[0.0, 0.0], [0.0, 5.0], [5.0, 0.0]]
    out = nt.image_similitude(mask, P, P, order=0)
    assert out.dtype == np.float64
    np.testing.assert_array_equal(out, mask.astype(float))
