"""glDrawPixels and glReadPixels, emulated against Mesa's native pipeline: every format and type,
every pixel-store parameter, bytes read back compared exactly (untouched bytes included)."""

from __future__ import annotations

import numpy as np
import pytest
from raster_harness import (
    DTYPES,
    FORMATS,
    SENTINEL,
    SIZE,
    TYPES,
    assert_images_equal,
    assert_same,
    both,
    enum,
    match_fraction,
    paint_pattern,
    pixel_data,
)

COMPONENTS = {
    "GL_RGB": 3,
    "GL_RGBA": 4,
    "GL_LUMINANCE": 1,
    "GL_LUMINANCE_ALPHA": 2,
    "GL_RED": 1,
    "GL_GREEN": 1,
    "GL_BLUE": 1,
    "GL_ALPHA": 1,
}


def draw_program(fmt, gl_type, width=13, height=11, at=(5, 7), store=(), seed=1, extra=64):
    """glDrawPixels of random data under the given GL_UNPACK_* settings (enough data for any)."""
    data = pixel_data((width + extra) * (height + extra) * 4, gl_type, seed)

    def program(gl):
        for pname, value in store:
            gl.glPixelStorei(enum(pname), value)
        gl.glRasterPos2i(*at)
        gl.glDrawPixels(width, height, enum(fmt), enum(gl_type), data)

    return program


def read_program(fmt, gl_type, x=3, y=4, width=13, height=9, store=(), seed=7):
    """Paint the window, then glReadPixels into a sentinel-filled array of the type's dtype."""

    def program(gl):
        paint_pattern(gl, seed=seed)
        for pname, value in store:
            gl.glPixelStorei(enum(pname), value)
        out = np.full(4096, SENTINEL, np.uint8).view(DTYPES[gl_type])
        returned = gl.glReadPixels(x, y, width, height, enum(fmt), enum(gl_type), out)
        return {"bytes": out.view(np.uint8).copy(), "returned_same_array": returned is out}

    return program


# --- every format x type ------------------------------------------------------------------------
@pytest.mark.parametrize("gl_type", TYPES)
@pytest.mark.parametrize("fmt", FORMATS)
def test_draw_pixels_format_type(fmt, gl_type):
    assert_same(*both(draw_program(fmt, gl_type)))


@pytest.mark.parametrize("gl_type", TYPES)
@pytest.mark.parametrize("fmt", FORMATS)
def test_read_pixels_format_type(fmt, gl_type):
    assert_same(*both(read_program(fmt, gl_type)))


@pytest.mark.parametrize("gl_type", ("GL_UNSIGNED_INT", "GL_INT"))
@pytest.mark.parametrize("fmt", ("GL_RGB", "GL_LUMINANCE"))
def test_int_types_draw_and_read(fmt, gl_type):
    """Beyond the lecture's types. Reads are exact; GL_INT draws leave a residue: 32-bit
    integers through a float32 texture round at a different point than Mesa's own path, a 1/255
    step for a value sitting on a rounding boundary (2 of 1920 pixels here)."""
    emulated, native = both(draw_program(fmt, gl_type))
    if gl_type == "GL_INT":
        assert match_fraction(emulated.image, native.image, tolerance=1) == 1.0
        assert match_fraction(emulated.image, native.image, tolerance=0) >= 0.995
    else:
        assert_same(emulated, native)
    assert_same(*both(read_program(fmt, gl_type)))


# --- GL_UNPACK_* and GL_PACK_* ----------------------------------------------------------------
STORE_CASES = {
    "align1": (("ALIGNMENT", 1),),
    "align2": (("ALIGNMENT", 2),),
    "align4": (("ALIGNMENT", 4),),
    "align8": (("ALIGNMENT", 8),),
    "row_length": (("ROW_LENGTH", 17),),
    "skip_pixels": (("SKIP_PIXELS", 3),),
    "skip_rows": (("SKIP_ROWS", 2),),
    "all": (("ALIGNMENT", 8), ("ROW_LENGTH", 19), ("SKIP_PIXELS", 5), ("SKIP_ROWS", 3)),
    "all_align1": (("ALIGNMENT", 1), ("ROW_LENGTH", 15), ("SKIP_PIXELS", 1), ("SKIP_ROWS", 1)),
}
STORE_FORMATS = (
    ("GL_RGB", "GL_UNSIGNED_BYTE"),
    ("GL_LUMINANCE", "GL_UNSIGNED_BYTE"),
    ("GL_LUMINANCE_ALPHA", "GL_BYTE"),
    ("GL_RGB", "GL_SHORT"),
    ("GL_RED", "GL_UNSIGNED_SHORT"),
    ("GL_RGBA", "GL_FLOAT"),
)


def _store(prefix, case):
    return tuple((f"GL_{prefix}_{name}", value) for name, value in STORE_CASES[case])


@pytest.mark.parametrize("fmt,gl_type", STORE_FORMATS)
@pytest.mark.parametrize("case", STORE_CASES)
def test_unpack_store(case, fmt, gl_type):
    assert_same(*both(draw_program(fmt, gl_type, width=11, store=_store("UNPACK", case))))


@pytest.mark.parametrize("fmt,gl_type", STORE_FORMATS)
@pytest.mark.parametrize("case", STORE_CASES)
def test_pack_store(case, fmt, gl_type):
    assert_same(*both(read_program(fmt, gl_type, width=11, store=_store("PACK", case))))


@pytest.mark.parametrize("alignment", (1, 2, 4, 8))
@pytest.mark.parametrize("width", (1, 5, 50))
def test_read_back_with_each_pack_alignment(alignment, width):
    """The row padding GL writes (and leaves alone) for RGB bytes at each GL_PACK_ALIGNMENT."""
    store = (("GL_PACK_ALIGNMENT", alignment),)
    assert_same(
        *both(read_program("GL_RGB", "GL_UNSIGNED_BYTE", x=0, y=0, width=width, height=7, store=store))
    )


def test_read_back_without_an_array_is_pyopengls():
    """PyOpenGL returns bytes for GL_UNSIGNED_BYTE, else a (width, height[, components]) array,
    and leaves GL_PACK_ALIGNMENT at 1."""

    def program(gl):
        paint_pattern(gl)
        results = {}
        for fmt in ("GL_RGB", "GL_LUMINANCE"):
            for gl_type in ("GL_UNSIGNED_BYTE", "GL_BYTE", "GL_FLOAT"):
                value = gl.glReadPixels(2, 3, 7, 5, enum(fmt), enum(gl_type))
                results[fmt, gl_type] = value if isinstance(value, bytes) else np.asarray(value)
        results["alignment"] = int(gl.glGetIntegerv(gl.GL_PACK_ALIGNMENT))
        return results

    assert_same(*both(program))


def test_depth_read_float():
    """GL_DEPTH_COMPONENT / GL_FLOAT of triangles at several depths and of cleared depths.

    The read itself is exact: on both sides the float equals the 24-bit depth value d read as
    GL_UNSIGNED_INT, converted as d / (2^24 - 1). The depth values themselves may differ by a few
    24-bit steps (the emulated clear and rasterisation round z differently from Mesa's), which is
    not a raster operation; that residue is bounded here."""

    def program(gl):
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glClearDepth(0.7)
        gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
        for i, z in enumerate((-0.75, 0.1, 0.6, 0.0)):
            gl.glBegin(gl.GL_TRIANGLES)
            gl.glVertex3f(2 + 10 * i, 2, z)
            gl.glVertex3f(30 + 5 * i, 5, -z / 2)
            gl.glVertex3f(10, 35 - 3 * i, z / 3)
            gl.glEnd()
        floats = np.full(SIZE[0] * SIZE[1], -1.0, np.float32)
        gl.glReadPixels(0, 0, SIZE[0], SIZE[1], gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, floats)
        ints = np.zeros(SIZE[0] * SIZE[1], np.uint32)
        gl.glReadPixels(0, 0, SIZE[0], SIZE[1], gl.GL_DEPTH_COMPONENT, gl.GL_UNSIGNED_INT, ints)
        gl.glDisable(gl.GL_DEPTH_TEST)
        gl.glClearDepth(1.0)
        return floats, ints >> 8

    emulated, native = both(program)
    assert_images_equal(emulated.image, native.image)
    for floats, depth24 in (emulated.result, native.result):
        expected = (depth24.astype(np.float64) / (2**24 - 1)).astype(np.float32)
        assert np.abs(floats - expected).max() <= np.spacing(np.float32(1.0))
    steps = np.abs(emulated.result[1].astype(np.int64) - native.result[1].astype(np.int64))
    assert steps.max() <= 2
    assert (steps == 0).mean() >= 0.5


def test_draw_pixels_takes_the_depth_test():
    """Fragments of glDrawPixels carry the raster position's z into the depth test."""
    data = pixel_data(20 * 20 * 3, "GL_UNSIGNED_BYTE", 3)

    def program(gl):
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glColor3f(1.0, 0.0, 0.0)
        gl.glBegin(gl.GL_QUADS)
        for x, y in ((5, 5), (25, 5), (25, 25), (5, 25)):
            gl.glVertex3f(x, y, 0.0)
        gl.glEnd()
        gl.glRasterPos3f(10, 10, 0.5)  # behind the quad (eye looks down -z; ortho z -> depth)
        gl.glDrawPixels(20, 20, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, data)
        gl.glRasterPos3f(15, 1, -0.5)  # in front
        gl.glDrawPixels(20, 20, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, data)
        gl.glDisable(gl.GL_DEPTH_TEST)

    assert_same(*both(program))
