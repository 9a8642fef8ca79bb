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
        subprocess.run([sys.executable, "-m", "pip", "install", "-q", source], check=True)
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
# alt: The cut graphs drawn in red on a torus, two loops around and through the hole, and a red cut path on the closed mushroom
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
plot_cut(Vm, Fm, Vmc, Fmc, Jm, fig.add_subplot(1, 2, 2, projection="3d"), elev=10, azim=-60)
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
# *(This section is written by the atlas part of the package: `nt.atlas` and the
# comparison with xatlas.)*
