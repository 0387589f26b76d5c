"""Ray tracing (strålföljning): a scene file traced by the CPU reference and shown with glDrawPixels.

Lecture pages 102–104. What you see: the scene file's picture (default `scenes/raytrace/whitted.toml`:
a mirror sphere, a glass sphere, a checkered floor, two lights) traced at the window's size — shadows
from the shadow test toward each point light, reflections followed recursively in the main
reflection direction, refraction through the glass. The traced pixels go to the window the way the
lecture's raster-copy program draws memory: `glRasterPos2d(0, 0)` + `glDrawPixels`.
`python -m app raytrace FILE.toml` traces the same file on the GPU or CPU and prints statistics.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from app.scene.base import Param, Scene
from app.scene.window_coordinates import window_coordinates

SHIPPED = Path(__file__).resolve().parent.parent  # the folder that holds scenes/raytrace/*.toml


def scene_path(file: str) -> Path:
    """A relative path that names no file from here is looked up beside the shipped scenes, so the
    default `scenes/raytrace/whitted.toml` is found from any folder the command runs in."""
    path = Path(file)
    if path.is_absolute() or path.exists() or not (SHIPPED / path).exists():
        return path
    return SHIPPED / path


class RaytraceScene(Scene):
    """Ray tracing: a scene file traced recursively (shadows, mirrors, glass) and drawn as pixels."""

    name = "raytrace"
    page = "102-104"
    size = (320, 240)
    params = {
        "file": Param("scenes/raytrace/whitted.toml", "scene file (TOML, see docs/raytrace.md)"),
        "depth": Param(-1, "recursion depth; -1 keeps the file's max_depth", minimum=-1, maximum=16),
    }

    def __init__(self, **values) -> None:
        super().__init__(**values)
        self.cached: tuple[tuple, np.ndarray] | None = None
        self.width, self.height = self.size

    def traced(self, width: int, height: int) -> np.ndarray:
        """The traced image at this size, rows bottom-up as glDrawPixels wants (cached per size)."""
        key = (self["file"], self["depth"], width, height)
        if self.cached is None or self.cached[0] != key:
            from app.raytrace.cpu import to_uint8, trace_bands
            from app.raytrace.scene_file import load_scene

            scene = load_scene(scene_path(self["file"])).with_overrides(
                size=(width, height), max_depth=None if self["depth"] < 0 else self["depth"]
            )
            # Band by band into 8-bit pixels, no statistics: 3 bytes a pixel, so even 8192 x 8192
            # fits in memory (the float64 picture and statistics would take some 15 GB); a progress
            # bar on a terminal for the large ones.
            pixels = np.empty((width * height, 3), np.uint8)
            for band, colours in trace_bands(scene, progress=width * height >= 1_000_000):
                pixels[band] = to_uint8(colours)
            self.cached = (key, np.ascontiguousarray(pixels.reshape(height, width, 3)[::-1]))
        return self.cached[1]

    def reshape(self, gl, width: int, height: int) -> None:
        self.width, self.height = width, height
        window_coordinates(gl, width, height)

    def display(self, gl) -> None:
        pixels = self.traced(self.width, self.height)
        gl.glClearColor(0.0, 0.0, 0.0, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)  # RGB rows of any width, unpadded
        gl.glRasterPos2d(0, 0)
        gl.glDrawPixels(self.width, self.height, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, pixels)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)
