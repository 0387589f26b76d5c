"""Rows 23–24, where texture minification and clip planes fail as methods (each drawn on the
emulation and on Mesa's native pipeline, which must agree: the failure is GL's, not the emulation's):

  23  minification without mipmaps: a texture of 1-texel checks squeezed 3.7 texels to a pixel;
      GL_NEAREST (and GL_LINEAR, whose 2 × 2 footprint is still far smaller than a pixel's) pick a
      few texels per pixel, so the picture is a moiré of full black and white instead of the
      checks' average grey; a mipmap chain (GL_LINEAR_MIPMAP_LINEAR) samples the level whose texels
      are a pixel's size, already averaged: grey;
  24  clip planes are fixed in eye space when glClipPlane is called (GL transforms the plane by the
      inverse of the modelview then): a plane given before the object's rotation stays where it
      was in the view and cuts the rotated object elsewhere; given after it, the plane turns with
      the object."""

from __future__ import annotations

import numpy as np

from app.stability.common import entry, finite

SIZE = (32, 32)
TEXELS = 128  # the checker's side, one texel per check
REACH = 0.925  # texture coordinates 0…0.925 over the view: 118.4 texels over 32 pixels (3.7 a pixel)
# 3.7, not 3.6: no pixel centre falls within 0.05 texel of a texel edge, where the texel GL_NEAREST
# picks is a tie that rounding decides (3.6 puts every fifth row on an edge, and there Mesa and the
# emulation pick opposite texels)


def _open(fixed_function: str):
    from app.scene.offscreen import open_headless

    return open_headless(SIZE, fixed_function=fixed_function)


def _fine_checker() -> bytes:
    i, j = np.meshgrid(np.arange(TEXELS), np.arange(TEXELS), indexing="ij")
    return np.repeat((((i + j) % 2) * 255).astype(np.uint8)[..., None], 3, axis=2).tobytes()


def _minified(fixed_function: str, filter_name: str) -> np.ndarray:
    with _open(fixed_function) as gl:
        gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        data = _fine_checker()
        rgb, ubyte = gl.GL_RGB, gl.GL_UNSIGNED_BYTE
        if filter_name == "GL_LINEAR_MIPMAP_LINEAR":
            gl.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, rgb, TEXELS, TEXELS, rgb, ubyte, data)
        else:
            gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, rgb, TEXELS, TEXELS, 0, rgb, ubyte, data)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, getattr(gl, filter_name))
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glBegin(gl.GL_QUADS)
        for x, y in ((-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)):
            gl.glTexCoord2f(REACH * (x + 1) / 2, REACH * (y + 1) / 2)
            gl.glVertex2f(x, y)
        gl.glEnd()
        image = gl.read_image()
        assert gl.glGetError() == 0, f"{fixed_function}: a GL error after the minified quad"
        return image


def _agreement(a: np.ndarray, b: np.ndarray) -> float:
    return float((np.abs(a.astype(int) - b.astype(int)).max(axis=-1) <= 2).mean())


def minification_row() -> dict:
    filters = ("GL_NEAREST", "GL_LINEAR", "GL_LINEAR_MIPMAP_LINEAR")
    spread, match, pictures = {}, {}, []
    for name in filters:
        emulated, native = _minified("emulated", name), _minified("native", name)
        pictures += [emulated, native]
        grey = emulated[..., 0].astype(int)
        spread[name] = int(grey.max() - grey.min())  # the checks' average is one grey: 0 is exact
        match[name] = _agreement(emulated, native)
    ok = (
        spread["GL_NEAREST"] > 200
        and spread["GL_LINEAR"] > 100
        and spread["GL_LINEAR_MIPMAP_LINEAR"] <= 8
        and match["GL_NEAREST"] == 1.0  # a texel fetch: exact
        and min(match.values()) >= 0.995
    )
    return entry(
        23,
        "texture minification",
        f"a {TEXELS}² checker of 1-texel checks over a 32² view, {TEXELS * REACH / SIZE[0]:.1f} texels a pixel",
        "without mipmaps each pixel samples a footprint far smaller than itself: the fine pattern "
        "aliases into a coarse moiré of black and white; a mipmap level whose texels are the pixel's size "
        "(already the checks' average) cures it",
        "GL_NEAREST and GL_LINEAR spread over most of 0–255 (moiré); GL_LINEAR_MIPMAP_LINEAR a flat grey "
        "(spread ≤ 8); every filter = Mesa (GL_NEAREST exactly)",
        "; ".join(f"{n}: spread {spread[n]}, match Mesa {match[n]:.4f}" for n in filters),
        ok,
        finite=all(finite(p) for p in pictures),
        spread=spread,
        match=match,
    )


def _clipped_square(fixed_function: str, plane_after_rotation: bool) -> np.ndarray:
    """A white square filling the view, rotated 90° about z, with clip plane y ≥ 0 given before or
    after the rotation."""
    with _open(fixed_function) as gl:
        plane = (0.0, 1.0, 0.0, 0.0)
        if not plane_after_rotation:
            gl.glClipPlane(gl.GL_CLIP_PLANE0, plane)
        gl.glRotatef(90.0, 0.0, 0.0, 1.0)
        if plane_after_rotation:
            gl.glClipPlane(gl.GL_CLIP_PLANE0, plane)
        gl.glEnable(gl.GL_CLIP_PLANE0)
        gl.glColor3f(1.0, 1.0, 1.0)
        gl.glBegin(gl.GL_QUADS)
        for x, y in ((-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)):
            gl.glVertex2f(x, y)
        gl.glEnd()
        image = gl.read_image()
        assert gl.glGetError() == 0, f"{fixed_function}: a GL error after the clipped square"
        return image


def _half(image: np.ndarray) -> str:
    """Which half of the view is drawn (read_image's row 0 is the top)."""
    drawn = image[..., 0] > 128
    h, w = drawn.shape
    halves = {
        "top": drawn[: h // 2].all() and not drawn[h // 2 :].any(),
        "bottom": drawn[h // 2 :].all() and not drawn[: h // 2].any(),
        "left": drawn[:, : w // 2].all() and not drawn[:, w // 2 :].any(),
        "right": drawn[:, w // 2 :].all() and not drawn[:, : w // 2].any(),
    }
    return next((name for name, yes in halves.items() if yes), "neither half")


def clip_space_row() -> dict:
    kept, exact, pictures = {}, {}, []
    for after, name in ((False, "plane before the rotation"), (True, "plane after the rotation")):
        emulated, native = _clipped_square("emulated", after), _clipped_square("native", after)
        pictures += [emulated, native]
        kept[name] = _half(emulated)
        exact[name] = bool(np.array_equal(emulated, native))
    ok = (
        kept["plane before the rotation"] == "top"
        and kept["plane after the rotation"] == "left"
        and all(exact.values())
    )
    return entry(
        24,
        "clip planes",
        "clip plane (0, 1, 0, 0) (keep y ≥ 0) given before or after glRotatef(90°, z); a square filling the view",
        "glClipPlane fixes the plane in eye space with the modelview current at the call: given before "
        "the object's transform it stays put in the view (it does not follow the object); given after it, "
        "it is the object's own y ≥ 0 and turns with it",
        "before: the view's top half kept; after: the object's +y half, which the rotation takes to the "
        "left; both pixel for pixel Mesa's",
        "; ".join(f"{n}: {kept[n]} kept, = Mesa {exact[n]}" for n in kept),
        ok,
        finite=all(finite(p) for p in pictures),
        kept=kept,
        exact=exact,
    )


def rows() -> list[dict]:
    return [minification_row(), clip_space_row()]
