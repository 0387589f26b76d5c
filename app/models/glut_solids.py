"""GLUT's solids as Meshes with freeglut 3.4's exact geometry (Debian's libglut3.12 is freeglut 3.4.0).

freeglut 3.x in a compatibility context fills float32 vertex and normal arrays and draws them with
glDrawArrays / glDrawElements: the sphere, cone and torus as one GL_TRIANGLE_STRIP per stack (per side
for the torus), the polyhedra as separate GL_TRIANGLES with a copy of every vertex per face (quads
and pentagons fanned into triangles), the teapot as GL_TRIANGLES over Bezier patches. Every value
here is computed the way freeglut computes it, in float32 (sines and cosines in double, then rounded,
as freeglut calls sin() on a float argument), so that the emulation gets the very same vertices and
normals and therefore the same pixels as native freeglut. Positions and normals are stored as float64
holding those float32 values.

Smooth (per-vertex normals of the curved surface): sphere, cone, torus, teapot. Flat (one normal per
face, every corner duplicated): cube, tetrahedron, octahedron, dodecahedron, icosahedron — the lecture
says only glutSolidCube is flat (page 98), but freeglut gives every Platonic solid face normals too.

Every generator is cached per parameter set and returns a read-only Mesh.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

from app.models import teapot
from app.models.mesh import GL_LINE_LOOP, GL_LINE_STRIP, GL_LINES, GL_TRIANGLE_STRIP, GL_TRIANGLES, Mesh

f32 = np.float32
# freeglut's M_PI, rounded to float where it is used: (GLfloat)M_PI.
_PI_F = f32(math.pi)


def _circle_table(n: int, half_circle: bool) -> tuple[np.ndarray, np.ndarray]:
    """freeglut's fghCircleTable: |n|+1 samples of sin and cos; a negative n walks the circle backwards.

    The step is computed in float, each sample as sin(step * i) in double rounded to float; the last
    sample is the first again (full circle) or exactly (0, -1) (half circle), never a computed one.
    """
    size = abs(n)
    angle = f32(f32(1 if half_circle else 2) * _PI_F) / f32(1 if n == 0 else n)
    sines = np.zeros(size + 1, np.float32)
    cosines = np.zeros(size + 1, np.float32)
    cosines[0] = 1.0
    for i in range(1, size):
        step = float(f32(angle * f32(i)))
        sines[i] = math.sin(step)
        cosines[i] = math.cos(step)
    if half_circle:
        sines[size], cosines[size] = 0.0, -1.0
    else:
        sines[size], cosines[size] = sines[0], cosines[0]
    return sines, cosines


def _indices(values) -> np.ndarray:
    return np.asarray(values, np.int64)


# -- sphere ---------------------------------------------------------------------------------------


def _sphere_arrays(radius: float, slices: int, stacks: int):
    """Top pole, stacks-1 rings of `slices` vertices from the top down, bottom pole (fghGenerateSphere)."""
    r = f32(radius)
    sin1, cos1 = _circle_table(-slices, False)
    sin2, cos2 = _circle_table(stacks, True)
    rings = np.arange(1, stacks)
    x = cos1[None, :slices] * sin2[rings, None]  # float32 products, as freeglut's GLfloat x, y, z
    y = sin1[None, :slices] * sin2[rings, None]
    z = np.broadcast_to(cos2[rings, None], x.shape)
    unit = np.stack([x, y, z], axis=-1).reshape(-1, 3)
    normals = np.concatenate([[[0, 0, 1]], unit, [[0, 0, -1]]]).astype(np.float32)
    positions = np.concatenate([[[0, 0, r]], unit * r, [[0, 0, -r]]]).astype(np.float32)
    return positions, normals


@lru_cache(maxsize=64)
def solid_sphere(radius: float = 1.0, slices: int = 16, stacks: int = 16) -> Mesh:
    """glutSolidSphere: one triangle strip per stack; the pole stacks are strips through the pole."""
    if slices == 0 or stacks < 2:
        return Mesh(np.zeros((0, 3)), np.zeros((0, 3)), (), name="sphere")
    positions, normals = _sphere_arrays(radius, slices, stacks)
    last = len(positions) - 1
    ring = np.arange(slices + 1) % slices  # j = 0..slices-1, then the first again to close the strip
    draws = [(GL_TRIANGLE_STRIP, np.stack([1 + ring, np.zeros_like(ring)], axis=1).ravel())]
    for i in range(stacks - 2):
        offset = 1 + i * slices
        draws.append((GL_TRIANGLE_STRIP, np.stack([offset + slices + ring, offset + ring], axis=1).ravel()))
    offset = 1 + (stacks - 2) * slices
    draws.append((GL_TRIANGLE_STRIP, np.stack([np.full_like(ring, last), offset + ring], axis=1).ravel()))
    return Mesh(positions, normals, tuple(draws), smooth=True, name="sphere", convex=True)


@lru_cache(maxsize=64)
def wire_sphere(radius: float = 1.0, slices: int = 16, stacks: int = 16) -> Mesh:
    """glutWireSphere: a line strip pole to pole per slice, then a line loop per ring."""
    if slices == 0 or stacks < 2:
        return Mesh(np.zeros((0, 3)), np.zeros((0, 3)), (), name="sphere")
    positions, normals = _sphere_arrays(radius, slices, stacks)
    last = len(positions) - 1
    draws = [
        (GL_LINE_STRIP, _indices([0, *(1 + i + np.arange(stacks - 1) * slices), last])) for i in range(slices)
    ]
    draws += [(GL_LINE_LOOP, 1 + i * slices + np.arange(slices)) for i in range(stacks - 1)]
    return Mesh(positions, normals, tuple(draws), smooth=True, name="sphere")


# -- cone -----------------------------------------------------------------------------------------


def _cone_arrays(base: float, height: float, slices: int, stacks: int):
    """Base centre, the base ring again with the base's normal, then stacks+1 side rings (fghGenerateCone)."""
    base, height = f32(base), f32(height)
    sin, cos = _circle_table(-slices, False)
    z_step = f32(height / f32(stacks if stacks > 0 else 1))
    r_step = f32(base / f32(stacks if stacks > 0 else 1))
    hypotenuse = math.sqrt(float(f32(f32(height * height) + f32(base * base))))
    cos_n = f32(float(height) / hypotenuse)
    sin_n = f32(float(base) / hypotenuse)
    positions = [[0.0, 0.0, 0.0]]
    normals = [[0.0, 0.0, -1.0]]
    positions += [[cos[j] * base, sin[j] * base, 0.0] for j in range(slices)]
    normals += [[0.0, 0.0, -1.0]] * slices
    z, r = f32(0.0), base
    for _ in range(stacks + 1):
        positions += [[cos[j] * r, sin[j] * r, z] for j in range(slices)]
        normals += [[cos[j] * cos_n, sin[j] * cos_n, sin_n] for j in range(slices)]
        z = f32(z + z_step)  # accumulated in float, as freeglut steps z and r
        r = f32(r - r_step)
    return np.array(positions, np.float32), np.array(normals, np.float32)


@lru_cache(maxsize=64)
def solid_cone(base: float = 1.0, height: float = 1.0, slices: int = 16, stacks: int = 16) -> Mesh:
    """glutSolidCone: a strip fanning the base disc around its centre, then one strip per stack."""
    if slices == 0 or stacks < 1:
        return Mesh(np.zeros((0, 3)), np.zeros((0, 3)), (), name="cone")
    positions, normals = _cone_arrays(base, height, slices, stacks)
    ring = np.arange(slices + 1) % slices
    draws = [(GL_TRIANGLE_STRIP, np.stack([np.zeros_like(ring), 1 + ring], axis=1).ravel())]
    for i in range(stacks):
        offset = 1 + (i + 1) * slices
        draws.append((GL_TRIANGLE_STRIP, np.stack([offset + ring, offset + slices + ring], axis=1).ravel()))
    return Mesh(positions, normals, tuple(draws), smooth=True, name="cone", convex=True)


@lru_cache(maxsize=64)
def wire_cone(base: float = 1.0, height: float = 1.0, slices: int = 16, stacks: int = 16) -> Mesh:
    """glutWireCone: one GL_LINES draw base-to-apex per slice, then a line loop per stack ring."""
    if slices == 0 or stacks < 1:
        return Mesh(np.zeros((0, 3)), np.zeros((0, 3)), (), name="cone")
    positions, normals = _cone_arrays(base, height, slices, stacks)
    j = np.arange(slices)
    lines = np.stack([1 + j + slices, 1 + j + (stacks + 1) * slices], axis=1).ravel()
    draws = [(GL_LINES, lines)]
    draws += [(GL_LINE_LOOP, 1 + (i + 1) * slices + j) for i in range(stacks)]
    return Mesh(positions, normals, tuple(draws), smooth=True, name="cone")


# -- torus ----------------------------------------------------------------------------------------


def _torus_arrays(inner: float, outer: float, sides: int, rings: int):
    """Ring-major grid: vertex j*sides + i is side i of ring j (fghGenerateTorus)."""
    inner, outer = f32(inner), f32(outer)
    sin_psi, cos_psi = _circle_table(rings, False)
    sin_phi, cos_phi = _circle_table(-sides, False)
    cp, sp = cos_psi[:rings, None], sin_psi[:rings, None]
    cf, sf = cos_phi[None, :sides], sin_phi[None, :sides]
    tube = outer + cf * inner  # float32 throughout, in freeglut's order of operations
    shape = (rings, sides)
    positions = np.stack([cp * tube, sp * tube, np.broadcast_to(sf * inner, shape)], axis=-1)
    normals = np.stack([cp * cf, sp * cf, np.broadcast_to(sf, shape)], axis=-1)
    return positions.reshape(-1, 3), normals.reshape(-1, 3)


@lru_cache(maxsize=64)
def solid_torus(inner: float = 0.25, outer: float = 1.0, sides: int = 16, rings: int = 16) -> Mesh:
    """glutSolidTorus(innerRadius, outerRadius, nsides, rings): one strip per side, around all rings."""
    if sides < 2 or rings < 2:
        return Mesh(np.zeros((0, 3)), np.zeros((0, 3)), (), name="torus")
    positions, normals = _torus_arrays(inner, outer, sides, rings)
    draws = []
    ring = np.arange(rings + 1) % rings
    for i in range(sides):
        step = 1 if i < sides - 1 else -i  # the last side's neighbour is side 0
        first = ring * sides + i
        draws.append((GL_TRIANGLE_STRIP, np.stack([first, first + step], axis=1).ravel()))
    return Mesh(positions, normals, tuple(draws), smooth=True, name="torus")


@lru_cache(maxsize=64)
def wire_torus(inner: float = 0.25, outer: float = 1.0, sides: int = 16, rings: int = 16) -> Mesh:
    """glutWireTorus: a line loop around each ring's tube, then one along each side."""
    if sides < 2 or rings < 2:
        return Mesh(np.zeros((0, 3)), np.zeros((0, 3)), (), name="torus")
    positions, normals = _torus_arrays(inner, outer, sides, rings)
    draws = [(GL_LINE_LOOP, j * sides + np.arange(sides)) for j in range(rings)]
    draws += [(GL_LINE_LOOP, np.arange(rings) * sides + i) for i in range(sides)]
    return Mesh(positions, normals, tuple(draws), smooth=True, name="torus")


# -- polyhedra ------------------------------------------------------------------------------------

# freeglut fans a quad as (0,1,2)(0,2,3) and a pentagon as (0,1,2)(0,2,4)(4,2,3).
_FAN = {3: (0, 1, 2), 4: (0, 1, 2, 0, 2, 3), 5: (0, 1, 2, 0, 2, 4, 4, 2, 3)}


def _polyhedron(
    name: str, vertices, faces, scale: float = 1.0, unit_normals: bool = True
) -> tuple[Mesh, Mesh]:
    """Solid and wire meshes of a polyhedron as freeglut submits it.

    Every face gets its own copy of its corners with the face's normal. freeglut stores each face
    normal as a constant: for most solids the unit direction of the face's centroid; for the
    icosahedron the raw cross product of two edges, (v1 - v0) x (v2 - v0), whose length is about
    0.957 — not normalised, so without GL_NORMALIZE its faces light slightly darker (`unit_normals`
    False). Computed here in double and rounded to float, as the constants are. Solid: one
    GL_TRIANGLES draw (fanned faces); wire: a GL_LINE_LOOP per face.
    """
    vertices = np.asarray(vertices, np.float64)
    faces = np.asarray(faces, np.int64)
    if unit_normals:
        centroids = vertices[faces].mean(axis=1)
        face_normals = (centroids / np.linalg.norm(centroids, axis=1, keepdims=True)).astype(np.float32)
    else:
        corners = vertices[faces]
        face_normals = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]).astype(
            np.float32
        )
    corners = vertices.astype(np.float32)[faces.ravel()]
    positions = corners * f32(scale) if scale != 1.0 else corners
    k = faces.shape[1]
    normals = np.repeat(face_normals, k, axis=0)
    fan = np.asarray(_FAN[k])
    triangles = (np.arange(len(faces))[:, None] * k + fan[None, :]).ravel()
    solid = Mesh(positions, normals, ((GL_TRIANGLES, triangles),), smooth=False, name=name, convex=True)
    loops = tuple((GL_LINE_LOOP, f * k + np.arange(k)) for f in range(len(faces)))
    wire = Mesh(positions, normals, loops, smooth=False, name=name)
    return solid, wire


def _cube_vertices():
    # freeglut's corner order: the +z square counter-clockwise from (+,+), then the -z corners.
    return [
        (0.5, 0.5, 0.5),
        (-0.5, 0.5, 0.5),
        (-0.5, -0.5, 0.5),
        (0.5, -0.5, 0.5),
        (0.5, -0.5, -0.5),
        (0.5, 0.5, -0.5),
        (-0.5, 0.5, -0.5),
        (-0.5, -0.5, -0.5),
    ]


# Faces +z, +x, +y, -x, -y, -z with the first corner and the winding freeglut uses.
_CUBE_FACES = ((0, 1, 2, 3), (0, 3, 4, 5), (0, 5, 6, 1), (1, 6, 7, 2), (7, 4, 3, 2), (4, 7, 6, 5))


@lru_cache(maxsize=64)
def _cube(size: float) -> tuple[Mesh, Mesh]:
    return _polyhedron("cube", _cube_vertices(), _CUBE_FACES, float(f32(size)))


def solid_cube(size: float = 1.0) -> Mesh:
    """glutSolidCube: flat, 6 faces of 2 triangles, edge length `size`, centred at the origin."""
    return _cube(float(size))[0]


def wire_cube(size: float = 1.0) -> Mesh:
    """glutWireCube: a line loop around each face."""
    return _cube(float(size))[1]


@lru_cache(maxsize=1)
def _tetrahedron() -> tuple[Mesh, Mesh]:
    # Unit circumradius: one corner on +x, the others at x = -1/3 (freeglut's "magic numbers").
    s2, s6 = math.sqrt(2.0), math.sqrt(6.0)
    vertices = [
        (1.0, 0.0, 0.0),
        (-1 / 3, 2 * s2 / 3, 0.0),
        (-1 / 3, -s2 / 3, s6 / 3),
        (-1 / 3, -s2 / 3, -s6 / 3),
    ]
    faces = ((1, 3, 2), (0, 2, 3), (0, 3, 1), (0, 1, 2))  # face i lies opposite corner i
    return _polyhedron("tetrahedron", vertices, faces)


def solid_tetrahedron() -> Mesh:
    """glutSolidTetrahedron: flat, circumradius 1."""
    return _tetrahedron()[0]


def wire_tetrahedron() -> Mesh:
    return _tetrahedron()[1]


@lru_cache(maxsize=1)
def _octahedron() -> tuple[Mesh, Mesh]:
    vertices = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (-1, 0, 0), (0, -1, 0), (0, 0, -1)]
    faces = ((0, 1, 2), (0, 5, 1), (0, 2, 4), (0, 4, 5), (3, 2, 1), (3, 1, 5), (3, 4, 2), (3, 5, 4))
    return _polyhedron("octahedron", vertices, faces)


def solid_octahedron() -> Mesh:
    """glutSolidOctahedron: flat, corners on the axes at distance 1."""
    return _octahedron()[0]


def wire_octahedron() -> Mesh:
    return _octahedron()[1]


@lru_cache(maxsize=1)
def _icosahedron() -> tuple[Mesh, Mesh]:
    # Poles on ±x; two rings of five at x = ±1/sqrt(5), radius 2/sqrt(5), the lower ring turned by 36°.
    x, r = 1 / math.sqrt(5.0), 2 / math.sqrt(5.0)
    upper = [(x, r * math.cos(math.radians(72 * k)), r * math.sin(math.radians(72 * k))) for k in range(5)]
    # The lower ring is the upper one turned 180° about the z axis (x and y negated); built that way, not from sin(180° - 72k), its first corner has z exactly 0 as in
    # freeglut's table (sin(pi) is 1.2e-16, not 0).
    lower = [(-x, -y, z) for _, y, z in upper]
    vertices = [(1.0, 0.0, 0.0), *upper, *lower, (-1.0, 0.0, 0.0)]
    faces = (
        (0, 1, 2), (0, 2, 3), (0, 3, 4), (0, 4, 5), (0, 5, 1),
        (1, 8, 2), (2, 7, 3), (3, 6, 4), (4, 10, 5), (5, 9, 1),
        (1, 9, 8), (2, 8, 7), (3, 7, 6), (4, 6, 10), (5, 10, 9),
        (11, 9, 10), (11, 8, 9), (11, 7, 8), (11, 6, 7), (11, 10, 6),
    )  # fmt: skip
    return _polyhedron("icosahedron", vertices, faces, unit_normals=False)


def solid_icosahedron() -> Mesh:
    """glutSolidIcosahedron: flat, circumradius 1; freeglut's face normals have length ~0.957."""
    return _icosahedron()[0]


def wire_icosahedron() -> Mesh:
    return _icosahedron()[1]


@lru_cache(maxsize=1)
def _dodecahedron() -> tuple[Mesh, Mesh]:
    # The cube (±1, ±1, ±1) with two pentagons on each face: the other corners are cyclic
    # permutations of (0, ±phi, ±1/phi).
    phi = (1 + math.sqrt(5.0)) / 2
    a = phi - 1  # 1/phi
    vertices = [
        (0, phi, a), (-1, 1, 1), (-a, 0, phi), (a, 0, phi), (1, 1, 1),
        (0, phi, -a), (1, 1, -1), (a, 0, -phi), (-a, 0, -phi), (-1, 1, -1),
        (0, -phi, a), (1, -1, 1), (-1, -1, 1), (0, -phi, -a), (-1, -1, -1),
        (1, -1, -1), (phi, -a, 0), (phi, a, 0), (-phi, a, 0), (-phi, -a, 0),
    ]  # fmt: skip
    faces = (
        (0, 1, 2, 3, 4), (5, 6, 7, 8, 9), (10, 11, 3, 2, 12), (13, 14, 8, 7, 15),
        (3, 11, 16, 17, 4), (2, 1, 18, 19, 12), (7, 6, 17, 16, 15), (8, 14, 19, 18, 9),
        (17, 6, 5, 0, 4), (16, 11, 10, 13, 15), (18, 1, 0, 5, 9), (19, 14, 13, 10, 12),
    )  # fmt: skip
    return _polyhedron("dodecahedron", vertices, faces)


def solid_dodecahedron() -> Mesh:
    """glutSolidDodecahedron: flat, corners at distance sqrt(3), each pentagon fanned into 3 triangles."""
    return _dodecahedron()[0]


def wire_dodecahedron() -> Mesh:
    return _dodecahedron()[1]


# -- teapot ---------------------------------------------------------------------------------------


@lru_cache(maxsize=16)
def solid_teapot(size: float = 1.0) -> Mesh:
    """glutSolidTeapot: 32 Bezier patches on an 8×8 grid, one GL_TRIANGLES draw; smooth.

    freeglut computes the normals once, at the size of the first call, and only moves the vertices
    for later sizes; here they are computed at `size`. Normalised, the two agree exactly where the
    sizes differ by a power of two and to a float rounding otherwise.
    """
    n = teapot.SOLID_SUBDIVISIONS
    positions, normals = teapot.teapot_grid(size, n)
    draws = ((GL_TRIANGLES, teapot.solid_triangles(teapot.PATCH_COUNT, n)),)
    return Mesh(positions, normals, draws, smooth=True, name="teapot")


@lru_cache(maxsize=16)
def wire_teapot(size: float = 1.0) -> Mesh:
    """glutWireTeapot: each patch's 10×10 grid as line strips, first along one parameter, then the other."""
    n = teapot.WIRE_SUBDIVISIONS
    positions, normals = teapot.teapot_grid(size, n)
    draws = tuple((GL_LINE_STRIP, strip) for strip in teapot.wire_strips(teapot.PATCH_COUNT, n))
    return Mesh(positions, normals, draws, smooth=True, name="teapot")
