"""Back faces left out of convex GLUT solids (app/gl/hidden_faces.py): never a changed pixel.

The geometry is checked on its own terms — every left-out triangle lies behind the solid's front by
the margin, found by brute force over all triangles rather than by the ball the module uses — then
the pixels: the same states drawn with the saving on and off read back byte-identical, against
native freeglut too, and a deliberately wrong margin shows that these comparisons can fail.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from lighting_harness import assert_matches, camera

import app
from app.enums import GL
from app.gl import hidden_faces
from app.gl.primitives import TRIANGLES, assemble
from app.gl.state import State
from app.models import glut_solids

SOLIDS = {
    "sphere 32x24": lambda: glut_solids.solid_sphere(1.0, 32, 24),
    "sphere 64x64": lambda: glut_solids.solid_sphere(1.0, 64, 64),
    "sphere 7x3": lambda: glut_solids.solid_sphere(0.8, 7, 3),
    "cone 40x10": lambda: glut_solids.solid_cone(0.8, 1.5, 40, 10),
    "cone 5x1": lambda: glut_solids.solid_cone(1.0, 0.6, 5, 1),
    "cube": lambda: glut_solids.solid_cube(1.0),
    "tetrahedron": glut_solids.solid_tetrahedron,
    "octahedron": glut_solids.solid_octahedron,
    "dodecahedron": glut_solids.solid_dodecahedron,
    "icosahedron": glut_solids.solid_icosahedron,
}


def triangles(mesh) -> np.ndarray:
    parts = []
    for mode, indices in mesh.draws:
        kind, local = assemble(mode, len(indices))
        assert kind == TRIANGLES
        parts.append(indices[local.reshape(-1)])
    return np.concatenate(parts).reshape(-1, 3)


def face_planes(positions, tris):
    """Unit normals and offsets of the triangles that have a plane (the cone's fans have slivers)."""
    corners = positions[tris]
    normals = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    lengths = np.linalg.norm(normals, axis=1)
    proper = lengths > 1e-9 * lengths.max()
    return normals[proper] / lengths[proper, None], corners[proper, 0]


@pytest.mark.parametrize("name", SOLIDS)
def test_solids_marked_convex_are_convex_and_hold_their_ball(name):
    mesh = SOLIDS[name]()
    assert mesh.convex
    positions, tris = mesh.positions, triangles(mesh)
    normals, points = face_planes(positions, tris)
    centre = positions.mean(axis=0)
    outward = np.sign(np.einsum("ij,ij->i", normals, points - centre))[:, None] * normals
    # every vertex on the inner side of every face plane: the solid is convex
    signed = np.einsum("fk,fvk->fv", outward, positions[None, :, :] - points[:, None, :])
    assert signed.max() <= 1e-6, f"a vertex lies {signed.max():.2e} outside a face plane"
    solid = hidden_faces.convex_solid(positions, tris)
    assert solid is not None
    distances = np.einsum("ij,ij->i", outward, points - solid.centre)
    assert distances.min() >= solid.radius > 0.5 * distances.min()


def test_solids_that_are_not_convex_are_not_marked():
    assert not glut_solids.solid_torus(0.3, 0.9, 12, 16).convex
    assert not glut_solids.solid_teapot(1.0).convex
    assert not glut_solids.wire_sphere(1.0, 16, 16).convex


# --- the geometry: brute force over all triangles --------------------------------------------------
def perspective(fovy, aspect, near, far):
    f = 1.0 / math.tan(math.radians(fovy) / 2.0)
    return np.array(
        [
            [f / aspect, 0, 0, 0],
            [0, f, 0, 0],
            [0, 0, (far + near) / (near - far), 2 * far * near / (near - far)],
            [0, 0, -1, 0],
        ]
    )


def orthographic(half, near, far):
    return np.array(
        [
            [1 / half, 0, 0, 0],
            [0, 1 / half, 0, 0],
            [0, 0, -2 / (far - near), -(far + near) / (far - near)],
            [0, 0, 0, 1],
        ]
    )


def rotation(rng) -> np.ndarray:
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    return q * np.sign(np.diag(r))


def random_view(rng) -> np.ndarray:
    """clip_from_object: a rotated, possibly stretched solid somewhere in front of the camera."""
    eye_from_object = np.eye(4)
    eye_from_object[:3, :3] = rotation(rng) @ np.diag(rng.uniform(0.4, 1.6, 3))
    distance = rng.uniform(2.5, 8.0)
    eye_from_object[:3, 3] = (*rng.uniform(-0.25, 0.25, 2) * distance, -distance)
    if rng.random() < 0.3:
        return orthographic(2.5, 0.5, 20.0) @ eye_from_object
    return perspective(rng.uniform(30, 70), rng.uniform(0.7, 1.4), 0.5, 20.0) @ eye_from_object


def window(clip_from_object, positions, size=512, depth_range=(0.0, 1.0)):
    clip = np.c_[positions, np.ones(len(positions))] @ clip_from_object.T
    ndc = clip[:, :3] / clip[:, 3:]
    near, far = depth_range
    return np.c_[(ndc[:, :2] + 1) * size / 2, near + (far - near) * (ndc[:, 2] + 1) / 2]


def front_depth(points_xy, win, tris):
    """The smallest depth of any triangle covering each window point (the solid's front there)."""
    a, b, c = win[tris[:, 0]], win[tris[:, 1]], win[tris[:, 2]]
    area = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])
    keep = np.abs(area) > 1e-12
    a, b, c, area = a[keep], b[keep], c[keep], area[keep]
    out = np.full(len(points_xy), np.inf)
    for i, (x, y) in enumerate(points_xy):
        wa = ((b[:, 0] - x) * (c[:, 1] - y) - (b[:, 1] - y) * (c[:, 0] - x)) / area
        wb = ((c[:, 0] - x) * (a[:, 1] - y) - (c[:, 1] - y) * (a[:, 0] - x)) / area
        wc = 1.0 - wa - wb
        inside = (wa >= -1e-9) & (wb >= -1e-9) & (wc >= -1e-9)
        if inside.any():
            out[i] = (wa * a[:, 2] + wb * b[:, 2] + wc * c[:, 2])[inside].min()
    return out


@pytest.mark.parametrize("name", ["sphere 32x24", "cone 40x10", "dodecahedron", "sphere 7x3"])
def test_every_left_out_triangle_lies_behind_the_front_by_the_margin(name):
    mesh = SOLIDS[name]()
    tris = triangles(mesh)
    solid = hidden_faces.convex_solid(mesh.positions, tris)
    rng = np.random.default_rng(1234)
    left_out_total = 0
    views = 0
    while views < 12:
        clip_from_object = random_view(rng)
        depth_range = (0.0, 1.0) if rng.random() < 0.5 else (0.2, 0.7)
        visible = hidden_faces.visible_triangles(solid, clip_from_object, depth_range)
        if visible is None:  # part of the solid outside the view: every face drawn, nothing to check
            continue
        views += 1
        kept = {tuple(t) for t in visible.tolist()}
        left_out = np.array([t for t in tris.tolist() if tuple(t) not in kept]).reshape(-1, 3)
        left_out_total += len(left_out)
        if not len(left_out):
            continue
        win = window(clip_from_object, mesh.positions, depth_range=depth_range)
        corners = win[left_out]  # (k, 3 corners, xyz)
        samples = np.concatenate([corners.reshape(-1, 3), corners.mean(axis=1)])
        gap = samples[:, 2] - front_depth(samples[:, :2], win, tris)
        assert gap.min() >= hidden_faces.DEPTH_MARGIN * (1 - 1e-6), f"a left-out face is {gap.min():.2e} deep"
    assert left_out_total > 0, "no view left anything out: the test would pass vacuously"


def test_a_64_sphere_in_front_of_the_camera_keeps_little_more_than_its_visible_cap():
    mesh = SOLIDS["sphere 64x64"]()
    solid = hidden_faces.convex_solid(mesh.positions, triangles(mesh))
    clip_from_object = perspective(40.0, 1.0, 1.0, 20.0) @ np.diag([1.8, 1.8, 1.8, 1.0])
    clip_from_object[:, 3] += perspective(40.0, 1.0, 1.0, 20.0)[:, 2] * -6.0
    visible = hidden_faces.visible_triangles(solid, clip_from_object, (0.0, 1.0))
    assert visible is not None
    share = len(visible) / len(solid.triangles)
    # From 6 radii/1.8 away the eye sees a cap of (1 - 1.8/6)/2 = 35% of the sphere; the ring of
    # back faces along the outline, where the gap closes, is drawn too.
    assert 0.35 < share < 0.5


def eye_looking_at(distance, scale=(1.0, 1.0, 1.0), near=0.5, projection=None):
    model = np.diag([*scale, 1.0])
    model[2, 3] = -distance
    return (projection if projection is not None else perspective(50.0, 1.0, near, 20.0)) @ model


@pytest.mark.parametrize(
    "case,clip_from_object",
    [
        ("the eye inside the sphere", eye_looking_at(0.3)),
        ("the near plane cuts the sphere", eye_looking_at(1.2, near=0.5)),
        ("behind the eye", eye_looking_at(-4.0)),
    ],
)
def test_views_that_keep_every_face(case, clip_from_object):
    mesh = SOLIDS["sphere 32x24"]()
    solid = hidden_faces.convex_solid(mesh.positions, triangles(mesh))
    assert hidden_faces.visible_triangles(solid, clip_from_object, (0.0, 1.0)) is None, case


def tilt(degrees: float) -> np.ndarray:
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])


def test_a_flattened_sphere_keeps_every_face_unless_seen_edge_on():
    """Squashed to a millionth, front and back lie within a few depth steps, face-on or tilted:
    nothing is provably hidden. Edge-on the pancake is deep along the line of sight again (its
    near rim hides its far one), and faces are left out."""
    mesh = SOLIDS["sphere 32x24"]()
    solid = hidden_faces.convex_solid(mesh.positions, triangles(mesh))
    squash = np.diag([1.0, 1.0, 1e-6, 1.0])
    for projection in (perspective(50.0, 1.0, 0.5, 20.0), orthographic(2.0, 0.5, 20.0)):
        view = eye_looking_at(5.0, projection=projection)
        for degrees in (0.0, 60.0):
            visible = hidden_faces.visible_triangles(solid, view @ tilt(degrees) @ squash, (0.0, 1.0))
            assert len(visible) == len(solid.triangles), degrees
        edge_on = hidden_faces.visible_triangles(solid, view @ tilt(90.0) @ squash, (0.0, 1.0))
        assert len(edge_on) < len(solid.triangles)


def test_reversed_or_empty_depth_range_keeps_every_face():
    """Reversed, GL_LESS keeps the far side of the solid; empty, every depth ties."""
    state = State(8, 8)
    state.enabled.add(GL["GL_DEPTH_TEST"])
    assert hidden_faces.state_allows(state)
    for depth_range in ((1.0, 0.0), (0.5, 0.5)):
        state.depth_range = depth_range
        assert not hidden_faces.state_allows(state)


@pytest.mark.parametrize(
    "change",
    [
        ("depth test off", lambda s: s.enabled.discard(GL["GL_DEPTH_TEST"])),
        ("GL_GREATER", lambda s: setattr(s, "depth_func", GL["GL_GREATER"])),
        ("GL_ALWAYS", lambda s: setattr(s, "depth_func", GL["GL_ALWAYS"])),
        ("GL_EQUAL", lambda s: setattr(s, "depth_func", GL["GL_EQUAL"])),
        ("face culling", lambda s: s.enabled.add(GL["GL_CULL_FACE"])),
        ("back faces as lines", lambda s: setattr(s, "polygon_mode", (GL["GL_FILL"], GL["GL_LINE"]))),
        ("front faces as points", lambda s: setattr(s, "polygon_mode", (GL["GL_POINT"], GL["GL_FILL"]))),
    ],
    ids=lambda change: change[0],
)
def test_fragment_states_that_keep_every_face(change):
    state = State(8, 8)
    state.enabled.add(GL["GL_DEPTH_TEST"])
    assert hidden_faces.state_allows(state)
    state.depth_func = GL["GL_LEQUAL"]
    assert hidden_faces.state_allows(state)
    change[1](state)
    assert not hidden_faces.state_allows(state)


# --- the pixels ---------------------------------------------------------------------------------------
SIZE = (96, 96)


def random_scene(seed: int):
    """A lit solid in a random pose, projection, shading and depth state; returns program(gl)."""
    rng = np.random.default_rng(seed)
    name = ["sphere 32x24", "sphere 64x64", "cone 48x12"][seed % 3]
    shade = ["GL_SMOOTH", "GL_FLAT", "PHONG"][rng.integers(3)]
    depth_func = ["GL_LESS", "GL_LEQUAL"][rng.integers(2)]
    two_side = bool(rng.integers(2))
    ortho = rng.random() < 0.3
    angles = rng.uniform(0, 360, 3)
    scale = rng.uniform(0.5, 1.4, 3)
    distance = rng.uniform(3.0, 6.0)
    depth_range = (0.0, 1.0) if rng.random() < 0.6 else (0.1, 0.8)
    offset = rng.uniform(-0.3, 0.3, 2)

    def program(gl):
        gl.glClearColor(0.1, 0.1, 0.2, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glDepthFunc(getattr(gl, depth_func))
        gl.glDepthRange(*depth_range)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, int(two_side))
        gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.9, 0.1, 0.1, 1.0))  # a shown back would be red
        gl.glShadeModel(getattr(gl, shade))
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        if ortho:
            gl.glOrtho(-2.2, 2.2, -2.2, 2.2, 0.5, 20.0)
        else:
            gl.gluPerspective(45.0, 1.0, 0.5, 20.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glTranslatef(offset[0], offset[1], -distance)
        for axis, angle in zip(np.eye(3), angles, strict=True):
            gl.glRotatef(angle, *axis)
        gl.glScalef(*scale)
        gl.glEnable(gl.GL_NORMALIZE)
        if name.startswith("sphere"):
            slices, stacks = map(int, name.split()[1].split("x"))
            gl.glutSolidSphere(1.0, slices, stacks)
        else:
            gl.glTranslatef(0.0, 0.0, -0.7)
            gl.glutSolidCone(0.8, 1.5, 48, 12)

    return program


def render_both(program) -> tuple[np.ndarray, np.ndarray]:
    """The program's picture with hidden faces left out, then with every face drawn."""
    images = []
    with app.headless(SIZE, fixed_function="emulated") as gl:
        for hide in (True, False):
            gl.hide_back_faces = hide
            program(gl)
            images.append(gl.read_image())
        assert gl.glGetError() == 0
    return images[0], images[1]


@pytest.mark.parametrize("seed", range(24))
def test_leaving_hidden_faces_out_changes_no_pixel(seed):
    hidden, every = render_both(random_scene(seed))
    assert (every[..., :3] > 30).any(), "the scene draws nothing"
    assert np.array_equal(hidden, every)


def test_most_random_scenes_leave_faces_out():
    """The identity above is worth something only if the saving ran: count the scenes where it did."""
    from app.gl import meshes

    calls = {"left out": 0, "draws": 0}
    original = meshes._visible_indices

    def counting(buffers, state):
        visible = original(buffers, state)
        calls["draws"] += 1
        calls["left out"] += visible is not None and visible.size < buffers.solid.triangles.size
        return visible

    meshes._visible_indices = counting
    try:
        for seed in range(24):
            with app.headless(SIZE, fixed_function="emulated") as gl:
                random_scene(seed)(gl)
                gl.finish()
    finally:
        meshes._visible_indices = original
    assert calls["draws"] == 24
    assert calls["left out"] >= 18, calls


def test_a_wrong_margin_is_caught(monkeypatch):
    """With the margin gone negative the test leaves out front faces too, and the pictures differ:
    the identity check can fail."""
    monkeypatch.setattr(hidden_faces, "DEPTH_MARGIN", -1.0)
    hidden, every = render_both(random_scene(0))
    assert not np.array_equal(hidden, every)


@pytest.mark.parametrize(
    "solid,args",
    [
        ("glutSolidSphere", (1.0, 40, 30)),
        ("glutSolidSphere", (1.2, 64, 48)),
        ("glutSolidCone", (0.8, 1.5, 48, 12)),
    ],
)
@pytest.mark.parametrize("shade", ["GL_SMOOTH", "GL_FLAT"])
def test_left_out_faces_match_freeglut(xvfb, solid, args, shade):
    """Real freeglut draws every face; the emulation leaves the hidden ones out: the same picture."""

    def program(gl):
        gl.glClearColor(0.1, 0.1, 0.2, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        for capability in (gl.GL_DEPTH_TEST, gl.GL_LIGHTING, gl.GL_LIGHT0):
            gl.glEnable(capability)
        gl.glShadeModel(getattr(gl, shade))
        camera(gl, distance=5.0)
        gl.glRotatef(25.0, 1.0, 0.4, 0.2)
        getattr(gl, solid)(*args)

    assert_matches(program, size=(128, 128), at_least=1.0)


def extreme_scene(near: float, far: float, distance: float, depth_range=(0.0, 1.0), scale=(1.0, 1.0, 1.0)):
    """A 64×64 sphere under a projection and depth range chosen to squeeze depth precision."""

    def program(gl):
        gl.glClearColor(0.1, 0.1, 0.2, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        for capability in (gl.GL_DEPTH_TEST, gl.GL_LIGHTING, gl.GL_LIGHT0, gl.GL_NORMALIZE):
            gl.glEnable(capability)
        gl.glDepthRange(*depth_range)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.gluPerspective(45.0, 1.0, near, far)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glTranslatef(0.0, 0.0, -distance)
        gl.glRotatef(30.0, 1.0, 1.0, 0.0)
        gl.glScalef(*scale)
        gl.glutSolidSphere(distance / 4.0, 64, 64)

    return program


@pytest.mark.parametrize(
    "case",
    [
        ("near 1e-2, far 1e3: some left out", (1e-2, 1e3, 5.0), True),
        ("near 1e-4, far 1e5", (1e-4, 1e5, 5.0), False),
        ("far away: 3e4 in a far plane of 1e5", (1.0, 1e5, 3e4), False),
        ("depth range 1e-7 wide", (0.5, 20.0, 5.0, (0.5, 0.5000001)), False),
        ("squashed to 1e-5 along a tilted axis", (0.5, 20.0, 5.0, (0.0, 1.0), (1.0, 1e-5, 1.0)), False),
    ],
    ids=lambda case: case[0],
)
def test_scenes_that_squeeze_depth_precision_change_no_pixel(case):
    """Where the depth buffer can barely tell the sphere's front from its back, the margin keeps
    every face; where it still can, faces go; the pictures stay identical either way."""
    from app.gl.glut_calls import left_out_share

    _, arguments, some_left_out = case
    program = extreme_scene(*arguments)
    with app.headless(SIZE, fixed_function="emulated") as gl:
        program(gl)
        share = left_out_share(gl, glut_solids.solid_sphere(arguments[2] / 4.0, 64, 64))
    assert (share > 0.3) if some_left_out else (share == 0.0), share
    hidden, every = render_both(program)
    assert np.array_equal(hidden, every)
