"""Model no more than a scene needs: tessellation from an error target instead of a fixed count.

A sphere drawn as a polygonal mesh has two kinds of error. Its *outline* is an inscribed polygon: an
edge spanning the angle 2π/n of a circle of radius r lies at most the sagitta r (1 − cos(π/n)) inside
the circle, so a silhouette tolerance τ pixels needs the smallest n with r_px (1 − cos(π/n)) ≤ τ,
where r_px is the sphere's radius as projected on the screen (`projected_radius_px`) — that is the
2D polygon (a disc, or a sphere whose outline runs along one edge loop); a slices × stacks sphere seen
from an arbitrary direction needs the stricter `sphere_outline_bound_px`, which `slices_for_sphere`
uses. Its *shading*
error (flat facets, Gouraud's missed highlights) has no such closed form; it is measured against the
analytic reference (app/oracle/reference.py) and `slices_for_error` picks the cheapest candidate that meets
the target. Scenes ask for a tolerance, and these functions turn it into a slice count.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

SLICE_LADDER = (4, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128, 192, 256)  # the tessellations bench charts


def sagitta_px(radius_px: float, slices: int) -> float:
    """How far (pixels) a regular `slices`-gon inscribed in a circle of `radius_px` falls inside it."""
    return radius_px * (1.0 - math.cos(math.pi / slices))


def slices_for_silhouette(radius_px: float, tolerance_px: float) -> int:
    """The smallest n ≥ 3 with radius_px (1 − cos(π/n)) ≤ tolerance_px.

    Solved in closed form, n = ⌈π / arccos(1 − τ/r)⌉, then nudged by one either way against rounding
    so the defining inequality holds for n and fails for n − 1 (when n − 1 ≥ 3).
    """
    if not tolerance_px > 0:
        raise ValueError(f"tolerance_px must be > 0, got {tolerance_px}")
    if not radius_px >= 0:
        raise ValueError(f"radius_px must be ≥ 0, got {radius_px}")
    if math.isinf(radius_px):
        raise ValueError("radius_px is infinite (the eye is inside the sphere): no tessellation is enough")
    ratio = tolerance_px / radius_px if radius_px > 0 else math.inf
    if ratio >= 1.0 - math.cos(math.pi / 3):
        return 3
    n = max(3, math.ceil(math.pi / math.acos(1.0 - ratio)))
    while sagitta_px(radius_px, n) > tolerance_px:
        n += 1
    while n > 3 and sagitta_px(radius_px, n - 1) <= tolerance_px:
        n -= 1
    return n


def stacks_for_slices(slices: int) -> int:
    """Stacks span π where slices span 2π: the same outline error from the side needs half as many."""
    return max(2, math.ceil(slices / 2))


def projected_radius_px(center_eye, radius: float, projection, viewport, samples: int = 256) -> float:
    """The radius in pixels of a sphere's outline on the screen: the semi-major axis of its image.

    `center_eye` is the centre in eye coordinates, `projection` the (4, 4) matrix in math convention
    (column vectors), `viewport` (x, y, width, height). Under perspective an off-axis sphere's image
    is an ellipse, elongated away from the axis (about 1/cos θ at θ off-axis), so the semi-major axis
    is the conservative radius for a silhouette tolerance. It is measured by projecting the sphere's
    silhouette circle — the circle of tangency of the cone from the eye (perspective) or the great
    circle across the view direction (orthographic) — at `samples` points and halving their widest
    extent over 256 directions (relative error about (π/samples)²/2 + (π/512)²/2). Returns inf when the eye is inside the sphere or the
    sphere straddles the eye plane, 0 when it is wholly behind the eye.
    """
    centre = np.asarray(center_eye, dtype=np.float64)
    projection = np.asarray(projection, dtype=np.float64)
    x0, y0, width, height = (float(v) for v in viewport)
    b0, b1, b2, b3 = (float(c) for c in projection[3])
    # np.allclose(projection[3], (0, 0, 0, 1)) spelled out: the call costs more than the rest
    orthographic = max(abs(b0), abs(b1), abs(b2)) <= 1e-8 and abs(b3 - 1.0) <= 1e-8 + 1e-5
    if orthographic:
        axis = np.array([0.0, 0.0, 1.0])
        circle_centre, circle_radius = centre, float(radius)
    else:
        distance = math.sqrt(float(centre @ centre))
        if distance <= radius:
            return math.inf
        axis = centre / distance
        circle_centre = centre * (1.0 - (radius / distance) ** 2)
        circle_radius = radius * math.sqrt(1.0 - (radius / distance) ** 2)
    u, v = _perpendiculars(axis)
    # The circle's points in clip space, c + r (cos t u + sin t v) through the projection: a fixed
    # part plus the projected u and v weighted by the cosine and sine tables, one row per coordinate.
    cosines, sines = _circle_table(samples)
    rows = projection[:, :3]
    clip = (rows @ circle_centre + projection[:, 3])[:, None]
    clip = clip + np.outer(circle_radius * (rows @ u), cosines) + np.outer(circle_radius * (rows @ v), sines)
    w = clip[3]
    if np.all(w <= 0):
        return 0.0
    if np.any(w <= 0):
        return math.inf
    window = np.empty((samples, 2))
    window[:, 0] = x0 + (clip[0] / w + 1.0) * (width / 2.0)
    window[:, 1] = y0 + (clip[1] / w + 1.0) * (height / 2.0)
    # The widest extent of the samples over a fan of directions: the polygon's diameter whatever the
    # projective skew (antipodal samples would do only for a centred ellipse), 45 times faster than
    # all pairs of samples (55 µs against 2.4 ms; scenes ask this of every sphere every frame).
    extents = window @ _DIRECTIONS
    return float((extents.max(axis=0) - extents.min(axis=0)).max() / 2.0)


def _perpendiculars(axis: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two unit vectors perpendicular to the unit `axis` and to each other (u × v = axis)."""
    a0, a1, a2 = (float(c) for c in axis)
    h0, h1 = (1.0, 0.0) if abs(a0) < 0.9 else (0.0, 1.0)  # a helper not parallel to the axis
    u = np.array([-a2 * h1, a2 * h0, a0 * h1 - a1 * h0])  # axis × (h0, h1, 0)
    u /= math.sqrt(float(u @ u))
    v = np.array([a1 * u[2] - a2 * u[1], a2 * u[0] - a0 * u[2], a0 * u[1] - a1 * u[0]])  # axis × u
    return u, v


@lru_cache(maxsize=8)
def _circle_table(samples: int) -> tuple[np.ndarray, np.ndarray]:
    """cos t and sin t at `samples` angles evenly round the circle, shared and read-only."""
    angles = np.linspace(0.0, 2.0 * math.pi, samples, endpoint=False)
    cosines, sines = np.cos(angles), np.sin(angles)
    cosines.setflags(write=False)
    sines.setflags(write=False)
    return cosines, sines


# 256 unit directions over half a turn (the first half of a 512-point circle): a width measured
# along the nearest one is within a factor cos(π/512), 2·10⁻⁵, of the width along any other.
_DIRECTIONS = np.stack([table[:256] for table in _circle_table(512)])


def sphere_outline_bound_px(radius_px: float, slices: int, stacks: int) -> float:
    """An upper bound (pixels) on how far a slices × stacks sphere's outline falls inside the true one.

    The polygon formula alone holds when the outline runs along one edge loop. Seen from any other
    direction (down the poles with an odd stack count, or between two meridians) the outline's
    vertices are themselves inset, and the insets add up. The mesh contains the sphere of radius
    r·cos(π/slices)·cos(π/(2·stacks)) (the least distance to a face plane), and its outline lies
    between that sphere's outline and the true one, whatever the view.
    """
    return radius_px * (1.0 - math.cos(math.pi / slices) * math.cos(math.pi / (2 * stacks)))


def slices_for_sphere(center_eye, radius, projection, viewport, tolerance_px: float) -> tuple[int, int]:
    """(slices, stacks), stacks = ⌈slices/2⌉, the cheapest whose outline is within `tolerance_px` of the
    true one in every orientation (`sphere_outline_bound_px`); the next smaller slice count is not.

    This needs about √2 × the slices of the single-polygon rule `slices_for_silhouette`, which it
    starts from (the bound is never below the polygon's sagitta, and it shrinks as slices grow).
    """
    radius_px = projected_radius_px(center_eye, radius, projection, viewport)
    slices = slices_for_silhouette(radius_px, tolerance_px)
    while sphere_outline_bound_px(radius_px, slices, stacks_for_slices(slices)) > tolerance_px:
        slices += 1
    return slices, stacks_for_slices(slices)


def slices_for_error(error, target: float, ladder=SLICE_LADDER) -> int:
    """The cheapest tessellation in `ladder` whose `error(n)` is ≤ `target`.

    `error` is any measured error (e.g. RMSE or FLIP of a render against the analytic reference).
    The ladder is walked from the cheapest up and stops at the first that meets the target, so
    expensive measurements are made only as far as needed; the error need not be strictly monotone
    (the answer is always the smallest rung that meets it among those measured in order). Raises
    ValueError naming the best error found when no rung meets the target.
    """
    best = (math.inf, None)
    for n in sorted(ladder):
        value = float(error(n))
        if value <= target:
            return n
        best = min(best, (value, n), key=lambda pair: pair[0])
    raise ValueError(
        f"no tessellation in {tuple(sorted(ladder))} meets {target}; best {best[0]} at n={best[1]}"
    )


def sphere_tessellation(gl, radius: float, tolerance_px: float, center=(0.0, 0.0, 0.0)) -> tuple[int, int]:
    """(slices, stacks) for glutSolidSphere(radius, …) drawn now, under `gl`'s current modelview,
    projection and viewport, with its outline within `tolerance_px` pixels: what a scene calls
    instead of a fixed slice count (`--set tolerance=0.5`).

    The modelview may scale: the sphere's eye-space radius is `radius` times the largest singular
    value of its 3×3 part (conservative for a non-uniform scale, whose image is an ellipsoid).
    """
    modelview = np.asarray(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX), dtype=np.float64).reshape(4, 4).T
    projection = np.asarray(gl.glGetDoublev(gl.GL_PROJECTION_MATRIX), dtype=np.float64).reshape(4, 4).T
    viewport = [int(v) for v in np.asarray(gl.glGetIntegerv(gl.GL_VIEWPORT)).ravel()[:4]]
    centre = modelview @ np.array([*center, 1.0])
    scale = float(np.linalg.svd(modelview[:3, :3], compute_uv=False).max())
    return slices_for_sphere(centre[:3] / centre[3], radius * scale, projection, viewport, tolerance_px)
