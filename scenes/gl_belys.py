"""GL_BELYS: four lit quads with a green front and a blue back — corner order and normal, every combination.

Lecture page 100 (front and back materials, page 99's glMaterial / glNormal / two-sided calls). Four
squares in the xy-plane, each with `glMaterialfv(GL_FRONT, GL_DIFFUSE, green)` and
`glMaterialfv(GL_BACK, GL_DIFFUSE, blue)`: top row corners counter-clockwise (as seen from +z), bottom
row clockwise; left column normal +z, right column −z. The arrowheads on each square show its corner
order; its label says which combination it is. The light is a headlight (given in eye coordinates, so
it stays with the viewer).

What you see, seen from the front (`view=front`), one-sided lighting (`two_side=off`):

- CCW, n=+z: green — the intended result: corners counter-clockwise and the normal out of the front.
- CCW, n=−z: black — the normal points away from the light (only the 0.2 × 0.2 global ambient is left).
- CW, n=+z: green too, but wrongly: you are looking at this square's *back* (its corners run clockwise),
  and one-sided lighting never uses the back material — it lights the front material with the normal
  as given, whichever side faces you.
- CW, n=−z: black.

With `two_side=on` GL lights back-facing polygons with the back material and the negated normal: now
"CW, n=−z" — the other square whose normal points out of its front — turns blue, the intended look of
a back; "CW, n=+z" turns black. Turn round (`view=back`, the squares rotated 180° about y) and the
roles swap: one-sided, only the squares whose normal happens to face you are lit, always green, so the
blue back is never seen; two-sided, "CCW, n=+z" shows its blue back and "CW, n=−z" its green front —
exactly the two squares whose normal points out of the front are right from both sides. The
lecture's rule: give the corners counter-clockwise and the normal out of the front; most other
combinations give a wrong (for example black) surface.
"""

from __future__ import annotations

import math

import numpy as np

from app.gl import glu
from app.scene.base import LightPositionParam, Param, Scene
from app.scene.labels import draw_label

GREEN = (0.0, 1.0, 0.0, 1.0)
BLUE = (0.0, 0.0, 1.0, 1.0)
SQUARE = ((-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0))  # counter-clockwise seen from +z
# (corner order, normal z, centre x, centre y): one square per combination, rows by corner order.
QUADS = (
    ("CCW", 1.0, -1.4, 1.35),
    ("CCW", -1.0, 1.4, 1.35),
    ("CW", 1.0, -1.4, -1.55),
    ("CW", -1.0, 1.4, -1.55),
)
VIEWS = {"front": 0.0, "back": 180.0}
MAX_VIEW = 1e6


class ViewParam(Param):
    """`front`, `back`, or a rotation about y in degrees."""

    def parse(self, name: str, text: str):
        value = text.strip().lower()
        self.check(name, value)
        return value

    def check(self, name: str, value) -> None:
        try:
            angle = view_angle(value)
        except ValueError:
            angle = math.nan
        if not abs(angle) <= MAX_VIEW:  # NaN too; GL's float sin(1e300 degrees) would be NaN
            raise ValueError(f"parameter {name!r} takes {self.describe()}, not {value!r}")

    def describe(self) -> str:
        return f"front, back or an angle in degrees about y, within ±{MAX_VIEW:g}"


def view_angle(view) -> float:
    """The turn about y in degrees for a `view` value ("front" 0, "back" 180, or a number)."""
    text = str(view).strip().lower()
    return VIEWS[text] if text in VIEWS else float(text)


def gl_matrix(gl, which) -> np.ndarray:
    """glGetDoublev's 16 values (column-major, as GL stores them) as a math-convention matrix."""
    return np.ravel(np.asarray(gl.glGetDoublev(which), np.float64)).reshape((4, 4), order="F")


def label_text(order: str, normal_z: float) -> str:
    return f"{order}, n={'+' if normal_z > 0 else '-'}z"


class GlBelys(Scene):
    """GL_BELYS: green front, blue back — corner order × normal direction, one- or two-sided (p. 100)."""

    name = "gl-belys"
    page = "100"
    size = (360, 360)
    params = {
        "two_side": Param(False, "GL_LIGHT_MODEL_TWO_SIDE: light back faces with the back material"),
        "view": ViewParam("front", "front, back, or degrees turned about y"),
        "light": LightPositionParam(
            (0.0, 0.0, 1.0, 0.0),
            "GL_POSITION of light 0 in eye coordinates (w=0: direction)",
            minimum=-1e3,
            maximum=1e3,
        ),
    }
    keys = {
        "t": "toggle two-sided lighting",
        "v": "front / back view",
        "left/right": "turn the squares 15 degrees",
    }
    examples = (
        {},
        {"two_side": True},
        {"view": "back"},
        {"view": "back", "two_side": True},
        {"view": "35", "two_side": True, "light": (1.0, 1.0, 2.0, 1.0)},
    )

    def init(self, gl) -> None:
        gl.glClearColor(0.35, 0.35, 0.4, 1.0)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, GREEN)  # grön framsida
        gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, BLUE)  # blå baksida
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)

    def reshape(self, gl, width: int, height: int) -> None:
        gl.glViewport(0, 0, width, height)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.gluPerspective(40.0, width / height, 1.0, 30.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        self.window = (width, height)

    def square(self, gl, order: str, normal_z: float) -> None:
        corners = SQUARE if order == "CCW" else SQUARE[::-1]
        gl.glNormal3f(0.0, 0.0, normal_z)
        gl.glBegin(gl.GL_QUADS)
        for x, y in corners:
            gl.glVertex3f(x, y, 0.0)
        gl.glEnd()

    def arrowheads(self, gl, order: str) -> None:
        """A small triangle at each edge's middle pointing along the corner order (unlit, on top)."""
        corners = SQUARE if order == "CCW" else SQUARE[::-1]
        gl.glBegin(gl.GL_TRIANGLES)
        for (x0, y0), (x1, y1) in zip(corners, corners[1:] + corners[:1], strict=True):
            dx, dy = (x1 - x0) / 2.0, (y1 - y0) / 2.0  # half an edge: unit length along the edge
            mx, my = 0.8 * (x0 + x1) / 2.0, 0.8 * (y0 + y1) / 2.0  # edge middle, pulled inside
            gl.glVertex3f(mx + 0.16 * dx, my + 0.16 * dy, 0.0)
            gl.glVertex3f(mx - 0.1 * dx - 0.09 * dy, my - 0.1 * dy + 0.09 * dx, 0.0)
            gl.glVertex3f(mx - 0.1 * dx + 0.09 * dy, my - 0.1 * dy - 0.09 * dx, 0.0)
        gl.glEnd()

    def display(self, gl) -> None:
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE if self["two_side"] else gl.GL_FALSE)
        gl.glLoadIdentity()
        # The light is given with the identity modelview: a headlight in eye coordinates.
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, self["light"])
        gl.gluLookAt(0.0, 0.0, 9.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
        gl.glRotated(view_angle(self["view"]), 0.0, 1.0, 0.0)
        label_points = []
        for order, normal_z, cx, cy in QUADS:
            gl.glPushMatrix()
            gl.glTranslated(cx, cy, 0.0)
            self.square(gl, order, normal_z)
            label_points.append((cx, cy - 1.2, 0.0))
            gl.glPopMatrix()
        # The corner-order arrows, drawn unlit over the squares so they show from either side.
        gl.glDisable(gl.GL_LIGHTING)
        gl.glDisable(gl.GL_DEPTH_TEST)
        gl.glColor3f(1.0, 0.85, 0.2)
        for order, _normal_z, cx, cy in QUADS:
            gl.glPushMatrix()
            gl.glTranslated(cx, cy, 0.0)
            self.arrowheads(gl, order)
            gl.glPopMatrix()
        self.labels(gl, label_points)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_LIGHTING)

    def labels(self, gl, points) -> None:
        """Each square's combination below it (projected with the current matrices), and a title."""
        modelview = gl_matrix(gl, gl.GL_MODELVIEW_MATRIX)
        projection = gl_matrix(gl, gl.GL_PROJECTION_MATRIX)
        width, height = self.window
        windows = glu.project(np.array(points), modelview, projection, (0, 0, width, height))
        for (order, normal_z, _cx, _cy), (x, y, _z) in zip(QUADS, windows, strict=True):
            draw_label(gl, label_text(order, normal_z), round(x), round(y) - 14, anchor="lc")
        sides = "two-sided" if self["two_side"] else "one-sided"
        angle = view_angle(self["view"])
        seen = {0.0: "the front", 180.0: "the back"}.get(angle % 360.0, f"{angle:g} degrees round")
        draw_label(gl, f"{sides}, seen from {seen}", 4, height - 4, anchor="ul")

    def centre_pixels(self, width: int, height: int) -> list[tuple[int, int]]:
        """Window pixel (x, y from the bottom) of each square's centre, with the same matrices as display."""
        projection = glu.perspective(40.0, width / height, 1.0, 30.0)
        angle = math.radians(view_angle(self["view"]))
        turn = np.eye(4)
        turn[0, 0], turn[0, 2], turn[2, 0], turn[2, 2] = (
            math.cos(angle),
            math.sin(angle),
            -math.sin(angle),
            math.cos(angle),
        )
        modelview = glu.look_at((0.0, 0.0, 9.0), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0)) @ turn
        points = np.array([(cx, cy, 0.0) for _order, _n, cx, cy in QUADS])
        windows = glu.project(points, modelview, projection, (0, 0, width, height))
        return [(int(x), int(y)) for x, y, _z in windows]

    def key(self, k: str) -> None:
        if k == "t":
            self.values["two_side"] = not self["two_side"]
        elif k == "v":
            self.values["view"] = "back" if view_angle(self["view"]) % 360.0 == 0.0 else "front"
        elif k in ("left", "right"):
            turned = view_angle(self["view"]) + (15.0 if k == "right" else -15.0)
            self.values["view"] = f"{math.fmod(turned, 360.0):g}"
