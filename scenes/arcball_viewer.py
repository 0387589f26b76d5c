"""Arcball viewer: turn a lit GLUT solid with the mouse on Shoemake's ball (bågboll).

Lecture page 90. What you see: one of GLUT's solids (default the teapot, `--set object=…`) in a
material from McReynolds & Blythe's table (`--set material=…`, `m` cycles), lit by up to three lights
that stay with the viewer while the object turns. Drag with the left button and the object turns
as if a glass ball around it were dragged by the point under the mouse: start point, current point
and the ball's centre span a plane (a great circle), and the turn is about that plane's normal by
the angle between the two points. The mouse is taken to model coordinates with gluUnProject (a ray
from the near to the far plane, intersected with the ball; outside the ball it slides along the
rim). Right drag (up: nearer) or the wheel zooms, middle drag pans; `b` draws the ball as
Shoemake's paper does — its silhouette circle and the arc from the press point to the current
point (after the release, the arc of the drag just made).

The three models (`--set model=…`, `a` cycles) differ in **path dependence**:

- `shoemake` (default): the orientation depends only on where the drag started and where the mouse
  is now — move in a circle and return, and the object is exactly where it was. A drag across the
  whole ball turns it by 180° (`gain=1`, the lecture's statement; Shoemake's paper uses `gain=2`).
- `bell` (Gavin Bell's trackball, sphere inside, hyperbolic sheet outside) and `holroyd` (Bell's
  surface projected onto the ball) add a small rotation per mouse event: the path matters, a closed
  loop leaves a net turn, and small circles near the rim spin the object about the view axis.

Keys: `f` / `g` / `p` flat, Gouraud, Phong shading (Phong is per-fragment lighting, which only the
emulation has: OpenGL 1.x cannot do it, so native draws no such picture); `m` / `M` material, `o` /
`O` object, `l` one to three lights, `2` two-sided lighting (the back material, cyan, appears on
faces seen from behind — inside the spout, or every back face in wireframe), `n` GL_NORMALIZE (the
solids are drawn with glScale, so without it the normals are too long and the lighting too bright,
page 99), `w` fill / line / point, `b` the ball, `c` axis constraint (none, view axes, object axes),
`a` arcball model, `+` / `-` distance, `r` reset the view, `h` the help overlay. Holding shift
while dragging turns about the nearest view axis only, ctrl about the nearest object axis
(Shoemake's constraints; headless: `--drag shift+x0,y0:x1,y1`).
"""

from __future__ import annotations

import math

import numpy as np

from app.arcball import MODELS, Arcball
from app.gl import glu
from app.models.materials import GL_BACK, GL_FRONT, MATERIALS, apply
from app.scene.base import Param, Scene
from app.scene.overlay import draw_help, text_panel

# name -> (GLUT call, its arguments, uniform scale to fit the unit ball, rotations (angle, axis)
# applied before it, translation applied before those). Each is drawn at freeglut's own size and
# scaled, so glScale is in every chain and GL_NORMALIZE matters for every object (page 99).
OBJECTS = {
    "teapot": ("glutSolidTeapot", (1.0,), 0.56, ((20.0, (1, 0, 0)),), (0.0, 0.0, 0.0)),
    "sphere": ("glutSolidSphere", (1.0, 32, 24), 0.9, ((-70.0, (1, 0, 0)),), (0.0, 0.0, 0.0)),
    "cube": ("glutSolidCube", (1.0,), 1.1, ((25.0, (1, 0, 0)), (-35.0, (0, 1, 0))), (0.0, 0.0, 0.0)),
    "torus": ("glutSolidTorus", (0.3, 0.7, 24, 48), 0.95, ((-60.0, (1, 0, 0)),), (0.0, 0.0, 0.0)),
    "cone": ("glutSolidCone", (1.0, 2.0, 32, 8), 0.7, ((-80.0, (1, 0, 0)),), (0.0, 0.0, -1.0)),
    "icosahedron": ("glutSolidIcosahedron", (), 0.95, ((20.0, (1, 0, 0)),), (0.0, 0.0, 0.0)),
    "dodecahedron": ("glutSolidDodecahedron", (), 0.55, ((20.0, (1, 0, 0)),), (0.0, 0.0, 0.0)),
    "octahedron": ("glutSolidOctahedron", (), 0.95, ((20.0, (1, 1, 0)),), (0.0, 0.0, 0.0)),
    "tetrahedron": ("glutSolidTetrahedron", (), 0.95, ((20.0, (1, 0, 0)),), (0.0, 0.0, 0.0)),
}

# Lights in the ball's frame before the arcball's rotation: they stay with the viewer while the
# object turns under them. A white key light from the upper left, a cool fill from the lower right,
# a warm point light above and in front (to show a positional light's moving highlight).
LIGHTS = (
    {"position": (-1.0, 1.0, 1.0, 0.0), "diffuse": (1.0, 1.0, 1.0, 1.0), "specular": (1.0, 1.0, 1.0, 1.0)},
    {"position": (1.0, -0.6, 0.6, 0.0), "diffuse": (0.3, 0.35, 0.5, 1.0), "specular": (0.2, 0.2, 0.3, 1.0)},
    {"position": (1.2, 1.6, 2.0, 1.0), "diffuse": (0.6, 0.45, 0.3, 1.0), "specular": (0.6, 0.5, 0.4, 1.0)},
)
BACKGROUND = (0.12, 0.13, 0.17, 1.0)
BALL_RADIUS = 1.0  # every object fits inside it (see OBJECTS' scales)
SHADINGS = ("flat", "gouraud", "phong")
POLYGON_MODES = ("fill", "line", "point")
CONSTRAINTS = ("none", "view", "object")
ZOOM_PER_PIXEL = 0.005  # right drag: distance × e^(0.005 per pixel down)
ZOOM_PER_NOTCH = 0.9  # wheel: one notch up brings the eye 10 % nearer
CIRCLE_POINTS, ARC_POINTS = 96, 48  # smooth at classroom sizes, a few hundred vertices a frame
DISTANCE = (1.5, 40.0)  # the eye stays outside the ball and the object stays visible


def cycle(options, current, step=1):
    options = tuple(options)
    return options[(options.index(current) + step) % len(options)]


class ArcballViewer(Scene):
    """Arcball viewer: drag a lit GLUT solid on Shoemake's ball; Bell's and Holroyd's trackballs too."""

    name = "arcball"
    page = "90"
    size = (640, 480)
    params = {
        "object": Param("teapot", "the GLUT solid", tuple(OBJECTS)),
        "material": Param("gold", "front material (McReynolds & Blythe)", tuple(MATERIALS)),
        "back_material": Param(
            "cyan_plastic", "back material, seen with two-sided lighting", tuple(MATERIALS)
        ),
        "shading": Param("gouraud", "flat, Gouraud or per-fragment Phong", SHADINGS),
        "lights": Param(2, "how many of the three lights are on", minimum=1, maximum=3),
        "two_sided": Param(False, "GL_LIGHT_MODEL_TWO_SIDE"),
        "normalize": Param(True, "GL_NORMALIZE (the solids are drawn scaled)"),
        "polygon": Param("fill", "glPolygonMode", POLYGON_MODES),
        "ball": Param(False, "draw the ball's silhouette and the drag arc"),
        "help": Param(False, "the help overlay"),
        "model": Param("shoemake", "arcball model", MODELS),
        "constraint": Param("none", "rotate about the nearest view or object axis only", CONSTRAINTS),
        "gain": Param(1.0, "rotation angle per angle on the ball (Shoemake: 2)", minimum=0.25, maximum=4.0),
        "distance": Param(4.5, "eye to ball centre", minimum=DISTANCE[0], maximum=DISTANCE[1]),
        "fov": Param(30.0, "vertical field of view, degrees", minimum=5.0, maximum=120.0),
    }
    keys = {
        "f": "flat",
        "g": "Gouraud",
        "p": "Phong (emulated only)",
        "m": "material (M back)",
        "o": "object (O back)",
        "l": "lights 1-3",
        "2": "two-sided",
        "n": "GL_NORMALIZE",
        "w": "fill/line/point",
        "b": "the ball",
        "c": "axis constraint",
        "a": "arcball model",
        "+": "nearer (- farther)",
        "r": "reset view",
        "h": "help overlay",
    }
    examples = (
        {},
        {"object": "cube", "shading": "flat", "material": "ruby"},
        {"object": "torus", "shading": "phong", "material": "polished_silver", "lights": 3},
        {"object": "dodecahedron", "polygon": "line", "two_sided": True, "material": "emerald"},
        {"ball": True, "lights": 1, "object": "icosahedron", "material": "turquoise"},
        {"help": True},
    )

    def __init__(self, **values):
        super().__init__(**values)
        self.width, self.height = self.size
        self.home_distance = self["distance"]  # where `r` goes back to: the --set value
        self.pan = np.zeros(2)
        self.button = None  # the button of the drag in progress: 0 rotate, 1 zoom, 2 pan
        self.grab = None  # what that drag started from (mouse position, distance or pan)
        self.last_arc = np.zeros((0, 3))  # the arc of the last drag, in the ball's frame
        self.help_image = None  # (key, picture): the overlay is drawn with pillow once per change
        self.ball = self.make_ball()

    @classmethod
    def native_can_draw(cls, values) -> bool:
        return values.get("shading", "gouraud") != "phong"

    def constrain_for(self, modifiers) -> None:
        """Shoemake's constraint on a modifier: shift about the nearest view axis, ctrl the nearest
        object axis, held for this drag only; without one, the `constraint` parameter applies."""
        constraint = (
            "view" if "shift" in modifiers else "object" if "ctrl" in modifiers else self["constraint"]
        )
        self.ball.constrain(None if constraint == "none" else constraint)

    def param_changed(self, name: str) -> None:
        """The window's parameter panel changed `name`: the ball is built from three of them."""
        if name in ("model", "constraint", "gain"):
            orientation = self.ball.orientation
            self.ball = self.make_ball()
            self.ball.orientation = orientation

    def make_ball(self) -> Arcball:
        ball = Arcball((0.0, 0.0, 0.0), BALL_RADIUS, self["model"], self["gain"])
        constraint = self["constraint"]
        ball.constrain(None if constraint == "none" else constraint)
        return ball

    # --- the camera: the same matrices for GL and for the arcball's gluUnProject ----------
    def depth_range(self) -> tuple[float, float]:
        distance = self["distance"]
        return max(0.1, distance - 2.0 * BALL_RADIUS), distance + 2.0 * BALL_RADIUS

    def projection(self) -> np.ndarray:
        near, far = self.depth_range()
        # A minimised window has no aspect; any will do, the arcball refuses an empty viewport anyway.
        aspect = self.width / self.height if self.width > 0 and self.height > 0 else 1.0
        return glu.perspective(self["fov"], aspect, near, far)

    def ball_frame(self) -> np.ndarray:
        """The modelview before the arcball's rotation: glTranslated(pan_x, pan_y, -distance)."""
        m = np.eye(4)
        m[:3, 3] = (self.pan[0], self.pan[1], -self["distance"])
        return m

    def view(self):
        viewport = (0, 0, self.width, self.height)
        return self.ball_frame(), self.projection(), viewport, self.height

    # --- callbacks --------------------------------------------------------------------------
    def reshape(self, gl, width: int, height: int) -> None:
        self.width, self.height = max(int(width), 0), max(int(height), 0)
        gl.glViewport(0, 0, self.width, self.height)
        self.help_image = None

    def display(self, gl) -> None:
        gl.glClearColor(*BACKGROUND)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        if self.width <= 0 or self.height <= 0:
            return
        near, far = self.depth_range()
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.gluPerspective(self["fov"], self.width / self.height, near, far)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glTranslated(self.pan[0], self.pan[1], -self["distance"])
        self.set_lights(gl)
        self.draw_object(gl)
        if self["ball"]:
            self.draw_ball(gl)
        if self["help"]:
            self.draw_help(gl)

    def set_lights(self, gl) -> None:
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE if self["two_sided"] else gl.GL_FALSE)
        for i, light in enumerate(LIGHTS):
            number = gl.GL_LIGHT0 + i
            if i >= self["lights"]:
                gl.glDisable(number)
                continue
            gl.glLightfv(number, gl.GL_POSITION, light["position"])  # in the ball frame, unrotated
            gl.glLightfv(number, gl.GL_DIFFUSE, light["diffuse"])
            gl.glLightfv(number, gl.GL_SPECULAR, light["specular"])
            gl.glEnable(number)

    def draw_object(self, gl) -> None:
        call, args, scale, rotations, offset = OBJECTS[self["object"]]
        shade = {"flat": gl.GL_FLAT, "gouraud": gl.GL_SMOOTH, "phong": gl.PHONG}[self["shading"]]
        gl.glShadeModel(shade)
        (gl.glEnable if self["normalize"] else gl.glDisable)(gl.GL_NORMALIZE)
        mode = {"fill": gl.GL_FILL, "line": gl.GL_LINE, "point": gl.GL_POINT}[self["polygon"]]
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, mode)
        gl.glPointSize(2.0)
        apply(gl, MATERIALS[self["material"]], GL_FRONT)
        apply(gl, MATERIALS[self["back_material"]], GL_BACK)
        gl.glPushMatrix()
        gl.glMultMatrixd(self.ball.gl_matrix())
        gl.glScaled(scale, scale, scale)
        for angle, axis in rotations:
            gl.glRotated(angle, *axis)
        gl.glTranslated(*offset)
        getattr(gl, call)(*args)
        gl.glPopMatrix()
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)

    def draw_ball(self, gl) -> None:
        """Shoemake's picture of the ball: its outline, and the arc of the drag in progress."""
        self.ball.set_view(*self.view())  # the outline follows zoom, pan and the window
        gl.glDisable(gl.GL_LIGHTING)
        gl.glDisable(gl.GL_DEPTH_TEST)  # drawn over the object: it is the ball around it
        arc = self.ball.drag_arc(ARC_POINTS) if self.ball.dragging else self.last_arc
        for points, mode, colour in (
            (self.ball.silhouette_circle(CIRCLE_POINTS), gl.GL_LINE_LOOP, (0.95, 0.85, 0.3)),
            (arc, gl.GL_LINE_STRIP, (1.0, 0.3, 0.25)),
        ):
            if len(points) < 2:
                continue
            gl.glColor3f(*colour)
            gl.glBegin(mode)
            for x, y, z in points:
                gl.glVertex3f(x, y, z)
            gl.glEnd()
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_LIGHTING)

    def help_lines(self) -> list[str]:
        """Short lines, several keys to a line: the fewer the columns, the larger the font can be."""
        v = self.values
        return [
            "arcball, page 90: drag the ball",
            "left: rotate  right, wheel: zoom  middle: pan",
            "f g p  flat, Gouraud, Phong (emulated)",
            "m M  material   o O  object   l  lights",
            "2  two-sided   n  normalize   w  fill/line/point",
            "b  ball   c  constraint   a  model   r  reset",
            "shift / ctrl + drag: about a view / object axis",
            "+ -  nearer, farther   F1  all keys   F2  parameters",
            "F12  screenshot   Tab  next scene   Esc  quit",
            f"{v['object']}, {v['material']}, {v['shading']}, {v['lights']} light(s)",
            f"{v['polygon']}, {v['model']}, constraint {v['constraint']}",
        ]

    def draw_help(self, gl) -> None:
        lines = self.help_lines()
        key = (tuple(lines), self.width, self.height)
        if self.help_image is None or self.help_image[0] != key:
            self.help_image = (key, text_panel(lines, self.width, self.height))
        draw_help(gl, lines, self.width, self.height, self.help_image[1])

    # --- input ------------------------------------------------------------------------------
    def mouse(self, button: int, action: int, x, y) -> None:
        if action == 1:
            if self.button is not None:  # a second button during a drag: the first drag goes on
                return
            self.button = button
            if button == 0:
                self.constrain_for(self.modifiers)
                self.ball.press(x, y, *self.view())
                self.last_arc = np.zeros((0, 3))
            elif button == 1:
                self.grab = (float(y), self["distance"])
            elif button == 2:
                self.grab = (float(x), float(y), self.pan.copy())
            return
        if button != self.button:
            return
        self.drag(x, y)  # the release point is the drag's last point, even if no motion event came
        if button == 0:
            self.last_arc = self.ball.drag_arc(ARC_POINTS)  # `b` keeps showing the drag just made
            self.ball.release()
        self.button = None
        self.grab = None

    def drag(self, x, y) -> None:
        if not (math.isfinite(x) and math.isfinite(y)):
            return  # nothing to learn from a position that is not one
        if self.button == 0:
            self.ball.drag(x, y)
        elif self.button == 1 and self.grab is not None:
            y0, distance0 = self.grab
            self.set_distance(distance0, ZOOM_PER_PIXEL * (y - y0))
        elif self.button == 2 and self.grab is not None:
            x0, y0, pan0 = self.grab
            # Pixels to the ball centre's plane, so the point under the mouse stays under it.
            per_pixel = 2.0 * self["distance"] * math.tan(math.radians(self["fov"]) / 2) / max(self.height, 1)
            self.pan = pan0 + per_pixel * np.array([x - x0, y0 - y])

    def scroll(self, dy) -> None:
        if math.isfinite(dy):
            self.set_distance(self["distance"], float(dy) * math.log(ZOOM_PER_NOTCH))

    def set_distance(self, distance: float, log_factor: float = 0.0) -> None:
        """distance × e^log_factor within DISTANCE; clipped in log space, so no input overflows."""
        low, high = (math.log(d) for d in DISTANCE)
        self.values["distance"] = math.exp(min(max(math.log(distance) + log_factor, low), high))

    def key(self, k: str) -> None:
        v = self.values
        toggles = {"2": "two_sided", "n": "normalize", "b": "ball", "h": "help"}
        if k in ("f", "g", "p"):
            v["shading"] = {"f": "flat", "g": "gouraud", "p": "phong"}[k]
        elif k in ("m", "M"):
            v["material"] = cycle(MATERIALS, v["material"], 1 if k == "m" else -1)
        elif k in ("o", "O"):
            v["object"] = cycle(OBJECTS, v["object"], 1 if k == "o" else -1)
        elif k == "l":
            v["lights"] = v["lights"] % len(LIGHTS) + 1
        elif k in toggles:
            v[toggles[k]] = not v[toggles[k]]
        elif k == "w":
            v["polygon"] = cycle(POLYGON_MODES, v["polygon"])
        elif k in ("c", "a"):
            self.switch_ball(k)
        elif k in ("+", "="):  # = is + without shift on most keyboards
            self.scroll(1.0)
        elif k == "-":
            self.scroll(-1.0)
        elif k == "r":
            self.reset_view()

    def switch_ball(self, k: str) -> None:
        """A new constraint or model keeps the orientation reached; a drag in progress ends."""
        if k == "c":
            self.values["constraint"] = cycle(CONSTRAINTS, self["constraint"])
        else:
            self.values["model"] = cycle(MODELS, self["model"])
        orientation = self.ball.orientation
        self.ball = self.make_ball()
        self.ball.orientation = orientation
        if self.button == 0:
            self.button = None

    def reset_view(self) -> None:
        self.ball.reset()
        self.last_arc = np.zeros((0, 3))
        self.pan = np.zeros(2)
        self.values["distance"] = self.home_distance
