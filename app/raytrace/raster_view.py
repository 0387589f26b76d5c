"""`--compare-raster`: a scene file drawn by the GL 1.x lighting model beside the ray-traced image.

The same camera, lights and materials as the tracer, written as a lecture program would write them:
gluPerspective / gluLookAt, GL lights at the scene's positions, glMaterial per object, spheres as
glutSolidSphere, planes, boxes and triangles as GL triangles. Per light and point, GL's
equation is the tracer's local term (emission + k_a I_ambient + att I_e (k_d N.L + k_s spec)), so
what differs is what page 92 says a rasterizer lacks: no shadow rays (every light reaches every
surface that faces it), no reflected or refracted rays (a mirror shows only its own dull colour,
glass is opaque), and lighting only at vertices (Gouraud). Also different by GL's design: the
specular term is Blinn's (N.H)^n -- the tracer's `specular = "half"` -- since Mesa's own pipeline,
which this same code must match, has no (R.V)^n.

`draw_scene(gl, scene)` takes either `gl` namespace: `app.headless(size)` (ours) or
`app.headless(size, fixed_function="native")` (Mesa's; its glutSolidSphere needs an X display).
"""

from __future__ import annotations

import math

import numpy as np

from app.models import lod
from app.raytrace.scene_file import Box, Plane, SceneDescription, Sphere, TracerMaterial, Triangle
from app.raytrace.shapes import plane_axes

MAX_GL_LIGHTS = 8  # GL 1.x guarantees GL_LIGHT0..GL_LIGHT7
OUTLINE_TOLERANCE_PX = 0.5  # sphere tessellation: outline within half a pixel (app/models/lod.py)
FALLBACK_SPHERE = (64, 32)  # slices, stacks when the eye is inside a sphere (no finite bound)
PLANE_CELLS = 40  # squares drawn on each side of the eye's foot point: a plane is infinite, GL's are not


def draw_scene(gl, scene: SceneDescription) -> None:
    """Clear and draw the whole scene into `gl`'s framebuffer (whose size is the camera's)."""
    width, height = scene.camera.size
    background = scene.render.background
    gl.glViewport(0, 0, width, height)
    gl.glClearColor(*background, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glShadeModel(gl.GL_SMOOTH)

    near, far = depth_range(scene)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPerspective(scene.camera.fov_y, width / height, near, far)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.gluLookAt(*scene.camera.eye, *scene.camera.look_at, *scene.camera.up)

    set_lights(gl, scene)
    for obj in scene.objects:
        if isinstance(obj, Sphere):
            set_material(gl, scene.materials[obj.material])
            draw_sphere(gl, obj)
        elif isinstance(obj, Plane):
            draw_plane(gl, scene, obj)
        elif isinstance(obj, Box):
            set_material(gl, scene.materials[obj.material])
            draw_box(gl, obj)
        else:
            set_material(gl, scene.materials[obj.material])
            draw_triangle(gl, obj)


def depth_range(scene: SceneDescription) -> tuple[float, float]:
    """near, far for gluPerspective: far past every object and the drawn part of each plane,
    near a 10^4th of it (24-bit depth keeps spheres resting on the floor apart)."""
    eye = np.asarray(scene.camera.eye, dtype=np.float64)
    reach = 1.0
    for obj in scene.objects:
        if isinstance(obj, Sphere):
            points, pad = [obj.center], obj.radius
        elif isinstance(obj, Plane):
            points, pad = [obj.point], math.sqrt(2.0) * PLANE_CELLS * obj.square
        elif isinstance(obj, Box):
            points, pad = [obj.min, obj.max], 0.0
        else:
            points, pad = [obj.a, obj.b, obj.c], 0.0
        for point in points:
            reach = max(reach, float(np.linalg.norm(np.asarray(point) - eye)) + pad)
    far = 2.0 * reach
    return far * 1e-4, far


def check_drawable(scene: SceneDescription) -> None:
    """NotImplementedError naming what GL 1.x cannot draw of the scene (asked before tracing)."""
    if len(scene.lights) > MAX_GL_LIGHTS:
        raise NotImplementedError(
            f"--compare-raster: {len(scene.lights)} lights; GL 1.x has {MAX_GL_LIGHTS} (GL_LIGHT0..7)"
        )


def set_lights(gl, scene: SceneDescription) -> None:
    """The scene's point lights as GL lights (positioned after gluLookAt: world coordinates).

    GL's light ambient is 0 and the scene's I_ambient is the global ambient, so the ambient term is
    k_a I_ambient as in the tracer; the local viewer makes V point at the eye, as the tracer's does;
    two-sided lighting lights a plane or triangle from either side, as the tracer's flipped normals."""
    check_drawable(scene)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (*scene.render.ambient, 1.0))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, gl.GL_TRUE)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE)
    for i, light in enumerate(scene.lights):
        name = gl.GL_LIGHT0 + i
        gl.glEnable(name)
        gl.glLightfv(name, gl.GL_POSITION, (*light.position, 1.0))
        gl.glLightfv(name, gl.GL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
        gl.glLightfv(name, gl.GL_DIFFUSE, (*light.color, 1.0))
        gl.glLightfv(name, gl.GL_SPECULAR, (*light.color, 1.0))
        a, b, c = light.attenuation
        gl.glLightf(name, gl.GL_CONSTANT_ATTENUATION, a)
        gl.glLightf(name, gl.GL_LINEAR_ATTENUATION, b)
        gl.glLightf(name, gl.GL_QUADRATIC_ATTENUATION, c)


def set_material(gl, material: TracerMaterial) -> None:
    """glMaterial for both faces; an extended light source (`light = true`) is its emission only,
    as the tracer returns it. k_r, k_t and the ior have no GL 1.x counterpart."""
    black = (0.0, 0.0, 0.0)
    lit = not material.light
    face = gl.GL_FRONT_AND_BACK
    gl.glMaterialfv(face, gl.GL_AMBIENT, (*(material.ambient if lit else black), 1.0))
    gl.glMaterialfv(face, gl.GL_DIFFUSE, (*(material.diffuse if lit else black), 1.0))
    gl.glMaterialfv(face, gl.GL_SPECULAR, (*(material.specular if lit else black), 1.0))
    gl.glMaterialfv(face, gl.GL_EMISSION, (*material.emission, 1.0))
    gl.glMaterialf(face, gl.GL_SHININESS, material.shininess if lit else 0.0)


def draw_sphere(gl, sphere: Sphere) -> None:
    gl.glPushMatrix()
    gl.glTranslated(*sphere.center)
    try:
        slices, stacks = lod.sphere_tessellation(gl, sphere.radius, OUTLINE_TOLERANCE_PX)
    except ValueError:  # the eye inside the sphere: its outline has no finite bound
        slices, stacks = FALLBACK_SPHERE
    gl.glutSolidSphere(sphere.radius, slices, stacks)
    gl.glPopMatrix()


def plane_cells(scene: SceneDescription, plane: Plane) -> tuple[np.ndarray, np.ndarray, np.ndarray, range]:
    """The plane's frame (point, u, v) and the cell indices drawn along each axis: PLANE_CELLS
    squares either side of the square under the eye, so the near floor is complete."""
    u, v = plane_axes(plane)
    point = np.asarray(plane.point, dtype=np.float64)
    rel = np.asarray(scene.camera.eye, dtype=np.float64) - point
    i0 = math.floor(float(rel @ u) / plane.square)
    j0 = math.floor(float(rel @ v) / plane.square)
    return point, u, v, (range(i0 - PLANE_CELLS, i0 + PLANE_CELLS), range(j0 - PLANE_CELLS, j0 + PLANE_CELLS))


# Squares and box faces go to GL as two triangles each, not as GL_QUADS: where a quad crosses the
# edge of the view, Mesa's pipeline splits it along the other diagonal than the emulation does, and
# Gouraud colours then differ inside it (up to 124/255 on a quad with one white corner). The corner
# order is counter-clockwise about the outward normal; for a plane's square, v x u = n.
QUAD_AS_TRIANGLES = (0, 1, 2, 0, 2, 3)
SQUARE_CORNERS = ((0, 0), (0, 1), (1, 1), (1, 0))


def draw_plane(gl, scene: SceneDescription, plane: Plane) -> None:
    """The plane as squares of side `square`, two triangles each (GL lights at the corners, so the
    squares are also the tessellation); on a checker plane first every square of one material,
    then the other's, so each material is set once."""
    point, u, v, (cells_i, cells_j) = plane_cells(scene, plane)
    normal = np.asarray(plane.normal, dtype=np.float64) / np.linalg.norm(plane.normal)
    s = plane.square
    parities = (0, 1) if plane.checker else (None,)
    for parity in parities:
        name = plane.checker if parity == 1 else plane.material
        set_material(gl, scene.materials[name])
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glNormal3f(*normal)
        for i in cells_i:
            for j in cells_j:
                if parity is not None and (i + j) & 1 != parity:
                    continue
                for corner in QUAD_AS_TRIANGLES:
                    di, dj = SQUARE_CORNERS[corner]
                    gl.glVertex3f(*(point + ((i + di) * s) * u + ((j + dj) * s) * v))
        gl.glEnd()


# A box's faces: the outward normal and the corners (0: min, 1: max per axis), counter-clockwise
# seen from outside.
BOX_FACES = (
    ((-1, 0, 0), ((0, 0, 0), (0, 0, 1), (0, 1, 1), (0, 1, 0))),
    ((1, 0, 0), ((1, 0, 0), (1, 1, 0), (1, 1, 1), (1, 0, 1))),
    ((0, -1, 0), ((0, 0, 0), (1, 0, 0), (1, 0, 1), (0, 0, 1))),
    ((0, 1, 0), ((0, 1, 0), (0, 1, 1), (1, 1, 1), (1, 1, 0))),
    ((0, 0, -1), ((0, 0, 0), (0, 1, 0), (1, 1, 0), (1, 0, 0))),
    ((0, 0, 1), ((0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1))),
)


def draw_box(gl, box: Box) -> None:
    low, high = np.asarray(box.min, dtype=np.float64), np.asarray(box.max, dtype=np.float64)
    gl.glBegin(gl.GL_TRIANGLES)
    for normal, corners in BOX_FACES:
        gl.glNormal3f(*normal)
        for corner in QUAD_AS_TRIANGLES:
            gl.glVertex3f(*np.where(np.asarray(corners[corner]) == 1, high, low))
    gl.glEnd()


def draw_triangle(gl, triangle: Triangle) -> None:
    a, b, c = (np.asarray(p, dtype=np.float64) for p in (triangle.a, triangle.b, triangle.c))
    normal = np.cross(b - a, c - a)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glNormal3f(*(normal / np.linalg.norm(normal)))
    for corner in (a, b, c):
        gl.glVertex3f(*corner)
    gl.glEnd()


def render_raster(scene: SceneDescription, fixed_function: str = "emulated") -> np.ndarray:
    """The (h, w, 3) uint8 GL 1.x picture of the scene, row 0 at the top."""
    from app.scene.offscreen import open_headless

    with open_headless(tuple(scene.camera.size), fixed_function=fixed_function) as gl:
        draw_scene(gl, scene)
        return np.ascontiguousarray(gl.read_image()[:, :, :3])


def comparison_strip(traced: np.ndarray, raster: np.ndarray) -> np.ndarray:
    """Ray traced | rasterized, labelled (app/pictures/sheets.py)."""
    from app.pictures.sheets import labelled_strip

    return labelled_strip(
        [traced, raster], ["ray traced", "GL 1.x raster: no shadows, reflection, refraction"]
    )
