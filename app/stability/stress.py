"""Row 15: the program under load — many frames on one context, many contexts one after another.

`frames` frames of a turning, lit scene (gl-ljus, two spheres, a light, an inset) on one headless
context, read back every frame: memory (resident set) and frame time must stay flat — the median
of the last tenth of the frames within 1.5 × that of the first tenth (after a warm-up), and memory
growing less than 2 KB a frame. And `cycles` open/close cycles three ways: moderngl's own standalone
EGL context (which keeps about 39 KB of the process each time — Mesa's, not ours; an OSMesa context
about 46 KB), `app.headless`
on a fresh context each time (the same leak and a little more), and `app.headless` inside
`shared_contexts()` (app/context/shared.py: one context lent to every render, the workaround the
commands that render many pictures use), which must keep less than 4 KB a cycle.
`stability --stress` runs it at 10,000 frames and 1,000 cycles; the tests run a small version.
"""

from __future__ import annotations

import gc
import os
import time

import numpy as np

from app.stability.common import entry, finite, fmt

FRAME_SIZE = (96, 64)
STRESS_FRAMES = 10_000
STRESS_CYCLES = 1_000


def resident_kb() -> float:
    """The process's resident set now (Linux /proc; 0 where there is none)."""
    try:
        with open("/proc/self/statm") as handle:
            pages = int(handle.read().split()[1])
    except (OSError, ValueError, IndexError):
        return 0.0
    return pages * os.sysconf("SC_PAGE_SIZE") / 1024.0


def frames_figures(frames: int) -> dict:
    """Milliseconds per frame (first and last tenth) and KB of growth per frame on one context."""
    import app
    from scenes.gl_ljus import GlLjus

    scene = GlLjus(period=4.0)
    width, height = FRAME_SIZE
    warm = max(200, frames // 20)  # label and shader caches fill in the first frames
    times = np.empty(frames)
    states_finite = True
    with app.headless(FRAME_SIZE) as gl:
        scene.init(gl)
        scene.reshape(gl, width, height)
        for i in range(warm + frames):
            if i == warm:
                gc.collect()
                before = resident_kb()
            started = time.perf_counter()
            scene.idle(i / 60.0)
            scene.display(gl)
            image = gl.read_image()  # a read-back waits for the frame, as ctx.finish() would
            if i >= warm:
                times[i - warm] = time.perf_counter() - started
        states_finite = finite(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX)) and image.shape == (height, width, 4)
        gc.collect()
        after = resident_kb()
    tenth = max(1, frames // 10)
    return {
        "frames": frames,
        "ms_first": 1000 * float(np.median(times[:tenth])),
        "ms_last": 1000 * float(np.median(times[-tenth:])),
        "kb_per_frame": (after - before) / frames,
        "finite": states_finite,
    }


def _cycles(open_close, cycles: int) -> tuple[float, float]:
    """(KB kept per cycle, ms per cycle) of `open_close()` repeated, after a few to warm up."""
    for _ in range(5):
        open_close()
    gc.collect()
    before, started = resident_kb(), time.perf_counter()
    for _ in range(cycles):
        open_close()
    gc.collect()
    return (resident_kb() - before) / cycles, 1000 * (time.perf_counter() - started) / cycles


def cycles_figures(cycles: int) -> dict:
    import moderngl

    import app
    from app.context.shared import shared_contexts

    def raw_moderngl():
        moderngl.create_standalone_context(backend="egl", require=330).release()

    def headless():
        with app.headless((16, 16)) as gl:
            gl.glClear(gl.GL_COLOR_BUFFER_BIT)
            gl.read_image()

    figures = {"cycles": cycles}
    try:
        figures["kb_moderngl"], figures["ms_moderngl"] = _cycles(raw_moderngl, cycles)
    except Exception as exc:  # no EGL here: the leak cannot be measured, the rest still can
        figures["kb_moderngl"], figures["ms_moderngl"], figures["moderngl_error"] = (
            float("nan"),
            0.0,
            str(exc),
        )
    try:  # Mesa's other headless path keeps about as much
        from app.context import open_core

        figures["kb_osmesa"], figures["ms_osmesa"] = _cycles(lambda: open_core("osmesa").release(), cycles)
    except Exception as exc:
        figures["kb_osmesa"], figures["ms_osmesa"], figures["osmesa_error"] = float("nan"), 0.0, str(exc)
    figures["kb_fresh"], figures["ms_fresh"] = _cycles(headless, cycles)
    with shared_contexts():
        figures["kb_shared"], figures["ms_shared"] = _cycles(headless, cycles)
    return figures


def stress_row(frames: int = STRESS_FRAMES, cycles: int = STRESS_CYCLES) -> dict:
    f = frames_figures(frames)
    c = cycles_figures(cycles)
    flat_time = f["ms_last"] <= 1.5 * f["ms_first"] + 0.2
    flat_memory = f["kb_per_frame"] < 2.0
    shared_flat = c["kb_shared"] < 4.0
    measured = (
        f"{f['frames']} frames: {fmt(f['ms_first'])} → {fmt(f['ms_last'])} ms/frame, "
        f"{fmt(f['kb_per_frame'])} KB/frame; {c['cycles']} open/close: moderngl EGL "
        f"{fmt(c['kb_moderngl'])} KB/cycle, OSMesa {fmt(c['kb_osmesa'])} KB/cycle, "
        f"app.headless {fmt(c['kb_fresh'])} KB/cycle "
        f"({fmt(c['ms_fresh'])} ms), shared {fmt(c['kb_shared'])} KB/cycle ({fmt(c['ms_shared'])} ms)"
    )
    return entry(
        15,
        "the program under load",
        f"{frames} frames of gl-ljus on one context; {cycles} context open/close cycles",
        "each moderngl EGL context keeps ~39 KB after release (Mesa's EGL); a slow leak of ours "
        "would show as growing memory or frame time",
        "frame time and memory flat over the frames; with shared_contexts() under 4 KB a cycle",
        measured,
        flat_time and flat_memory and shared_flat,
        finite=f["finite"] and finite(c["kb_fresh"], c["kb_shared"], f["ms_first"], f["ms_last"]),
        **{k: v for k, v in {**f, **c}.items() if k != "finite"},
    )


def rows(frames: int = STRESS_FRAMES, cycles: int = STRESS_CYCLES) -> list[dict]:
    return [stress_row(frames, cycles)]
