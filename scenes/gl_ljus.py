"""GL_LJUS: GL_ANIM with light — copper and silver spheres, the left one looking like an ellipsoid.

Lecture page 101 (GL_ANIM.c extended to GL_LJUS.c). The same two spheres, eye, fitted field of view
and view from above as `gl-anim`, now lit by light 0 (a direction given in world coordinates, so it
stays put while the eye moves) with materials from McReynolds & Blythe's table (page 96) in place of
colours: the shading shows them as balls, and the left one still looks like a tall ellipse at short
distances. Why: the right sphere hides its right-hand side; the inset shows the sight line that cuts it.

Measured by `outline_aspects()` (ray-cast exact spheres through this scene's own camera, four times the
window's resolution), the left sphere's outline width / height — the whole outline, and the part the
right sphere leaves visible — and how much of its disc is visible:

<!-- begin:outline-aspects -->
| distance (radii) | fovy (deg) | whole outline w/h | visible outline w/h | visible area |
| ---: | ---: | ---: | ---: | ---: |
| 2 | 96.5 | 1.012 | 0.537 | 45.1 % |
| 4 | 51.0 | 1.009 | 0.861 | 85.9 % |
| 8 | 26.7 | 1.003 | 0.956 | 97.0 % |
| 16 | 13.7 | 1.001 | 0.993 | 99.8 % |
| 32 | 7.0 | 1.000 | 1.000 | 100.0 % |
<!-- end:outline-aspects -->

Perspective alone stretches the outline the other way (a little wider than tall); the ellipse is the
hiding. At 32 radii the sight lines are nearly parallel and the whole left sphere is seen: round again.
Regenerate the table (here, in docs/scenes.md and in the README) with `python -m app docs --tables`.
"""

from __future__ import annotations

from app.models import materials, sphere_outline
from app.scene.base import LightPositionParam, Param
from scenes.gl_anim import RADIUS, GlAnim

DISTANCES = (2.0, 4.0, 8.0, 16.0, 32.0)
MATERIAL_NAMES = tuple(sorted(materials.MATERIALS))


class GlLjus(GlAnim):
    """GL_LJUS: the two spheres of GL_ANIM lit, with materials; the outline aspect measured (p. 101)."""

    name = "gl-ljus"
    page = "101"
    params = {
        **GlAnim.params,
        "period": Param(0.0, "seconds per turn of the pair (0: no turning)", minimum=0.0, maximum=1e6),
        "left_material": Param("copper", "material of the left sphere", choices=MATERIAL_NAMES),
        "right_material": Param("silver", "material of the right sphere", choices=MATERIAL_NAMES),
        "light": LightPositionParam(
            (-1.0, 2.0, 3.0, 0.0), "GL_POSITION of light 0 in world coordinates", minimum=-1e3, maximum=1e3
        ),
    }
    examples = (
        {},
        {"distance": 2.0},
        {"distance": 32.0},
        {"left_material": "gold", "right_material": "polished_silver", "light": (3.0, 3.0, 6.0, 1.0)},
    )

    def init(self, gl) -> None:
        super().init(gl)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)

    def light(self, gl) -> None:
        gl.glEnable(gl.GL_LIGHTING)  # the inset switched it off
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, self["light"])  # after gluLookAt: world coordinates

    def sphere_material(self, gl, index: int) -> None:
        name = self["left_material"] if index == 0 else self["right_material"]
        materials.apply(gl, materials.MATERIALS[name], gl.GL_FRONT)

    def sphere_colour(self, index: int) -> tuple[float, float, float]:
        name = self["left_material"] if index == 0 else self["right_material"]
        return materials.MATERIALS[name].diffuse[:3]


def outline_aspects(distances=DISTANCES, scale: int = 4) -> list[dict]:
    """The left sphere's outline measured on a ray-cast picture of this scene's main view, `scale`
    times the window's resolution, at turn 0: width / height of the whole outline and of its visible
    part (the right sphere in front), and the visible fraction of its area."""
    rows = []
    for distance in distances:
        scene = GlLjus(distance=float(distance))
        _x, _y, w, h = scene.viewports()[0]
        fovy = scene.fovy(w / h)
        left, right = scene.eye_centres(0.0)
        size = (w * scale, h * scale)
        whole = sphere_outline.ray_cast([left], RADIUS, fovy, size) == 0
        visible = sphere_outline.ray_cast([left, right], RADIUS, fovy, size) == 0
        rows.append(
            {
                "distance": float(distance),
                "fovy": fovy,
                "whole": sphere_outline.outline_aspect(whole),
                "visible": sphere_outline.outline_aspect(visible),
                "visible_area": visible.sum() / whole.sum(),
            }
        )
    return rows


def aspect_table(rows) -> str:
    lines = [
        "| distance (radii) | fovy (deg) | whole outline w/h | visible outline w/h | visible area |",
        "| ---: | ---: | ---: | ---: | ---: |",
    ]
    for row in rows:
        lines.append(
            f"| {row['distance']:g} | {row['fovy']:.1f} | {row['whole']:.3f} | {row['visible']:.3f} "
            f"| {row['visible_area']:.1%} |".replace("%", " %")
        )
    return "\n".join(lines)
