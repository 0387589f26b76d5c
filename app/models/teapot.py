"""The teapot as freeglut 3.4 tessellates it: 10 bicubic Bezier patches of the Utah teapot (Martin
Newell's data, public domain, in the quadrant form of SGI's GLUT), evaluated on a regular grid.

freeglut evaluates each patch on an n×n grid (n = 8 solid, 10 wire) in float32; rim, body, lid and
bottom are then turned into the other three quadrants about the y axis, handle and spout mirrored in
z. The vertical axis of the data (z) becomes GL's y, the teapot is centred at y = 0 (offset 1.575) and
scaled by size / 2. Normals come from the cross product of the two partial derivatives; at the lid's
knob and the bottom's centre that is zero, so freeglut replaces those rows by straight up / down.
"""

from __future__ import annotations

import numpy as np

f32 = np.float32
SOLID_SUBDIVISIONS = 8
WIRE_SUBDIVISIONS = 10
Z_OFFSET = f32(1.575)

# Control points (x, y, z) of one quadrant, z up.
CONTROL_POINTS = (
    (1.4, 0.0, 2.4),
    (1.4, -0.784, 2.4),
    (0.784, -1.4, 2.4),
    (0.0, -1.4, 2.4),
    (1.3375, 0.0, 2.53125),
    (1.3375, -0.749, 2.53125),
    (0.749, -1.3375, 2.53125),
    (0.0, -1.3375, 2.53125),
    (1.4375, 0.0, 2.53125),
    (1.4375, -0.805, 2.53125),
    (0.805, -1.4375, 2.53125),
    (0.0, -1.4375, 2.53125),
    (1.5, 0.0, 2.4),
    (1.5, -0.84, 2.4),
    (0.84, -1.5, 2.4),
    (0.0, -1.5, 2.4),
    (1.75, 0.0, 1.875),
    (1.75, -0.98, 1.875),
    (0.98, -1.75, 1.875),
    (0.0, -1.75, 1.875),
    (2.0, 0.0, 1.35),
    (2.0, -1.12, 1.35),
    (1.12, -2.0, 1.35),
    (0.0, -2.0, 1.35),
    (2.0, 0.0, 0.9),
    (2.0, -1.12, 0.9),
    (1.12, -2.0, 0.9),
    (0.0, -2.0, 0.9),
    (2.0, 0.0, 0.45),
    (2.0, -1.12, 0.45),
    (1.12, -2.0, 0.45),
    (0.0, -2.0, 0.45),
    (1.5, 0.0, 0.225),
    (1.5, -0.84, 0.225),
    (0.84, -1.5, 0.225),
    (0.0, -1.5, 0.225),
    (1.5, 0.0, 0.15),
    (1.5, -0.84, 0.15),
    (0.84, -1.5, 0.15),
    (0.0, -1.5, 0.15),
    (0.0, 0.0, 3.15),
    (0.0, -0.002, 3.15),
    (0.002, 0.0, 3.15),
    (0.8, 0.0, 3.15),
    (0.8, -0.45, 3.15),
    (0.45, -0.8, 3.15),
    (0.0, -0.8, 3.15),
    (0.0, 0.0, 2.85),
    (0.2, 0.0, 2.7),
    (0.2, -0.112, 2.7),
    (0.112, -0.2, 2.7),
    (0.0, -0.2, 2.7),
    (0.4, 0.0, 2.55),
    (0.4, -0.224, 2.55),
    (0.224, -0.4, 2.55),
    (0.0, -0.4, 2.55),
    (1.3, 0.0, 2.55),
    (1.3, -0.728, 2.55),
    (0.728, -1.3, 2.55),
    (0.0, -1.3, 2.55),
    (1.3, 0.0, 2.4),
    (1.3, -0.728, 2.4),
    (0.728, -1.3, 2.4),
    (0.0, -1.3, 2.4),
    (0.0, 0.0, 0.0),
    (0.0, -1.425, 0.0),
    (0.798, -1.425, 0.0),
    (1.425, -0.798, 0.0),
    (1.425, 0.0, 0.0),
    (0.0, -1.5, 0.075),
    (0.84, -1.5, 0.075),
    (1.5, -0.84, 0.075),
    (1.5, 0.0, 0.075),
    (-1.6, 0.0, 2.025),
    (-1.6, -0.3, 2.025),
    (-1.5, -0.3, 2.25),
    (-1.5, 0.0, 2.25),
    (-2.3, 0.0, 2.025),
    (-2.3, -0.3, 2.025),
    (-2.5, -0.3, 2.25),
    (-2.5, 0.0, 2.25),
    (-2.7, 0.0, 2.025),
    (-2.7, -0.3, 2.025),
    (-3.0, -0.3, 2.25),
    (-3.0, 0.0, 2.25),
    (-2.7, 0.0, 1.8),
    (-2.7, -0.3, 1.8),
    (-3.0, -0.3, 1.8),
    (-3.0, 0.0, 1.8),
    (-2.7, 0.0, 1.575),
    (-2.7, -0.3, 1.575),
    (-3.0, -0.3, 1.35),
    (-3.0, 0.0, 1.35),
    (-2.5, 0.0, 1.125),
    (-2.5, -0.3, 1.125),
    (-2.65, -0.3, 0.9375),
    (-2.65, 0.0, 0.9375),
    (-2.0, 0.0, 0.9),
    (-2.0, -0.3, 0.9),
    (-1.9, -0.3, 0.6),
    (-1.9, 0.0, 0.6),
    (1.7, 0.0, 1.425),
    (1.7, -0.66, 1.425),
    (1.7, -0.66, 0.6),
    (1.7, 0.0, 0.6),
    (2.6, 0.0, 1.425),
    (2.6, -0.66, 1.425),
    (3.1, -0.66, 0.825),
    (3.1, 0.0, 0.825),
    (2.3, 0.0, 2.1),
    (2.3, -0.25, 2.1),
    (2.4, -0.25, 2.025),
    (2.4, 0.0, 2.025),
    (2.7, 0.0, 2.4),
    (2.7, -0.25, 2.4),
    (3.3, -0.25, 2.4),
    (3.3, 0.0, 2.4),
    (2.8, 0.0, 2.475),
    (2.8, -0.25, 2.475),
    (3.525, -0.25, 2.49375),
    (3.525, 0.0, 2.49375),
    (2.9, 0.0, 2.475),
    (2.9, -0.15, 2.475),
    (3.45, -0.15, 2.5125),
    (3.45, 0.0, 2.5125),
    (2.8, 0.0, 2.4),
    (2.8, -0.15, 2.4),
    (3.2, -0.15, 2.4),
    (3.2, 0.0, 2.4),
)

# 16 control point indices per patch: rim, body (2), lid (2), bottom, handle (2), spout (2).
PATCHES = (
    (0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15),
    (12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27),
    (24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39),
    (40, 41, 42, 40, 43, 44, 45, 46, 47, 47, 47, 47, 48, 49, 50, 51),
    (48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63),
    (64, 64, 64, 64, 65, 66, 67, 68, 69, 70, 71, 72, 39, 38, 37, 36),
    (73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88),
    (85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100),
    (101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116),
    (113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128),
)
ROTATED_PATCHES = 6  # the first six are copied into all four quadrants; the rest are mirrored once
LID_TOP, BOTTOM = 3, 5  # patches whose first row of normals is degenerate


def _bernstein(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Cubic Bernstein weights and their derivatives at s / (n - 1), in freeglut's float32 order."""
    values = np.zeros((n, 4), np.float32)
    slopes = np.zeros((n, 4), np.float32)
    for s in range(n):
        x = f32(f32(s) / f32(n - 1.0))
        inv = f32(1.0) - x
        inv2, x2 = inv * inv, x * x
        values[s] = (inv * inv2, f32(3) * x * inv2, f32(3) * x2 * inv, x * x2)
        slopes[s] = (
            f32(-3) * inv2,
            f32(3) * inv2 - f32(6) * x * inv,
            f32(6) * x * inv - f32(3) * x2,
            f32(3) * x2,
        )
    return values, slopes


def _patch_control_points(patch, scale) -> np.ndarray:
    """4×4×3 control points moved into GL's frame: (x, z - offset, -y) * scale / 2, in float32."""
    cp = np.asarray(CONTROL_POINTS, np.float32)[list(patch)]
    half = f32(2.0)
    out = np.empty((16, 3), np.float32)
    out[:, 0] = cp[:, 0] * scale / half
    out[:, 1] = (cp[:, 2] - Z_OFFSET) * scale / half
    out[:, 2] = -cp[:, 1] * scale / half
    return out.reshape(4, 4, 3)


def _evaluate(cp: np.ndarray, values: np.ndarray, slopes: np.ndarray):
    """Grid points and unit normals of one patch; the sums run in freeglut's order (j inner, i outer)."""
    n = len(values)
    points = np.zeros((n, n, 3), np.float32)
    tangent_u = np.zeros((n, n, 3), np.float32)
    tangent_v = np.zeros((n, n, 3), np.float32)
    for i in range(4):
        along = np.zeros((n, 3), np.float32)  # indexed by v
        slope = np.zeros((n, 3), np.float32)
        for j in range(4):
            along = along + values[:, j, None] * cp[i, j][None, :]
            slope = slope + slopes[:, j, None] * cp[i, j][None, :]
        points = points + values[:, i, None, None] * along[None, :, :]
        tangent_u = tangent_u + values[:, i, None, None] * slope[None, :, :]
        tangent_v = tangent_v + slopes[:, i, None, None] * along[None, :, :]
    a, b = tangent_u, tangent_v
    normals = np.stack(
        [a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1],
         a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2],
         a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]],
        axis=-1,
    )  # fmt: skip
    squared = (
        normals[..., 0] * normals[..., 0]
        + normals[..., 1] * normals[..., 1]
        + normals[..., 2] * normals[..., 2]
    )
    length = np.sqrt(squared.astype(np.float64)).astype(np.float32)  # sqrt in double, rounded, as freeglut
    with np.errstate(invalid="ignore", divide="ignore"):
        normals = normals / length[..., None]
    return points.reshape(-1, 3), normals.reshape(-1, 3)


def _copies(block: np.ndarray, rotate: bool, n: int) -> list[np.ndarray]:
    """The patch itself and its copies: three quarter turns about y, or one mirror in z with the rows
    reversed (to keep the winding counter-clockwise)."""
    x, y, z = block[:, 0], block[:, 1], block[:, 2]
    if rotate:
        return [block, np.stack([z, y, -x], 1), np.stack([-x, y, -z], 1), np.stack([-z, y, x], 1)]
    mirrored = np.stack([x, y, -z], 1).reshape(n, n, 3)[::-1].reshape(-1, 3)
    return [block, mirrored]


def teapot_grid(size: float, n: int) -> tuple[np.ndarray, np.ndarray]:
    """All patch grids (32 patches × n² vertices) with normals, in freeglut's order."""
    scale = f32(size)
    values, slopes = _bernstein(n)
    positions, normals = [], []
    for p, patch in enumerate(PATCHES):
        points, unit = _evaluate(_patch_control_points(patch, scale), values, slopes)
        if p in (LID_TOP, BOTTOM):
            unit[:n] = (0.0, 1.0 if p == LID_TOP else -1.0, 0.0)
        rotate = p < ROTATED_PATCHES
        positions += _copies(points, rotate, n)
        normals += _copies(unit, rotate, n)
    return np.concatenate(positions), np.concatenate(normals)


def solid_triangles(patches: int, n: int) -> np.ndarray:
    """Two triangles per grid square, (a, b, c) (a, c, d) with b and c one row further."""
    r, c = np.meshgrid(np.arange(n - 1), np.arange(n - 1), indexing="ij")
    first = (r * n + c).ravel()
    square = np.stack([first, first + n, first + n + 1, first, first + n + 1, first + 1], axis=1)
    return (np.arange(patches)[:, None, None] * n * n + square[None]).ravel()


def wire_strips(patches: int, n: int) -> list[np.ndarray]:
    """Line strips: for every patch its columns (constant v), then for every patch its rows."""
    grid = np.arange(n * n).reshape(n, n)
    strips = [p * n * n + grid[:, c] for p in range(patches) for c in range(n)]
    strips += [p * n * n + grid[r, :] for p in range(patches) for r in range(n)]
    return strips


PATCH_COUNT = ROTATED_PATCHES * 4 + (len(PATCHES) - ROTATED_PATCHES) * 2  # 32 patches drawn
