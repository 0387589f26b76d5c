"""GL_TEXTURE_BORDER_COLOR against Mesa's fixed-function pipeline: GL_CLAMP_TO_BORDER under both
filters and GL 1.x's GL_CLAMP, which blends the border colour in at the edge under GL_LINEAR, on every
base internal format (a luminance texture's border takes red, an alpha one's alpha)."""

from __future__ import annotations

import pytest
from test_textures import SIZE, assert_close, assert_exact, load_texture, textured_quad

BASES = [
    ("GL_RGBA", "GL_RGBA"),
    ("GL_RGB", "GL_RGB"),
    ("GL_LUMINANCE", "GL_LUMINANCE"),
    ("GL_LUMINANCE_ALPHA", "GL_LUMINANCE_ALPHA"),
    ("GL_ALPHA", "GL_ALPHA"),
    ("GL_RGBA", "GL_INTENSITY"),
    ("GL_RGB", "GL_LUMINANCE"),
    ("GL_RGBA", "GL_LUMINANCE_ALPHA"),
]
BORDER = (0.9, 0.15, 0.6, 0.35)


def bordered(gl, fmt, internal, filt, wrap, border=BORDER, integer=False) -> None:
    load_texture(gl, fmt, internal, filt=filt, wrap=wrap)
    if integer:
        gl.glTexParameteriv(
            gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR, [int(v * 2147483647) for v in border]
        )
    else:
        gl.glTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR, border)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    textured_quad(gl)


@pytest.mark.parametrize(("fmt", "internal"), BASES, ids=[f"{f}-{i}" for f, i in BASES])
def test_clamp_to_border_nearest_is_exact(fmt, internal):
    assert_exact(lambda gl: bordered(gl, fmt, internal, "GL_NEAREST", "GL_CLAMP_TO_BORDER"))


@pytest.mark.parametrize("wrap", ["GL_CLAMP_TO_BORDER", "GL_CLAMP"])
@pytest.mark.parametrize(("fmt", "internal"), BASES, ids=[f"{f}-{i}" for f, i in BASES])
def test_linear_blends_the_border_colour(fmt, internal, wrap):
    assert_close(lambda gl: bordered(gl, fmt, internal, "GL_LINEAR", wrap))


def test_integer_and_out_of_range_border_colours():
    assert_exact(
        lambda gl: bordered(gl, "GL_RGBA", "GL_RGBA", "GL_NEAREST", "GL_CLAMP_TO_BORDER", integer=True)
    )
    assert_exact(
        lambda gl: bordered(
            gl, "GL_RGBA", "GL_RGBA", "GL_NEAREST", "GL_CLAMP_TO_BORDER", (1.5, -0.5, 0.5, 2.0)
        )
    )


def test_a_border_the_stored_components_cannot_hold_is_refused():
    import app

    with app.headless(SIZE) as gl:
        with pytest.raises(NotImplementedError, match="GL_TEXTURE_BORDER_COLOR on a rgba texture"):
            bordered(gl, "GL_LUMINANCE_ALPHA", "GL_RGBA", "GL_NEAREST", "GL_CLAMP_TO_BORDER")
        assert gl.glGetError() == 0
