"""The lit test scenes that the shading benchmark, its charts and stability rows 1–2 share.

Three scene kinds, each a camera, eye-space lights, a material and a mesh at tessellation n:

- `sphere`: the smooth unit sphere as glutSolidSphere(1, n, ⌈n/2⌉) tessellates it (flat shading shows
  facets, Gouraud a polygonal highlight, both a polygonal outline);
- `face-highlight`: a 2×2 square as an n×n grid (n odd, so no vertex lies under the light) with a
  point light just above its centre: the highlight falls inside one large face, where Gouraud cannot
  see it (lecture page 97);
- `teapot`: freeglut's Bezier teapot on an n×n grid per patch. It has no closed form, so its
  reference is the per-fragment (Phong) rendering of the finest grid, and says so.

Meshes are submitted as GL_TRIANGLES with each triangle's provoking vertex last, so flat shading
picks the very normal glutSolidSphere's strips would; they are compiled once into a display list
(GPU-resident on both pipelines), so a frame measures shading, not Python.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from app.gl import glu
from app.models import glut_solids, teapot
from app.models.lights import Light
from app.models.lod import SLICE_LADDER, stacks_for_slices
from app.models.materials import Material
from app.models.mesh import GL_TRIANGLE_STRIP, GL_TRIANGLES, Mesh
from app.oracle import reference
from app.oracle.lighting_model import LightModel, apply_light

SHADINGS = ("flat", "gouraud", "phong")
CLEAR = (0.0, 0.0, 0.0, 0.0)
PLASTIC = Material(
    "bench-plastic",
    ambient=(0.1, 0.1, 0.15, 1.0),
    diffuse=(0.55, 0.35, 0.25, 1.0),
    specular=(0.8, 0.8, 0.8, 1.0),
    shininess=40.0,
)
SHINY = Material(
    "bench-shiny",
    ambient=(0.05, 0.05, 0.1, 1.0),
    diffuse=(0.2, 0.3, 0.6, 1.0),
    specular=(1.0, 1.0, 1.0, 1.0),
    shininess=100.0,
)


@dataclass(frozen=True)
class Case:
    """One scene kind: everything a GL program and the analytic reference both need."""

    kind: str
    ladder: tuple[int, ...]
    modelview: np.ndarray
    projection_of: object  # aspect -> (4, 4) projection (math convention)
    lights: tuple[Light, ...]  # eye space
    material: Material
    mesh_of: object  # n -> Mesh
    shapes: tuple = ()  # analytic shapes; empty: no closed form (the reference is `reference_n` Phong)
    reference_n: int = 0
    light_model: LightModel = field(default_factory=LightModel)

    def projection(self, size) -> np.ndarray:
        return self.projection_of(size[0] / size[1])


def _sphere_mesh(n: int) -> Mesh:
    return glut_solids.solid_sphere(1.0, n, stacks_for_slices(n))


def grid_mesh(n: int, half: float = 1.0) -> Mesh:
    """The square [−half, half]² in z = 0 as n×n quads, two triangles each, normals +z."""
    ticks = np.linspace(-half, half, n + 1)
    x, y = np.meshgrid(ticks, ticks, indexing="xy")
    positions = np.column_stack([x.ravel(), y.ravel(), np.zeros(x.size)])
    normals = np.broadcast_to((0.0, 0.0, 1.0), positions.shape)
    r, c = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    a = (r * (n + 1) + c).ravel()
    b, d = a + 1, a + n + 1
    quads = np.stack([a, b, d + 1, a, d + 1, d], axis=1).ravel()
    return Mesh(positions, normals, ((GL_TRIANGLES, quads),), smooth=False, name=f"grid-{n}")


def _teapot_mesh(n: int) -> Mesh:
    positions, normals = teapot.teapot_grid(1.0, n)
    draws = ((GL_TRIANGLES, teapot.solid_triangles(teapot.PATCH_COUNT, n)),)
    return Mesh(positions, normals, draws, smooth=True, name=f"teapot-{n}")


def _look(eye, centre=(0.0, 0.0, 0.0)):
    return glu.look_at(eye, centre, (0.0, 1.0, 0.0))


def _eye_light(modelview, position, **values) -> Light:
    """A light given in model space, as GL stores it: transformed by the modelview of the glLight call."""
    eye = modelview @ np.asarray(position, dtype=np.float64)
    return Light.gl_default(0, position=tuple(float(v) for v in eye), **values)


def cases() -> dict[str, Case]:
    """The three scene kinds, fresh each call (no module-global state)."""
    sphere_view = _look((0.0, 0.0, 5.0))
    face_view = _look((0.0, -0.6, 3.0))
    teapot_view = _look((0.0, 1.2, 3.2))
    return {
        "sphere": Case(
            kind="sphere",
            ladder=SLICE_LADDER,
            modelview=sphere_view,
            projection_of=lambda aspect: glu.perspective(30.0, aspect, 1.0, 20.0),
            lights=(Light.gl_default(0, position=(0.5, 0.6, 1.0, 0.0)),),
            material=PLASTIC,
            mesh_of=_sphere_mesh,
            shapes=(reference.Sphere(radius=1.0, material=PLASTIC),),
        ),
        "face-highlight": Case(
            kind="face-highlight",
            ladder=(1, 3, 5, 9, 17, 33, 65, 129),
            modelview=face_view,
            projection_of=lambda aspect: glu.perspective(45.0, aspect, 0.5, 20.0),
            lights=(_eye_light(face_view, (0.0, 0.0, 0.6, 1.0)),),
            material=SHINY,
            mesh_of=grid_mesh,
            shapes=(reference.Plane(half_size=(1.0, 1.0), material=SHINY),),
        ),
        "teapot": Case(
            kind="teapot",
            ladder=(3, 4, 6, 8, 12, 16, 24, 32),
            modelview=teapot_view,
            projection_of=lambda aspect: glu.perspective(40.0, aspect, 1.0, 20.0),
            lights=(Light.gl_default(0, position=(0.4, 0.8, 1.0, 0.0)),),
            material=PLASTIC,
            mesh_of=_teapot_mesh,
            reference_n=48,
        ),
    }


def triangles(mesh: Mesh) -> np.ndarray:
    """Vertex indices as independent triangles, each with its provoking vertex last (GL's rule for
    strips and triangles alike), odd strip triangles reordered so the winding stays the same."""
    out = []
    for mode, indices in mesh.draws:
        if mode == GL_TRIANGLES:
            out.append(indices.reshape(-1, 3))
        elif mode == GL_TRIANGLE_STRIP:
            i = np.arange(len(indices) - 2)
            even = i % 2 == 0
            first = np.where(even, indices[i], indices[i + 1])
            second = np.where(even, indices[i + 1], indices[i])
            out.append(np.column_stack([first, second, indices[i + 2]]))
        else:
            raise ValueError(f"mesh {mesh.name!r} draws mode {mode}; the shading cases need triangles")
    return np.concatenate(out)


def submit(gl, mesh: Mesh) -> None:
    """The mesh in immediate mode, as the lecture's programs draw."""
    corners = triangles(mesh).ravel()
    positions, normals = mesh.positions[corners], mesh.normals[corners]
    gl.glBegin(gl.GL_TRIANGLES)
    for p, nrm in zip(positions.tolist(), normals.tolist(), strict=True):
        gl.glNormal3f(*nrm)
        gl.glVertex3f(*p)
    gl.glEnd()


def compile_mesh(gl, mesh: Mesh):
    """A callable drawing `mesh`: a display list where the pipeline has them, immediate mode otherwise."""
    try:
        name = gl.glGenLists(1)
        gl.glNewList(name, gl.GL_COMPILE)
        submit(gl, mesh)
        gl.glEndList()
    except (AttributeError, NotImplementedError):
        return lambda: submit(gl, mesh)
    return lambda: gl.glCallList(name)


def setup(gl, case: Case, size, shading: str) -> None:
    """Camera, light, material and shade model on any `gl` namespace (native Phong raises)."""
    if shading not in SHADINGS:
        raise ValueError(f"unknown shading {shading!r}; accepted: {', '.join(SHADINGS)}")
    gl.glViewport(0, 0, *size)
    gl.glClearColor(*CLEAR)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadMatrixd(case.projection(size).T.ravel().tolist())
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()  # lights are given in eye space
    for index, light in enumerate(case.lights):
        apply_light(gl, index, light)
    from app.models.materials import apply

    apply(gl, case.material)
    gl.glLoadMatrixd(case.modelview.T.ravel().tolist())
    mode = {"flat": gl.GL_FLAT, "gouraud": gl.GL_SMOOTH, "phong": getattr(gl, "PHONG", None)}[shading]
    gl.glShadeModel(mode)


def frame(gl, draw) -> None:
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    draw()


def mask_of(image: np.ndarray) -> np.ndarray:
    """Covered pixels: the clear colour has alpha 0, every lit material here alpha 1."""
    return image[:, :, 3] > 0


def analytic(case: Case, size) -> reference.Rendering:
    """The exact shape lit per pixel (cases with a closed form only)."""
    if not case.shapes:
        raise ValueError(f"scene kind {case.kind!r} has no analytic reference")
    return reference.render(
        case.shapes,
        case.modelview,
        case.projection(size),
        (0, 0, *size),
        case.lights,
        case.light_model,
        CLEAR,
        size,
    )


def sphere_slices(case: Case, size, tolerance_px: float) -> int:
    """The slice count whose outline stays within `tolerance_px` of the true one (`slices_for_sphere`)
    for the unit sphere at the case's model origin."""
    from app.models.lod import slices_for_sphere

    centre = case.modelview @ np.array([0.0, 0.0, 0.0, 1.0])
    return slices_for_sphere(centre[:3], 1.0, case.projection(size), (0, 0, *size), tolerance_px)[0]
