# ---
# jupyter:
#   jupytext:
#     formats: ipynb,py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#       format_version: '1.3'
#       jupytext_version: 1.19.8
#   kernelspec:
#     display_name: Python 3 (ipykernel)
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Parameterization methods, side by side
#
# The first tour flattened Nefertiti with one linear method: the harmonic map with
# cotangent weights and a fixed boundary. This second tour compares it with the methods
# that libigl, CGAL or Blender offer for disk-topology meshes, all available in
# `nt_toolbox`:
#
# | method | boundary | what it guarantees |
# |---|---|---|
# | Tutte (uniform weights) | fixed, convex | bijective; ignores the geometry |
# | mean value | fixed, convex | bijective; reproduces planar meshes |
# | cotangent (the tour) | fixed, convex | harmonic: the least Dirichlet energy for the boundary it is given, converging to the smooth harmonic map as the mesh is refined (conformal only if the boundary placement is); may flip triangles where weights are negative |
# | cotangent, clamped | fixed, convex | bijective (positive weights), no longer exactly harmonic |
# | LSCM | free, two pins | least-squares conformal; a similarity on planar meshes; not bijective in general |
# | ARAP | free | as isometric as possible; exact on developable surfaces; not bijective in general |
#
# "Bijective" is the theorem of Tutte (1963) and Floater (2003): a harmonic map with
# *positive* weights, whose boundary is placed on a *strictly convex* polygon (the circle
# here), embeds the mesh in the plane with no flipped triangle. It also holds on a polygon
# with straight sides (a square, or chosen corners, as at the end of this tour) provided no
# interior edge joins two boundary vertices on the same side: otherwise that edge lies on
# the side and a triangle can flatten to a segment. We check the result after every solve.
#
# * M. S. Floater and K. Hormann, *Surface Parameterization: a Tutorial and Survey*,
#   in Advances in Multiresolution for Geometric Modelling, pp. 157–186, Springer, 2005.
# * K. Hormann, K. Polthier and A. Sheffer, *Mesh Parameterization: Theory and Practice*,
#   SIGGRAPH Asia Course Notes, 2008.

# %% [markdown]
# **Setup.** From a checkout of the repository the package is imported from the folder
# above `tours/`; elsewhere it is installed first (set `NT_TOOLBOX_SOURCE` to a pip
# requirement for this repository if it is neither installed nor in a checkout).

# %%
import importlib.util
import os
import subprocess
import sys
from pathlib import Path

if importlib.util.find_spec("nt_toolbox") is None:
    checkout = Path.cwd().resolve().parent
    if (checkout / "nt_toolbox" / "__init__.py").is_file():
        sys.path.insert(0, str(checkout))
    else:
        # the repository's pip address, e.g. "git+https://github.com/OWNER/REPO"
        source = os.environ.get("NT_TOOLBOX_SOURCE", "")
        if not source:
            raise RuntimeError(
                "nt_toolbox is not installed and this notebook is not in a checkout: run "
                "%env NT_TOOLBOX_SOURCE=<pip address of the repository> in a cell (or set "
                "source above), then this cell again"
            )
        # with the widget libraries of the slider and of the 3D view (the [widgets] extra)
        subprocess.run([sys.executable, "-m", "pip", "install", "-q", source,
                        "ipywidgets>=8.1", "anywidget>=0.9"], check=True)
        importlib.invalidate_caches()  # a package installed after the interpreter started

# %%
import time

import matplotlib.pyplot as plt
import numpy as np

import nt_toolbox as nt

# %matplotlib inline
plt.rcParams["figure.dpi"] = 80  # keeps the figures stored in the notebook small

# %% [markdown]
# ## The mesh and its weights
#
# We load Nefertiti, as in the first tour: $n$ vertices $x_i$, faces `F`, and its
# boundary loop `B`.

# %%
V, F = nt.load_mesh("nefertiti")
B = nt.boundary_loop(F)
print(f"{len(V)} vertices, {len(F)} faces, {len(B)} boundary vertices")

# %% [markdown]
# Every fixed-boundary method solves the same linear system, $(L\,u)_i = 0$ at each
# interior vertex with $u$ given on the boundary, for a Laplacian $L = D - W$ built from
# edge weights $W_{ij}$ and their row sums $D_{ii} = \sum_j W_{ij}$. Only the weights
# change:
#
# * **uniform** (Tutte 1963): $W_{ij} = 1$ on each edge; each vertex is the barycentre
#   of its neighbours.
# * **cotangent** (Pinkall and Polthier 1993): $W_{ij} = \cot\alpha_{ij} + \cot\beta_{ij}$,
#   the angles opposite the edge. An obtuse angle has a negative cotangent, so a weight
#   can be negative.
# * **mean value** (Floater 2003): with $\gamma_{ij}$ and $\delta_{ij}$ the angles *at*
#   $x_i$ of the two triangles on each side of the edge,
#   $$W_{ij} = \frac{\tan(\gamma_{ij}/2) + \tan(\delta_{ij}/2)}{\|x_i - x_j\|} > 0.$$
#   Positive, but not symmetric: $W_{ij} \neq W_{ji}$, so $L$ is not symmetric and the
#   solver uses a general sparse LU instead of a symmetric factorisation.
#
# Nefertiti has obtuse triangles, hence negative cotangent weights:

# %%
W_cot = nt.cotangent_weights(V, F)
W_mv = nt.mean_value_weights(V, F)
print(f"cotangent weights: {np.count_nonzero(W_cot.data < 0) // 2} negative edges "
      f"of {W_cot.nnz // 2}, smallest {W_cot.data.min():.3f}")
print(f"mean-value weights: smallest {W_mv.data.min():.3f}, "
      f"largest asymmetry |W - W^T| = {abs(W_mv - W_mv.T).max():.3f}")

# %% [markdown]
# A fourth choice keeps the cotangent formula but removes the negative weights of the
# interior edges without changing the geometry: flip, *intrinsically* along the surface,
# every interior edge whose opposite angles add up to more than $\pi$, until the
# triangulation is Delaunay (Bobenko and Springborn 2007; Fisher et al. 2007). A boundary
# edge cannot be flipped and keeps its weight, negative under an obtuse angle; it joins two
# fixed vertices, so it does not enter the fixed-boundary system (hence the count below,
# over the edges with an interior vertex). The edge lengths come from the
# surface and the vertices stay the same; only which vertices are joined changes. This is
# libigl's `intrinsic_delaunay_cotmatrix`.

# %%
W_id = nt.intrinsic_delaunay_cotangent_weights(V, F)
interior = np.ones(len(V), dtype=bool)
interior[B] = False
C = W_id.tocoo()
inner_edges = interior[C.row] | interior[C.col]
print(f"intrinsic Delaunay: smallest weight on an edge with an interior vertex "
      f"{C.data[inner_edges].min():.3f}")

# %% [markdown]
# ## Free-boundary methods
#
# A fixed boundary forces the shape of the domain, and the triangles near it pay for it.
# The free-boundary methods let the boundary find its own shape.
#
# **LSCM** (Lévy, Petitjean, Ray and Maillot 2002; Desbrun, Meyer and Alliez 2002) asks
# each triangle's map to satisfy the Cauchy–Riemann equations
# $\nabla v = R_{90}\nabla u$ (angles kept) in the least-squares sense,
# $$E_{\mathrm{LSCM}}(u, v) = \sum_t A_t\, \|\nabla v - R_{90} \nabla u\|^2 ,$$
# a quadratic energy that vanishes on every similarity, hence two vertices are pinned
# (by default the two boundary vertices farthest apart, at their 3D distance), and one
# sparse linear solve gives the map.
#
# **ARAP** (Liu, Zhang, Xu, Gotsman and Gortler 2008) asks each triangle to move
# rigidly: with $x^t_{ij}$ the edge $x_i - x_j$ of triangle $t$ laid flat in its own plane,
# $$E_{\mathrm{ARAP}}(u, R) = \sum_t \sum_{(i,j) \in t} \cot\theta^t_{ij}\,
# \|(u_i - u_j) - R_t\, x^t_{ij}\|^2 ,$$
# minimised by alternating a *local* step (the best rotation $R_t$ of each triangle, one
# $2\times 2$ SVD each, vectorised) and a *global* step (a Poisson problem with the
# cotangent Laplacian, factored once). It starts from the LSCM map.

# %% [markdown]
# ## Six maps of Nefertiti
#
# `nt.parameterize` runs every method and checks the result for flipped triangles (negative
# signed area in the plane, or a triangle collapsed to zero area: either way the map is not
# one-to-one there); with `return_info=True` it says what it did. By default a flip raises
# an error; here we let the maps through (`on_flip="ignore"`) and count the flips in the
# distortion table below.

# %%
METHODS = {
    "Tutte": dict(method="tutte"),
    "mean value": dict(method="mean_value"),
    "cotan": dict(method="harmonic"),
    "cotan clamped": dict(method="harmonic", clamp=1e-2),
    "LSCM": dict(method="lscm"),
    "ARAP": dict(method="arap"),
}


def run_all(V, F):
    maps, seconds = {}, {}
    for name, kwargs in METHODS.items():
        start = time.perf_counter()
        maps[name] = nt.parameterize(V, F, on_flip="ignore", **kwargs)
        seconds[name] = time.perf_counter() - start
    # LSCM leaves the rotation, scale and position of the map free, ARAP the
    # rotation and position (its energy fixes the scale): move both, by the
    # similarity that fits them best, onto the mean-value map
    for name in ("LSCM", "ARAP"):
        A, t = nt.fit_affine(maps[name], maps["mean value"], kind="similarity")
        maps[name] = maps[name] @ A.T + t
    return maps, seconds


maps, seconds = run_all(V, F)

# %% [markdown]
# LSCM and ARAP fix no boundary, so their maps come out at the pins' whim: tilted, and at
# the scale of the surface. `run_all` moves each of them onto the mean-value map by the
# similarity (rotation, uniform scale, translation) that fits it best. A similarity
# changes none of the distortion measures below, and it flips nothing, so the six maps
# can be compared directly.
#
# The parameter domains: the boundary vertices in red, the first one, `B[0]`, larger, and
# the eyes and the mouth (the landmarks of the first tour) as black triangles. The four
# fixed-boundary maps share the same boundary circle, `B[0]` at angle 0 and the loop
# running counter-clockwise, which happens to turn the face upside down: the mouth is at
# the top, the eyes at the bottom. Nothing in the method chooses this: which boundary
# vertex goes to angle 0 is arbitrary (`boundary_loop` starts the loop where it does), and
# rotating the circle would stand the face upright. The dense patches of small triangles around them
# are the lips, the eyes and the nose. Tutte's map ignores the geometry and crowds these
# patches, the other three look alike at this scale. LSCM and ARAP choose their own
# boundary, which follows the outline of the face.

# %%
# alt: Six parameter domains, one per method, the boundary vertices in red and the eyes and the mouth as black triangles
landmarks = nt.mesh_landmarks("nefertiti")  # left eye, right eye, mouth (vertex indices)
fig, axes = plt.subplots(2, 3, figsize=(10.5, 7))
for ax, (name, UV) in zip(axes.flat, maps.items()):
    nt.plot_parameterization(UV, F, ax=ax, boundary=B, linewidth=0.4)
    ax.plot(*UV[landmarks].T, "k^", ms=7)
    ax.set_title(name)
for vertex, label in zip(landmarks, ("eye", "eye", "mouth")):
    axes[0, 0].annotate(label, maps["Tutte"][vertex], xytext=(6, -10),
                        textcoords="offset points")
plt.show()

# %% [markdown]
# ## Checkerboards
#
# A checkerboard texture shows the distortion directly: a conformal map keeps the squares
# square (but lets their size vary), an isometry keeps both their shape and their size.
# `nt.plot_checkerboard` fits each map into the unit square of the texture (keeping its
# aspect ratio) and renders the face from the front, the view `nt.TOUR_VIEW` of the first
# tour.

# %%
# alt: A checkerboard mapped on the mesh through each of the six maps
def checkerboards(V, F, maps):
    fig, axes = plt.subplots(2, 3, figsize=(9, 6.5))
    for ax, (name, UV) in zip(axes.flat, maps.items()):
        nt.plot_checkerboard(V, F, UV, ax=ax, squares=20, size=300)
        ax.set_title(name)
    plt.show()


checkerboards(V, F, maps)

# %% [markdown]
# **Turn them.** One 3D view of the checkerboard, and a selector of the method (drag to
# turn the face, wheel to zoom). Without a live kernel, or without `anywidget`, you see
# the still picture.

# %%
# NBVAL_IGNORE_OUTPUT
# (what a widget shows depends on the front end)
# alt: Still picture of the 3D view: a checkerboard on the face through the first method's map, Tutte's; the view's selector changes the method
try:  # Colab renders ipywidgets 8 only with its custom widget manager
    from google.colab import output

    output.enable_custom_widget_manager()
except ImportError:
    pass
try:
    box = nt.method_view(V, F, maps, squares=20, height=360)
except ImportError as err:  # no ipywidgets: the checkerboards above are the still pictures
    box = print(err)
box

# %% [markdown]
# ## Distortion
#
# `nt.distortion(V, F, UV)` measures every triangle, as in the section "Examine the
# distortion" of the first tour. On each triangle the map is affine; the singular values
# $\sigma_1 \ge \sigma_2$ of its Jacobian (from the triangle laid flat to its image) say how
# it is deformed. After removing the global scale
# $s^2 = \text{area in the plane} / \text{area on the surface}$:
#
# * **conformal** distortion $\sigma_1/\sigma_2 \ge 1$, 1 where angles are kept;
# * **area** distortion $\sigma_1\sigma_2 / s^2$, 1 where areas are kept up to the scale;
#   its mean is 1 by construction, so the table gives its range;
# * the **stretch** of Sander et al. (2001), $L^2 = \sqrt{(\sigma_1^{-2} + \sigma_2^{-2})/2}$
#   and $L^\infty = 1/\sigma_2$ (with $\sigma/s$), the **symmetric Dirichlet** energy
#   $\sigma_1^2 + \sigma_1^{-2} + \sigma_2^2 + \sigma_2^{-2}$ (1, 1 and 4 for an isometry),
#   and the **angle error** at each corner, in degrees;
# * "stretch L2 (mesh)" is the $L^2$ stretch of the whole map, 1 only when every triangle
#   is mapped by a similarity of one common scale (rotations may differ); "flipped faces" counts the folds ($\det J < 0$), as
#   `parameterize` does.
#
# `nt.distortion_table` gives the means (weighted by the area on the surface) and the
# maxima side by side.

# %%
dist = {name: nt.distortion(V, F, UV) for name, UV in maps.items()}
print(nt.distortion_table(dist))

# %% [markdown]
# No map flips a triangle of Nefertiti, not even the exact cotangent one despite its 43
# negative weights. The fixed-boundary maps pay for the circle: the smallest triangles get
# 0.26 to 0.42 times their share of area, the largest 2.3 to 4.5 times, and angles are
# off by 7.7° to 8.5° on average (15° for Tutte). Freeing the boundary does much better.
# LSCM, which minimises a least-squares conformal energy, keeps angles to 1.3° on average
# (mean $\sigma_1/\sigma_2$ of 1.05 against 1.33 for the cotangent map: the harmonic map
# with this boundary is not conformal). ARAP, which asks every
# triangle to move by a rotation, has the most even areas (0.62 to 1.20), the lowest
# $L^2$ stretch (1.007 for the whole map; LSCM's mean $L^\infty$ stretch is lower) and
# the lowest symmetric Dirichlet energy. Tutte's map is bijective but the worst on every
# count. The mean-value map, although its weights are not the cotangent weights of the
# harmonic map, distorts angles almost as little as the cotangent map (mean conformal
# distortion 1.34 against 1.33), and clamping the cotangent weights costs a little more
# (1.37).
#
# Timings of the whole `parameterize` call, in milliseconds (they vary from run to run):

# %%
# NBVAL_IGNORE_OUTPUT
print("  ".join(f"{name}: {1e3 * t:.1f}" for name, t in seconds.items()))

# %% [markdown]
# ## The denser Nefertiti
#
# `nefertiti-dense` has 4565 vertices, $8992 = 16 \times 562$ faces and
# $136 = 4 \times 34$ boundary vertices: exactly the counts of two rounds of 1-to-4
# subdivision of the coarse mesh, each round splitting every triangle into four and every
# edge into two ($299 + 860 + 3406 = 4565$ vertices, one new vertex per edge). Its first
# 299 vertices have the valences of the coarse ones and every new vertex is regular. We
# also checked it outside the tour against libigl's Loop subdivision (`igl.loop`, two
# rounds) of the coarse mesh: once the vertices are matched (igl numbers the new ones
# differently; nearest neighbours match them one to one) the triangles are the same, and
# the vertices agree to within
# 0.006 (the coarse edges are 0.32 long on average). It is a refinement of the same
# surface, smoothed by the subdivision, so the two meshes can be compared.
#
# The same six maps of it. The ranking of the means does not change: the differences between the
# methods are those of the continuous problems they discretise (a disk imposed or not,
# angles or lengths kept), not of the mesh. LSCM gets closer to a conformal map, its mean
# conformal distortion dropping from 1.05 to 1.01, its largest from 1.44 to 1.10, and its
# mean angle error from 1.3° to 0.3°. The cotangent and mean-value maps (clamped or not)
# change little (mean conformal distortion 1.29 to 1.31 against 1.33 to 1.37): most of
# their distortion comes from the boundary, nailed to the circle at uniform angles, not
# from the mesh. The exact cotangent map converges to the smooth harmonic map with that
# boundary, which is not conformal either.

# %%
Vd, Fd = nt.load_mesh("nefertiti-dense")
Bd = nt.boundary_loop(Fd)
print(f"{len(Vd)} vertices, {len(Fd)} faces, {len(Bd)} boundary vertices")
print(f"{len(Fd) / len(F):g} times the faces, {len(Bd) / len(B):g} times the boundary vertices")
maps_dense, seconds_dense = run_all(Vd, Fd)
dist_dense = {name: nt.distortion(Vd, Fd, UV) for name, UV in maps_dense.items()}
print(nt.distortion_table(dist_dense))

# %%
# NBVAL_IGNORE_OUTPUT
print("  ".join(f"{name}: {1e3 * t:.1f}" for name, t in seconds_dense.items()))

# %% [markdown]
# Its checkerboards are not shown: at this size they cannot be told apart from those of
# the coarse mesh above.

# %% [markdown]
# ## When the cotangent map folds
#
# Negative weights break the Tutte–Floater theorem, and a mesh with many obtuse
# triangles can make the exact cotangent map fold. Here is a bumpy, jittered grid (seeded)
# with random diagonals:

# %%
rng = np.random.default_rng(2)
k = 12
x, y = np.meshgrid(np.linspace(0, 1, k), np.linspace(0, 1, k))
Vg = np.column_stack([x.ravel(), y.ravel(), np.zeros(k * k)])
h = 1 / (k - 1)
inside = (Vg[:, 0] > 0) & (Vg[:, 0] < 1) & (Vg[:, 1] > 0) & (Vg[:, 1] < 1)
Vg[inside, :2] += rng.uniform(-0.45 * h, 0.45 * h, (inside.sum(), 2))
Vg[:, 2] = h * rng.standard_normal(k * k)
i, j = np.meshgrid(np.arange(k - 1), np.arange(k - 1))
a = (j * k + i).ravel()
diag = rng.random(a.size) < 0.5
Fg = np.concatenate([
    np.where(diag[:, None], np.column_stack([a, a + 1, a + k + 1]), np.column_stack([a, a + 1, a + k])),
    np.where(diag[:, None], np.column_stack([a, a + k + 1, a + k]), np.column_stack([a + 1, a + k + 1, a + k])),
])

try:
    nt.parameterize(Vg, Fg)
except nt.FlippedTrianglesError as err:
    print(err)

# %% [markdown]
# `on_flip="fallback"` re-solves with mean-value weights on the same boundary, which
# cannot flip. The intrinsic Delaunay weights are non-negative on interior edges, but
# their guarantee holds for the intrinsic triangulation: drawn with the mesh's own
# triangles, the map can still fold or collapse triangles. Here it flips none but
# collapses two: the intrinsic edge flips leave three interior vertices with only two
# neighbours each, and the harmonic map puts each of them on the segment between its two
# neighbours; at two of them that segment is an edge of one of their own triangles, which
# collapses. `parameterize` counts collapsed triangles as flips. Over 40 such grids (seeds
# 0 to 39), the exact cotangent map flips triangles on 15, the intrinsic Delaunay one flips
# or collapses triangles on 11 (flips on 1, collapses on 10).
#
# In the figure, the exact cotangent map with its two folds (red, ringed), one of them
# enlarged with the three triangles that share an edge with it (shaded): the red triangle
# is turned over, so it lies on top of a neighbour instead of beside it. On the right, the
# fallback.

# %%
# alt: An exact cotangent map onto the circle with 2 flipped triangles circled in red, the dashed box enlarged to show a flipped sliver, and the mean-value fallback with none flipped
UV_cot = nt.parameterize(Vg, Fg, on_flip="ignore")
UV_safe, info = nt.parameterize(Vg, Fg, on_flip="fallback", return_info=True)
print({key: info[key] for key in ("weights", "fallback", "flips_before_fallback", "flips")})
UV_id, info_id = nt.parameterize(Vg, Fg, weights="intrinsic_delaunay", on_flip="ignore",
                                 return_info=True)
d_id = nt.distortion(Vg, Fg, UV_id)
print(f"intrinsic Delaunay cotangent weights: {d_id.flipped.sum()} flipped, "
      f"{d_id.degenerate.sum()} collapsed; parameterize counts {info_id['flips']} flips")

flipped = nt.distortion(Vg, Fg, UV_cot).flipped
# the zoom: a square around the first fold and the triangles that share an edge with it
fold = np.flatnonzero(flipped)[0]
shared = np.isin(Fg, Fg[fold]).sum(axis=1) == 2
corners_uv = UV_cot[Fg[shared]].reshape(-1, 2)
centre = (corners_uv.min(axis=0) + corners_uv.max(axis=0)) / 2
half = 0.6 * (corners_uv.max(axis=0) - corners_uv.min(axis=0)).max()
lo, hi = centre - half, centre + half

fig, axes = plt.subplots(1, 3, figsize=(13, 4.6))
panels = [(UV_cot, "exact cotangent"), (UV_cot, None), (UV_safe, "mean-value fallback")]
for ax, (UV, title) in zip(axes, panels):
    nt.plot_parameterization(UV, Fg, ax=ax, linewidth=0.5)
    bad = nt.distortion(Vg, Fg, UV).flipped
    for tri in UV[Fg[bad]]:
        ax.fill(*tri.T, color="red", zorder=3)
    if title:
        ax.set_title(f"{title}: {bad.sum()} flipped" + (" (red)" if bad.any() else ""))
for tri in UV_cot[Fg[flipped]]:  # ring the small folds so that they can be found
    axes[0].plot(*tri.mean(axis=0), "o", ms=16, mfc="none", mec="red", mew=1.5)
axes[0].add_patch(plt.Rectangle(lo, *(hi - lo), fill=False, ls="--", lw=1))
for tri in UV_cot[Fg[shared]]:
    axes[1].fill(*tri.T, color="tab:blue", alpha=0.25)
axes[1].set_xlim(lo[0], hi[0])
axes[1].set_ylim(lo[1], hi[1])
axes[1].set_title("the dashed box, enlarged")
plt.show()

# %% [markdown]
# ## Other convex boundaries
#
# `map_to_polygon` places the boundary on any convex polygon, with corners (black squares
# below) at chosen boundary vertices (positions in `B`). Here the mean-value map onto a
# regular hexagon, its corners at every sixth of `B`, and onto a square whose corners are
# the boundary vertices closest to the four corners of the boundary's bounding box in the
# plane of the face, $(x, y)$ (instead of every quarter of `B`, as in the first tour),
# with the sides spaced by arc length. Sending the bottom-left vertex to $(0, 0)$ and so on
# stands the face upright in the square. The hexagon, like the circle, has `B[0]` at
# angle 0 (the large red dot, on the right), which again puts the mouth at the top: an
# arbitrary choice, as for the disk.
#
# Non-convex or clockwise targets are refused, since the bijection needs convexity. On
# these polygons the boundary vertices between two corners are collinear, so the theorem
# needs one more condition: no interior edge may join two boundary vertices of the same
# side, or its triangle would flatten to a segment on that side. `parameterize` would
# report such a triangle as a flip and raise; it raises on neither map here.

# %%
# alt: The face mapped onto a hexagon and onto a square whose corners, black squares, are the boundary vertices nearest the corners of the face's bounding box
hexagon_corners = np.linspace(0, len(B), 6, endpoint=False).astype(int)
UV_hex = nt.parameterize(V, F, method="mean_value", boundary="polygon", corners=hexagon_corners)

front = V[B][:, [0, 1]]  # the face lies roughly in the (x, y) plane
box = np.array([[front[:, 0].min(), front[:, 1].min()], [front[:, 0].max(), front[:, 1].min()],
                [front[:, 0].max(), front[:, 1].max()], [front[:, 0].min(), front[:, 1].max()]])
corners = np.array([np.argmin(np.linalg.norm(front - c, axis=1)) for c in box])
start = np.argmin(corners)
corners = np.roll(corners, -start)
square = np.roll(np.array([[0.0, 0], [1, 0], [1, 1], [0, 1]]), -start, axis=0)
print(f"square corners at positions {corners.tolist()} of B")
UV_sq = nt.parameterize(V, F, method="mean_value", boundary="polygon", corners=corners,
                        polygon=square, spacing="arclength")

fig, axes = plt.subplots(1, 2, figsize=(10, 5))
for ax, UV, title in zip(axes, (UV_hex, UV_sq), ("hexagon", "square, chosen corners")):
    nt.plot_parameterization(UV, F, ax=ax, boundary=B, linewidth=0.4)
    ax.plot(*UV[B[corners if title.startswith("square") else hexagon_corners]].T, "ks")
    ax.set_title(title)
plt.show()

try:
    nt.map_to_polygon(V, B, [0, 10, 20, 30], polygon=[[0, 0], [1, 0], [0.4, 0.4], [0, 1]])
except ValueError as err:
    print(err)

# %% [markdown]
# ## Summary
#
# * With positive weights (Tutte, mean value, clamped cotangent) the map is always a
#   bijection when the boundary is on a strictly convex polygon, or on a polygon with
#   straight sides (square, chosen corners) provided no interior edge joins two boundary
#   vertices on the same side; mean value is the most faithful of the three.
# * The exact cotangent map is the discrete harmonic map for the boundary it is given (the
#   least Dirichlet energy), converging to the smooth harmonic map as the mesh is refined.
#   That map is conformal only if the boundary placement is, and uniform angles on the
#   circle are not: mean $\sigma_1/\sigma_2$ of 1.33 (1.29 on the denser mesh) against
#   1.05 (1.01) for LSCM. It can also fold on meshes with obtuse triangles;
#   `parameterize(..., on_flip="fallback")` guards it.
# * Freeing the boundary (LSCM, ARAP) lowers the distortion a lot, at the price of the
#   guarantee: they are checked for flips like the others.
#
# References: W. T. Tutte, *How to draw a graph*, 1963. M. S. Floater, *One-to-one
# piecewise linear mappings over triangulations*, Math. Comp. 2003 (the theorem behind
# "bijective"). M. S. Floater, *Mean value coordinates*, CAGD 2003. U. Pinkall and K. Polthier, *Computing discrete minimal
# surfaces and their conjugates*, 1993. A. Bobenko and B. Springborn, *A discrete
# Laplace–Beltrami operator for simplicial surfaces*, 2007. B. Lévy et al., *Least squares
# conformal maps for automatic texture atlas generation*, SIGGRAPH 2002. M. Desbrun,
# M. Meyer and P. Alliez, *Intrinsic parameterizations of surface meshes*, Eurographics
# 2002. L. Liu et al., *A local/global approach to mesh parameterization*, SGP 2008.
# P. Sander et al., *Texture mapping progressive meshes*, SIGGRAPH 2001.
