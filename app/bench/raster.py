"""`bench raster`: the raster operations, emulated vs Mesa's native pipeline, at 1024x768.

Each row is timed in one process, method after method (one context rendered fully before the
next is opened), three rounds in turn: warm-up calls, then repeated calls each followed by glFinish
before the clock (perf_counter) is read. Rows follow the schema of app/bench/harness.py; `ratio` is emulated / native."""

from __future__ import annotations

import time

import numpy as np

from app.bench.harness import row
from app.scene.headless import start_scene
from app.scene.offscreen import open_headless
from app.scene.window_coordinates import window_coordinates

SIZE = (1024, 768)
IMAGE = (400, 300)  # the rectangle drawn, copied and read
WARMUP = 3
REPEATS = 25


def _cases():
    """name -> (setup(gl) -> state, step(gl, state)); the data comes from a fixed seed."""
    w, h = IMAGE
    rng = np.random.default_rng(2005)
    rgb = rng.integers(0, 256, w * h * 3 + 64, dtype=np.uint8)
    signed = rgb.view(np.int8) // 2  # GLbyte components, 0..127 as the lecture's Minne
    read_ubyte = np.zeros(w * h * 3 + 64, np.uint8)
    read_byte = np.zeros(w * h * 3 + 64, np.int8)

    def draw(zoom, data, gl_type_name):
        def step(gl, _):
            gl.glRasterPos2i(10, 10)
            gl.glPixelZoom(*zoom)
            gl.glDrawPixels(w, h, gl.GL_RGB, getattr(gl, gl_type_name), data)

        return step

    def copy(gl, _):
        gl.glRasterPos2i(500, 400)
        gl.glPixelZoom(1.0, 1.0)
        gl.glCopyPixels(0, 0, w, h, gl.GL_COLOR)

    def read(out, gl_type_name):
        def step(gl, _):
            gl.glReadPixels(0, 0, w, h, gl.GL_RGB, getattr(gl, gl_type_name), out)

        return step

    def frame_setup(gl):
        from scenes.raster_copy import RasterCopy

        scene = RasterCopy()
        start_scene(scene, gl, *SIZE)
        return scene

    return {
        "glDrawPixels RGB/UNSIGNED_BYTE zoom 1": (None, draw((1.0, 1.0), rgb, "GL_UNSIGNED_BYTE")),
        "glDrawPixels RGB/UNSIGNED_BYTE zoom 2x3": (None, draw((2.0, 3.0), rgb, "GL_UNSIGNED_BYTE")),
        "glDrawPixels RGB/BYTE zoom 1": (None, draw((1.0, 1.0), signed, "GL_BYTE")),
        "glCopyPixels 400x300": (None, copy),
        "glReadPixels RGB/UNSIGNED_BYTE": (None, read(read_ubyte, "GL_UNSIGNED_BYTE")),
        "glReadPixels RGB/BYTE": (None, read(read_byte, "GL_BYTE")),
        "raster-copy frame": (frame_setup, lambda gl, scene: scene.display(gl)),
    }


def _time(method: str, setup, step) -> list[float]:
    with open_headless(SIZE, fixed_function=method) as gl:
        window_coordinates(gl, *SIZE)
        gl.glClearColor(0.2, 0.4, 0.6, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        state = setup(gl) if setup else None
        times = []
        for i in range(WARMUP + REPEATS):
            start = time.perf_counter()
            step(gl, state)
            gl.glFinish()
            if i >= WARMUP:
                times.append((time.perf_counter() - start) * 1000.0)
        return times


def bench_raster(rounds: int = 3) -> list[dict]:
    """Every row; the two pipelines take turns `rounds` times, so a slow spell of the machine falls
    on both rather than on whichever ran then."""
    rows = []
    for name, (setup, step) in _cases().items():
        times: dict[str, list[float]] = {"native": [], "emulated": []}
        for _ in range(rounds):
            for method in times:
                times[method] += _time(method, setup, step)
        rows.append(row(name, "native", times))
    return rows


def format_table(rows: list[dict]) -> str:
    lines = [f"{'row':42} {'native ms':>10} {'emulated ms':>12} {'ratio':>6}"]
    for entry in rows:
        lines.append(
            f"{entry['name']:42} {entry['ms']['native']:10.3f} {entry['ms']['emulated']:12.3f} {entry['ratio']:6.2f}"
        )
    return "\n".join(lines)


if __name__ == "__main__":
    print(format_table(bench_raster()))
