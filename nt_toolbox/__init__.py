"""nt_toolbox: disk-topology mesh parameterization, after G. Peyré's Numerical Tours.

Plain arrays throughout: ``V`` (n, 3) float64 vertex positions, ``F`` (m, 3)
int64 0-based triangles, ``B`` an int array of boundary vertices, ``Z`` and
``UV`` (., 2) positions in the plane. The data flows one way::

    read_mesh / load_mesh -> boundary_loop -> cotangent_weights, laplacian
    -> map_to_circle / map_to_square -> harmonic_map -> distortion
    -> plotting, texture

Plotting (:mod:`nt_toolbox.plotting`), the slider (:mod:`nt_toolbox.widgets`)
and the WebGL view (:func:`view3d`, module :mod:`nt_toolbox.view3d`) are
re-exported here lazily, so that importing the package imports neither
matplotlib nor ipywidgets nor anywidget.
"""

from .batch import BatchRecord, parameterize_many
from .atlas import Atlas, atlas
from .boundary import map_to_circle, map_to_polygon, map_to_square
from .checks import MeshProblem, MeshReport, check_mesh, remove_unreferenced
from .cut import cut_graph, cut_to_disk
from .datasets import (
    dataset_names,
    load_mesh,
    load_texture,
    mesh_landmarks,
    mesh_path,
    texture_landmarks,
)
from .distortion import Distortion, DistortionSummary, distortion, distortion_table
from .export import write_textured_obj
from .freeboundary import arap, arap_energy, lscm
from .geometry_image import (
    geometry_image,
    geometry_image_error,
    grid_faces,
    map_cut_to_square,
    mesh_from_geometry_image,
    remesh_geometry_image,
    surface_distance,
    vertex_normals,
)
from .mesh_io import read_mesh, write_mesh
from .operators import DegenerateFaceWarning, cotangent_weights, laplacian
from .parameterize import FlippedTrianglesError, FlippedTrianglesWarning, parameterize
from .solve import SOLVERS, HarmonicSolver, IllConditionedWarning, available_solvers, harmonic_map
from .texture import checkerboard, fit_affine, image_similitude, pixel_to_uv, uv_to_pixel
from .topology import boundary_loop, boundary_loops, edges, euler_characteristic
from .weights import intrinsic_delaunay_cotangent_weights, mean_value_weights, uniform_weights

__version__ = "0.1.0"

_WIDGETS = {"ShiftExplorer", "shift_explorer", "eye_angle", "distortion_view", "method_view"}

_VIEW3D = {"view3d", "View3D", "StillPictureWarning"}

_PLOTTING = {
    "TOUR_VIEW",
    "plot_mesh",
    "plot_boundary",
    "plot_parameterization",
    "plot_textured_mesh",
    "plot_image_landmarks",
    "render_textured_mesh",
    "TexturedView",
    "plot_distortion",
    "plot_distortion_histogram",
    "plot_checkerboard",
}

__all__ = [
    "read_mesh",
    "write_mesh",
    "boundary_loops",
    "boundary_loop",
    "edges",
    "euler_characteristic",
    "check_mesh",
    "MeshReport",
    "MeshProblem",
    "remove_unreferenced",
    "cut_to_disk",
    "cut_graph",
    "cotangent_weights",
    "laplacian",
    "DegenerateFaceWarning",
    "map_to_circle",
    "map_to_square",
    "harmonic_map",
    "HarmonicSolver",
    "available_solvers",
    "IllConditionedWarning",
    "SOLVERS",
    "image_similitude",
    "fit_affine",
    "uv_to_pixel",
    "pixel_to_uv",
    "checkerboard",
    "distortion",
    "distortion_table",
    "Distortion",
    "DistortionSummary",
    "load_mesh",
    "mesh_path",
    "load_texture",
    "texture_landmarks",
    "mesh_landmarks",
    "dataset_names",
    "uniform_weights",
    "mean_value_weights",
    "intrinsic_delaunay_cotangent_weights",
    "map_to_polygon",
    "lscm",
    "arap",
    "arap_energy",
    "parameterize",
    "FlippedTrianglesError",
    "FlippedTrianglesWarning",
    "write_textured_obj",
    "parameterize_many",
    "BatchRecord",
    "atlas",
    "Atlas",
    "geometry_image",
    "mesh_from_geometry_image",
    "surface_distance",
    "geometry_image_error",
    "grid_faces",
    "vertex_normals",
    "map_cut_to_square",
    "remesh_geometry_image",
    *sorted(_PLOTTING),
    *sorted(_WIDGETS),
    *sorted(_VIEW3D),
]


def __getattr__(name):
    if name in _PLOTTING:
        from . import plotting

        return getattr(plotting, name)
    if name in _WIDGETS:
        from . import widgets

        return getattr(widgets, name)
    if name in _VIEW3D:
        import importlib

        module = importlib.import_module(".view3d", __name__)
        # importing the submodule bound the package's "view3d" to the module;
        # nt.view3d is the function (the module stays in sys.modules)
        globals()["view3d"] = module.view3d
        return getattr(module, name)
    raise AttributeError(f"module 'nt_toolbox' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | _PLOTTING | _WIDGETS | _VIEW3D)
