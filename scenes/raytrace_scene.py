"""Ray tracing (strålföljning): a scene file traced by the CPU reference and shown with glDrawPixels.

Lecture pages 102–104. What you see: the scene file's picture (default `scenes/raytrace/whitted.toml`:
a mirror sphere, a glass sphere, a checkered floor, two lights) traced at the window's size — shadows
from the shadow test toward each point light, reflections followed recursively in the main
reflection direction, refraction through the glass. The traced pixels go to the window the way the
lecture's raster-copy program draws memory: `glRasterPos2d(0, 0)` + `glDrawPixels`.
`python -m app raytrace FILE.toml` traces the same file on the GPU or CPU and prints statistics.

In a window (`in_window`, set by the window) a hardware GPU traces the picture at once with the
GPU tracer (shaders/raytrace.glsl); a software rasterizer (llvmpipe) would take seconds in one
call, so there the CPU tracer traces a band of rows per frame, top down, with the part done shown
and a progress label over it, and the window keeps answering keys and Esc meanwhile. A relative `file` that is not
found from the current folder is looked up beside the shipped scenes, so the default works from
any folder.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from app.scene.base import Param, Scene
from app.scene.labels import draw_label
from app.scene.window_coordinates import window_coordinates

RAYS_PER_BAND = 16384  # a band of rows per window frame: about 0.1 s of the CPU tracer
SOFTWARE_RENDERERS = ("llvmpipe", "softpipe", "swrast", "software")


def hardware_gpu(gl) -> bool:
    """True for the emulation on a GPU of its own (not Mesa's software rasterizers)."""
    ctx = getattr(gl, "ctx", None)
    if ctx is None or not hasattr(gl, "fbo"):
        return False
    renderer = str(ctx.info.get("GL_RENDERER", "")).lower()
    return not any(name in renderer for name in SOFTWARE_RENDERERS)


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
        self.partial = None  # (key, tracer, rays, image, next row) while a window traces by bands
        self.gpu = None  # the GPU tracer, made on the window's context the first time it is needed
        self.width, self.height = self.size

    def scene_file(self) -> Path:
        path = Path(self["file"])
        if not path.is_absolute() and not path.exists():
            shipped = Path(__file__).resolve().parents[1] / path
            if shipped.exists():
                return shipped
        return path

    def description(self, width: int, height: int):
        from app.raytrace.scene_file import load_scene

        return load_scene(self.scene_file()).with_overrides(
            size=(width, height), max_depth=None if self["depth"] < 0 else self["depth"]
        )

    def traced(self, width: int, height: int) -> np.ndarray:
        """The traced image at this size, rows bottom-up as glDrawPixels wants (cached per size)."""
        key = (self["file"], self["depth"], width, height)
        if self.cached is None or self.cached[0] != key:
            from app.raytrace.cpu import to_uint8, trace_bands

            # Band by band into 8-bit pixels, no statistics: 3 bytes a pixel, so even 8192 x 8192
            # fits in memory (the float64 picture and statistics would take some 15 GB); a progress
            # bar on a terminal for the large ones.
            pixels = np.empty((width * height, 3), np.uint8)
            for band, colours in trace_bands(
                self.description(width, height), progress=width * height >= 1_000_000
            ):
                pixels[band] = to_uint8(colours)
            self.cached = (key, np.ascontiguousarray(pixels.reshape(height, width, 3)[::-1]))
        return self.cached[1]

    def traced_on_gpu(self, gl, width: int, height: int) -> np.ndarray:
        """The whole picture from the GPU tracer on the window's own context (cached per size)."""
        key = (self["file"], self["depth"], width, height)
        if self.cached is None or self.cached[0] != key:
            from app.raytrace.cpu import to_uint8
            from app.raytrace.gpu import GpuTracer

            if self.gpu is None:
                self.gpu = GpuTracer(gl.ctx)
            image, _ = self.gpu.render(self.description(width, height), stats=False)
            gl.fbo.use()  # the tracer drew into a framebuffer of its own; the emulation draws here
            self.cached = (key, np.ascontiguousarray(to_uint8(image)[::-1]))
        return self.cached[1]

    def traced_by_bands(self, width: int, height: int) -> tuple[np.ndarray, float]:
        """The picture so far (bottom-up rows) and the fraction done; one band more per call."""
        from app.raytrace.camera import primary_rays
        from app.raytrace.cpu import CpuTracer, Rays, to_uint8
        from app.raytrace.stats import TraceStats

        key = (self["file"], self["depth"], width, height)
        if self.cached is not None and self.cached[0] == key:
            return self.cached[1], 1.0
        if self.partial is None or self.partial[0] != key:
            scene = self.description(width, height)
            rays = primary_rays(scene.camera)
            image = np.zeros((height, width, 3), np.uint8)  # top row first, as the tracer counts
            self.partial = [key, CpuTracer(scene, TraceStats(width, height)), rays, image, 0]
        _key, tracer, (origin, direction), image, row = self.partial
        rows = max(1, RAYS_PER_BAND // max(width, 1))
        end = min(row + rows, height)
        pixels = np.arange(row * width, end * width)
        colour = tracer.color(Rays(origin[pixels], direction[pixels], np.ones(len(pixels)), pixels), 0)
        image[row:end] = to_uint8(colour.reshape(end - row, width, 3))
        self.partial[4] = end
        bottom_up = np.ascontiguousarray(image[::-1])
        if end >= height:
            self.cached, self.partial = (key, bottom_up), None
            return bottom_up, 1.0
        return bottom_up, end / height

    def reshape(self, gl, width: int, height: int) -> None:
        self.width, self.height = width, height
        window_coordinates(gl, width, height)

    def display(self, gl) -> None:
        done = 1.0
        if getattr(self, "in_window", False) and hardware_gpu(gl):
            pixels = self.traced_on_gpu(gl, self.width, self.height)
        elif getattr(self, "in_window", False):
            pixels, done = self.traced_by_bands(self.width, self.height)
        else:
            pixels = self.traced(self.width, self.height)
        gl.glClearColor(0.0, 0.0, 0.0, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)  # RGB rows of any width, unpadded
        gl.glRasterPos2d(0, 0)
        gl.glDrawPixels(self.width, self.height, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, pixels)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)
        if done < 1.0:
            draw_label(gl, f"tracing on the CPU: {done:.0%}", 4, self.height - 4, anchor="ul")
