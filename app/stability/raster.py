"""Rows 7–9: raster operations at their edges (lecture pages 89–91) — a raster position outside the
window, writer and reader disagreeing on the pixel-store alignment, and GL_BYTE read-back."""

from __future__ import annotations

import numpy as np

from app.stability.common import entry


def _window(gl, size):
    gl.glViewport(0, 0, *size)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, size[0], 0, size[1], -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glClearColor(0.0, 0.0, 0.0, 0.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)


def outside_draw(use_window_pos: bool, fixed_function="emulated") -> tuple[int, bool]:
    """A 20×20 red block at x = −10: (pixels changed, whether the raster position is valid)."""
    from app.scene.offscreen import open_headless

    size = (64, 48)
    block = np.zeros((20, 20, 3), np.uint8)
    block[..., 0] = 255
    with open_headless(size, fixed_function=fixed_function) as gl:
        _window(gl, size)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        if use_window_pos:
            gl.glWindowPos2d(-10, 10)
        else:
            gl.glRasterPos2d(-10, 10)
        valid = bool(gl.glGetBooleanv(gl.GL_CURRENT_RASTER_POSITION_VALID))
        gl.glDrawPixels(20, 20, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, block)
        image = gl.read_image()
    return int((image[:, :, 0] > 0).sum()), valid


def raster_outside_row() -> dict:
    """Row 7."""
    figures = {}
    for name, window_pos in (("glRasterPos2d", False), ("glWindowPos2d", True)):
        ours = outside_draw(window_pos)
        mesa = outside_draw(window_pos, "native")
        figures[name] = {"pixels": ours[0], "valid": ours[1], "mesa_pixels": mesa[0], "mesa_valid": mesa[1]}
    raster, window = figures["glRasterPos2d"], figures["glWindowPos2d"]
    ok = (
        raster["pixels"] == 0
        and not raster["valid"]
        and window["pixels"] == 10 * 20  # the 10 columns inside the window
        and all(f["pixels"] == f["mesa_pixels"] and f["valid"] == f["mesa_valid"] for f in figures.values())
    )
    return entry(
        7,
        "raster position",
        "glRasterPos2d(−10, 10) then glDrawPixels of 20×20; the same with glWindowPos2d",
        "a raster position outside the clip volume is invalid and glDrawPixels draws nothing at all, "
        "not even the part that would be inside",
        "nothing drawn (position invalid); glWindowPos draws the 200 visible pixels; = Mesa",
        f"glRasterPos2d: {raster['pixels']} pixels, valid {raster['valid']}; "
        f"glWindowPos2d: {window['pixels']} pixels, valid {window['valid']}",
        ok,
        figures=figures,
    )


def alignment_draw(alignment: int, fixed_function="emulated") -> tuple[np.ndarray, np.ndarray]:
    """50×8 RGB pixels packed tightly (150 bytes a row, as a writer at alignment 1 leaves them),
    drawn with GL_UNPACK_ALIGNMENT `alignment`; returns (the drawn 50×8 region, the intended one)."""
    from app.scene.offscreen import open_headless

    size = (64, 16)
    x = np.arange(50)
    pixels = np.zeros((8, 50, 3), np.uint8)
    pixels[:, :, 0] = np.where(x % 10 < 5, 250, 0)  # vertical red stripes: a skew shears them
    pixels[:, :, 1] = 40
    with open_headless(size, fixed_function=fixed_function) as gl:
        _window(gl, size)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, alignment)
        gl.glRasterPos2d(2, 2)
        # The buffer holds 8 tight rows plus the padding a 4-aligned reader runs past at the end.
        data = np.concatenate([pixels.ravel(), np.zeros(16, np.uint8)])
        gl.glDrawPixels(50, 8, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, data)
        image = gl.read_image()
    return image[size[1] - 10 : size[1] - 2, 2:52, :3][::-1], pixels


def alignment_row() -> dict:
    """Row 8."""
    figures = {}
    for alignment in (1, 4):
        ours, intended = alignment_draw(alignment)
        mesa, _ = alignment_draw(alignment, "native")
        wrong = np.any(ours != intended, axis=2)
        figures[alignment] = {
            "wrong_pixels": int(wrong.sum()),
            "first_row_right": bool(not wrong[0].any()),
            "equals_mesa": bool(np.array_equal(ours, mesa)),
        }
    ok = (
        figures[1]["wrong_pixels"] == 0
        and figures[4]["wrong_pixels"] > 100
        and figures[4]["first_row_right"]  # the skew starts at the second row: 2 bytes more per row
        and figures[1]["equals_mesa"]
        and figures[4]["equals_mesa"]
    )
    return entry(
        8,
        "pixel-store alignment",
        "a 50-pixel RGB image written tightly (150 bytes a row) and read at GL_UNPACK_ALIGNMENT 1 and 4",
        "at alignment 4 each row is taken as 152 bytes: every row starts 2 bytes later, colours rotate "
        "and the image shears",
        "alignment 1 exact; alignment 4 first row right, later rows skewed; both byte-identical to Mesa",
        f"wrong pixels: alignment 1 {figures[1]['wrong_pixels']}, alignment 4 {figures[4]['wrong_pixels']} "
        f"of 400; = Mesa: {figures[1]['equals_mesa'] and figures[4]['equals_mesa']}",
        ok,
        figures={str(k): v for k, v in figures.items()},
    )


BYTE_VALUES = (0.0, 0.25, 0.5, 0.75, 1.0)


def byte_readback(fixed_function="emulated") -> list[int]:
    """glClearColor(v, …) then glReadPixels(GL_RED, GL_BYTE) of one pixel, for each v."""
    from app.scene.offscreen import open_headless

    out = []
    with open_headless((4, 4), fixed_function=fixed_function) as gl:
        gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
        for value in BYTE_VALUES:
            gl.glClearColor(value, 0.0, 0.0, 1.0)
            gl.glClear(gl.GL_COLOR_BUFFER_BIT)
            data = gl.glReadPixels(0, 0, 1, 1, gl.GL_RED, gl.GL_BYTE)
            out.append(int(np.frombuffer(np.asarray(data).tobytes(), np.int8)[0]))
    return out


def byte_row() -> dict:
    """Row 9: the values are pinned from Mesa; 1.0 must read 127 (the lecture's full intensity)."""
    ours, mesa = byte_readback(), byte_readback("native")
    ok = ours == mesa and ours[-1] == 127 and ours[0] == 0
    return entry(
        9,
        "GL_BYTE read-back",
        "clear to red " + ", ".join(f"{v:g}" for v in BYTE_VALUES) + ", read GL_RED as GL_BYTE",
        "a signed byte holds 0…127 for 0…1: the stored 8-bit value s becomes (s − 1) / 2 rounded, "
        "0.5 (s = 128) → 64, 0.75 (191) → 95; a reader assuming 0…255 sees half the intensity",
        "1.0 → 127, 0 → 0, every value equal to Mesa's",
        ", ".join(f"{v:g} → {b}" for v, b in zip(BYTE_VALUES, ours, strict=True)) + f" (Mesa {mesa})",
        ok,
        bytes=ours,
        mesa_bytes=mesa,
    )


def rows() -> list[dict]:
    return [raster_outside_row(), alignment_row(), byte_row()]
