"""Tests of the command line (nt_toolbox.cli) on one mesh: every option
in-process through main(argv), and one run as a subprocess. Files are written
only under tmp_path. Many meshes (folders, --jobs, --scheduler, resuming) are
tested in test_batch.py."""

import csv
import io
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from _meshes import grid_disk

import nt_toolbox as nt
from nt_toolbox import cli
from nt_toolbox.cli import main


@pytest.fixture(scope="module")
def small_mesh(tmp_path_factory):
    """A small disk (a bumpy 6 x 6 grid) written as OFF: fast to parameterize."""
    V, F = grid_disk(6, z=lambda x, y: 0.2 * np.sin(3 * x) * np.cos(2 * y))
    path = tmp_path_factory.mktemp("mesh") / "bump.off"
    nt.write_mesh(path, V, F)
    return path


def outputs(outdir):
    """{relative path: bytes} of every file under outdir but summary.csv (the
    table of the last run, rewritten by each run)."""
    outdir = Path(outdir)
    return {str(q.relative_to(outdir)): q.read_bytes() for q in sorted(outdir.rglob("*"))
            if q.is_file() and q.name != "summary.csv"}


def run(argv):
    """main(argv) with its stderr captured: (exit status, stderr text)."""
    err = io.StringIO()
    code = main([str(a) for a in argv], stderr=err)
    return code, err.getvalue()


def png(path):
    """The pixels of a PNG file, (h, w[, c]) uint8."""
    from PIL import Image

    with Image.open(path) as im:
        return np.asarray(im)


def report(outdir, name):
    return json.loads((Path(outdir) / f"{name}_distortion.json").read_text())


def test_default_run_on_nefertiti(tmp_path):
    """No MESH: the tour's Nefertiti, square boundary, harmonic cotan map, astronaut."""
    code, err = run(["-o", tmp_path])
    assert code == 0, err
    names = sorted(p.name for p in tmp_path.iterdir())
    assert names == [".nt-param", "nefertiti.mtl", "nefertiti.obj", "nefertiti.png",
                     "nefertiti_distortion.json", "nefertiti_uv.png", "summary.csv"]
    assert [p.name for p in (tmp_path / ".nt-param").iterdir()] == ["nefertiti.json"]
    V, F, UV = nt.read_mesh(tmp_path / "nefertiti.obj", return_uv=True)
    V0, F0 = nt.load_mesh("nefertiti")
    np.testing.assert_array_equal(V, V0)
    np.testing.assert_array_equal(F, F0)
    assert UV.min() >= -1e-12 and UV.max() <= 1 + 1e-12
    rep = report(tmp_path, "nefertiti")
    assert rep["vertices"] == 299 and rep["faces"] == 562 and rep["boundary_vertices"] == 34
    assert rep["options"] == {"method": "harmonic", "weights": "cotan", "clamp": None,
                              "boundary": "square", "spacing": "uniform", "shift": 0,
                              "on_flip": "raise", "texture": "astronaut", "align": True,
                              "landmarks": None}
    assert rep["distortion"]["faces"] == 562 and rep["distortion"]["flipped"] == 0
    assert set(rep["seconds"]) >= {"read", "parameterize", "distortion", "write", "plot"}
    # progress: one line per step, with timings
    assert "nt-param: reading nefertiti ..." in err and " s\n" in err
    assert png(tmp_path / "nefertiti_uv.png").shape[:2] == (600, 600)
    assert png(tmp_path / "nefertiti.png").shape == (200, 200, 3)


def test_mesh_path_name_and_quiet(tmp_path, small_mesh):
    code, err = run([small_mesh, "-o", tmp_path / "new" / "dir", "--name", "bumpy", "-q"])
    assert code == 0 and err == ""
    out = tmp_path / "new" / "dir"
    assert (out / "bumpy.obj").is_file() and (out / "bumpy_uv.png").is_file()
    assert report(out, "bumpy")["mesh"] == str(small_mesh)


def test_default_name_is_the_file_stem(tmp_path, small_mesh):
    assert run([small_mesh, "-o", tmp_path, "-q"])[0] == 0
    assert (tmp_path / "bump.obj").is_file()


def test_boundary_circle(tmp_path, small_mesh):
    code, _ = run([small_mesh, "-o", tmp_path, "--boundary", "circle", "-q"])
    assert code == 0
    V, F, UV = nt.read_mesh(tmp_path / "bump.obj", return_uv=True)
    B = nt.boundary_loop(F)
    # the unit circle, rescaled into the texture square: centre (1/2, 1/2), radius 1/2
    np.testing.assert_allclose(np.linalg.norm(UV[B] - 0.5, axis=1), 0.5, atol=1e-12)
    assert report(tmp_path, "bump")["options"]["boundary"] == "circle"


@pytest.mark.parametrize("spacing", ["uniform", "arclength"])
@pytest.mark.parametrize("shift", [0, 3, -2])
def test_spacing_and_shift(tmp_path, small_mesh, spacing, shift):
    # (a shifted corner leaves a grid corner on a side: its triangle collapses)
    code, err = run([small_mesh, "-o", tmp_path, "--spacing", spacing, "--shift", shift, "-q",
                     "--on-flip", "ignore"])
    assert code == 0, err
    V, F, UV = nt.read_mesh(tmp_path / "bump.obj", return_uv=True)
    B = nt.boundary_loop(F)
    np.testing.assert_allclose(UV[B], nt.map_to_square(V, B, spacing=spacing, shift=shift), atol=1e-12)
    opts = report(tmp_path, "bump")["options"]
    assert opts["spacing"] == spacing and opts["shift"] == shift


@pytest.mark.parametrize("weights, clamp", [("cotan", None), ("cotan-clamped", None), ("cotan-clamped", 0.5)])
def test_weights(tmp_path, small_mesh, weights, clamp):
    argv = [small_mesh, "-o", tmp_path, "--weights", weights, "-q"]
    if clamp is not None:
        argv += ["--clamp", clamp]
    assert run(argv)[0] == 0
    V, F, UV = nt.read_mesh(tmp_path / "bump.obj", return_uv=True)
    B = nt.boundary_loop(F)
    W = nt.cotangent_weights(V, F, clamp=None if weights == "cotan" else (clamp or 1e-2))
    expected = nt.harmonic_map(nt.laplacian(W), B, nt.map_to_square(V, B))
    np.testing.assert_allclose(UV, expected, atol=1e-12)
    opts = report(tmp_path, "bump")["options"]
    assert opts["weights"] == weights
    assert opts["clamp"] == (None if weights == "cotan" else (clamp or 1e-2))


@pytest.mark.parametrize("method", list(cli.METHODS))
def test_every_method(tmp_path, small_mesh, method):
    """Every method offered runs, and lands in the texture's square."""
    assert "harmonic" in cli.METHODS
    code, err = run([small_mesh, "-o", tmp_path, "--method", method, "-q"])
    assert code == 0, err
    V, F, UV = nt.read_mesh(tmp_path / "bump.obj", return_uv=True)
    assert UV.min() >= -1e-9 and UV.max() <= 1 + 1e-9  # in the texture's square
    opts = report(tmp_path, "bump")["options"]
    assert opts["method"] == method
    fixed = cli.METHODS[method][2]
    assert (opts["boundary"] == "square") == fixed and (opts["weights"] == "cotan") == (method == "harmonic")


@pytest.mark.parametrize("weights", list(cli.WEIGHTS))
def test_every_weight(tmp_path, small_mesh, weights):
    code, err = run([small_mesh, "-o", tmp_path, "--weights", weights, "-q"])
    assert code == 0, err
    assert report(tmp_path, "bump")["options"]["weights"] == weights


@pytest.mark.parametrize("option", [["--boundary", "circle"], ["--shift", "2"], ["--spacing", "uniform"],
                                    ["--weights", "cotan"], ["--clamp", "0.1"], ["--geometry-image", "8"],
                                    ["--on-flip", "fallback"]])
def test_free_boundary_methods_reject_boundary_options(tmp_path, small_mesh, option):
    code, err = run([small_mesh, "-o", tmp_path / "out", "--method", "lscm", *option])
    assert code == 2 and err.count("\n") == 1 and err.startswith("nt-param: error: --")
    assert not (tmp_path / "out").exists()


def test_fixed_weights_methods_reject_weights(tmp_path, small_mesh):
    code, err = run([small_mesh, "-o", tmp_path / "out", "--method", "tutte", "--weights", "uniform"])
    assert code == 2 and "--weights applies to --method harmonic only" in err


def test_on_flip(tmp_path):
    """The mannequin's cotangent map flips 4 triangles: ignore keeps it and warns,
    fallback fixes, raise (the default, as in nt.parameterize) fails."""
    code, err = run(["mannequin", "-o", tmp_path / "ignore", "-q", "--on-flip", "ignore"])
    assert code == 0
    assert err == ("nt-param: warning: 4 of 839 triangles are flipped by method='harmonic' with "
                   "weights='cotangent'\n")
    rep = report(tmp_path / "ignore", "mannequin")
    assert rep["distortion"]["flipped"] == 4 and rep["parameterize"]["flips"] == 4
    assert rep["options"]["on_flip"] == "ignore" and not rep["parameterize"]["fallback"]

    code, err = run(["mannequin", "-o", tmp_path / "fallback", "--on-flip", "fallback"])
    assert code == 0
    assert "4 flipped triangles: fell back to mean-value weights" in err
    rep = report(tmp_path / "fallback", "mannequin")
    assert rep["distortion"]["flipped"] == 0 and rep["parameterize"]["fallback"]
    assert rep["parameterize"]["weights"] == "mean_value"

    for flag in ([], ["--on-flip", "raise"]):
        code, err = run(["mannequin", "-o", tmp_path / "raise", *flag, "-q"])
        assert code == 1 and not (tmp_path / "raise" / "mannequin.obj").exists()  # only summary.csv
        assert err == ("nt-param: error: 4 of 839 triangles are flipped (--on-flip raise); use "
                       "--on-flip fallback or --weights cotan-clamped for a bijective map\n")


@pytest.mark.parametrize("texture", ["astronaut", "checkerboard", "file"])
def test_texture(tmp_path, small_mesh, texture):
    from PIL import Image

    if texture == "file":
        img = np.zeros((10, 14, 3), np.uint8)
        img[:5] = 255
        path = tmp_path / "stripes.png"
        Image.fromarray(img).save(path)
        texture = str(path)
    out = tmp_path / "out"
    assert run([small_mesh, "-o", out, "--texture", texture, "-q"])[0] == 0
    written = png(out / "bump.png")
    expected = {"astronaut": (200, 200, 3), "checkerboard": (512, 512, 3)}.get(texture, (10, 14, 3))
    assert written.shape == expected
    if texture.endswith(".png"):
        np.testing.assert_array_equal(written, img)


def test_geometry_image(tmp_path, small_mesh):
    code, err = run([small_mesh, "-o", tmp_path, "--geometry-image", 9])
    assert code == 0, err
    G = np.load(tmp_path / "bump_geometry_image.npy")
    assert G.shape == (9, 9, 3) and np.isfinite(G).all()
    assert png(tmp_path / "bump_geometry_image.png").shape == (9, 9, 3)
    gi = report(tmp_path, "bump")["geometry_image"]
    assert gi["size"] == 9 and 0 <= gi["rms"] <= gi["hausdorff"] < 0.1 * gi["bounding_box_diagonal"]
    assert "geometry image 9 x 9 ..." in err


def test_render(tmp_path, small_mesh):
    assert run([small_mesh, "-o", tmp_path, "--render", "-q"])[0] == 0
    im = png(tmp_path / "bump_render.png")
    assert im.shape == (600, 600, 4) and im[..., 3].max() == 255


def test_help_and_version(capsys):
    assert main(["--help"]) == 0
    text = capsys.readouterr().out
    for option in ["MESH", "--output", "--name", "--method", "--weights", "--clamp", "--boundary",
                   "--spacing", "--shift", "--on-flip", "--texture", "--geometry-image", "--render",
                   "--quiet", "--version", "nefertiti", "cotan-clamped", "checkerboard",
                   "--jobs", "--scheduler", "--force", "summary.csv"]:
        assert option in text
    assert main(["--version"]) == 0
    assert capsys.readouterr().out.strip() == f"nt-param {nt.__version__}"


@pytest.mark.parametrize(
    "argv, match",
    [
        (["-o", "{tmp}", "--method", "nope"], "argument --method: invalid choice: 'nope'"),
        (["-o", "{tmp}", "--weights", "nope"], "argument --weights: invalid choice"),
        (["-o", "{tmp}", "--boundary", "triangle"], "argument --boundary: invalid choice"),
        (["-o", "{tmp}", "--spacing", "random"], "argument --spacing: invalid choice"),
        (["-o", "{tmp}", "--on-flip", "warn"], "argument --on-flip: invalid choice"),
        (["-o", "{tmp}", "--shift", "1.5"], "argument --shift: invalid int value"),
        (["-o", "{tmp}", "--clamp", "nan"], "argument --clamp: expected a finite number"),
        (["-o", "{tmp}", "--clamp", "0"], "argument --clamp: expected a number > 0; got '0'"),
        (["nefertiti", "-o", "{tmp}", "--boundary", "circle", "--geometry-image", "8"],
         "--geometry-image needs a fixed-boundary --method with --boundary square"),
        (["nefertiti", "-o", "{tmp}", "--method", "lscm", "--clamp", "1"],
         "--clamp does not apply to --method lscm (a free-boundary method); it applies to "
         "--method harmonic --weights cotan-clamped"),
        (["nefertiti", "-o", "{tmp}", "--method", "arap", "--weights", "uniform"],
         "--weights does not apply to --method arap (a free-boundary method); it applies to "
         "--method harmonic"),
        (["nefertiti", "-o", "{tmp}", "--clamp", "0.1"], "--clamp applies to --weights cotan-clamped only"),
        (["nefertiti", "-o", "{tmp}", "--method", "lscm", "--shift", "3"],
         "--shift does not apply to --method lscm"),
        (["-o", "{tmp}", "--clamp", "-5"], "argument --clamp: expected a number > 0; got '-5'"),
        (["-o", "{tmp}", "--geometry-image", "1"], "argument --geometry-image: expected an integer >= 2"),
        (["-o", "{tmp}", "--geometry-image", "big"], "argument --geometry-image: expected a positive integer"),
        ([], "the following arguments are required: -o/--output"),
    ],
)
def test_bad_options_exit_2(tmp_path, capsys, argv, match):
    argv = [a.format(tmp=tmp_path) for a in argv]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("nt-param: error: ") and match in err
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize(
    "argv, match, started",
    [
        # (a mesh that is not a disk gets an atlas: tests/test_atlas.py)
        (["nosuchmesh", "-o", "{tmp}"], "MESH 'nosuchmesh' is neither a file", False),
        (["missing.off", "-o", "{tmp}"], "no mesh file at missing.off", False),
        (["{mesh}", "-o", "{tmp}", "--texture", "nosuch"], "--texture 'nosuch' is neither an image file",
         False),
        (["{mesh}", "-o", "{tmp}", "--texture", "{bad_image}"], "cannot read the texture image", False),
        (["{bad_mesh}", "-o", "{tmp}"], "line 2", True),
    ],
)
def test_errors_exit_1_with_one_line(tmp_path, small_mesh, argv, match, started):
    """A missing input or an unreadable texture stops the command before it
    starts; a mesh that fails leaves only its error row in summary.csv."""
    (tmp_path / "afile").write_text("x")
    (tmp_path / "bad.png").write_text("not a png")
    (tmp_path / "bad.off").write_text("OFF\n3 1\n0 0 0\n")
    subs = {"tmp": tmp_path / "out", "mesh": small_mesh, "file": tmp_path / "afile",
            "bad_image": tmp_path / "bad.png", "bad_mesh": tmp_path / "bad.off"}
    code, err = run([a.format(**subs) for a in argv])
    assert code == 1
    lines = err.splitlines()
    assert lines[-1].startswith("nt-param: error: ") and match in lines[-1]
    if not started:
        assert not (tmp_path / "out").exists()
        return
    assert outputs(tmp_path / "out") == {}  # no mesh file, no manifest
    with open(tmp_path / "out" / "summary.csv", newline="") as fh:
        (row,) = csv.DictReader(fh)
    assert row["status"] == "error" and lines[-1] == f"nt-param: error: {row['message']}"


@pytest.mark.parametrize(
    "argv, match",
    [
        (["{mesh}", "-o", "{file}"], "exists and is not a folder"),
        (["{mesh}", "-o", "{out}", "--name", "a/b"], "--name must be a file stem"),
        (["{mesh}", "-o", "{out}", "--name", ""], "--name must be a file stem"),
        (["{mesh}", "-o", "{out}", "--name", ".."], "--name must be a file stem"),
        # -o the mesh's own folder: NAME.obj would be the mesh itself
        (["{obj}", "-o", "{tmp}"], "would replace the input"),
        (["{mesh}", "-o", "{tmp}", "--name", "tex", "--texture", "{png}"], "would replace the input"),
    ],
)
def test_bad_paths_exit_2_before_anything_is_read(tmp_path, small_mesh, argv, match):
    """Output names and folders are options: checked before the run, and an
    input is never overwritten (it was, silently, with -o its own folder)."""
    V, F = nt.read_mesh(small_mesh)
    nt.write_mesh(tmp_path / "scan.obj", V, F)
    (tmp_path / "afile").write_text("x")
    nt.write_textured_obj(tmp_path / "tex.obj", V, F, V[:, :2], np.zeros((4, 4)))
    before = {q.name: q.read_bytes() for q in tmp_path.iterdir()}
    subs = {"tmp": tmp_path, "out": tmp_path / "out", "mesh": small_mesh, "file": tmp_path / "afile",
            "obj": tmp_path / "scan.obj", "png": tmp_path / "tex.png"}
    code, err = run([a.format(**subs) for a in argv])
    assert code == 2
    assert err.count("\n") == 1 and err.startswith("nt-param: error: ") and match in err
    assert {q.name: q.read_bytes() for q in tmp_path.iterdir()} == before


def test_a_failed_run_leaves_the_previous_files(tmp_path, small_mesh, monkeypatch):
    """Every file is written at the end, together: a failure before or while
    writing leaves the previous run's files as they were (a failed run used
    to leave a new OBJ beside the old report)."""
    import nt_toolbox.mesh_io as mesh_io

    out = tmp_path / "out"
    assert run([small_mesh, "-o", out, "-q"])[0] == 0
    before = outputs(out)
    calls = []
    real = os.fsync

    def full_disk(fd):
        calls.append(fd)
        if len(calls) == 4:  # the fourth file: the OBJ, MTL and PNG are staged
            raise OSError(28, "No space left on device")
        return real(fd)

    monkeypatch.setattr(mesh_io.os, "fsync", full_disk)
    code, err = run([small_mesh, "-o", out, "-q", "--method", "tutte"])
    assert code == 1 and "No space left on device" in err
    assert outputs(out) == before  # no temporaries either, and the manifest still holds
    assert run([small_mesh, "-o", out])[1] == (
        f"nt-param: {small_mesh}: up to date (same input file and options); --force redoes it\n")


def test_any_failure_is_one_line(tmp_path, small_mesh, monkeypatch):
    """Errors outside the expected kinds (MemoryError, an image library's
    own) also print one line and exit 1, not a traceback."""
    import nt_toolbox.cli as cli

    def boom(*args, **kwargs):
        raise MemoryError("Unable to allocate 74.5 GiB")

    monkeypatch.setattr(cli, "_distortion_summary", boom)
    code, err = run([small_mesh, "-o", tmp_path / "out", "-q"])
    assert code == 1 and err == "nt-param: error: MemoryError: Unable to allocate 74.5 GiB\n"


@pytest.mark.parametrize("mode", ["I;16", "I", "F"])
def test_textures_of_16_bits_and_floats(tmp_path, small_mesh, mode):
    """A grey ramp of 16 bits or floats keeps its values (Pillow's RGB
    conversion clipped them to 0..255: white, or black)."""
    from PIL import Image

    ramp = np.linspace(0, 1, 64)[None, :].repeat(16, axis=0)
    if mode == "F":
        im = Image.fromarray(ramp.astype(np.float32), mode="F")
        path = tmp_path / "ramp.tiff"
    else:
        im = Image.fromarray((ramp * 65535).round().astype(np.uint16 if mode == "I;16" else np.int32))
        path = tmp_path / ("ramp.png" if mode == "I;16" else "ramp.tiff")
    im.save(path)
    out = tmp_path / "out"
    assert run([small_mesh, "-o", out, "-q", "--texture", path])[0] == 0
    written = np.asarray(Image.open(out / "bump.png").convert("L"), dtype=float) / 255
    np.testing.assert_allclose(written.mean(axis=0), ramp[0], atol=1 / 255)
    bad = tmp_path / "bad.tiff"
    Image.fromarray((ramp * 3).astype(np.float32), mode="F").save(bad)
    code, err = run([small_mesh, "-o", out, "-q", "--texture", bad])
    assert code == 1 and "expected values in [0, 1]" in err


def test_quiet_error_is_the_only_line(tmp_path):
    code, err = run([tmp_path / "missing.off", "-o", tmp_path / "out", "-q"])
    assert code == 1 and err.count("\n") == 1 and err.startswith("nt-param: error: no mesh file")


def test_subprocess_python_m(tmp_path, small_mesh):
    """``python -m nt_toolbox`` as a user runs it: exit status, files, stderr."""
    root = Path(nt.__file__).resolve().parent.parent
    paths = [str(root)] + ([os.environ["PYTHONPATH"]] if os.environ.get("PYTHONPATH") else [])
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(paths), MPLBACKEND="Agg")
    ok = subprocess.run([sys.executable, "-m", "nt_toolbox", str(small_mesh), "-o", "out"],
                        cwd=tmp_path, env=env, capture_output=True, text=True, timeout=120)
    assert ok.returncode == 0, ok.stderr
    assert ok.stdout == ""
    assert "nt-param: wrote 5 files to out" in ok.stderr
    assert (tmp_path / "out" / "bump.obj").is_file()
    bad = subprocess.run([sys.executable, "-m", "nt_toolbox", "nosuch.obj", "-o", "out2"],
                         cwd=tmp_path, env=env, capture_output=True, text=True, timeout=120)
    assert bad.returncode == 1
    assert bad.stderr.splitlines()[-1] == "nt-param: error: no mesh file at nosuch.obj"


def test_console_script_entry_point():
    """pyproject's [project.scripts] nt-param points at cli.main."""
    import importlib
    import tomllib

    # the checkout's pyproject, next to tests/ (the package may be installed elsewhere)
    root = Path(__file__).resolve().parents[1]
    scripts = tomllib.loads((root / "pyproject.toml").read_text())["project"]["scripts"]
    module, func = scripts["nt-param"].split(":")
    assert getattr(importlib.import_module(module), func) is main


def test_warnings_are_one_line_each(tmp_path, small_mesh):
    """A degenerate (zero-area) face warns once, on one line, and the run succeeds."""
    V, F = nt.read_mesh(small_mesh)
    B = nt.boundary_loop(F)
    a, b = B[0], B[1]  # a boundary edge, used as a -> b by a face
    V = np.vstack([V, (V[a] + V[b]) / 2])  # its midpoint: collinear with a and b
    F = np.vstack([F, [b, a, len(V) - 1]])
    path = tmp_path / "degenerate.off"
    nt.write_mesh(path, V, F)
    code, err = run([path, "-o", tmp_path / "out", "-q", "--on-flip", "ignore"])
    assert code == 0, err
    lines = err.splitlines()
    assert lines[0] == ("nt-param: warning: 1 of 51 faces have zero area; they contribute no cotangent "
                        "weight and are not checked for flips")
    assert all(line.startswith("nt-param: warning: ") for line in lines)  # distortion may warn too


def test_json_has_no_nan_or_infinity():
    assert cli._jsonable({"a": np.float64(np.inf), "b": [np.int64(2), np.nan], "c": np.bool_(True)}) == {
        "a": None, "b": [2, None], "c": True}



def test_collapsed_triangles_are_counted_and_explained(tmp_path):
    """The summary line counted flipped triangles only (0 where --on-flip raise
    failed on 1 collapsed); the failure suggested weights already in use."""
    V = np.array([[0.0, 0, 0], [1, 0, 0], [2, 0, 0], [2, 2, 0], [0, 2, 0], [-0.5, 1, 0],
                  [1, 1, 0]])
    F = np.array([[0, 1, 6], [1, 2, 6], [2, 3, 6], [3, 4, 6], [4, 0, 6], [4, 5, 0]])
    nt.write_mesh(tmp_path / "ear.off", V, F)
    code, err = run([tmp_path / "ear.off", "-o", tmp_path / "a", "--method", "mean-value",
                     "--on-flip", "ignore", "--texture", "checkerboard"])
    assert code == 0 and "(1 flipped or collapsed of 6 faces)" in err
    code, err = run([tmp_path / "ear.off", "-o", tmp_path / "b", "--method", "mean-value",
                     "--on-flip", "raise", "-q"])
    assert code == 1
    assert err == ("nt-param: error: 1 of 6 triangles are flipped (1 of them collapsed to zero "
                   "area) (--on-flip raise); the weights are positive, so an interior edge joins "
                   "two boundary vertices of one side of the square, and its triangles collapse "
                   "with any weights: use --boundary circle\n")


def test_downloads_are_not_logged_during_a_run():
    """pooch's 'Downloading data from ...' broke the progress line and --quiet."""
    import logging

    import pooch

    from nt_toolbox.cli import _downloads_unlogged

    logger = pooch.get_logger()
    before = logger.level
    with _downloads_unlogged():
        assert logger.level == logging.WARNING
    assert logger.level == before


def test_bad_output_folders_are_bad_options_at_once(tmp_path):
    """A dangling symlink, or a file on the way, as -o ran the whole job and
    failed at the end with 'File exists' / 'Not a directory'."""
    afile = tmp_path / "afile"
    afile.write_text("x")
    (tmp_path / "dangling").symlink_to(tmp_path / "nowhere")
    for out, message in ((tmp_path / "dangling", "is a broken symbolic link"),
                         (afile / "sub", "is a file, not a folder")):
        code, err = run(["nefertiti", "-o", out, "-q"])
        assert code == 2 and message in err, err


def test_only_the_outputs_of_this_run_are_checked_against_the_inputs(tmp_path):
    """A previous run's NAME_render.png as --texture was refused by a run that
    writes no render."""
    out = tmp_path / "out"
    code, _ = run(["nefertiti", "-o", out, "-q", "--render"])
    assert code == 0
    render = out / "nefertiti_render.png"
    code, err = run(["nefertiti", "-o", out, "-q", "--texture", render])
    assert code == 0, err
    code, err = run(["nefertiti", "-o", out, "-q", "--texture", render, "--render"])
    assert code == 2 and "would replace the input" in err


@pytest.mark.parametrize("cli_name, weights", [("uniform", nt.uniform_weights),
                                               ("mean-value", nt.mean_value_weights),
                                               ("intrinsic-delaunay", nt.intrinsic_delaunay_cotangent_weights)])
def test_every_weight_is_the_one_used(tmp_path, small_mesh, cli_name, weights):
    """The map solved is the harmonic map of the weights asked for, not only
    the weights named in the report."""
    assert run([small_mesh, "-o", tmp_path, "--weights", cli_name, "-q"])[0] == 0
    V, F, UV = nt.read_mesh(tmp_path / "bump.obj", return_uv=True)
    B = nt.boundary_loop(F)
    W = weights(F, n=len(V)) if weights is nt.uniform_weights else weights(V, F)
    expected = nt.harmonic_map(nt.laplacian(W), B, nt.map_to_square(V, B))
    np.testing.assert_allclose(UV, expected, atol=1e-12)


def _grid_file(tmp_path, name="grid.off"):
    """A 4 x 4 grid whose corner vertices 3 and 12 are in one triangle each:
    --shift 1 puts such a triangle's three vertices on one side of the square."""
    V, F = grid_disk(4, z=lambda x, y: 0.9 * x * y)
    path = tmp_path / name
    nt.write_mesh(path, V, F)
    return path


@pytest.mark.parametrize("weights", ["uniform", "mean-value", "cotan-clamped"])
def test_advice_for_positive_weights_on_the_square(tmp_path, weights):
    """Positive weights cannot help a triangle whose vertices are on one side
    of the square: the advice is the circle, not the fallback."""
    code, err = run([_grid_file(tmp_path), "-o", tmp_path / "out", "-q", "--shift", "1",
                     "--on-flip", "raise", "--weights", weights])
    assert code == 1
    assert "use --boundary circle" in err
    assert "--on-flip fallback" not in err


def test_argparse_errors_go_to_the_given_stream(capsys):
    code, err = run(["nefertiti", "--method", "foo", "-o", "x"])
    assert code == 2 and "invalid choice: 'foo'" in err
    assert capsys.readouterr().err == ""


def test_a_palette_texture_keeps_its_transparency(tmp_path):
    from PIL import Image

    rgb = np.zeros((8, 8, 3), np.uint8)
    rgb[:, 4:] = 255
    im = Image.fromarray(rgb, "RGB").convert("P")
    im.save(tmp_path / "tex.png", transparency=im.getpixel((0, 0)))  # black is transparent
    assert run(["nefertiti", "-o", tmp_path / "out", "-q", "--texture", tmp_path / "tex.png"])[0] == 0
    with Image.open(tmp_path / "out" / "nefertiti.png") as out:
        assert out.mode == "RGBA" and out.getpixel((0, 0)) == (0, 0, 0, 0)
        assert out.getpixel((7, 0)) == (255, 255, 255, 255)


def test_whitespace_in_names(tmp_path):
    """OBJ's mtllib line takes several names separated by spaces: the stem of
    'grid 4.off' becomes grid_4, and a --name with a space is refused."""
    path = _grid_file(tmp_path, "grid 4.off")
    assert run([path, "-o", tmp_path / "out", "-q"])[0] == 0
    assert (tmp_path / "out" / "grid_4.obj").is_file()
    assert "mtllib grid_4.mtl" in (tmp_path / "out" / "grid_4.obj").read_text()
    code, err = run([path, "-o", tmp_path / "out", "-q", "--name", "a b"])
    assert code == 2 and "--name must have no whitespace" in err
    V, F = nt.read_mesh(path)
    with pytest.raises(ValueError, match="without whitespace"):
        nt.write_textured_obj(tmp_path / "a b.obj", V, F, V[:, :2], np.ones((2, 2)))
@pytest.mark.parametrize("spelling", ["mean-value", "mean_value"])
def test_the_api_spelling_of_a_choice_is_accepted(tmp_path, small_mesh, spelling):
    """parameterize says mean_value, the command line mean-value: both work."""
    code, err = run([small_mesh, "-o", tmp_path / "m", "--method", spelling, "-q"])
    assert code == 0, err
    assert report(tmp_path / "m", "bump")["options"]["method"] == "mean-value"
    code, err = run([small_mesh, "-o", tmp_path / "w", "--weights", spelling, "-q"])
    assert code == 0, err
    assert report(tmp_path / "w", "bump")["parameterize"]["weights"] == "mean_value"
    V, F = nt.read_mesh(small_mesh)
    np.testing.assert_array_equal(nt.parameterize(V, F, method="mean-value"),
                                  nt.parameterize(V, F, method="mean_value"))


def _texture_at(image, rc):
    """Bilinear samples of image (h, w, 3) at (row, col) points (k, 2)."""
    from scipy import ndimage

    return np.stack([ndimage.map_coordinates(image[..., c], rc.T, order=1) for c in range(3)], 1)


def _mismatch(warped, photo, A, t):
    """Mean colour difference between warped at T(p) = A p + t and photo at p,
    over the points p of a grid whose image T(p) falls inside warped."""
    r, c = np.meshgrid(np.arange(10.0, 190, 4), np.arange(10.0, 190, 4))
    p = np.column_stack([r.ravel(), c.ravel()])
    q = p @ A.T + t
    inside = np.all((q >= 1) & (q <= np.array(warped.shape[:2]) - 2), axis=1)
    return float(np.abs(_texture_at(warped, q[inside]) - _texture_at(photo, p[inside])).mean())


def test_the_texture_is_aligned_by_the_landmarks_by_default(tmp_path):
    """The eyes and mouth of the picture land on the mesh's landmark vertices:
    the written texture, read at the landmarks' texture coordinates, has the
    colours of the photo at its own landmarks; --no-align keeps the photo."""
    code, err = run(["nefertiti", "-o", tmp_path / "a", "--shift", "5"])
    assert code == 0, err
    assert "aligning the texture (landmarks of nefertiti and astronaut)" in err
    _, _, UV = nt.read_mesh(tmp_path / "a" / "nefertiti.obj", return_uv=True)
    written = png(tmp_path / "a" / "nefertiti.png") / 255.0
    photo = nt.load_texture("astronaut")
    marks, src = nt.mesh_landmarks("nefertiti"), nt.texture_landmarks("astronaut")
    dst = nt.uv_to_pixel(UV[marks], written.shape)
    assert np.abs(dst - src).max() > 20  # the raw map puts them elsewhere
    rep = report(tmp_path / "a", "nefertiti")
    assert rep["alignment"]["aligned"] and rep["alignment"]["vertices"] == marks.tolist()
    A, t = np.array(rep["alignment"]["A"]), np.array(rep["alignment"]["t"])
    np.testing.assert_allclose(src @ A.T + t, dst, atol=1e-6)
    assert _mismatch(written, photo, A, t) < 0.02 < 0.05 < _mismatch(photo, photo, A, t)

    code, err = run(["nefertiti", "-o", tmp_path / "raw", "--shift", "5", "--no-align", "-q"])
    assert code == 0, err
    np.testing.assert_array_equal(png(tmp_path / "raw" / "nefertiti.png"),
                                  np.round(photo * 255).astype(np.uint8))
    assert report(tmp_path / "raw", "nefertiti")["alignment"] == {"aligned": False,
                                                                  "reason": "--no-align"}


def test_a_mesh_without_landmarks_keeps_the_raw_texture(tmp_path, small_mesh):
    code, err = run([small_mesh, "-o", tmp_path])
    assert code == 0, err
    assert "texture not aligned: the mesh is not a dataset with landmarks (see --landmarks)" in err
    assert not report(tmp_path, "bump")["alignment"]["aligned"]


def test_landmarks_file(tmp_path, small_mesh):
    """--landmarks FILE: the user's vertex ids and image points; the texture
    is warped so that the image points land on those vertices."""
    V, F = nt.read_mesh(small_mesh)
    ids = [7, 10, 27, 22]  # four vertices: fitted by least squares, exact here
    points = [[40.0, 50.0], [45.0, 160.0], [150.0, 60.0], [150.0, 150.0]]
    spec = tmp_path / "marks.json"
    spec.write_text(json.dumps({"vertices": ids, "image_points": points}))
    code, err = run([small_mesh, "-o", tmp_path / "out", "--landmarks", spec, "-q"])
    assert code == 0, err
    rep = report(tmp_path / "out", "bump")
    assert rep["options"]["landmarks"] == str(spec) and rep["alignment"]["aligned"]
    _, _, UV = nt.read_mesh(tmp_path / "out" / "bump.obj", return_uv=True)
    photo = nt.load_texture("astronaut")
    dst = nt.uv_to_pixel(UV[ids], photo.shape)
    A, t = nt.fit_affine(np.array(points), dst)
    np.testing.assert_allclose(np.array(rep["alignment"]["A"]), A, atol=1e-12)
    written = png(tmp_path / "out" / "bump.png") / 255.0
    assert _mismatch(written, photo, A, t) < 0.02 < 0.05 < _mismatch(photo, photo, A, t)


@pytest.mark.parametrize("content, message", [
    ("not json", "is not JSON"),
    ('{"vertices": [1, 2, 3]}', 'must be a JSON object with "vertices" and "image_points"'),
    ('{"vertices": [1, 2, 3], "image_points": [[0, 0], [1, 1]]}', "got 3 vertices and 2 points"),
    ('{"vertices": [1, 2.5, 3], "image_points": [[0, 0], [1, 1], [2, 0]]}', "must be a list of integers"),
    ('{"vertices": [1, 2, 3], "image_points": [[0, 0], [1], [2, 0]]}', "pairs of finite numbers"),
    ('{"vertices": [1, 2, 99], "image_points": [[0, 0], [1, 1], [2, 0]]}', r"vertex ids must be in \[0, 35\]"),
    ('{"vertices": [0, 1, 2], "image_points": [[0, 0], [1, 1], [2, 2]]}', "cannot align the texture"),
])
def test_bad_landmarks_files(tmp_path, small_mesh, content, message):
    spec = tmp_path / "marks.json"
    spec.write_text(content)
    code, err = run([small_mesh, "-o", tmp_path / "out", "--landmarks", spec, "-q"])
    assert code == 1 and re.search(message, err), err
    assert not (tmp_path / "out" / "bump.obj").exists()  # the error row of summary.csv only


def test_landmarks_and_no_align_do_not_go_together(tmp_path, small_mesh):
    code, err = run([small_mesh, "-o", tmp_path, "--landmarks", "x.json", "--no-align"])
    assert code == 2 and "--landmarks and --no-align do not go together" in err


def test_a_collapse_is_explained_with_the_options_that_help(tmp_path):
    """A closed tube with one triangle removed: every fixed boundary is far
    too small; the error says so and names --method lscm or arap."""
    from _meshes import capped_tube

    nt.write_mesh(tmp_path / "tube.off", *capped_tube())
    code, err = run([tmp_path / "tube.off", "-o", tmp_path / "out", "--method", "tutte",
                     "--boundary", "circle", "-q"])
    assert code == 1 and len(err.splitlines()) == 1
    assert "(--on-flip raise): " in err and "far too small for the mesh" in err
    assert "--method lscm or arap" in err and "--on-flip fallback" not in err
