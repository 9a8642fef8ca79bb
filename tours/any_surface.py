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
# # Any surface: cuts, geometry images and atlases
#
# The first two tours flatten disks. Most meshes are not disks: they are closed
# (a sphere, a torus, a surface of genus 2), or they have several holes, or several
# pieces. A map onto the plane needs a disk, so such a surface is first **cut** along
# some of its edges. This tour cuts closed and holed meshes into disks
# (`nt.cut_to_disk`), remeshes closed surfaces through **geometry images** (Gu, Gortler
# and Hoppe 2002), and, in its last part, covers surfaces with a texture atlas.
#
# * J. Erickson and K. Whittlesey, *Greedy optimal homotopy and homology generators*,
#   SODA 2005.
# * X. Gu, S. J. Gortler and H. Hoppe, *Geometry images*, ACM Transactions on Graphics
#   21(3) (SIGGRAPH 2002), 355–361.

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
import matplotlib.pyplot as plt
import numpy as np

import nt_toolbox as nt

# %matplotlib inline
plt.rcParams["figure.dpi"] = 80  # keeps the figures stored in the notebook small


def describe(F):
    loops = nt.boundary_loops(F)
    return f"Euler characteristic {nt.euler_characteristic(F)}, {len(loops)} boundary loop(s)"


# %% [markdown]
# ## Cutting a closed surface into a disk
#
# A closed orientable surface of genus $g$ has Euler characteristic $\chi = 2 - 2g$;
# a disk has $\chi = 1$ and one boundary loop. Cutting along a graph of edges whose
# complement is a disk — a *cut graph* — duplicates the vertices of the cut and gives
# that disk. For $g \ge 1$ the cut graph holds $2g$ loops through one point;
# `cut_to_disk` takes the shortest such system through its root (Erickson and
# Whittlesey: the shortest-path tree $T$ from the root, a maximum spanning tree of the
# dual over the other edges weighted by the length of the loop each closes, and one loop
# per edge left over), tries a few roots and keeps the shortest. A sphere ($g = 0$) is
# cut along the shortest path between two far-apart vertices.
#
# The torus has $\chi = 0$:

# %%
V, F = nt.load_mesh("torus")
Vc, Fc, J = nt.cut_to_disk(V, F)
print("torus:", describe(F), "->", describe(Fc))
print(f"{len(Vc) - len(V)} vertices duplicated; same faces: {np.array_equal(J[Fc], F)}")


# %% [markdown]
# The cut drawn on the surface: the boundary of the disk, mapped back to the torus,
# is the two loops (a meridian and the inner equator), each run along twice.

# %%
# alt: The cut graphs drawn in red on a torus, two loops around and through the hole, and on the upright closed mushroom a red cut path from the top of the cap down the stem
def plot_cut(V, F, Vc, Fc, J, ax, **view):
    nt.plot_mesh(V, F, ax=ax, edgecolor="none", **view)
    for B in nt.boundary_loops(Fc):
        P = V[J[np.append(B, B[0])]]
        ax.plot(P[:, 0], P[:, 1], P[:, 2], color="crimson", linewidth=2, zorder=10)
    return ax


fig = plt.figure(figsize=(10, 5))
plot_cut(V, F, Vc, Fc, J, fig.add_subplot(1, 2, 1, projection="3d"), elev=60, azim=-60)
Vm, Fm = nt.load_mesh("mushroom")
Vmc, Fmc, Jm = nt.cut_to_disk(Vm, Fm)
plot_cut(Vm, Fm, Vmc, Fmc, Jm, fig.add_subplot(1, 2, 2, projection="3d"))  # upright, the tour's view
fig.suptitle("cut graphs: the torus (genus 1) and the mushroom (genus 0)")
plt.show()
print("mushroom:", describe(Fm), "->", describe(Fmc))

# %% [markdown]
# ## Holes and surfaces of higher genus
#
# Holes are joined to one another along shortest paths (each hole is coned off by a
# virtual vertex first, so the same algorithm joins them), so the disk has one boundary.
# The pig has 7 holes; a genus-2 surface is made here by marching cubes of the signed
# distance to two overlapping tori.

# %%
# alt: The pig's seven holes joined by red cut paths, and the four red loops that cut a genus-2 surface (two tori joined) into a disk
from skimage.measure import marching_cubes

Vp, Fp = nt.load_mesh("pig")
Vpc, Fpc, Jp = nt.cut_to_disk(Vp, Fp)
print("pig:", describe(Fp), "->", describe(Fpc))

h = 0.08
x, y, z = np.arange(-1.6, 3.6 + h, h), np.arange(-1.6, 1.6 + h, h), np.arange(-0.6, 0.6 + h, h)
X, Y, Z = np.meshgrid(x, y, z, indexing="ij")
dist = np.minimum(np.hypot(np.hypot(X, Y) - 1, Z), np.hypot(np.hypot(X - 2, Y) - 1, Z)) - 0.35
V2, F2, _, _ = marching_cubes(dist, 0.0, spacing=(h, h, h))
V2, F2 = V2 + [x[0], y[0], z[0]], F2[:, ::-1].astype(np.int64)  # faces outwards
V2c, F2c, J2 = nt.cut_to_disk(V2, F2)
print("genus 2:", describe(F2), "->", describe(F2c))

fig = plt.figure(figsize=(10, 5))
plot_cut(Vp, Fp, Vpc, Fpc, Jp, fig.add_subplot(1, 2, 1, projection="3d"), elev=20, azim=-120)
plot_cut(V2, F2, V2c, F2c, J2, fig.add_subplot(1, 2, 2, projection="3d"), elev=55, azim=-70)
fig.suptitle("the pig's 7 holes joined; the 4 loops of a genus-2 surface")
plt.show()

# %% [markdown]
# ## Geometry images
#
# A geometry image stores a surface as an image of positions. The cut disk's boundary
# goes on the square's boundary, the interior follows by a harmonic map, and the square
# is sampled on a grid. For the rebuilt mesh to close up, the two sides of each cut must
# be sampled at the *same* points: `map_cut_to_square` cuts the boundary at the cut's
# branch points and ends, gives each piece a whole number of grid steps — both sides of a
# cut the same number — and spreads its vertices by arc length, one side mirroring the
# other. The grid samples along the two sides are then the same surface points, and
# `mesh_from_geometry_image(G, seams=...)` makes each such pair one vertex: the remesh is watertight with
# the input's Euler characteristic. `remesh_geometry_image` does it all, and grows the
# cut towards the parts that the harmonic map shrinks most (Gu et al., section 3.2).

# %%
# alt: The torus's 129 x 129 geometry image, x, y, z as red, green, blue, and the torus rebuilt from it, welded along the seams
size = 129
Vg, Fg, G, seams = nt.remesh_geometry_image(V, F, size, return_image=True)
d = nt.surface_distance(V, F, Vg, Fg)
diag = np.linalg.norm(V.max(0) - V.min(0))
print(f"torus remeshed on {size} x {size}: {describe(Fg)}, {len(seams)} welded sample pairs")
print(f"distance to the input: RMS {d['rms'] / diag:.3%}, max {d['hausdorff'] / diag:.3%} of the diagonal")

fig = plt.figure(figsize=(10, 5))
ax = fig.add_subplot(1, 2, 1)
lo, hi = G.reshape(-1, 3).min(0), G.reshape(-1, 3).max(0)
ax.imshow((G - lo) / (hi - lo))
ax.set_title("geometry image: (x, y, z) as (R, G, B)")
ax.axis("off")
nt.plot_mesh(Vg, Fg, ax=fig.add_subplot(1, 2, 2, projection="3d"), edgecolor="none", elev=60, azim=-60)
plt.title("the remesh, welded along the seams")
plt.show()

# %% [markdown]
# The genus-2 surface, remeshed the same way: the harmonic map alone squeezes bands of
# it against the seams, which the reweighting by stretch spreads out. At 257 x 257 it is
# within 2% of the diagonal everywhere; the worst places are at the branch points of the
# cut, where the four loops meet.

# %%
# alt: The genus-2 surface's 257 x 257 geometry image in false colour, and the surface rebuilt from it
size = 257
Vg2, Fg2, G2, _ = nt.remesh_geometry_image(V2, F2, size, return_image=True)
d2 = nt.surface_distance(V2, F2, Vg2, Fg2)
diag2 = np.linalg.norm(V2.max(0) - V2.min(0))
print(f"genus 2 remeshed on {size} x {size}: {describe(Fg2)}")
print(f"distance to the input: RMS {d2['rms'] / diag2:.3%}, max {d2['hausdorff'] / diag2:.3%} of the diagonal")
fig = plt.figure(figsize=(10, 5))
ax = fig.add_subplot(1, 2, 1)
lo, hi = G2.reshape(-1, 3).min(0), G2.reshape(-1, 3).max(0)
ax.imshow((G2 - lo) / (hi - lo))
ax.set_title("geometry image of the genus-2 surface")
ax.axis("off")
nt.plot_mesh(Vg2, Fg2, ax=fig.add_subplot(1, 2, 2, projection="3d"), edgecolor="none", elev=55, azim=-70)
plt.title("its remesh")
plt.show()

# %% [markdown]
# The same pieces, one at a time, give a map of the cut torus onto the square: a
# checkerboard through it shows the two sides of the seams matching square for square.

# %%
# alt: A checkerboard on the torus through its cut map, and the cut torus's triangles on the unit square, crowded near two corners
B, Zb, _ = nt.map_cut_to_square(Vc, Fc, J, 129)
UV = nt.harmonic_map(nt.laplacian(nt.cotangent_weights(Vc, Fc, clamp=1e-2)), B, Zb)
fig, ax = plt.subplots(1, 2, figsize=(10, 5))
nt.plot_checkerboard(Vc, Fc, UV, ax=ax[0], squares=16, size=400, elev=60, azim=-60)
ax[0].set_title("checkerboard on the torus")
ax[1].triplot(UV[:, 0], UV[:, 1], Fc, linewidth=0.2)
ax[1].set_aspect("equal")
ax[1].set_title("the cut torus on the square")
plt.show()

# %% [markdown]
# ## Texture atlases
#
# A cut makes one disk of the whole surface, and one map: on a closed surface of
# high genus its boundary is long and the map stretches near it. A **texture atlas**
# cuts the surface into several *charts* instead, each a disk flattened with little
# stretch, and packs them side by side into the texture's square. `nt.atlas(V, F)`
#
# 1. grows the charts face by face from seeds, keeping the face normals of a chart
#    within a cone, and adding a face only if the chart stays a topological disk (glued
#    along one edge with a new vertex, or along two consecutive boundary edges);
# 2. flattens each chart by the least-squares conformal map (`nt.lscm`), splits the
#    charts whose map folds a triangle or whose boundary crosses itself, merges
#    neighbouring charts while the merged chart still flattens well, and relaxes each
#    chart by ARAP (`nt.arap`) where it lowers the stretch;
# 3. scales each chart to minimise the atlas's stretch, turns it to its smallest
#    bounding box and packs the charts without overlap into $[0, 1]^2$, leaving a gap of
#    `padding` texels between them at the texture's `resolution`.
#
# The stretch is the $L^2$ texture stretch of Sander et al. (2001): if $S_s, S_t$ are the
# partial derivatives of the map from the texture to the surface on a triangle $T$,
# $L^2(T) = \sqrt{(|S_s|^2 + |S_t|^2)/2}$, and over the atlas
# $L^2 = \sqrt{\sum_T A(T)\, L^2(T)^2 / \sum_T A(T)} \cdot \sqrt{\sum_T A'(T) / \sum_T A(T)}$
# ($A$ the areas on the surface, $A'$ in the texture): 1 for an isometry up to scale.
# A chart of the atlas has its own texture coordinates: a vertex on a seam has one per
# chart, so the atlas is `UV` (k, 2) with per-corner indices `FUV` (m, 3), as OBJ's
# `f v/vt` stores it, and `vertex` (k,) says which vertex each row of `UV` belongs to.
#
# * B. Lévy, S. Petitjean, N. Ray and J. Maillot, *Least squares conformal maps for
#   automatic texture atlas generation*, SIGGRAPH 2002.
# * P. V. Sander, J. Snyder, S. J. Gortler and H. Hoppe, *Texture mapping progressive
#   meshes*, SIGGRAPH 2001.
#
# The closed mushroom and the pig with its 7 holes:

# %%
from matplotlib.collections import PolyCollection
from matplotlib.colors import ListedColormap

VIEWS = {"mushroom": {}, "pig": {"elev": 20, "azim": -60, "roll": 0}}  # {} is the tour's view
atlases = {}
for name in ("mushroom", "pig"):
    V, F = nt.load_mesh(name)
    A = nt.atlas(V, F, resolution=1024, padding=2)
    atlases[name] = (V, F, A)
    s = A.summary()
    print(f"{name:>8}: {s['charts']} charts, stretch {s['stretch']:.4f}, packing "
          f"{s['packing_efficiency']:.2f}, folds {s['folds']}, overlaps {s['overlaps']}")
    print(f"{'':>8}  {len(V)} vertices, {len(A.UV)} texture coordinates; "
          f"vertex[FUV] == F: {np.array_equal(A.vertex[A.FUV], F)}")

# %% [markdown]
# The charts, one colour each, on the surface and packed in the texture's square:

# %%
# alt: The mushroom and the pig with each chart of their atlases in its own colour, beside the charts packed without overlap in the unit square
fig = plt.figure(figsize=(11, 10))
for row, (name, (V, F, A)) in enumerate(atlases.items()):
    colours = plt.get_cmap("tab20")(A.chart % 20)
    ax = fig.add_subplot(2, 2, 2 * row + 1, projection="3d")
    nt.plot_mesh(V, F, ax=ax, face_values=A.chart, edgecolor="none",
                 cmap=ListedColormap(plt.get_cmap("tab20")(np.arange(A.charts) % 20)), **VIEWS[name])
    ax.set_title(f"{name}: {A.charts} charts")
    ax = fig.add_subplot(2, 2, 2 * row + 2)
    ax.add_collection(PolyCollection(A.UV[A.FUV], facecolors=colours,
                                     edgecolors=(0, 0, 0, 0.25), linewidths=0.2))
    ax.set(xlim=(0, 1), ylim=(0, 1), aspect="equal",
           title=f"packed: {A.packing_efficiency:.0%} of the square")
plt.tight_layout()

# %% [markdown]
# A checkerboard through the atlas: squares of one size everywhere (the charts are
# scaled together), square and not sheared inside each chart; the seams show where the
# squares of two charts meet.

# %%
# alt: A black and white checkerboard drawn through the atlases on the mushroom and on the pig: squares of one size, meeting at the seams between charts
board = nt.checkerboard(1024, squares=32)
fig, axs = plt.subplots(1, 2, figsize=(11, 5.5))
for ax, (name, (V, F, A)) in zip(axs, atlases.items()):
    image = nt.render_textured_mesh(V[A.vertex], A.FUV, A.UV, board, size=500, **VIEWS[name])
    ax.imshow(image)
    ax.set_axis_off()
    ax.set_title(name)
plt.tight_layout()

# %% [markdown]
# **Against xatlas.** [xatlas](https://github.com/jpcy/xatlas) is the atlas generator of
# many game engines, and a pip package. `benchmarks/bench_atlas.py` runs both on the same
# meshes in one process and measures both atlases with the same code (charts, $L^2$
# stretch on the mesh cut at the seams, UV area over its bounding square, folded faces,
# crossing seam edges, seconds). When xatlas is installed, the cell below runs it on the
# two meshes above; otherwise it prints the figures stored from the benchmark's last run
# (see benchmarks/README.md), and says so.

# %%
# NBVAL_IGNORE_OUTPUT
# (the live figures depend on whether xatlas is installed, and the seconds on the machine)
STORED = {  # benchmarks/bench_atlas.py, run of 2026-12-25 02:23 UTC (benchmarks/README.md)
    "mushroom": {"nt": (6, 1.0021, 0.603, 0), "xatlas": (8, 1.0029, 0.507, 0)},
    "pig": {"nt": (12, 1.0019, 0.575, 0), "xatlas": (26, 1.0030, 0.600, 0)},
}


def xatlas_figures(V, F):
    """(charts, stretch, packing, folds) of xatlas's atlas, measured as nt.atlas's."""
    import xatlas

    atlas = xatlas.Atlas()
    atlas.add_mesh(V.astype(np.float32), F.astype(np.uint32))
    atlas.generate()
    vmapping, indices, uvs = atlas[0]
    UV = uvs.astype(float) * [atlas.width, atlas.height]  # in texels: the same scale on u and v
    FUV = indices.astype(np.int64)
    P = UV[FUV]
    e1, e2 = P[:, 1] - P[:, 0], P[:, 2] - P[:, 0]
    a = (e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]) / 2
    stretch = nt.distortion(V[vmapping.astype(np.int64)], FUV, UV).summary()["stretch_l2_mesh"]
    side = max(np.ptp(UV[:, 0]), np.ptp(UV[:, 1]))
    # a fold: a face turned against the others of its chart (xatlas mirrors some charts)
    import scipy.sparse as sp
    from scipy.sparse.csgraph import connected_components

    G = sp.coo_array((np.ones(FUV.size), (np.repeat(np.arange(len(FUV)), 3), FUV.ravel())))
    _, chart = connected_components((G @ G.T).tocsr(), directed=False)
    sign = np.sign(np.bincount(chart, weights=a))
    return atlas.chart_count, stretch, np.abs(a).sum() / side**2, int(np.sum(a * sign[chart] <= 0))


try:
    import xatlas  # noqa: F401

    live = True
except ImportError:
    live = False
print("xatlas is installed: measured now" if live else
      "xatlas is not installed: the figures stored from benchmarks/bench_atlas.py")
print(f"{'mesh':>8} | {'tool':>8} {'charts':>6} {'stretch':>8} {'packing':>8} {'folds':>6}")
for name, (V, F, A) in atlases.items():
    rows = {"nt": (A.charts, A.stretch, A.packing_efficiency, A.folds)}
    rows["xatlas"] = xatlas_figures(V, F) if live else STORED[name]["xatlas"]
    for tool, (charts, stretch, packing, folds) in rows.items():
        print(f"{name:>8} | {tool:>8} {charts:>6} {stretch:>8.4f} {packing:>8.2f} {folds:>6}")

# %% [markdown]
# On these meshes the atlas has fewer charts than xatlas's, a stretch no higher, and
# none of its faces folds. The packing goes both ways: xatlas packs the pig's 26 small
# charts tighter (0.60 against 0.57), the mushroom's 8 looser (0.51 against 0.60). The full
# table (six meshes, including the 35k-vertex closed bunny and a genus-2 surface, with
# the timings) is in benchmarks/README.md.
