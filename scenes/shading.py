"""Flat, Gouraud and Phong shading side by side: a sphere, a cube and one large quad (pages 97–98).

Three columns, the same lit objects in each: flat (`glShadeModel(GL_FLAT)`, one value per polygon from
its true normal), Gouraud (`GL_SMOOTH`: per-vertex normals averaged from the neighbouring faces with
`app.models.normals.vertex_normals` — "this step you must do yourself" — lit at the corners, colours
interpolated) and Phong (normals interpolated, lit per fragment: the emulation's `gl.PHONG`, which
fixed-function GL does not have; `models=gl` leaves it out). The light is positional, at the eye, with a
local viewer, so on a flat face the highlight lies where the face is nearest the eye.

What you see: the coarse sphere (`slices`, `stacks`) is faceted flat, smooth but with a blotchy,
polygon-shaped highlight under Gouraud, smooth with a round highlight under Phong. The cube keeps its
edges (a 45° crease angle stops the averaging across them). The quad has one normal at every corner,
so flat and Gouraud give the same picture (page 98) — and both miss the highlight in its middle, since
no corner sees it; Phong catches it. `specular=reflect` switches to the lecture's (R·V)^n (page 94)
instead of OpenGL's half-vector (N·H)^n; `normals=face` / `normals=vertex` draws the face normals or the
averaged vertex normals as short yellow lines.
"""

from __future__ import annotations

import numpy as np

from app.models import materials, polygons
from app.models.normals import face_normals, vertex_normals
from app.scene.base import Param, Scene
from app.scene.labels import draw_label
from app.scene.viewport_grid import drawable, grid

MODELS = {"all": ("flat", "gouraud", "phong"), "gl": ("flat", "gouraud")}
TITLES = {"flat": "flat (GL_FLAT)", "gouraud": "Gouraud (GL_SMOOTH)", "phong": "Phong (per fragment)"}
OBJECTS = ("sphere", "cube", "quad")
TITLE_BAND = 18
DISTANCE = 3.6  # eye to each object's centre
ORIENTATION = {"sphere": (0.0, 0.0), "cube": (25.0, -35.0), "quad": (0.0, 0.0)}  # about x, about y


class Shading(Scene):
    """Shading: flat / Gouraud / Phong side by side; Gouraud misses a highlight in a face's middle (pp. 97-98)."""

    name = "shading"
    page = "97, 98"
    size = (600, 560)
    params = {
        "models": Param("all", "all: flat, Gouraud, Phong; gl: only what GL 1.x has", choices=tuple(MODELS)),
        "slices": Param(12, "sphere slices", minimum=3, maximum=128),
        "stacks": Param(8, "sphere stacks", minimum=2, maximum=128),
        "specular": Param(
            "half", "half: OpenGL's (N.H)^n; reflect: the lecture's (R.V)^n", choices=("half", "reflect")
        ),
        "shininess": Param(60.0, "GL_SHININESS n", minimum=0.0, maximum=128.0),
        "normals": Param(
            "off", "draw normals: off, face or vertex (averaged)", choices=("off", "face", "vertex")
        ),
        "material": Param("polished_copper", "material", choices=tuple(sorted(materials.MATERIALS))),
    }
    keys = {
        "n": "normals: off / face / vertex",
        "s": "specular: half vector / R.V",
        "+/-": "finer / coarser sphere",
    }
    examples = (
        {},
        {"models": "gl"},
        {"specular": "reflect", "normals": "vertex", "slices": 8, "stacks": 6},
        {"models": "gl", "normals": "face", "shininess": 20.0, "slices": 24, "stacks": 16},
    )

    @classmethod
    def native_can_draw(cls, values) -> bool:
        return values["models"] == "gl" and values["specular"] == "half"

    def meshes(self) -> dict[str, tuple[np.ndarray, list, np.ndarray, np.ndarray]]:
        """object -> (vertices, faces, face normals, averaged vertex normals per face corner)."""
        models = {
            "sphere": polygons.uv_sphere(self["slices"], self["stacks"]),
            "cube": polygons.cube(1.3),
            "quad": polygons.quad(2.2),
        }
        out = {}
        for name, (vertices, faces) in models.items():
            crease = 45.0 if name == "cube" else None
            if crease is None:
                smooth = vertex_normals(vertices, faces, weighting="angle")
                corner_normals = [smooth[face] for face in faces]
            else:
                split_vertices, split_normals, split_faces = vertex_normals(
                    vertices, faces, weighting="angle", crease_angle_deg=crease
                )
                corner_normals = [split_normals[face] for face in split_faces]
            out[name] = (vertices, faces, face_normals(vertices, faces), corner_normals)
        return out

    def init(self, gl) -> None:
        gl.glClearColor(0.1, 0.1, 0.12, 1.0)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, gl.GL_TRUE)

    def reshape(self, gl, width: int, height: int) -> None:
        self.window = (width, height)

    def cells(self, width: int, height: int) -> dict[tuple[str, str], tuple[int, int, int, int]]:
        """(shading model, object) -> viewport: one column per model, one row per object."""
        columns = MODELS[self["models"]]
        viewports = grid(len(columns) * len(OBJECTS), width, height, columns=len(columns), top=TITLE_BAND)
        return {
            (model, obj): viewports[row * len(columns) + column]
            for row, obj in enumerate(OBJECTS)
            for column, model in enumerate(columns)
        }

    def display(self, gl) -> None:
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        specular = gl.SPECULAR_REFLECT if self["specular"] == "reflect" else gl.SPECULAR_HALF_VECTOR
        gl.glLightModeli(gl.LIGHT_MODEL_SPECULAR, specular)
        material = materials.MATERIALS[self["material"]]
        if getattr(self, "models_for", None) != (self["slices"], self["stacks"]):  # new or re-tessellated
            self.models, self.models_for = self.meshes(), (self["slices"], self["stacks"])
        width, height = self.window
        for (model, obj), (x, y, w, h) in self.cells(width, height).items():
            if not drawable((x, y, w, h)):  # a window too small for every picture keeps what fits
                continue
            gl.glViewport(x, y, w, h)
            gl.glMatrixMode(gl.GL_PROJECTION)
            gl.glLoadIdentity()
            gl.gluPerspective(40.0, w / h, 1.0, 10.0)
            gl.glMatrixMode(gl.GL_MODELVIEW)
            gl.glLoadIdentity()
            gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 0.0, 0.0, 1.0))  # at the eye
            gl.glTranslated(0.0, 0.0, -DISTANCE)
            about_x, about_y = ORIENTATION[obj]
            gl.glRotated(about_x, 1.0, 0.0, 0.0)
            gl.glRotated(about_y, 0.0, 1.0, 0.0)
            materials.apply(gl, material, gl.GL_FRONT)
            gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, self["shininess"])
            self.draw(gl, model, *self.models[obj])
            if self["normals"] != "off":
                self.draw_normals(gl, *self.models[obj])
        for (model, obj), (x, _y, _w, _h) in self.cells(width, height).items():
            if obj == OBJECTS[0]:
                draw_label(gl, TITLES[model], x + 4, height - 2, anchor="ul")

    def draw(self, gl, model: str, vertices, faces, face_normal, corner_normals) -> None:
        if model == "flat":
            gl.glShadeModel(gl.GL_FLAT)
        else:
            gl.glShadeModel(gl.GL_SMOOTH if model == "gouraud" else gl.PHONG)
        for face, normal, normals in zip(faces, face_normal, corner_normals, strict=True):
            gl.glBegin(gl.GL_POLYGON)
            if model == "flat":
                gl.glNormal3f(*normal)  # the polygon's true normal, for all its corners
            for index, corner_normal in zip(face, normals, strict=True):
                if model != "flat":
                    gl.glNormal3f(*corner_normal)
                gl.glVertex3f(*vertices[index])
            gl.glEnd()

    def draw_normals(self, gl, vertices, faces, face_normal, corner_normals) -> None:
        """Short yellow lines: each face's true normal at its centre, or the averaged corner normals."""
        gl.glDisable(gl.GL_LIGHTING)
        gl.glColor3f(1.0, 0.9, 0.2)
        gl.glBegin(gl.GL_LINES)
        for face, normal, normals in zip(faces, face_normal, corner_normals, strict=True):
            points = vertices[face]
            if self["normals"] == "face":
                starts, directions = [points.mean(axis=0)], [normal]
            else:
                starts, directions = points, normals
            for start, direction in zip(starts, directions, strict=True):
                gl.glVertex3f(*start)
                gl.glVertex3f(*(start + 0.25 * np.asarray(direction)))
        gl.glEnd()
        gl.glEnable(gl.GL_LIGHTING)

    def key(self, k: str) -> None:
        if k == "n":
            order = ("off", "face", "vertex")
            self.values["normals"] = order[(order.index(self["normals"]) + 1) % 3]
        elif k == "s":
            self.values["specular"] = "reflect" if self["specular"] == "half" else "half"
        elif k in ("+", "-"):
            factor = 2 if k == "+" else 0.5
            self.values["slices"] = int(min(max(self["slices"] * factor, 3), 128))
            self.values["stacks"] = int(min(max(self["stacks"] * factor, 2), 128))
