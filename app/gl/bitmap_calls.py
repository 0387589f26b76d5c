"""glBitmap (GL 1.x §3.7): a bitmap drawn at the raster position in the raster colour, then the raster
position advanced. The bits are unpacked when glBitmap is called (app/gl/bitmap.py), with the
GL_UNPACK_* state of that moment, so a display list keeps the bitmap as it was compiled, as GL says;
`bitmap_mask` is the command the list records."""

from __future__ import annotations

import math

from app.enums import GL
from app.gl.bitmap import unpack_bits
from app.gl.commands import command, unsupported
from app.gl.render_mode import BITMAP_TOKEN, GL_RENDER
from app.gl.state import RasterPosition
from app.gl.texturing import texture_inputs

GL_ALPHA_TEST = GL["GL_ALPHA_TEST"]

# Mesa adds this before flooring the corner (main/drawpix.c), so a raster position a rounding error
# below an integer still lands on it.
EPSILON = 0.0001


class BitmapCalls:
    def glBitmap(self, width, height, xorig, yorig, xmove, ymove, bitmap) -> None:
        if width < 0 or height < 0:
            inside = self.assembly.mode is not None
            code = "GL_INVALID_OPERATION" if inside else "GL_INVALID_VALUE"
            return self.errors.record(code, f"glBitmap: size {width}x{height}")
        mask = unpack_bits("glBitmap", int(width), int(height), bitmap, self.state.unpack)
        self.bitmap_mask(mask, float(xorig), float(yorig), float(xmove), float(ymove))

    @command()
    def bitmap_mask(self, mask, xorig: float, yorig: float, xmove: float, ymove: float) -> None:
        """glBitmap with its bits unpacked: (height, width) booleans, row 0 at the bottom."""
        raster = self.state.raster
        if not raster.valid:
            return
        x, y, z = raster.window
        if self.render_mode.mode != GL_RENDER:  # a token in feedback, nothing in selection
            self.render_mode_pipeline.raster_token(BITMAP_TOKEN)
            mask = mask[:0]
        if mask.size and raster.lit:
            raise unsupported("glBitmap", "a raster position set with GL_LIGHTING on (its lit colour)")
        if mask.size and self.state.glsl_program is not None:
            raise unsupported("glBitmap", "a GLSL program in use (GL shades the bitmap's fragments with it)")
        if mask.size:  # GL alpha-tests and textures a bitmap's fragments; its quad does neither
            if GL_ALPHA_TEST in self.state.enabled:
                raise unsupported("glBitmap", "GL_ALPHA_TEST enabled")
            if texture_inputs(self.state) is not None:
                raise unsupported("glBitmap", "GL_TEXTURE_2D enabled with a complete texture bound")
        if mask.size:
            x0 = math.floor(x + EPSILON - xorig)
            y0 = math.floor(y + EPSILON - yorig)
            self.pixels.draw_bitmap(mask, x0, y0)
        self.state.raster = RasterPosition(
            window=(x + xmove, y + ymove, z),
            clip_w=raster.clip_w,
            valid=True,
            color=raster.color,
            lit=raster.lit,
            distance=raster.distance,
            texcoord=raster.texcoord,
        )
