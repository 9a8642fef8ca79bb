# ---
# jupyter:
#   jupytext:
#     formats: ipynb,py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#       format_version: '1.3'
#   kernelspec:
#     display_name: Python 3 (ipykernel)
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Mesh Parameterization
#
# This tour flattens a triangulated surface onto the plane with *linear* methods: the
# positions in the plane are harmonic functions on the mesh, fixed on the boundary.
# It follows the Numerical Tours "Mesh Parameterization" of Gabriel Peyré, step by step,
# with the computations done by the `nt_toolbox` package of this repository.
#
# A survey of mesh parameterization:
#
# * M. S. Floater and K. Hormann, *Surface Parameterization: a Tutorial and Survey*,
#   in Advances in Multiresolution for Geometric Modelling, pp. 157–186, Springer, 2005.
# * K. Hormann, K. Polthier and A. Sheffer, *Mesh Parameterization: Theory and Practice*,
#   SIGGRAPH Asia Course Notes, 2008.

# %% [markdown]
# **Setup.** From a checkout of the repository the package is imported from the folder
# above `tours/`; in Colab (or anywhere it is missing) it is installed first. Set
# `NT_TOOLBOX_SOURCE` to the address of this repository (a pip requirement such as
# `git+https://github.com/OWNER/REPO`) if it is not installed and not in a checkout.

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

try:  # Colab renders ipywidgets 8 only with its custom widget manager
    from google.colab import output

    output.enable_custom_widget_manager()
except ImportError:
    pass

# %%
import matplotlib.pyplot as plt
import numpy as np

import nt_toolbox as nt

# %matplotlib inline
plt.rcParams["figure.dpi"] = 80  # keeps the figures stored in the notebook small

# %% [markdown]
# ## The mesh
#
# A mesh is a set of $n$ vertices $x_i \in \mathbb{R}^3$ and $m$ triangular faces, each a
# triple of vertex indices. The tour writes them as matrices $X \in \mathbb{R}^{3\times n}$
# and $F \in \{1,\dots,n\}^{3\times m}$. The toolbox stores one row per element, as libigl
# and trimesh do: `V` has shape `(n, 3)` (so $X$ = `V.T`) and `F` has shape `(m, 3)` with
# 0-based indices.
#
# We load the head of Nefertiti. The data loader looks in the folder named by the
# environment variable `NT_TOOLBOX_DATA`, then in a user cache, and otherwise downloads
# the file from a pinned address and checks its SHA-256.

# %%
V, F = nt.load_mesh("nefertiti")
n, m = len(V), len(F)
print(f"{n} vertices, {m} faces")

# %% [markdown]
# Real meshes are often dirty: `check_mesh` names what would break the rest of the tour
# (unreferenced or duplicate vertices, non-manifold edges, inconsistent orientation,
# zero-area faces, more than one boundary...). Nefertiti is clean:

# %%
print(nt.check_mesh(V, F))

# %% [markdown]
# Flattening a surface onto a convex domain of the plane requires the topology of a disk:
# one connected piece with a single boundary curve and no handles (Euler characteristic
# $V - E + F = 1$). The boundary is the closed loop
# $B = (i_1, \dots, i_p)$ of vertices such that each edge $(i_k, i_{k+1})$ has a single
# adjacent face $(i_k, i_{k+1}, \ell)$.
#
# `boundary_loop` returns it starting at its smallest vertex index and oriented like the
# faces: each step $i_k \to i_{k+1}$ is an edge of its face in the face's own order. (A mesh
# that is not a disk gets an error that gives its number of boundary loops and its Euler
# characteristic.)

# %%
B = nt.boundary_loop(F)
p = len(B)
print(f"p = {p} boundary vertices, starting with {B[:6].tolist()}")
print(f"Euler characteristic: {nt.euler_characteristic(F)}")

# %% [markdown]
# The mesh, seen from the front, with its boundary in red.

# %%
# alt: Nefertiti's triangle mesh in 3D, a face mask, with its boundary loop drawn in red around the edge
fig = plt.figure(figsize=(5, 5))
ax = fig.add_subplot(projection="3d")
nt.plot_mesh(V, F, ax=ax)
nt.plot_boundary(V, B, ax=ax)
plt.show()

# %% [markdown]
# ## The conformal Laplacian
#
# The cotangent weights give an accurate discretisation of the Laplace–Beltrami operator;
# they were introduced as its linear finite-element approximation in
#
# * U. Pinkall and K. Polthier, *Computing Discrete Minimal Surfaces and their
#   Conjugates*, Experimental Mathematics 2(1):15–36, 1993.
#
# The weight matrix $W \in \mathbb{R}^{n\times n}$ is
# $$ W_{ij} = \begin{cases} \cot(\alpha_{ij}) + \cot(\beta_{ij}) & \text{if } i \sim j, \\
#    0 & \text{otherwise,} \end{cases} $$
# where $i \sim j$ means that $(i, j)$ is an edge of the mesh, and $\alpha_{ij} =
# \widehat{x_i x_k x_j}$, $\beta_{ij} = \widehat{x_i x_\ell x_j}$ are the angles opposite
# it in its two faces $(i, j, k)$ and $(i, j, \ell)$; a boundary edge has a single face and
# only the term $\cot(\alpha_{ij})$. (The finite-element stiffness matrix is
# $(D - W)/2 = L/2$, with the Laplacian $L$ below: its off-diagonal entries are $-W_{ij}/2$;
# the factor does not change the harmonic map.)
#
# Each angle $\alpha$ of each face thus contributes $\cot\alpha$ to the weight of the
# opposite edge. With $u, v \in \mathbb{R}^3$ the two edges leaving the corner,
# $\cot\alpha = \langle u, v\rangle / \|u \times v\|$, which needs no $\arccos$. The tour
# clamps each contribution below at $10^{-2}$ "to avoid degeneracy": obtuse angles have
# negative cotangents, and the clamp keeps all weights positive.
#
# First with the formula, looping over the three corners of all faces at once:

# %%
import scipy.sparse as sp

W_formula = sp.csr_array((n, n))
for k in range(3):
    i, j, l = F[:, k], F[:, (k + 1) % 3], F[:, (k + 2) % 3]
    u, v = V[j] - V[i], V[l] - V[i]
    cot = np.sum(u * v, axis=1) / np.linalg.norm(np.cross(u, v), axis=1)
    cot = np.maximum(cot, 1e-2)  # the tour's clamp
    W_formula += sp.csr_array((cot, (j, l)), shape=(n, n))
    W_formula += sp.csr_array((cot, (l, j)), shape=(n, n))

# %% [markdown]
# Then with the toolbox, which does the same, vectorised, with `clamp=1e-2` reproducing the
# tour's clamp (`clamp=None`, the default, gives the exact weights):

# %%
W = nt.cotangent_weights(V, F, clamp=1e-2)
gap = abs(W - W_formula).max() / abs(W).max()  # rounding: below 1e-15
print(f"equal to the formula up to rounding (relative gap < 1e-12): {gap < 1e-12}")
print(f"{W.nnz // 2} edges, weights in [{W.data.min():.3f}, {W.data.max():.3f}]")

# %% [markdown]
# The loop above is kept in the package beside its fast kernel, as
# `_cotangent_weights_reference` in
# [`nt_toolbox/operators.py`](../nt_toolbox/operators.py), and the tests hold the two
# together; the kernel itself (`corner_cotangents` in
# [`nt_toolbox/_geometry.py`](../nt_toolbox/_geometry.py)) computes the same
# $\cot = \langle u, v\rangle / \|u \times v\|$ one block of faces at a time.

# %% [markdown]
# The Laplacian is $L = D - W$ with $D = \mathrm{diag}_i\big(\sum_j W_{ij}\big)$. It is
# symmetric and each of its rows sums to zero (constant functions are harmonic).

# %%
L = nt.laplacian(W)
row_sums = abs(L.sum(axis=1)).max() / abs(L).max()  # rounding: below 1e-15
print(f"symmetric: {abs(L - L.T).max() == 0},  rows sum to zero up to rounding: {row_sums < 1e-12}")

# %% [markdown]
# ## Fixed-boundary harmonic parameterization
#
# A parameterization gives each vertex $i$ a position $y_i = (y_i^1, y_i^2) \in
# \mathbb{R}^2$. It is valid when the planar mesh with the same faces and the positions
# $y_i$ has no flipped triangle: all faces keep the same orientation in the plane.
#
# The linear method of this tour asks both coordinates to be harmonic inside the mesh and
# fixes them on the boundary (Dirichlet conditions):
# $$ \forall s \in \{1, 2\}, \quad \forall i \notin B, \quad (L y^s)_i = 0
#    \quad\text{and}\quad \forall j \in B, \quad y^s_j = z^s_j . $$
# With positive weights and boundary positions $z_j$ in order along a strictly convex
# polygon, the result is a valid parameterization: this is Tutte's theorem (1963),
# extended to any positive weights by Floater (1997, 2003). On a polygon with straight
# sides, such as the square below, it also needs that no interior edge joins two boundary
# vertices of the same side; otherwise a triangle can flatten to a segment.
#
# * W. T. Tutte, *How to Draw a Graph*, Proc. London Math. Soc. 13:743–768, 1963.
# * M. S. Floater, *Parametrization and Smooth Approximation of Surface Triangulations*,
#   Computer Aided Geometric Design 14(3):231–250, 1997.
# * M. S. Floater, *One-to-one Piecewise Linear Mappings over Triangulations*,
#   Mathematics of Computation 72(242):685–696, 2003.
#
# Here we place the boundary on the unit circle, $z_{i_k} = (\cos\theta_k, \sin\theta_k)$
# with $\theta_k = 2\pi (k - 1) / p$, counter-clockwise like the loop: the first vertex
# of the loop, `B[0]` in the code, goes to $(1, 0)$.

# %%
Z = nt.map_to_circle(V, B)

# %% [markdown]
# The tour solves $L_1 y^s = r^s$, where $L_1$ is $L$ with the rows of $B$ replaced by rows
# of the identity and $r^s$ holds $z^s$ on $B$ and zero elsewhere. `harmonic_map` solves
# the same equations but keeps everything sparse: splitting the vertices into interior
# ones $I$ and boundary ones $B$, the boundary values move to the right-hand side,
# $$ L_{II}\, y_I = - L_{IB}\, z , $$
# and the symmetric positive definite block $L_{II}$ is factored once for both
# coordinates.

# %%
# alt: The mesh flattened into the unit disk: the boundary vertices in red on the circle, B[0] larger at (1, 0), the interior triangles inside
UV_circle = nt.harmonic_map(L, B, Z)

fig, ax = plt.subplots(figsize=(5, 5))
nt.plot_parameterization(UV_circle, F, ax=ax, boundary=B)
ax.set_title("harmonic map on the circle ($B[0]$ marked)")
plt.show()

# %% [markdown]
# The face comes out upside down on the disk: the small triangles of the mouth are at the
# top, those of the eyes below. Nothing is wrong: which boundary vertex goes to angle 0 is
# an accident of the vertex numbering, and the same accident tilts the square below.

# %% [markdown]
# ## Parameterization on a square
#
# A square domain is what a *geometry image* needs: an image whose pixels store the
# positions of the surface.
#
# **Worked example 1.** Place the boundary on the square $[0, 1]^2$. Since $p = 34$ is not
# divisible by 4, take $q = \lfloor p / 4 \rfloor$ points on each of the first three sides,
# starting from the corners $(0, 0)$, $(1, 0)$ and $(1, 1)$, and the remaining $p - 3q$
# points on the fourth side, from $(0, 1)$ down to $(0, 0)$.

# %%
# alt: The boundary points placed on the unit square: red dots along its four sides, the first one circled at the corner (0, 0)
q = p // 4
t = np.arange(q) / q
t1 = np.arange(p - 3 * q) / (p - 3 * q)
Z_tour = np.column_stack([
    np.concatenate([t, np.ones(q), 1 - t, np.zeros(p - 3 * q)]),
    np.concatenate([np.zeros(q), t, np.ones(q), 1 - t1]),
])
Z = nt.map_to_square(V, B)
print(f"q = {q}: {q} points on three sides, {p - 3 * q} on the fourth;",
      f"same as the toolbox: {np.array_equal(Z, Z_tour)}")

fig, ax = plt.subplots(figsize=(4, 4))
ax.plot(*np.vstack([Z, Z[:1]]).T, "-", color="tab:blue", linewidth=2)
ax.plot(*Z.T, ".", color="red", markersize=10)
ax.plot(*Z[0], "o", color="red", markersize=12, fillstyle="none")
ax.set_aspect("equal")
ax.set_axis_off()
ax.set_title(f"p = {p} boundary points on the square")
plt.show()

# %% [markdown]
# **Worked example 2.** The harmonic map with this boundary. The interior block $L_{II}$
# does not depend on the boundary positions, so a `HarmonicSolver` factors it once and
# then solves for any placement of $B$ at the cost of two triangular solves per
# coordinate.

# %%
# alt: The mesh flattened onto the unit square, the boundary vertices in red on its sides; the face comes out tilted
solver = nt.HarmonicSolver(L, B)
UV_square = solver.solve(Z)

fig, ax = plt.subplots(figsize=(5, 5))
nt.plot_parameterization(UV_square, F, ax=ax, boundary=B)
ax.set_title("harmonic map on the square")
plt.show()

# %% [markdown]
# **Worked example 3.** The face comes out tilted: which boundary vertex goes to the corner
# $(0, 0)$ is an accident of the vertex numbering. Shifting the assignment by $\delta$, so
# that vertex $B[(k + \delta) \bmod p]$ takes the position of $k$ (`shift=delta`, i.e.
# `np.roll(Z, delta, axis=0)`), rotates the face inside the square.
#
# To choose $\delta$ we follow three landmark vertices of the mesh, at the centres of the
# eyes and of the mouth, and measure the slope of the line through the eyes for every
# shift.

# %%
marks = nt.mesh_landmarks("nefertiti")  # left eye, right eye, mouth (vertex indices)
angles = np.array([nt.eye_angle(solver.solve(nt.map_to_square(V, B, shift=d)), marks)
                   for d in range(p)])
upright = [d for d in range(p) if abs(angles[d]) < 90]  # left eye on the left
delta = min(upright, key=lambda d: abs(angles[d]))
print(f"delta = {delta}: eye line at {angles[delta]:+.1f} degrees")

# %% [markdown]
# With our loop (starting at vertex 0, oriented like the faces) the eyes are nearly
# horizontal (+3.1°)
# for $\delta = 5$: vertex $B[5]$ goes to the corner $(0, 0)$. (The original tour, with
# 1-based indices and its own boundary loop, writes `delta = 6`; the value depends on where
# the loop starts and which way it runs, which is why ours is stated.)

# %%
# alt: Two square maps side by side: on the left, no shift, the eyes-mouth triangle tilted; on the right, shifted by delta, the eye line nearly horizontal. A black square marks the vertex at the corner (0, 0)
UV_shift = solver.solve(nt.map_to_square(V, B, shift=delta))

fig, axes = plt.subplots(1, 2, figsize=(9, 4.5))
for ax, uv, d in [(axes[0], UV_square, 0), (axes[1], UV_shift, delta)]:
    nt.plot_parameterization(uv, F, ax=ax, boundary=B)
    eyes, = ax.plot(*uv[np.append(marks, marks[0])].T, ".-", color="crimson", linewidth=2,
                    markersize=10)
    # a hollow square, so that B[0]'s red dot stays visible inside it when d = 0
    corner, = ax.plot(*uv[B[d]], "s", color="black", markerfacecolor="none", markersize=13,
                      markeredgewidth=2)
    start, = ax.plot([], [], "o", color="red", markersize=9)
    if d == 0:  # one vertex, one entry
        handles, labels = [(start, corner)], ["$B[0]$: start of the loop, at (0, 0)"]
    else:
        handles, labels = [start, corner], ["$B[0]$, start of the loop", f"$B[{d}]$, at (0, 0)"]
    ax.legend([eyes, *handles], ["eyes, mouth", *labels], loc="upper center",
              bbox_to_anchor=(0.5, 0.0), ncol=1, frameon=False)
    ax.set_title(rf"$\delta = {d}$: eye line at {nt.eye_angle(uv, marks):+.1f}°")
plt.show()

# %% [markdown]
# **Try it.** Move the slider: each position re-solves the harmonic map with the
# factorization computed above (only the right-hand side changes) and maps the face
# texture through it. The texture is not re-aligned here, so you see what the shift does.
# The 3D view above the figure turns with the mouse while the slider moves (drag to turn,
# wheel to zoom, right button to pan): each step sends it the new texture coordinates only.
# Without a live kernel (or without `anywidget`) you see the still picture instead.

# %%
# NBVAL_IGNORE_OUTPUT
# (what a widget shows depends on the front end)
# alt: The textured mesh at the chosen shift, with the boundary shift slider below it
texture = nt.load_texture("astronaut")
explorer = nt.ShiftExplorer(V, F, B, solver, texture, landmarks=marks)
try:
    box = explorer.widget(value=delta, view3d=True, height=360)
except ImportError:  # no ipywidgets: the picture at delta, without the slider
    from IPython.display import Image

    explorer.update(delta)
    box = Image(explorer.png())
box

# %% [markdown]
# ## Examine the distortion
#
# The original tour ends with "examine the resulting distortion" but never measures it.
# A parameterization is affine on each triangle: written in an orthonormal frame of the
# triangle's plane, it is $x \mapsto J x + t$ with a $2\times 2$ Jacobian $J$ per face. The
# singular values $\sigma_1 \ge \sigma_2 \ge 0$ of $J$ say how the triangle is deformed: a
# small circle on the surface becomes an ellipse of semi-axes $\sigma_1$ and $\sigma_2$ in
# the plane. Per face:
#
# * **conformal distortion** $\sigma_1/\sigma_2 \ge 1$, equal to 1 when angles are kept;
# * **area distortion** $\sigma_1\sigma_2 = |\det J|$, divided by the global ratio
#   $\sum \text{UV areas} / \sum \text{3D areas}$: flattening onto the unit disk or square
#   shrinks the whole face by a factor that says nothing about quality, so 1 means "area
#   kept up to that scale";
# * the **stretch** of Sander et al., $L^2 = \sqrt{(\sigma_1^{-2} + \sigma_2^{-2})/2}$ and
#   $L^\infty = 1/\sigma_2$ (how much a texture is stretched on the surface), and the
#   **symmetric Dirichlet energy** $\sigma_1^2 + \sigma_1^{-2} + \sigma_2^2 + \sigma_2^{-2}$
#   (4 at an isometry, more otherwise), both after the same global rescaling;
# * the **angle error** $|\theta^{UV} - \theta^{3D}|$ at each corner, and whether the
#   triangle is **flipped** ($\det J < 0$).
#
# `nt.distortion(V, F, UV)` computes them for all faces at once, in closed form; its
# `summary()` weights each face by its area on the surface.
#
# * P. V. Sander, J. Snyder, S. J. Gortler and H. Hoppe, *Texture Mapping Progressive
#   Meshes*, SIGGRAPH 2001.
# * J. Smith and S. Schaefer, *Bijective Parameterization with Free Boundaries*, SIGGRAPH
#   2015.

# %%
shifted = f"square, δ = {delta}"
dist = {"circle": nt.distortion(V, F, UV_circle),
        "square": nt.distortion(V, F, UV_square),
        shifted: nt.distortion(V, F, UV_shift)}
print(nt.distortion_table(dist))

# %% [markdown]
# No triangle is flipped, and the circle keeps angles best: on average a small circle on
# the surface becomes an ellipse of aspect ratio 1.37 on the disk, 1.6 on the square. The
# area-weighted mean of the area distortion is 1 by construction, so the table gives its
# range instead: on every map some triangles shrink by a factor of about 3 and others
# grow by 2.5 to 3.5.
#
# **Where the boundary forces area distortion.** The colours use a log scale, white at 1:
# blue triangles are shrunk in the plane, red ones enlarged (the scale stops at the 99th
# percentile; the arrows of the colour bar say that a few faces go beyond).

# %%
# alt: Area distortion of the circle map, coloured on the surface and in the disk: blue where faces shrink (the nose most), red where they grow (towards the boundary)
nt.plot_distortion(V, F, UV_circle, measure="area")
plt.show()

# %% [markdown]
# **Turn it.** The same colours on the surface in 3D, for each map and each measure:
# choose them above the view, drag to turn it.

# %%
# NBVAL_IGNORE_OUTPUT
# (what a widget shows depends on the front end)
# alt: Still picture of the 3D view: the face and its circle map coloured by area distortion, red where the map spreads a triangle, blue where it squeezes it, the nose dark blue
try:
    box = nt.distortion_view(V, F, {"circle": UV_circle, "square": UV_square, shifted: UV_shift},
                             measure="area", height=360)
except ImportError as err:  # no ipywidgets: the figures of this section are the still pictures
    box = print(err)
box

# %% [markdown]
# With its boundary nailed to the circle, the map is not free to give each part of the
# surface the room it needs. The middle of the face bulges out, so it has more area than
# the middle of a flat disk: the nose is squeezed to a third of its share of the disk,
# while the sides of the head, along the boundary, are spread out. Grouping the faces by
# their distance, in edges, to the boundary:

# %%
E = nt.edges(F)
ring = np.full(len(V), -1)
ring[B] = 0
while (ring < 0).any():  # breadth-first, one ring of vertices at a time
    front = np.isin(E, np.flatnonzero(ring == ring.max())).any(axis=1)
    reached = np.unique(E[front])
    ring[reached[ring[reached] < 0]] = ring.max() + 1
face_ring = ring[F].min(axis=1)

d = dist["circle"]
print("ring  share of the surface  area distortion (geometric mean)")
for r in range(face_ring.max() + 1):
    f = face_ring == r
    w = d.area_3d[f]
    print(f"{r:>4}  {w.sum() / d.area_3d.sum():>20.0%}  "
          f"{np.exp(w @ np.log(d.area[f]) / w.sum()):>12.2f}")

# %% [markdown]
# The outer ring gets 14% more than its share of the domain, the four innermost rings (the
# middle of the face, around the nose) 15 to 27% less: the map pushes area out towards the
# boundary.
#
# **Why the square's corners concentrate angle distortion.** Conformal distortion now, on
# the circle and on the shifted square, with the same colour scale.

# %%
# alt: Conformal distortion of the circle map, coloured on the surface and in the disk
# alt: Conformal distortion of the shifted square map, coloured on the surface and in the square
for name, uv in [("circle", UV_circle), (shifted, UV_shift)]:
    out = nt.plot_distortion(V, F, uv, measure="conformal", vmax=7)
    out["mesh"].axes.set_title(f"{name}, on the surface", fontsize=10)
    plt.show()

# %% [markdown]
# On both maps the worst triangles touch the boundary. The square adds its corners: the
# boundary of the surface is a smooth curve, so the angles of the faces around a boundary
# vertex add up to about 180° (printed below), and at a corner of the square they must
# fit in 90°. The
# triangles there are flattened to about half their angles. Measuring the angle sum at the
# four corner vertices, and the distortion of the faces that touch them:

# %%
def corner_angles(P):
    """Angle at each corner of each triangle; P is (m, 3, 3)."""
    u = np.roll(P, -1, axis=1) - P  # corner k -> k + 1
    v = np.roll(P, -2, axis=1) - P  # corner k -> k + 2
    return np.arctan2(np.linalg.norm(np.cross(u, v), axis=2), np.einsum("fkd,fkd->fk", u, v))


angle_sum = np.degrees(np.bincount(F.ravel(), corner_angles(V[F]).ravel(), minlength=len(V)))
print(f"angle sum at boundary vertices: {angle_sum[B].min():.0f} to {angle_sum[B].max():.0f}"
      f" degrees, median {np.median(angle_sum[B]):.0f}")
for name, shift in [("square", 0), (shifted, delta)]:
    corners = B[(np.arange(4) * q + shift) % p]  # vertex B[(k + shift) % p] goes to k
    d = dist[name]
    near = np.isin(F, corners).any(axis=1)
    w = d.area_3d
    print(f"\n{name}: corners at vertices {corners.tolist()}, angle sums "
          + ", ".join(f"{a:.0f}" for a in angle_sum[corners]) + " degrees")
    print(f"  faces touching a corner: {w[near].sum() / w.sum():.1%} of the surface")
    print(f"  conformal distortion {w[near] @ d.conformal[near] / w[near].sum():.2f} there, "
          f"{w[~near] @ d.conformal[~near] / w[~near].sum():.2f} elsewhere")
    print(f"  angle error {np.degrees(d.angle_error[near]).mean():.0f} degrees there, "
          f"{np.degrees(d.angle_error[~near]).mean():.0f} elsewhere")

# %% [markdown]
# The faces touching a corner cover only 3 to 5% of the surface, but their conformal
# distortion is about twice that of the rest, and their angles are off by 26 to 33° against
# 10 to 11° elsewhere. The shift that levels the eyes puts a corner on the vertex with 219° of
# angle around it, which costs a little more (mean conformal distortion 1.64 instead of
# 1.62). The histograms, weighted by area, show the whole distribution: the circle's is
# narrow, the squares' have a long tail.

# %%
# alt: Histograms of the conformal and of the area distortion over the faces, for the maps on the circle and on the square
fig, axes = plt.subplots(1, 2, figsize=(11, 3.5))
nt.plot_distortion_histogram(dist, measure="conformal", ax=axes[0])
nt.plot_distortion_histogram(dist, measure="area", ax=axes[1])
plt.show()

# %% [markdown]
# A checkerboard mapped through each parameterization shows the same at a glance:
# squares stay square where the map is conformal and keep their size where it preserves
# area. On the square map, look at the cheeks and the chin, near the corners.

# %%
# alt: A checkerboard texture mapped on the mesh through the circle, square and shifted square maps
fig, axes = plt.subplots(1, 3, figsize=(12, 4.5))
for ax, (name, uv) in zip(axes, [("circle", UV_circle), ("square", UV_square),
                                 (shifted, UV_shift)]):
    nt.plot_checkerboard(V, F, uv, ax=ax, size=400)
    ax.set_title(name)
plt.show()

# %% [markdown]
# **What clamping the cotangent weights costs, and what it buys.** The tour clamps each
# angle's contribution $\cot\alpha$ to at least $10^{-2}$. The exact cotangent weights are
# those of the linear finite-element Laplacian, so among maps with this boundary their
# harmonic map minimises the Dirichlet energy, which is the conformal energy up to the
# (fixed) area of the image. But an obtuse angle has a negative cotangent: since
# $\cot\alpha + \cot\beta = \sin(\alpha + \beta) / (\sin\alpha \sin\beta)$, an interior
# edge gets a negative weight when its two opposite angles add up to more than 180°, and a
# boundary edge when its single opposite angle is obtuse. Tutte's and Floater's theorems,
# which guarantee that no triangle flips, need positive weights. Compare both:

# %%
W_exact = nt.cotangent_weights(V, F)
changed = (abs(W - W_exact).data > 1e-12).sum() // 2
print(f"exact weights: {(W_exact.data < 0).sum() // 2} of {W_exact.nnz // 2} edges negative,"
      f" smallest {W_exact.data.min():.2f};  clamped: {changed} edges changed,"
      f" smallest {W.data.min():.2f}")
solver_exact = nt.HarmonicSolver(nt.laplacian(W_exact), B)
exact = {"circle": solver_exact.solve(nt.map_to_circle(V, B)),
         shifted: solver_exact.solve(nt.map_to_square(V, B, shift=delta))}
compare = {"circle, clamp": dist["circle"],
           "circle, exact": nt.distortion(V, F, exact["circle"]),
           "δ-square, clamp": dist[shifted],
           "δ-square, exact": nt.distortion(V, F, exact[shifted])}
print(nt.distortion_table(compare))

# %% [markdown]
# On Nefertiti, 43 of the 860 edges have a negative exact weight. Clamping each angle's
# cotangent at $10^{-2}$ changes 135 edge weights: the 43 negative ones and every other edge
# opposite an angle of more than 89.4° (where $\cot\alpha < 10^{-2}$). It costs 2 to 3% of
# conformality: the mean conformal
# distortion goes from 1.33 to 1.37 on the circle and from 1.61 to 1.64 on the shifted
# square, the mean angle error from 7.7° to 8.5° and from 11.8° to 12.5°, and the mesh
# stretch rises by about 1%. What it buys is a guarantee, not a margin: here the exact
# weights flip nothing either, and their most shrunk triangle even keeps more of its area
# (0.35 against 0.30).
# But with negative weights nothing forbids a fold on another mesh, while with clamped
# weights and a strictly convex boundary (the circle), Floater's theorem rules it out on
# every mesh.

# %% [markdown]
# ## Re-aligning the texture
#
# To map a real image onto the surface, the image itself must be aligned with the
# parameterization: its eyes and mouth must land where the mesh's eyes and mouth are in
# the parameter domain. The tour used Lena; we use the face of astronaut Eileen Collins
# (NASA, public domain), which ships with scikit-image.
#
# First, the texture mapped as it is, through the square parameterization with the eyes
# horizontal. Texture coordinates follow the OBJ convention: $(0, 0)$ is the bottom-left
# corner of the image and $(1, 1)$ its top-right corner.

# %%
# alt: The astronaut photo mapped on the mesh as it is, not aligned: its eyes and mouth miss the mesh's
fig, ax = plt.subplots(figsize=(4.5, 4.5))
nt.plot_textured_mesh(V, F, UV_shift, texture, ax=ax)
ax.set_title("texture not aligned")
plt.show()

# %% [markdown]
# The positions $(u_1, u_2, u_3)$ of the eyes and the mouth in the texture, in pixels
# (row, column), measured on the image:

# %%
# alt: The astronaut photo with yellow markers on the left eye, the right eye and the mouth
src = nt.texture_landmarks("astronaut")
print(np.round(src, 1))

fig, ax = plt.subplots(figsize=(5, 5))
nt.plot_image_landmarks(texture, src, ax=ax, labels=["left eye", "right eye", "mouth"],
                        color="yellow")
plt.show()

# %% [markdown]
# ("Left" and "right" as seen in the picture, as on the mesh's front view: the eye on the
# left of the image is the astronaut's right eye.)

# %% [markdown]
# The positions $(v_1, v_2, v_3)$ of the same features in the parameter domain are those
# of the landmark vertices, converted to pixels of an image covering $[0, 1]^2$:

# %%
# alt: The square map with a red triangle joining the two eyes and the mouth of the mesh
dst = nt.uv_to_pixel(UV_shift[marks], texture.shape)
print(np.round(dst, 1))

fig, ax = plt.subplots(figsize=(4.5, 4.5))
nt.plot_parameterization(UV_shift, F, ax=ax)
ax.plot(*UV_shift[np.append(marks, marks[0])].T, ".-", color="crimson", linewidth=2,
        markersize=12)
ax.set_title("landmarks on the parameter domain")
plt.show()

# %% [markdown]
# The affine map $T(x) = A x + t$ with $T(u_k) = v_k$ for $k = 1, 2, 3$ (six equations, six
# unknowns; with more landmarks it would be fitted by least squares), acting on (row,
# column) pixel coordinates, is applied to the image: the warped image takes at each pixel
# $q$ the colour of the texture at $T^{-1}(q)$, so what was at $u_k$ appears at $v_k$. The
# function keeps the tour's name, `image_similitude`, but the map is a general affine one
# (`kind="similarity"` restricts it to rotation, scale and translation); `fit_affine`
# returns $A$ and $t$.

# %%
texture_aligned = nt.image_similitude(texture, src, dst)
A, t = nt.fit_affine(src, dst)
print("A =", np.round(A, 3).tolist(), " t =", np.round(t, 1).tolist())

# %% [markdown]
# The parameter domain over the warped texture: the red triangle of the mesh's landmarks
# now sits on the eyes and the mouth of the image.

# %%
# alt: The warped photo under the square map's white triangles: the red triangle of the mesh's landmarks sits on the photo's eyes and mouth
fig, ax = plt.subplots(figsize=(5, 5))
nt.plot_parameterization(UV_shift, F, ax=ax, texture=texture_aligned, color="white",
                         linewidth=0.5)
ax.plot(*UV_shift[np.append(marks, marks[0])].T, ".-", color="red", linewidth=2,
        markersize=12)
ax.set_xlim(0, 1)
ax.set_ylim(0, 1)
plt.show()

# %% [markdown]
# And the textured mesh. Each pixel shows the nearest of the triangles that cover it
# (a depth buffer resolves what is hidden); its texture coordinates are interpolated in that
# triangle and the texture is sampled there at its own resolution, then shaded by the
# surface normal.

# %%
# alt: The textured mesh, front view and a three-quarter view from her left: the astronaut's eyes and smile lie on Nefertiti's eyes and mouth
fig, axes = plt.subplots(1, 2, figsize=(9, 4.5))
nt.plot_textured_mesh(V, F, UV_shift, texture_aligned, ax=axes[0])
axes[0].set_title("front")
# the front view turned by 60 degrees about the vertical axis of the picture
nt.plot_textured_mesh(V, F, UV_shift, texture_aligned, ax=axes[1], elev=30, azim=0, roll=90)
axes[1].set_title("three-quarter view from her left")
plt.show()

# %% [markdown]
# ## Geometry images
#
# The square boundary is what makes the next step possible. Once the mesh is
# mapped onto $[0,1]^2$, the surface can be *resampled on a regular grid* of
# the square: sample $(r, c)$ of an $s \times s$ image stores the 3D point
# whose parameter is $(u, v) = \big(c/(s-1),\ 1 - r/(s-1)\big)$. This array of
# positions is a **geometry image** (Gu, Gortler & Hoppe 2002): an ordinary
# image whose three channels are $x, y, z$ instead of red, green and blue, so
# it can be stored, compressed and filtered with image tools. The border of
# the image is the boundary of the mesh.
#
# `nt.geometry_image` rasterizes the triangles of `UV_shift` at the sample
# points and interpolates the positions with barycentric coordinates;
# `nt.mesh_from_geometry_image` joins each $2 \times 2$ block of samples into
# two triangles, giving a regular mesh of $s^2$ vertices and $2(s-1)^2$ faces.

# %%
# alt: The 64 x 64 geometry image: its x, y and z channels in false colour, and the three as red, green and blue
size = 64
G = nt.geometry_image(V, F, UV_shift, size)
lo, hi = G.reshape(-1, 3).min(0), G.reshape(-1, 3).max(0)

fig, axes = plt.subplots(1, 4, figsize=(13, 3.6))
for k, name in enumerate("xyz"):
    axes[k].imshow(G[..., k], cmap="viridis")
    axes[k].set_title(f"{name} channel")
axes[3].imshow((G - lo) / (hi - lo))
axes[3].set_title("(x, y, z) as (red, green, blue)")
for ax in axes:
    ax.set_axis_off()
fig.tight_layout()
plt.show()

# %% [markdown]
# Rebuilding the surface from a coarse and a finer geometry image: the regular
# grid of the square becomes a grid on the face, sparser where the harmonic map
# shrinks the surface (the nose, squeezed into a small part of the square) and
# denser where it expands it.

# %%
# alt: The input mesh beside the meshes rebuilt from 16 x 16 and 32 x 32 geometry images: three 3D views
fig = plt.figure(figsize=(12, 4.4))
ax = fig.add_subplot(1, 3, 1, projection="3d")
nt.plot_mesh(V, F, ax=ax)
ax.set_title(f"input: {len(F)} faces")
for i, s in enumerate([16, 32]):
    Vg, Fg = nt.mesh_from_geometry_image(nt.geometry_image(V, F, UV_shift, s))
    ax = fig.add_subplot(1, 3, i + 2, projection="3d")
    nt.plot_mesh(Vg, Fg, ax=ax)
    ax.set_title(f"geometry image {s} x {s}: {len(Fg)} faces")
fig.subplots_adjust(left=0, right=1, bottom=0, top=0.9, wspace=0)
plt.show()

# %% [markdown]
# How close is the rebuilt surface? `nt.geometry_image_error` samples points
# on both surfaces and measures their exact distance to the other one: an
# estimate (from below) of the Hausdorff distance, the worst point, and the root
# mean square (RMS). Sampling a smooth surface with a grid of step $h$ makes an
# error of order $h^2$ (slope $-2$ below). Here the RMS error falls by about 3
# each time the size doubles (slope about $-1.5$): the input is itself
# piecewise flat, and along its creases, which no grid follows, the error is
# of order $h$ on a band of width $h$. The Hausdorff distance sits on such a
# crease and falls about as $h$ (slope $-1$); the regions the map squeezes
# most, such as the nose, set its constant.

# %%
# alt: Log-log plot of the Hausdorff and RMS reconstruction errors against the geometry image size, beside dashed and dotted reference lines of slopes -2 and -1
err = nt.geometry_image_error(V, F, UV_shift, [8, 16, 32, 64, 128], samples=5000)
rel_h = err["hausdorff"] / err["diagonal"]
rel_rms = err["rms"] / err["diagonal"]
for s, h, r in zip(err["size"], rel_h, rel_rms):
    print(f"size {s:4d}   Hausdorff {h:.1e}   RMS {r:.1e}   (fraction of the bounding-box diagonal)")

fig, ax = plt.subplots(figsize=(4.5, 3.5))
ax.loglog(err["size"], rel_h, "o-", label="Hausdorff")
ax.loglog(err["size"], rel_rms, "s-", label="RMS")
ax.loglog(err["size"], rel_rms[0] * (err["size"][0] / err["size"]) ** 2, "k--", lw=0.8, label="slope -2")
ax.loglog(err["size"], rel_h[0] * (err["size"][0] / err["size"]), "k:", lw=0.8, label="slope -1")
ax.set_xticks(err["size"], [str(s) for s in err["size"]])
ax.minorticks_off()
ax.set_xlabel("geometry image size s")
ax.set_ylabel("error / bounding-box diagonal")
ax.legend()
fig.tight_layout()
plt.show()
