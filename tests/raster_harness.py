"""Running one small GL program twice — emulated and on Mesa's native pipeline — and comparing.

A program is a function `program(gl) -> result` that makes GL 1.x calls; `result` is whatever it
wants compared (bytes read back, glGet values). Pixel data comes from fixed-seed generators made
outside the program, so both runs see the same bytes."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

import app
from app.enums import GL
from app.scene.window_coordinates import window_coordinates

SIZE = (48, 40)  # small and non-square, so x and y mix-ups show
SENTINEL = 0xA5  # what read-back buffers hold before GL writes, so untouched bytes are compared too


@dataclass
class Outcome:
    image: np.ndarray
    result: Any
    error: int


def render(program, fixed_function: str, size=SIZE, backend: str = "auto") -> Outcome:
    with app.headless(size, backend=backend, fixed_function=fixed_function) as gl:
        window_coordinates(gl, *size)
        gl.glClearColor(0.25, 0.5, 0.75, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        result = program(gl)
        image = gl.read_image()
        error = gl.glGetError()
    return Outcome(image, result, error)


def both(program, size=SIZE, backend: str = "auto") -> tuple[Outcome, Outcome]:
    """(emulated, native): one context rendered fully before the next is opened."""
    return render(program, "emulated", size, backend), render(program, "native", size)


def match_fraction(a: np.ndarray, b: np.ndarray, tolerance: int = 2) -> float:
    """The fraction of pixels within `tolerance`/255 on every channel (the match of app/oracle/metrics.py)."""
    diff = np.abs(a.astype(np.int16) - b.astype(np.int16)).max(axis=-1)
    return float((diff <= tolerance).mean())


def assert_images_equal(emulated: np.ndarray, native: np.ndarray) -> None:
    if not np.array_equal(emulated, native):
        diff = np.abs(emulated.astype(np.int16) - native.astype(np.int16)).max(axis=-1)
        rows, cols = np.nonzero(diff)
        raise AssertionError(
            f"{len(rows)} of {diff.size} pixels differ (max {diff.max()}/255), first at "
            f"row {rows[0]} col {cols[0]}: emulated {emulated[rows[0], cols[0]]} "
            f"native {native[rows[0], cols[0]]}"
        )


def assert_same(emulated: Outcome, native: Outcome) -> None:
    """Identical pictures, identical results (bytes compared exactly), same glGetError."""
    assert_images_equal(emulated.image, native.image)
    assert_results_equal(emulated.result, native.result)
    assert emulated.error == native.error == 0


def assert_results_equal(a, b, path: str = "result") -> None:
    if isinstance(a, dict):
        assert a.keys() == b.keys(), path
        for key in a:
            assert_results_equal(a[key], b[key], f"{path}[{key!r}]")
    elif isinstance(a, (list, tuple)):
        assert len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            assert_results_equal(x, y, f"{path}[{i}]")
    elif isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        a, b = np.asarray(a), np.asarray(b)
        assert a.dtype == b.dtype and a.shape == b.shape, f"{path}: {a.dtype}{a.shape} vs {b.dtype}{b.shape}"
        if not np.array_equal(a, b, equal_nan=a.dtype.kind == "f"):
            where = np.argwhere(a != b)
            first = tuple(where[0])
            raise AssertionError(
                f"{path}: {len(where)} of {a.size} values differ, first at {first}: "
                f"emulated {a[first]} native {b[first]}"
            )
    else:
        assert a == b, f"{path}: emulated {a!r} native {b!r}"


# --- pixel data from fixed seeds ----------------------------------------------------------------
DTYPES = {
    "GL_UNSIGNED_BYTE": np.uint8,
    "GL_BYTE": np.int8,
    "GL_UNSIGNED_SHORT": np.uint16,
    "GL_SHORT": np.int16,
    "GL_UNSIGNED_INT": np.uint32,
    "GL_INT": np.int32,
    "GL_FLOAT": np.float32,
}
FORMATS = (
    "GL_RGB",
    "GL_RGBA",
    "GL_LUMINANCE",
    "GL_LUMINANCE_ALPHA",
    "GL_RED",
    "GL_GREEN",
    "GL_BLUE",
    "GL_ALPHA",
)
TYPES = ("GL_UNSIGNED_BYTE", "GL_BYTE", "GL_UNSIGNED_SHORT", "GL_SHORT", "GL_FLOAT")


def pixel_data(count: int, gl_type: str, seed: int) -> np.ndarray:
    """`count` random components of `gl_type`, covering the whole range (floats a bit beyond 0..1)."""
    rng = np.random.default_rng(seed)
    dtype = DTYPES[gl_type]
    if dtype == np.float32:
        return rng.uniform(-0.25, 1.25, count).astype(np.float32)
    info = np.iinfo(dtype)
    return rng.integers(info.min, info.max, count, endpoint=True, dtype=dtype)


def paint_pattern(gl, size=SIZE, seed: int = 7) -> None:
    """Fill the window with random RGBA bytes (drawn at alignment 1), as a source for reads."""
    width, height = size
    data = pixel_data(width * height * 4, "GL_UNSIGNED_BYTE", seed)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glWindowPos2i(0, 0)
    gl.glDrawPixels(width, height, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)


def enum(name: str) -> int:
    return GL[name]


def _ties(raster: float, zoom: float, count: int, window: int) -> np.ndarray:
    """Window pixels (along one axis) whose centres fall exactly on a boundary between two
    zoomed source pixels, or on the rectangle's edge, for a draw at `raster` (rounded, as Mesa
    rounds it)."""
    centres = np.arange(window) + 0.5
    u = (centres - np.floor(raster + 0.5)) / zoom
    return (u >= 0) & (u <= count) & (np.abs(u - np.round(u)) < 1e-9)


def assert_same_but_ties(emulated: Outcome, native: Outcome, rectangles, whole_tie_columns=False) -> None:
    """Identical, except at pixels that sit exactly on a texel boundary of a zoomed draw.

    The residue: native Mesa draws into OSMesa's window-system buffer, which the state tracker
    renders upside down (Y_0_TOP), so its interpolated texture coordinate reaches an exact tie
    from the other side and takes the neighbouring source row; the emulation's framebuffer
    object is bottom-up. Whole rows on y ties may differ; on x ties only the odd pixel where the
    two interpolations round apart (at most 0.5 % of the window). Everything else is exact.
    `whole_tie_columns` allows whole columns on x ties too (glCopyPixels at a negative x zoom:
    Mesa's copy takes the other column there; not reproduced yet).
    `rectangles` are (raster_x, raster_y, zoom_x, zoom_y, width, height) of the draws."""
    height, width = emulated.image.shape[:2]
    y_ties = np.zeros(height, bool)
    x_ties = np.zeros(width, bool)
    for x, y, zx, zy, w, h in rectangles:
        y_ties |= _ties(y, zy, h, height)[::-1]  # image row 0 is the top
        x_ties |= _ties(x, zx, w, width)
    differ = (emulated.image != native.image).any(axis=2)
    off = differ & ~y_ties[:, None] & ~x_ties[None, :]
    assert not off.any(), f"pixels {np.argwhere(off)[:5].tolist()} differ off the ties"
    share = (differ & ~y_ties[:, None]).mean()
    assert whole_tie_columns or share <= 0.005, f"{share:.2%} of the pixels differ on x ties"
    assert emulated.error == native.error == 0


def tilted_solid(gl, solid: str, angle: float = 30.0, axis=(1.0, 1.0, 0.0), size=None) -> None:
    """A GLUT solid in an orthographic view of [-1, 1]², turned `angle` degrees about `axis`, with the
    current attributes the caller set: `size` its arguments (a 0.8 cube, or a 0.8 sphere of 12 × 8)."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1, 1, -1, 1, -2, 2)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glRotatef(angle, *axis)
    getattr(gl, solid)(*(size or ((0.8,) if solid == "glutSolidCube" else (0.8, 12, 8))))
