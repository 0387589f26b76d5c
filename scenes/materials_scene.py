"""Materials, not colours: a sphere per material of McReynolds & Blythe's table, under a coloured light.

Lecture pages 96 and 92. `material=all` (the default) shows the whole published table, one lit sphere
per material with its name; `material=lecture` the four the lecture prints — silver (Silver), copper
(Koppar), gold (Guld), brass (Mässing) — with their k_a, k_d, k_s per R, G, B and shininess n; a single
name shows that material large, with its values. Each sphere is `glutSolidSphere` after
`glMaterialfv(GL_FRONT, GL_AMBIENT / GL_DIFFUSE / GL_SPECULAR, …)` and `glMaterialf(GL_SHININESS, n)`;
the lecture's copper keeps its printed ambient red 0.19225 (the published 0.19125 is in the table).

`light_color` is the colour of light 0 (diffuse and specular) and of the scene's ambient light
(0.2 × light_color): page 92's point is that an object has no colour of its own, only reflection
factors — a "red" object (red_plastic, ruby) under blue light (`--set light_color=0,0,1`) has no red
to reflect and looks black, while under white light the same spheres show their familiar colours.
"""

from __future__ import annotations

import math

from app.models import materials
from app.models.lod import sphere_tessellation
from app.scene.base import LightPositionParam, Param, Scene
from app.scene.labels import draw_label
from app.scene.viewport_grid import drawable, grid

LECTURE_NAMES = {"silver": "Silver", "copper": "Koppar", "gold": "Guld", "brass": "Mässing"}
CHOICES = ("all", "lecture", *sorted(materials.MATERIALS))
LABEL_BAND = 16  # pixels under each sphere for its name
BACKGROUND = (0.12, 0.12, 0.14)


def values_text(material) -> str:
    """k_a, k_d, k_s per R, G, B and n, laid out like the lecture's table (page 96)."""
    rows = [
        f"{key} " + " ".join(f"{v:.6g}" for v in getattr(material, attribute)[:3])
        for key, attribute in (("k_a", "ambient"), ("k_d", "diffuse"), ("k_s", "specular"))
    ]
    return "\n".join(rows + [f"n   {material.shininess:.6g}"])


class MaterialsScene(Scene):
    """Materials: McReynolds & Blythe's table as lit spheres; a red object under blue light is black (p. 96, 92)."""

    name = "materials"
    page = "96, 92"
    size = (720, 480)
    params = {
        "material": Param("all", "all, lecture (its four) or one material's name", choices=CHOICES),
        "light_color": Param(
            (1.0, 1.0, 1.0), "RGB of light 0 and of the ambient light (x 0.2)", minimum=-10.0, maximum=10.0
        ),
        "light": LightPositionParam(
            (-1.0, 1.0, 1.0, 0.0), "GL_POSITION of light 0 in eye coordinates", minimum=-1e3, maximum=1e3
        ),
        "tolerance": Param(
            0.5, "sphere outline tolerance in pixels (sets the tessellation)", minimum=0.05, maximum=100.0
        ),
    }
    keys = {"m": "next view: all, lecture, then each material", "l": "white / blue / red light"}
    examples = (
        {},
        {"material": "lecture"},
        {"light_color": (0.0, 0.0, 1.0)},
        {"material": "gold", "light_color": (1.0, 0.9, 0.7)},
    )

    def entries(self) -> list[tuple[str, materials.Material, bool]]:
        """(label, material, show values) for every sphere the view draws."""
        choice = self["material"]
        if choice == "all":
            return [(name, m, False) for name, m in materials.MATERIALS.items()]
        if choice == "lecture":
            return [
                (f"{LECTURE_NAMES[n]} ({n})", materials.LECTURE_MATERIALS[n], True) for n in LECTURE_NAMES
            ]
        return [(choice, materials.MATERIALS[choice], True)]

    def init(self, gl) -> None:
        gl.glClearColor(*BACKGROUND, 1.0)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)

    def reshape(self, gl, width: int, height: int) -> None:
        self.window = (width, height)  # one viewport per sphere, set in display

    def display(self, gl) -> None:
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        r, g, b = self["light_color"]
        # The light's colour is all there is to reflect (page 92): diffuse, specular and ambient alike.
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (r, g, b, 1.0))
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (r, g, b, 1.0))
        gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.2 * r, 0.2 * g, 0.2 * b, 1.0))
        width, height = self.window
        entries = self.entries()
        single = len(entries) == 1
        for (label, material, show_values), (x, _y, _w, _h), sphere in zip(
            entries, self.cells(width, height), self.sphere_viewports(width, height), strict=True
        ):
            self.sphere(gl, material, sphere)
            text = label if single or not show_values else f"{label}\n{values_text(material)}"
            draw_label(gl, text, x + 4, sphere[1] - 2, size=10, anchor="ul")
        if single:
            draw_label(
                gl, values_text(entries[0][1]), width // 2 + 10, height // 2 + 40, size=16, anchor="ul"
            )
        else:
            title = "McReynolds & Blythe" if self["material"] == "all" else "the lecture's table (page 96)"
            draw_label(gl, f"{title}, light colour {r:g},{g:g},{b:g}", 4, height - 2, anchor="ul")

    def cells(self, width: int, height: int) -> list[tuple[int, int, int, int]]:
        """One cell per entry; a single material gets the left half, its values go beside it."""
        count = len(self.entries())
        if count == 1:
            return grid(1, width // 2, height)
        return grid(count, width, height, columns=2 if count == 4 else None, top=18)

    def sphere_viewports(self, width: int, height: int) -> list[tuple[int, int, int, int]]:
        """Each cell less the band at its foot where the label (and values) go."""
        entries = self.entries()
        viewports = []
        for (_label, _material, show_values), (x, y, w, h) in zip(
            entries, self.cells(width, height), strict=True
        ):
            band = LABEL_BAND * (5 if show_values and len(entries) > 1 else 1)
            viewports.append((x, y + band, w, max(0, h - band)))
        return viewports

    def sphere(self, gl, material, viewport) -> None:
        if not drawable(viewport):  # a window too small for this cell: the labels are all it keeps
            return
        x, y, w, h = viewport
        gl.glViewport(x, y, w, h)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        # 30 degrees across the narrower side, so the sphere fits whichever way the cell is longer.
        fovy = 30.0 if w >= h else math.degrees(2.0 * math.atan(math.tan(math.radians(15.0)) * h / w))
        gl.gluPerspective(fovy, w / h, 1.0, 10.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, self["light"])  # eye coordinates: same on every sphere
        gl.glTranslated(0.0, 0.0, -4.2)
        materials.apply(gl, material, gl.GL_FRONT)
        gl.glutSolidSphere(1.0, *sphere_tessellation(gl, 1.0, self["tolerance"]))

    def key(self, k: str) -> None:
        if k == "m":
            self.values["material"] = CHOICES[(CHOICES.index(self["material"]) + 1) % len(CHOICES)]
        elif k == "l":
            cycle = ((1.0, 1.0, 1.0), (0.0, 0.0, 1.0), (1.0, 0.0, 0.0))
            current = tuple(self["light_color"])
            self.values["light_color"] = (
                cycle[(cycle.index(current) + 1) % 3] if current in cycle else cycle[0]
            )
