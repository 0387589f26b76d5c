"""Rows 10–11: projection at its edges — gluUnProject from a 24-bit depth value as zNear shrinks
(lecture page 90: mouse to model with gluUnProject), and the outline of an off-axis sphere under a
wide field of view (page 101: why the left sphere of GL_ANIM looks like an ellipsoid)."""

from __future__ import annotations

import math

import numpy as np

from app.gl import glu
from app.oracle import reference
from app.stability.common import entry, finite

DEPTH_BITS = 24
FAR = 100.0
NEARS = (1.0, 0.1, 0.01, 1e-3, 1e-4)


def unproject_errors(depth: float = 50.0, nears=NEARS, far: float = FAR) -> list[dict]:
    """For each zNear: project points around `depth` (model units in front of the eye), round their
    window z to the depth buffer's 24 bits, unproject, and take the largest distance error."""
    step = 1.0 / (2**DEPTH_BITS - 1)
    viewport = (0, 0, 512, 512)
    modelview = np.identity(4)
    distances = depth * (1.0 + np.linspace(-0.01, 0.01, 41))
    points = np.column_stack([np.full_like(distances, 0.1), np.zeros_like(distances), -distances])
    out = []
    for near in nears:
        projection = glu.perspective(45.0, 1.0, near, far)
        window = glu.project(points, modelview, projection, viewport)
        window[:, 2] = np.round(window[:, 2] / step) * step  # what glReadPixels(GL_DEPTH_COMPONENT) holds
        back = glu.unproject(window, modelview, projection, viewport)
        error = float(np.max(np.linalg.norm(back - points, axis=1)))
        # d(window z)/dd = f n / ((f − n) d²): half a step of z is this many model units at d.
        bound = 0.5 * step * depth**2 * (far - near) / (far * near)
        out.append({"near": near, "far": far, "error": error, "bound": bound})
    return out


def unproject_row() -> dict:
    """Row 10."""
    data = unproject_errors()
    errors = [d["error"] for d in data]
    growing = all(b > a for a, b in zip(errors, errors[1:], strict=False))
    within = all(d["error"] <= 1.1 * d["bound"] + 1e-12 for d in data)
    try:
        glu.unproject((1.0, 1.0, 0.5), np.identity(4), glu.perspective(45.0, 1.0, 0.0, FAR), (0, 0, 512, 512))
        refused = "zNear = 0 accepted"
    except ValueError as exc:
        refused = str(exc)
    ok = growing and within and finite(errors) and "singular" in refused
    return entry(
        10,
        "gluUnProject",
        f"a point 50 units away, depth read back at {DEPTH_BITS} bits, zFar {FAR:g}, zNear {NEARS[0]:g}…{NEARS[-1]:g}",
        "window z crowds towards 1 as zNear shrinks (z ≈ 1 − n/d), so one depth step spans d²/(n·2²⁴) "
        "model units: the unprojected point drifts",
        "error grows as zNear falls, stays within ½ step · d²(f − n)/(f n); zNear = 0 a clear error",
        ", ".join(f"n={d['near']:g}: {d['error']:.3g}" for d in data) + f"; zNear 0: {refused}",
        ok,
        finite=finite(errors),
        errors=data,
        zero_near=refused,
    )


def outline_aspect(mask: np.ndarray) -> float:
    """Width over height of the covered pixels' bounding box."""
    rows, cols = np.nonzero(mask)
    return (cols.max() - cols.min() + 1) / (rows.max() - rows.min() + 1)


def wide_view(theta_deg: float, size=(384, 384), fixed_function="emulated") -> tuple[float, float]:
    """(aspect in the GL render, aspect in the analytic ray cast) of a sphere θ off the axis of a
    120° view, radius 0.3 at distance 3."""
    from app.models import glut_solids
    from app.scene.offscreen import open_headless
    from app.stability import shading_cases as sc

    theta = math.radians(theta_deg)
    centre = (3.0 * math.sin(theta), 0.0, -3.0 * math.cos(theta))
    projection = glu.perspective(120.0, 1.0, 0.5, 10.0)
    exact = reference.render(
        [reference.Sphere(center=centre, radius=0.3)],
        np.identity(4),
        projection,
        (0, 0, *size),
        [{"diffuse": (1, 1, 1, 1), "position": (0, 0, 1, 0)}],
        size=size,
    )
    mesh = glut_solids.solid_sphere(0.3, 96, 48)
    with open_headless(size, fixed_function=fixed_function) as gl:
        gl.glViewport(0, 0, *size)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadMatrixd(projection.T.ravel().tolist())
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glTranslated(*centre)
        gl.glClearColor(0, 0, 0, 0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glColor4f(1, 1, 1, 1)
        sc.submit(gl, mesh)
        image = gl.read_image()
    return outline_aspect(sc.mask_of(image)), outline_aspect(exact.mask)


def wide_fov_row() -> dict:
    """Row 11."""
    figures = {}
    ok = True
    for theta in (0.0, 30.0, 45.0):
        ours, exact = wide_view(theta)
        expected = 1.0 / math.cos(math.radians(theta))
        figures[f"{theta:g}"] = {"gl": ours, "exact": exact, "1/cos": expected}
        ok &= abs(ours - expected) < 0.04 and abs(exact - expected) < 0.04
    return entry(
        11,
        "perspective, wide field of view",
        "a sphere 0°, 30°, 45° off the axis of a 120° view (r/d = 0.1)",
        "the image of an off-axis sphere is an ellipse stretched away from the axis by ≈ 1/cos θ; close "
        "up (short observer distance, GL_ANIM's left sphere) a sphere looks like an ellipsoid",
        "outline aspect ≈ 1, 1.155, 1.414 (±0.04) in the GL render and in the exact ray cast",
        ", ".join(
            f"{k}°: {v['gl']:.3f} (exact {v['exact']:.3f}, 1/cos {v['1/cos']:.3f})"
            for k, v in figures.items()
        ),
        ok,
        figures=figures,
    )


def rows() -> list[dict]:
    return [unproject_row(), wide_fov_row()]
