"""Rows 5–6: the edges of the lighting equation — shininess 0 and 128 with the n·L ≤ 0 gate
(0⁰ must not light the dark side), and spot cutoffs 180 / 90 / 89 with a directional light."""

from __future__ import annotations

import numpy as np

from app.models.lights import Light
from app.models.materials import Material
from app.oracle import reference
from app.oracle.metrics import compare
from app.stability import shading_cases as sc
from app.stability.common import entry, finite, gl_state_finite, lit_square_view

SIZE = (96, 96)
# Light from the right and a little behind: half the sphere has n·L ≤ 0, and part of that half has
# n·H > 0, where (n·H)⁰ = 1 would light it if GL's gate f = 0 for n·L ≤ 0 were missing.
SIDE_LIGHT = (1.0, 0.0, -0.3, 0.0)


def _material(shininess: float) -> Material:
    return Material(
        f"shininess-{shininess:g}",
        ambient=(0.2, 0.2, 0.2, 1.0),
        diffuse=(0.5, 0.4, 0.3, 1.0),
        specular=(0.7, 0.7, 0.7, 1.0),
        shininess=shininess,
    )


def shininess_case(shininess: float):
    case = sc.cases()["sphere"]
    material = _material(shininess)
    return sc.Case(
        kind=f"shininess-{shininess:g}",
        ladder=(64,),
        modelview=case.modelview,
        projection_of=case.projection_of,
        lights=(Light.gl_default(0, position=SIDE_LIGHT),),
        material=material,
        mesh_of=case.mesh_of,
        shapes=(reference.Sphere(radius=1.0, material=material),),
    )


def render_case(case, shading="phong", n=64, fixed_function="emulated", size=SIZE):
    from app.scene.offscreen import open_headless

    with open_headless(size, fixed_function=fixed_function) as gl:
        sc.setup(gl, case, size, shading)
        sc.frame(gl, sc.compile_mesh(gl, case.mesh_of(n)))
        return gl.read_image(), gl_state_finite(gl)


def dark_side_excess(image, exact: reference.Rendering) -> int:
    """The most any pixel well inside n·L < 0 exceeds the exact (ambient-only) colour there."""
    light = np.asarray(SIDE_LIGHT[:3]) / np.linalg.norm(SIDE_LIGHT[:3])
    n_dot_l = np.where(exact.mask, np.nan_to_num(exact.normals) @ light, 1.0)
    dark = exact.mask & (n_dot_l < -0.15) & sc.mask_of(image)
    excess = image[:, :, :3].astype(int) - exact.image[:, :, :3].astype(int)
    return int(excess[dark].max()) if dark.any() else 0


def shininess_row() -> dict:
    """Row 5."""
    figures, all_finite, ok = {}, True, True
    for shininess in (0.0, 128.0):
        case = shininess_case(shininess)
        exact = sc.analytic(case, SIZE)
        for shading in ("gouraud", "phong"):
            image, state_ok = render_case(case, shading)
            all_finite &= state_ok and finite(image)
            excess = dark_side_excess(image, exact)
            key = f"shininess {shininess:g} {shading}"
            figures[key] = {"dark_side_excess": excess, "peak": int(image[:, :, :3].max())}
            ok &= excess <= 2
            if shading == "gouraud":
                mesa, _ = render_case(case, shading, fixed_function="native")
                figures[key]["match_mesa"] = compare(mesa, image, flip=False)["match"]
                ok &= figures[key]["match_mesa"] >= 0.99
    # Shininess 0 makes the specular factor 1 wherever n·L > 0: the lit side saturates towards white.
    ok &= figures["shininess 0 phong"]["peak"] == 255
    return entry(
        5,
        "specular exponent",
        "shininess 0 and 128, light from behind-right (n·L ≤ 0 on half the sphere)",
        "pow(0, 0) is undefined in GLSL: without GL's gate (no specular where n·L ≤ 0) and 0⁰ = 1 the "
        "dark side lights up or turns NaN",
        "dark side exactly ambient (≤ 2/255 over the exact); shininess 0 lit side saturated; = Mesa",
        "; ".join(
            f"{k}: dark-side excess {v['dark_side_excess']}, peak {v['peak']}"
            + (f", match Mesa {v['match_mesa']:.4f}" if "match_mesa" in v else "")
            for k, v in figures.items()
        ),
        ok,
        finite=all_finite,
        figures=figures,
    )


def spot_plane(cutoff: float, direction, fixed_function="emulated"):
    """A plane facing the viewer under a directional light from the viewer with a spot cone."""
    from app.scene.offscreen import open_headless

    size = (32, 32)
    with open_headless(size, fixed_function=fixed_function) as gl:
        lit_square_view(gl, size)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, direction)
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, cutoff)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glBegin(gl.GL_QUADS)
        gl.glNormal3f(0.0, 0.0, 1.0)
        for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            gl.glVertex3f(x, y, 0.0)
        gl.glEnd()
        return int(gl.read_image()[16, 16, 0]), gl_state_finite(gl)


def spot_row() -> dict:
    """Row 6. The spot direction is 89.5° from the light's own direction −L, so cutoff 90 contains
    every point and 89 none: with a directional light the cone is all or nothing."""
    angle = np.radians(89.5)
    direction = (float(np.sin(angle)), 0.0, float(-np.cos(angle)))
    # GL's default material: ambient-only is 0.2 × 0.2 (global ambient) → 10; lit adds 0.8 → 214.
    ambient_only, lit = 10, 214
    measured, agree, all_finite = {}, True, True
    for cutoff in (180.0, 90.0, 89.0):
        ours, ok = spot_plane(cutoff, direction)
        mesa, _ = spot_plane(cutoff, direction, "native")
        measured[cutoff] = ours
        agree &= abs(ours - mesa) <= 1
        all_finite &= ok
    ok = agree and measured[180.0] == lit and measured[90.0] == lit and measured[89.0] == ambient_only
    return entry(
        6,
        "spotlight cone",
        "directional light with GL_SPOT_CUTOFF 180, 90, 89 (spot direction 89.5° off −L)",
        "the cone test uses the direction from the light to the point, for a directional light the same "
        "everywhere: everything inside, or everything outside (ambient only)",
        f"180 → lit ({lit}), 90 → lit, 89 → ambient only ({ambient_only}); = Mesa",
        ", ".join(f"cutoff {c:g}: {v}" for c, v in measured.items()),
        ok,
        finite=all_finite,
        red={f"{c:g}": v for c, v in measured.items()},
        agrees_with_mesa=bool(agree),
    )


def rows() -> list[dict]:
    return [shininess_row(), spot_row()]
