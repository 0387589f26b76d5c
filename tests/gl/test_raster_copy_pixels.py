"""glCopyPixels (overlapping, zoomed) and the raster-copy scene, emulated against Mesa's native
pipeline, on both core backends; and the two backends against each other."""

from __future__ import annotations

import numpy as np
import pytest
from raster_harness import assert_images_equal, assert_same, assert_same_but_ties, both, paint_pattern

from app.scene.headless import render_scene
from scenes.raster_copy import RasterCopy

OVERLAPS = {
    "right_up": ((6, 5, 20, 16), (9, 7)),
    "left_down": ((12, 10, 20, 16), (9, 7)),
    "same_place": ((8, 8, 16, 12), (8, 8)),
    "one_pixel_right": ((4, 4, 30, 20), (5, 4)),
}


@pytest.mark.parametrize("zoom", ((1.0, 1.0), (2.0, 2.0), (-1.0, 1.0), (1.0, -1.0), (1.5, 0.5), (-2.5, 3.0)))
@pytest.mark.parametrize("case", OVERLAPS)
def test_overlapping_copy_pixels(case, zoom):
    """Source and destination overlap: the result is as if the source were read first."""
    (x, y, w, h), destination = OVERLAPS[case]

    def program(gl):
        paint_pattern(gl)
        gl.glRasterPos2i(*destination)
        gl.glPixelZoom(*zoom)
        gl.glCopyPixels(x, y, w, h, gl.GL_COLOR)

    assert_same_but_ties(*both(program), [(*destination, *zoom, w, h)], whole_tie_columns=zoom[0] < 0)


def test_copy_pixels_unzoomed_is_exact_and_clipped():
    def program(gl):
        paint_pattern(gl)
        gl.glRasterPos2i(30, 25)
        gl.glCopyPixels(0, 0, 30, 30, gl.GL_COLOR)  # runs off the top and right

    assert_same(*both(program))


SCENE_SIZES = ((400, 300), (640, 480), (260, 180), (150, 100))


@pytest.mark.parametrize("backend", ("egl", "osmesa"))
@pytest.mark.parametrize("size", SCENE_SIZES, ids=lambda s: f"{s[0]}x{s[1]}")
def test_raster_copy_scene_matches_native(size, backend):
    emulated = render_scene(RasterCopy(), size=size, backend=backend)
    native = render_scene(RasterCopy(), size=size, fixed_function="native")
    assert_images_equal(emulated, native)


@pytest.mark.parametrize("size", SCENE_SIZES, ids=lambda s: f"{s[0]}x{s[1]}")
def test_raster_copy_scene_egl_equals_osmesa(size):
    egl = render_scene(RasterCopy(), size=size, backend="egl")
    osmesa = render_scene(RasterCopy(), size=size, backend="osmesa")
    assert np.array_equal(egl, osmesa)
