"""From pixels to eye rays (lecture page 104, steps 1.1–1.2): the world point behind each pixel centre.

Pixel (column i, row j), row 0 at the top, looks through the centre (i + ½, j + ½) of its square on
an image plane one unit in front of the eye; the plane's half height is tan(fov_y / 2). The GPU
tracer builds the same rays from gl_FragCoord, whose values are those centres.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from app.raytrace.scene_file import Camera


@dataclass(frozen=True)
class CameraFrame:
    """The eye and three vectors: forward, and right / up scaled to the image plane's half extents."""

    eye: np.ndarray
    forward: np.ndarray
    right: np.ndarray
    up: np.ndarray


def camera_frame(camera: Camera) -> CameraFrame:
    eye = np.asarray(camera.eye, dtype=np.float64)
    forward = np.asarray(camera.look_at, dtype=np.float64) - eye
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, np.asarray(camera.up, dtype=np.float64))
    if np.linalg.norm(right) < 1e-12:
        raise ValueError("camera 'up' is parallel to the viewing direction (eye → look_at)")
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    half_height = np.tan(np.radians(camera.fov_y) / 2.0)
    width, height = camera.size
    return CameraFrame(eye, forward, right * half_height * width / height, up * half_height)


def screen_coordinates(width: int, height: int) -> tuple[np.ndarray, np.ndarray]:
    """sx, sy in [-1, 1] of every pixel centre, row-major from the top-left pixel."""
    sx = 2.0 * (np.arange(width) + 0.5) / width - 1.0
    sy = 1.0 - 2.0 * (np.arange(height) + 0.5) / height
    gx, gy = np.meshgrid(sx, sy)
    return gx.ravel(), gy.ravel()


def primary_rays(camera: Camera, rows: range | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Origins and unit directions, (w·h, 3) each, in row-major pixel order; with `rows`, only those
    image rows' (the same numbers, elementwise: an 8192² image is traced a band at a time)."""
    frame = camera_frame(camera)
    width, height = camera.size
    if rows is None:
        sx, sy = screen_coordinates(width, height)
    else:
        x = 2.0 * (np.arange(width) + 0.5) / width - 1.0
        y = 1.0 - 2.0 * (np.arange(rows.start, rows.stop) + 0.5) / height
        gx, gy = np.meshgrid(x, y)
        sx, sy = gx.ravel(), gy.ravel()
    d = frame.forward + sx[:, None] * frame.right + sy[:, None] * frame.up
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    return np.broadcast_to(frame.eye, d.shape).copy(), d
