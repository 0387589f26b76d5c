"""app.models.glut_solids against native freeglut 3.4: the same pixels and the same submitted primitives.

Each case draws the real freeglut solid in one native (Mesa fixed-function) context and our Mesh in
another, submitting `draws` exactly as listed with glDrawElements, under GL lighting (light 0, default
material) with a perspective view, smooth and flat. Pixels must agree (>= 99.9 % within 2/255; in
practice they are identical). GL feedback mode then compares what reaches the rasteriser — every
primitive's window coordinates and lit colours, in submission order — which checks vertex order,
winding and primitive decomposition, not only the final picture.
"""

from __future__ import annotations

import numpy as np
import pytest

import app
from app.models import glut_solids
from app.models.mesh import Mesh

SIZE = (64, 64)

# (freeglut function, its arguments, our generator, extra uniform scale to keep the solid in view)
CASES = [
    ("glutSolidSphere", (1.0, 16, 12), glut_solids.solid_sphere, 1.0),
    ("glutSolidSphere", (0.8, 7, 3), glut_solids.solid_sphere, 1.0),
    ("glutSolidSphere", (1.1, 5, 2), glut_solids.solid_sphere, 1.0),
    ("glutWireSphere", (1.0, 10, 6), glut_solids.wire_sphere, 1.0),
    ("glutSolidCube", (1.3,), glut_solids.solid_cube, 1.0),
    ("glutSolidCube", (0.7,), glut_solids.solid_cube, 1.0),
    ("glutWireCube", (1.0,), glut_solids.wire_cube, 1.0),
    ("glutSolidTorus", (0.3, 0.9, 9, 14), glut_solids.solid_torus, 1.0),
    ("glutSolidTorus", (0.5, 0.7, 4, 3), glut_solids.solid_torus, 1.0),
    ("glutWireTorus", (0.3, 0.9, 9, 14), glut_solids.wire_torus, 1.0),
    ("glutSolidCone", (0.8, 1.5, 12, 4), glut_solids.solid_cone, 1.0),
    ("glutSolidCone", (1.0, 0.6, 5, 1), glut_solids.solid_cone, 1.0),
    ("glutWireCone", (0.8, 1.5, 12, 4), glut_solids.wire_cone, 1.0),
    ("glutSolidTetrahedron", (), glut_solids.solid_tetrahedron, 1.0),
    ("glutSolidOctahedron", (), glut_solids.solid_octahedron, 1.0),
    ("glutSolidDodecahedron", (), glut_solids.solid_dodecahedron, 0.5),
    ("glutSolidIcosahedron", (), glut_solids.solid_icosahedron, 1.0),
    ("glutWireIcosahedron", (), glut_solids.wire_icosahedron, 1.0),
    ("glutSolidTeapot", (1.0,), glut_solids.solid_teapot, 1.0),
    (
        "glutSolidTeapot",
        (0.5,),
        glut_solids.solid_teapot,
        2.0,
    ),  # power-of-two size: freeglut's cached normals agree
    ("glutWireTeapot", (0.8,), glut_solids.wire_teapot, 1.0),
]


@pytest.fixture(scope="session")
def freeglut(xvfb):
    """The X display for glutInit; the xvfb fixture shuts freeglut down before the server stops."""
    return xvfb


def native(size):
    """Mesa's own fixed-function pipeline, the oracle."""
    return app.headless(size, fixed_function="native")


def set_up(gl, shade_model, scale):
    gl.glClearColor(0.1, 0.1, 0.1, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glShadeModel(shade_model)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPerspective(40.0, SIZE[0] / SIZE[1], 0.5, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 2.0, 3.0, 0.0))  # eye coordinates
    gl.gluLookAt(2.0, 1.5, 3.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    gl.glRotated(20.0, 1.0, 0.5, 0.2)
    gl.glScaled(scale, scale, scale)


def draw_mesh(gl, mesh: Mesh) -> None:
    """Submit the mesh's draws exactly as listed, as freeglut does: vertex arrays + glDrawElements."""
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, gl.GL_DOUBLE, 0, mesh.positions)
    gl.glNormalPointer(gl.GL_DOUBLE, 0, mesh.normals)
    for mode, indices in mesh.draws:
        gl.glDrawElements(mode, len(indices), gl.GL_UNSIGNED_INT, np.ascontiguousarray(indices, np.uint32))
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glDisableClientState(gl.GL_NORMAL_ARRAY)


def render(draw, shade_model_name, scale):
    with native(SIZE) as gl:
        set_up(gl, getattr(gl, shade_model_name), scale)
        draw(gl)
        image = gl.read_image()
        assert gl.glGetError() == gl.GL_NO_ERROR
    return image.astype(int)


def feedback(draw, scale, size=400_000) -> np.ndarray:
    """What reaches the rasteriser, in GL_3D_COLOR feedback mode: per primitive a token, then each
    vertex's window x, y, z and lit RGBA. PyOpenGL's glRenderMode wrapper is broken (ctypes.voidp),
    so the raw entry points are used."""
    from OpenGL.raw.GL.VERSION import GL_1_0 as raw

    buffer = np.zeros(size, np.float32)
    with native(SIZE) as gl:
        set_up(gl, gl.GL_SMOOTH, scale)
        raw.glFeedbackBuffer(size, gl.GL_3D_COLOR, buffer)
        raw.glRenderMode(gl.GL_FEEDBACK)
        draw(gl)
        count = raw.glRenderMode(gl.GL_RENDER)
        assert gl.glGetError() == gl.GL_NO_ERROR
    assert 0 < count < size, f"feedback buffer of {size} overflowed or stayed empty ({count})"
    return buffer[:count].copy()


def case_id(case):
    name, args, _, _ = case
    return f"{name}{args}"


@pytest.mark.parametrize("case", CASES, ids=[case_id(c) for c in CASES])
@pytest.mark.parametrize("shade", ["GL_SMOOTH", "GL_FLAT"])
def test_mesh_gives_freeglut_pixels(freeglut, case, shade):
    name, args, generator, scale = case
    theirs = render(lambda gl: getattr(gl, name)(*args), shade, scale)
    ours = render(lambda gl: draw_mesh(gl, generator(*args)), shade, scale)
    drawn = (np.abs(theirs - render(lambda gl: None, shade, scale)) > 0).any(axis=2).mean()
    assert drawn > 0.02, f"{name}{args} covers only {drawn:.1%} of the frame: the test would prove nothing"
    within = (np.abs(theirs - ours) <= 2).all(axis=2).mean()
    exact = (theirs == ours).all(axis=2).mean()
    assert within >= 0.999, f"{name}{args} {shade}: {within:.4%} within 2/255, {exact:.4%} identical"
    assert exact == 1.0, f"{name}{args} {shade}: {exact:.4%} identical (within 2/255: {within:.4%})"


@pytest.mark.parametrize("case", CASES, ids=[case_id(c) for c in CASES])
def test_mesh_submits_freeglut_primitives(freeglut, case):
    name, args, generator, scale = case
    theirs = feedback(lambda gl: getattr(gl, name)(*args), scale)
    ours = feedback(lambda gl: draw_mesh(gl, generator(*args)), scale)
    assert len(ours) == len(theirs), (
        f"{name}{args}: {len(ours)} feedback values, freeglut gives {len(theirs)}"
    )
    if "Teapot" in name:
        # freeglut computes the teapot's normals once per process, at the size of its first call
        # (which another test may have made): the lit colours then differ in the last float bits.
        np.testing.assert_allclose(ours, theirs, rtol=1e-4, atol=1e-5)
    else:
        np.testing.assert_array_equal(ours, theirs)


def test_meshes_are_cached_read_only_and_flat_where_freeglut_is_flat():
    assert glut_solids.solid_sphere(1.0, 8, 4) is glut_solids.solid_sphere(1.0, 8, 4)
    assert glut_solids.solid_cube(2.0) is glut_solids.solid_cube(2.0)
    with pytest.raises(ValueError):
        glut_solids.solid_sphere(1.0, 8, 4).positions[0, 0] = 5.0
    assert (
        not glut_solids.solid_cube().smooth
        and glut_solids.solid_sphere().smooth
        and glut_solids.solid_torus().smooth
    )
    cube = glut_solids.solid_cube(2.0)
    assert len(cube.positions) == 24 and cube.draws[0][0] == 4 and len(cube.draws[0][1]) == 36
    np.testing.assert_array_equal(np.abs(cube.positions), 1.0)
