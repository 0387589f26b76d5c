"""GL_ANIM: two turning spheres, the right one partly hiding the left — and the view from above.

Lecture page 101 (example 17 of the OpenGL booklet). Two unlit spheres of radius 1, the left one
(orange) a little farther away than the right one (blue), stand side by side; the eye stands straight
in front of the right sphere, `distance` radii from its centre, and looks at the point between them.
The field of view is fitted to the pair, so the spheres fill the picture at any distance. With
`period` > 0 the pair turns about the vertical axis through its middle (one turn per `period`
seconds; `--time T` renders the moment T, `angle` adds a fixed turn).

What you see: at short distances the left sphere looks like a tall ellipse — not because perspective
squashes it (its whole outline is, if anything, a little *wider* than tall), but because the nearer
right sphere covers its right-hand side. The inset on the right shows it from above: the eye, the
frustum's side edges, both spheres and the sight lines from the eye tangent to each; the right sphere's
inner sight line cuts through the left sphere, and everything behind that line is hidden. At longer
distances the sight lines become parallel, the cut moves off the left sphere and it looks round again
("På längre observatörsavstånd blir det mera normalt"). Without lighting the spheres are flat discs of
colour; GL_LJUS (`gl-ljus`) adds the light.
"""

from __future__ import annotations

import math

import numpy as np

from app.gl import glu
from app.models import sphere_outline
from app.models.lod import sphere_tessellation
from app.scene.base import Param, Scene
from app.scene.labels import draw_label

RADIUS = 1.0
LEFT = (-1.05, 0.0, -1.0)  # a little farther from the eye than the right one
RIGHT = (1.05, 0.0, 1.0)
SPHERE_COLOURS = ((0.95, 0.45, 0.15), (0.25, 0.45, 0.95))  # left, right
INSET_FRACTION = 0.3  # of the window's width, on the right
BACKGROUND = (0.08, 0.08, 0.1)


def turned(point, degrees: float) -> np.ndarray:
    """`point` turned about the y-axis by `degrees`, as glRotated(degrees, 0, 1, 0) turns it."""
    a = math.radians(degrees)
    x, y, z = point
    return np.array([x * math.cos(a) + z * math.sin(a), y, -x * math.sin(a) + z * math.cos(a)])


class GlAnim(Scene):
    """GL_ANIM: two turning spheres, why the left one looks like an ellipsoid, seen from above (p. 101)."""

    name = "gl-anim"
    page = "101"
    size = (640, 400)
    params = {
        "distance": Param(4.0, "eye to the right sphere's centre, in radii", minimum=1.5, maximum=64.0),
        "period": Param(8.0, "seconds per turn of the pair (0: no turning)", minimum=0.0, maximum=1e6),
        "angle": Param(
            0.0, "a fixed turn of the pair about the vertical axis, degrees", minimum=-1e6, maximum=1e6
        ),
        "tolerance": Param(
            0.5, "sphere outline tolerance in pixels (sets the tessellation)", minimum=0.05, maximum=100.0
        ),
    }
    keys = {
        "+/-": "observer distance x2 / /2",
        "space": "stop / start turning",
    }
    examples = ({}, {"distance": 2.0}, {"distance": 16.0}, {"angle": 60.0})

    def __init__(self, **values) -> None:
        super().__init__(**values)
        self.t = 0.0
        self.clock = 0.0  # the last idle time: space restarts the turning from there
        self.turning_from = 0.0
        self.stopped_period = 8.0  # what space turns at again after stopping
        self.window = tuple(self.size)  # until reshape says otherwise

    # --- the observer ----------------------------------------------------------------------
    def eye(self) -> tuple[float, float, float]:
        """Straight in front of the right sphere (at the lecture's moment, turn 0)."""
        return (RIGHT[0], 0.0, RIGHT[2] + self["distance"])

    def turn(self) -> float:
        period = self["period"]
        # The part of a turn since the last whole one: t / period overflows for a tiny period.
        return self["angle"] + (360.0 * (math.fmod(self.t, period) / period) if period > 0 else 0.0)

    def view_matrix(self) -> np.ndarray:
        return glu.look_at(self.eye(), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0))

    def eye_centres(self, degrees: float) -> list[np.ndarray]:
        """Both centres in eye coordinates after turning the pair by `degrees`."""
        view = self.view_matrix()
        return [(view @ np.append(turned(c, degrees), 1.0))[:3] for c in (LEFT, RIGHT)]

    def fovy(self, aspect: float) -> float:
        """Fitted to the pair as the lecture shows it (turn 0), so it keeps its size on screen."""
        return sphere_outline.fitted_fovy(self.eye_centres(0.0), RADIUS, aspect)

    def viewports(self) -> tuple[tuple[int, int, int, int], tuple[int, int, int, int]]:
        width, height = self.window
        inset = round(width * INSET_FRACTION)
        return (0, 0, width - inset, height), (width - inset, 0, inset, height)

    # --- GLUT callbacks ----------------------------------------------------------------------
    def init(self, gl) -> None:
        gl.glClearColor(*BACKGROUND, 1.0)
        gl.glEnable(gl.GL_DEPTH_TEST)

    def reshape(self, gl, width: int, height: int) -> None:
        self.window = (width, height)  # display sets a viewport for the view and one for the inset

    def idle(self, t: float) -> None:
        self.clock = t
        self.t = t - self.turning_from

    def key(self, k: str) -> None:
        if k in ("+", "-"):
            scaled = self["distance"] * (2.0 if k == "+" else 0.5)
            self.values["distance"] = min(max(scaled, 1.5), 64.0)
        elif k == " ":  # GLUT's keyboard callback gives space as " "
            # Stop where the pair is (the angle keeps the turn) or turn on from there.
            self.values["angle"] = math.fmod(self.turn(), 360.0)
            if self["period"]:
                self.stopped_period, self.values["period"] = self["period"], 0.0
            else:
                self.values["period"] = self.stopped_period
            self.turning_from, self.t = self.clock, 0.0

    def display(self, gl) -> None:
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        (x, y, w, h), inset = self.viewports()
        gl.glViewport(x, y, w, h)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        fovy = self.fovy(w / h)
        near = max(0.05, 0.5 * (self["distance"] - RADIUS))
        gl.gluPerspective(fovy, w / h, near, self["distance"] + 8.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.gluLookAt(*self.eye(), 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
        self.light(gl)
        gl.glPushMatrix()
        gl.glRotated(self.turn(), 0.0, 1.0, 0.0)
        for index, centre in enumerate((LEFT, RIGHT)):
            gl.glPushMatrix()
            gl.glTranslated(*centre)
            self.sphere_material(gl, index)
            # As finely as the outline tolerance asks at this size on screen, and no finer.
            gl.glutSolidSphere(RADIUS, *sphere_tessellation(gl, RADIUS, self["tolerance"]))
            gl.glPopMatrix()
        gl.glPopMatrix()
        if inset[2] >= 1:  # a window one pixel wide has no room beside the view
            self.inset(gl, inset, fovy, w / h)
        draw_label(gl, f"distance {self['distance']:g} radii, fovy {fovy:.1f} deg", 4, h - 4, anchor="ul")

    # What GL_LJUS changes: the light and the materials ---------------------------------------
    def light(self, gl) -> None:
        pass

    def sphere_material(self, gl, index: int) -> None:
        gl.glColor3f(*SPHERE_COLOURS[index])

    def sphere_colour(self, index: int) -> tuple[float, float, float]:
        return SPHERE_COLOURS[index]

    # --- the view from above -------------------------------------------------------------------
    def inset(self, gl, viewport, fovy: float, aspect: float) -> None:
        """Eye, frustum edges, spheres and tangent sight lines in the xz-plane, seen from +y."""
        x, y, w, h = viewport
        eye = np.array(self.eye())[[0, 2]]
        # Screen y is -z: the eye near the bottom, looking up; one scale for x and y so circles
        # stay round, large enough for the turning pair (2.7 from the middle) and the eye.
        bottom = -(eye[1] + 0.8)
        scale = max((2.7 - bottom) / h, 2.0 * 2.7 / w)
        top, half = bottom + scale * h, scale * w / 2.0
        gl.glViewport(x, y, w, h)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(-half, half, bottom, top, -10.0, 10.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glRotated(90.0, 1.0, 0.0, 0.0)  # look down the y-axis: world z becomes screen -y
        gl.glDisable(gl.GL_LIGHTING)
        gl.glDisable(gl.GL_DEPTH_TEST)
        gl.glColor3f(0.2, 0.2, 0.24)
        gl.glBegin(gl.GL_QUADS)
        for px, pz in ((-half, -bottom), (half, -bottom), (half, -top), (-half, -top)):
            gl.glVertex3f(px, 0.0, pz)
        gl.glEnd()
        # The frustum's left and right edges, half-angle atan(tan(fovy/2) * aspect) about the gaze.
        gaze = -eye / np.linalg.norm(eye)
        half_x = math.atan(math.tan(math.radians(fovy) / 2.0) * aspect)
        reach = eye[1] + 4.0
        gl.glColor3f(0.6, 0.6, 0.6)
        gl.glBegin(gl.GL_LINES)
        for sign in (1.0, -1.0):
            c, s = math.cos(sign * half_x), math.sin(sign * half_x)
            edge = np.array([c * gaze[0] - s * gaze[1], s * gaze[0] + c * gaze[1]])
            gl.glVertex3f(eye[0], 0.0, eye[1])
            gl.glVertex3f(eye[0] + reach * edge[0], 0.0, eye[1] + reach * edge[1])
        gl.glEnd()
        for index, centre in enumerate((LEFT, RIGHT)):
            c = turned(centre, self.turn())[[0, 2]]
            gl.glColor3f(*self.sphere_colour(index))
            gl.glBegin(gl.GL_POLYGON)
            for k in range(64):
                a = 2.0 * math.pi * k / 64
                gl.glVertex3f(c[0] + RADIUS * math.cos(a), 0.0, c[1] - RADIUS * math.sin(a))
            gl.glEnd()
            # The two sight lines that graze this sphere, from the eye to where they touch it.
            gl.glColor3f(*(0.5 + 0.5 * v for v in self.sphere_colour(index)))
            gl.glBegin(gl.GL_LINES)
            for touch in sphere_outline.tangent_points(eye, c, RADIUS):
                gl.glVertex3f(eye[0], 0.0, eye[1])
                gl.glVertex3f(touch[0], 0.0, touch[1])
            gl.glEnd()
        gl.glColor3f(1.0, 1.0, 1.0)  # the eye: a small triangle pointing along the gaze
        size = (top - bottom) / h * 7.0
        gl.glBegin(gl.GL_TRIANGLES)
        side = np.array([-gaze[1], gaze[0]])
        for point in (eye + size * gaze, eye - size * gaze + size * side, eye - size * gaze - size * side):
            gl.glVertex3f(point[0], 0.0, point[1])
        gl.glEnd()
        gl.glEnable(gl.GL_DEPTH_TEST)
        draw_label(gl, "seen from above", x + 4, h - 4, anchor="ul")
        eye_x = x + (eye[0] + half) / (2.0 * half) * w
        eye_y = (-eye[1] - bottom) / (top - bottom) * h
        draw_label(gl, "eye", round(eye_x) + 9, round(eye_y) - 7)
