"""A sphere's outline as an eye sees it: its tangent cone, the field of view that holds it, the sight
lines tangent to it from above, and the outline measured on a ray-cast picture (lecture page 101).

The eye sees a sphere of radius r whose centre is at distance d inside the cone of rays tangent to it,
half-angle asin(r / d). With a perspective projection that cone cuts the image plane in an ellipse
(stretched away from the image centre), and where a nearer sphere covers part of a farther one the
farther one's *visible* outline is narrower still: the lecture's "why does the left sphere look like an
ellipsoid?". Everything here is in eye coordinates (eye at the origin looking down −z) unless named
otherwise, float64.
"""

from __future__ import annotations

import math

import numpy as np


def _unit(v) -> np.ndarray:
    v = np.asarray(v, np.float64)
    return v / np.linalg.norm(v)


def tangent_cone(center, radius: float, count: int = 720) -> np.ndarray:
    """(count, 3) unit directions from the eye that graze the sphere: its outline's rays."""
    center = np.asarray(center, np.float64)
    distance = float(np.linalg.norm(center))
    if distance <= radius:
        raise ValueError(f"the eye is inside the sphere (distance {distance:g} <= radius {radius:g})")
    axis = center / distance
    half_angle = math.asin(radius / distance)
    helper = np.array([0.0, 1.0, 0.0]) if abs(axis[1]) < 0.9 else np.array([1.0, 0.0, 0.0])
    e1 = _unit(np.cross(axis, helper))
    e2 = np.cross(e1, axis)
    phi = np.linspace(0.0, 2.0 * math.pi, count, endpoint=False)
    ring = np.cos(phi)[:, None] * e1 + np.sin(phi)[:, None] * e2
    return math.cos(half_angle) * axis + math.sin(half_angle) * ring


def image_extent(centers, radius: float) -> tuple[float, float]:
    """The largest |x/−z| and |y/−z| over every sphere's outline: the tan of the half-angles a
    symmetric frustum needs to hold them all (every sphere must lie in front of the eye)."""
    tx = ty = 0.0
    for center in centers:
        rays = tangent_cone(center, radius)
        if np.any(rays[:, 2] >= 0):
            raise ValueError("a sphere reaches beside or behind the eye: no frustum holds it")
        tx = max(tx, float(np.max(np.abs(rays[:, 0] / -rays[:, 2]))))
        ty = max(ty, float(np.max(np.abs(rays[:, 1] / -rays[:, 2]))))
    return tx, ty


def fitted_fovy(centers, radius: float, aspect: float, margin: float = 1.08) -> float:
    """gluPerspective's fovy (degrees) so that every sphere just fits, with `margin` to spare, in a
    viewport of width / height `aspect`."""
    tx, ty = image_extent(centers, radius)
    half = max(ty, tx / aspect) * margin
    return math.degrees(2.0 * math.atan(half))


def tangent_points(eye, center, radius: float) -> tuple[np.ndarray, np.ndarray]:
    """In a plane (2-vectors): the two points where the lines from `eye` touch the circle."""
    eye, center = np.asarray(eye, np.float64), np.asarray(center, np.float64)
    offset = center - eye
    distance = float(np.linalg.norm(offset))
    if distance <= radius:
        raise ValueError("the eye is inside the circle: no tangent lines")
    # The touching point sits at angle acos(r / d) from the centre's direction back to the eye.
    back = -offset / distance
    angle = math.acos(radius / distance)
    points = []
    for sign in (1.0, -1.0):
        c, s = math.cos(sign * angle), math.sin(sign * angle)
        rotated = np.array([c * back[0] - s * back[1], s * back[0] + c * back[1]])
        points.append(center + radius * rotated)
    return points[0], points[1]


def ray_cast(centers, radius: float, fovy: float, size: tuple[int, int]) -> np.ndarray:
    """Which sphere each pixel of a gluPerspective(fovy, w/h) view shows: (h, w) int, −1 for none,
    row 0 at the top; the exact spheres, nearest hit wins (what a depth buffer keeps)."""
    width, height = size
    ty = math.tan(math.radians(fovy) / 2.0)
    tx = ty * width / height
    px = ((np.arange(width) + 0.5) / width * 2.0 - 1.0) * tx
    py = (1.0 - (np.arange(height) + 0.5) / height * 2.0) * ty
    x, y = px[None, :], py[:, None]
    inverse_length = 1.0 / np.sqrt(x * x + y * y + 1.0)  # the ray (x, y, -1) made unit length
    nearest = np.full((height, width), np.inf)
    which = np.full((height, width), -1, dtype=np.int8)
    for index, center in enumerate(centers):
        cx, cy, cz = (float(v) for v in center)
        b = (x * cx + y * cy - cz) * inverse_length  # ray direction · centre
        disc = b * b - (cx * cx + cy * cy + cz * cz - radius * radius)
        t = np.where(disc >= 0.0, b - np.sqrt(np.maximum(disc, 0.0)), np.inf)
        closer = t < nearest
        nearest[closer] = t[closer]
        which[closer] = index
    return which


def outline_aspect(mask) -> float:
    """Width / height of a pixel mask's bounding box: 1 for a round outline, < 1 for a tall one."""
    rows, columns = np.nonzero(np.asarray(mask))
    if len(rows) == 0:
        return float("nan")
    return (columns.max() - columns.min() + 1) / (rows.max() - rows.min() + 1)
