"""The lighting model term by term: emission, ambient, diffuse, specular and their sum (pages 93–95).

Five pictures of one lit object (a sphere, or a tilted square with `object=plane`), the same camera in
each, each drawn with a material that keeps only one term of the lighting equation:

    I = I_e,surface + I_a + Σ_i att_i (I_d,i + I_s,i),   att = 1 / (a + b d + c d²)

emission (`GL_EMISSION`, the same everywhere: the surface glows), ambient (global ambient plus each
light's ambient, also flat — no direction), diffuse (k_d I_e (L·N): bright where the surface faces a
light, independent of the eye), specular (k_s I_e (N·H)^n, or the lecture's (R·V)^n with
`specular=reflect`: highlights that move with the eye), and the sum GL actually writes (clamped at 1).
`lights` sets how many of three coloured positional lights shine (page 95's N lights); `attenuation`
is (a, b, c). By default the picture is shaded per fragment (`shading=phong`), so each pixel is the
equation at that point; `shading=gouraud` is what fixed-function GL does (and what Mesa can draw).

The pixel probe (`probe(values, x, y)`, on the command line `probe lighting-terms --at x,y`) reads each
term's rendered colour at pixel (x, y) of a picture (top-left origin, every picture the same) and puts
it next to the CPU evaluation of the same formula (`app.oracle.lighting_model`, float64) at the surface point
that pixel sees: the way to check the formula against the picture. `--set probe=x,y` marks the pixel.
"""

from __future__ import annotations

import math

import numpy as np

from app.gl import glu
from app.models import materials
from app.oracle import lighting_model
from app.scene.base import Param, Scene
from app.scene.headless import render_scene
from app.scene.labels import draw_label
from app.scene.viewport_grid import drawable, grid

TERMS = ("emission", "ambient", "diffuse", "specular", "sum")
BLACK = (0.0, 0.0, 0.0, 1.0)
MODEL_AMBIENT = (0.2, 0.2, 0.2, 1.0)
# Three positional lights in eye coordinates: (position, diffuse = specular colour), ambient 0.05 each.
LIGHTS = (
    ((2.5, 2.5, -2.0, 1.0), (1.0, 1.0, 1.0, 1.0)),
    ((-3.0, 0.5, -3.0, 1.0), (1.0, 0.55, 0.2, 1.0)),
    ((0.5, -2.5, -2.5, 1.0), (0.3, 0.45, 1.0, 1.0)),
)
LIGHT_AMBIENT = (0.05, 0.05, 0.05, 1.0)
CENTRE_Z = -5.6  # the object's centre in eye coordinates
SPHERE_RADIUS = 1.2
PLANE_TILT = -50.0  # degrees about x: a square seen from above and in front
PLANE_HALF = 1.2
FOVY = 35.0


MIN_ATTENUATION = 1e-6


class AttenuationParam(Param):
    """GL refuses a negative factor (GL_INVALID_VALUE) and takes 0, 0, 0, whose 1/0 the two pipelines
    resolve differently: both are refused here, before either pipeline sees them."""

    def check(self, name: str, value) -> None:
        super().check(name, value)
        if max(value) < MIN_ATTENUATION:  # in GL's single precision 1e-300 is 0 too
            raise ValueError(
                f"parameter {name!r} takes a, b, c with one at least {MIN_ATTENUATION:g} "
                f"(1 / 0 is no attenuation), not {','.join(f'{v:g}' for v in value)}"
            )


class LightingTermsScene(Scene):
    """The lighting model term by term: emission, ambient, diffuse, specular, sum; attenuation, N lights, a probe (pp. 93-95)."""

    name = "lighting-terms"
    page = "93, 94, 95"
    size = (600, 420)
    params = {
        "object": Param("sphere", "the lit object", choices=("sphere", "plane")),
        "lights": Param(2, "how many of the three positional lights shine", minimum=1, maximum=3),
        "attenuation": AttenuationParam(
            (1.0, 0.0, 0.0), "a, b, c of 1 / (a + b d + c d^2)", minimum=0.0, maximum=1e3
        ),
        "material": Param("gold", "material", choices=tuple(sorted(materials.MATERIALS))),
        "emission": Param((0.0, 0.05, 0.1), "GL_EMISSION RGB of the material", minimum=-10.0, maximum=10.0),
        "shininess": Param(40.0, "GL_SHININESS n", minimum=0.0, maximum=128.0),
        "specular": Param(
            "half", "half: OpenGL's (N.H)^n; reflect: the lecture's (R.V)^n", choices=("half", "reflect")
        ),
        "shading": Param(
            "phong", "phong: per fragment; gouraud: per vertex, as GL 1.x", choices=("phong", "gouraud")
        ),
        "probe": Param(
            (-1.0, -1.0),
            "mark pixel x,y (top-left origin) in every picture; -1 none",
            minimum=-1.0,
            maximum=8192.0,
        ),
    }
    keys = {"l": "one, two, three lights", "a": "attenuation off / on", "s": "specular: half vector / R.V"}
    examples = (
        {},
        {"lights": 3, "attenuation": (0.3, 0.1, 0.02), "probe": (100.0, 90.0)},
        {"object": "plane", "specular": "reflect", "lights": 3, "attenuation": (0.5, 0.05, 0.02)},
        {"shading": "gouraud", "lights": 3},
    )

    @classmethod
    def native_can_draw(cls, values) -> bool:
        return values["shading"] == "gouraud" and values["specular"] == "half"

    # --- what each picture keeps ---------------------------------------------------------------
    def material(self) -> materials.Material:
        base = materials.MATERIALS[self["material"]]
        return materials.Material(
            base.name, base.ambient, base.diffuse, base.specular, (*self["emission"], 1.0), self["shininess"]
        )

    def term_material(self, term: str) -> materials.Material:
        """The material with every term but `term` zeroed (all of them for the sum)."""
        m = self.material()
        keep = {
            "emission": ("emission",),
            "ambient": ("ambient",),
            "diffuse": ("diffuse",),
            "specular": ("specular",),
            "sum": ("emission", "ambient", "diffuse", "specular"),
        }[term]

        def part(name):
            value = getattr(m, name)
            return value if name in keep else (0.0, 0.0, 0.0, value[3])

        return materials.Material(
            m.name, part("ambient"), part("diffuse"), part("specular"), part("emission"), m.shininess
        )

    def cells(self, width: int, height: int) -> list[tuple[int, int, int, int]]:
        """Six equal viewports, three by two: the five terms, then the legend."""
        return grid(6, width, height, columns=3)

    # --- GLUT callbacks -----------------------------------------------------------------------
    def init(self, gl) -> None:
        gl.glClearColor(0.0, 0.0, 0.0, 1.0)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, MODEL_AMBIENT)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, gl.GL_TRUE)

    def reshape(self, gl, width: int, height: int) -> None:
        self.window = (width, height)

    def display(self, gl) -> None:
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        specular = gl.SPECULAR_REFLECT if self["specular"] == "reflect" else gl.SPECULAR_HALF_VECTOR
        gl.glLightModeli(gl.LIGHT_MODEL_SPECULAR, specular)
        gl.glShadeModel(gl.PHONG if self["shading"] == "phong" else gl.GL_SMOOTH)
        width, height = self.window
        cells = self.cells(width, height)
        for term, (x, y, w, h) in zip(TERMS, cells, strict=False):
            if not drawable((x, y, w, h)):  # a window too small for six pictures keeps what fits
                continue
            gl.glViewport(x, y, w, h)
            gl.glMatrixMode(gl.GL_PROJECTION)
            gl.glLoadIdentity()
            gl.gluPerspective(FOVY, w / h, 1.0, 20.0)
            gl.glMatrixMode(gl.GL_MODELVIEW)
            gl.glLoadIdentity()
            self.set_lights(gl)
            materials.apply(gl, self.term_material(term), gl.GL_FRONT)
            self.draw_object(gl)
            draw_label(gl, term, x + 3, y + h - 3, anchor="ul")
            px, py = self["probe"]
            if px >= 0 and py >= 0:
                self.mark(gl, x + int(px), y + h - 1 - int(py))
        x, y, w, h = cells[5]
        draw_label(gl, self.legend(), x + 4, y + h - 4, size=10, anchor="ul")

    def set_lights(self, gl) -> None:
        """Light positions with the identity modelview: they are eye coordinates."""
        a, b, c = self["attenuation"]
        for index, (position, colour) in enumerate(LIGHTS):
            light = gl.GL_LIGHT0 + index
            if index >= self["lights"]:
                gl.glDisable(light)
                continue
            gl.glEnable(light)
            gl.glLightfv(light, gl.GL_POSITION, position)
            gl.glLightfv(light, gl.GL_AMBIENT, LIGHT_AMBIENT)
            gl.glLightfv(light, gl.GL_DIFFUSE, colour)
            gl.glLightfv(light, gl.GL_SPECULAR, colour)
            gl.glLightf(light, gl.GL_CONSTANT_ATTENUATION, a)
            gl.glLightf(light, gl.GL_LINEAR_ATTENUATION, b)
            gl.glLightf(light, gl.GL_QUADRATIC_ATTENUATION, c)

    def draw_object(self, gl) -> None:
        gl.glTranslated(0.0, 0.0, CENTRE_Z)
        if self["object"] == "sphere":
            gl.glutSolidSphere(SPHERE_RADIUS, 96, 64)
            return
        gl.glRotated(PLANE_TILT, 1.0, 0.0, 0.0)
        gl.glNormal3f(0.0, 0.0, 1.0)
        gl.glBegin(gl.GL_QUADS)
        for sx, sy in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            gl.glVertex3f(sx * PLANE_HALF, sy * PLANE_HALF, 0.0)
        gl.glEnd()

    def mark(self, gl, x: int, y: int) -> None:
        """A white cross around window pixel (x, y), leaving the pixel itself untouched."""
        cross = np.zeros((9, 9, 4), np.uint8)
        cross[4, :, :] = cross[:, 4, :] = 255
        cross[3:6, 3:6, :] = 0
        gl.glWindowPos2i(x - 4, y - 4)
        mask = cross[..., 0] > 0
        for row, column in zip(*np.nonzero(mask), strict=True):
            gl.glWindowPos2i(x - 4 + int(column), y - 4 + int(row))
            gl.glDrawPixels(1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, cross[row, column].copy())

    def legend(self) -> str:
        a, b, c = self["attenuation"]
        form = "(R.V)^n" if self["specular"] == "reflect" else "(N.H)^n"
        lines = [
            "I = I_e + I_a + sum att (I_d + I_s)",
            f"I_s = k_s I_e {form}",
            f"att = 1/({a:g} + {b:g} d + {c:g} d^2)",
            f"{self['lights']} light(s), {self['material']}, n = {self['shininess']:g}",
            f"{self['shading']} shading",
        ]
        return "\n".join(lines)

    def key(self, k: str) -> None:
        if k == "l":
            self.values["lights"] = self["lights"] % 3 + 1
        elif k == "a":
            off = tuple(self["attenuation"]) == (1.0, 0.0, 0.0)
            self.values["attenuation"] = (0.3, 0.1, 0.02) if off else (1.0, 0.0, 0.0)
        elif k == "s":
            self.values["specular"] = "reflect" if self["specular"] == "half" else "half"

    # --- the CPU side of the probe ----------------------------------------------------------------
    def surface_point(self, x: int, y: int, width: int, height: int):
        """Eye-space point and unit normal seen through the centre of pixel (x, y) (top-left origin) of
        a width x height picture, on the exact object; None where the ray misses it."""
        projection = glu.perspective(FOVY, width / height, 1.0, 20.0)
        window = np.array([[x + 0.5, height - y - 0.5, 0.0], [x + 0.5, height - y - 0.5, 1.0]])
        near, far = glu.unproject(window, np.identity(4), projection, (0, 0, width, height))
        direction = (far - near) / np.linalg.norm(far - near)
        centre = np.array([0.0, 0.0, CENTRE_Z])
        if self["object"] == "sphere":
            offset = near - centre
            b = offset @ direction
            disc = b * b - (offset @ offset - SPHERE_RADIUS**2)
            if disc < 0:
                return None
            point = near + (-b - math.sqrt(disc)) * direction
            return point, (point - centre) / SPHERE_RADIUS
        tilt = math.radians(PLANE_TILT)
        normal = np.array([0.0, -math.sin(tilt), math.cos(tilt)])  # +z turned about x by the tilt
        t = ((centre - near) @ normal) / (direction @ normal)
        point = near + t * direction
        local = point - centre
        u = local[0]
        v = local @ np.array([0.0, math.cos(tilt), math.sin(tilt)])
        if abs(u) > PLANE_HALF or abs(v) > PLANE_HALF:
            return None
        return point, normal

    def formula(self, point, normal) -> dict[str, np.ndarray]:
        """Each picture's colour (0..255) at one eye-space point by `app.oracle.lighting_model`, clamped as GL
        clamps each picture."""
        a, b, c = self["attenuation"]
        lights = [
            lighting_model.Light(
                ambient=LIGHT_AMBIENT,
                diffuse=colour,
                specular=colour,
                position=position,
                attenuation=(a, b, c),
            )
            for position, colour in LIGHTS[: self["lights"]]
        ]
        form = "reflect" if self["specular"] == "reflect" else "half"
        model = lighting_model.LightModel(ambient=MODEL_AMBIENT, local_viewer=True, specular_form=form)
        out = {}
        for term in TERMS:
            terms = lighting_model.evaluate([point], [normal], lights, self.term_material(term), model)
            out[term] = lighting_model.quantize(terms.color)[0, :3]
        return out


def probe(values: dict, x: int, y: int, size=None, fixed_function: str = "emulated") -> dict:
    """term -> (rendered RGB, formula RGB) at pixel (x, y) (top-left origin) of each term's picture.

    Raises ValueError where (x, y) lies outside the picture or its ray misses the object."""
    return probe_pixels(values, [(x, y)], size, fixed_function)[0]


def probe_pixels(values: dict, pixels, size=None, fixed_function: str = "emulated") -> list[dict]:
    """`probe` at several pixels of one rendered frame."""
    scene = LightingTermsScene(**values)
    width, height = size or scene.size
    image = render_scene(scene, (width, height), fixed_function=fixed_function)
    cells = scene.cells(width, height)
    _x, _y, w, h = cells[0]
    results = []
    for x, y in pixels:
        if not (0 <= x < w and 0 <= y < h):
            raise ValueError(f"pixel ({x}, {y}) is outside the {w}x{h} pictures")
        hit = scene.surface_point(x, y, w, h)
        if hit is None:
            raise ValueError(f"pixel ({x}, {y}) does not see the {scene['object']}")
        expected = scene.formula(*hit)
        out = {}
        for term, (cx, cy, _w, ch) in zip(TERMS, cells, strict=False):
            row = height - (cy + ch) + y  # the picture's top row in the image, then y down from it
            out[term] = (tuple(int(v) for v in image[row, cx + x, :3]), tuple(int(v) for v in expected[term]))
        results.append(out)
    return results
