"""Rows 20–22, where fog, blending and the depth test fail as methods (the emulation draws them as
Mesa does; these rows measure the methods themselves, on the emulated pipeline):

  20  linear fog beyond GL_FOG_END: the factor clamps to 0, so everything farther than the end is
      the fog colour exactly: depth differences there vanish;
  21  blending without depth sorting: the "over" operator (SRC_ALPHA, ONE_MINUS_SRC_ALPHA) depends
      on the drawing order, additive blending (ONE, ONE) does not;
  22  z-fighting: a coplanar face drawn over another with a different triangulation wins on some
      pixels and loses on others; glPolygonOffset decides every pixel."""

from __future__ import annotations

import numpy as np

from app.stability.common import entry, finite

SIZE = (32, 32)


def _open():
    from app.scene.offscreen import open_headless

    return open_headless(SIZE, fixed_function="emulated")


def _perspective(gl, near=1.0) -> None:
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.5 * near, 0.5 * near, -0.5 * near, 0.5 * near, near, 50.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def _square(gl, z: float, half: float = 2.0) -> None:
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((-half, -half), (half, -half), (half, half), (-half, half)):
        gl.glVertex3f(x, y, z)
    gl.glEnd()


def fog_beyond_end_row() -> dict:
    """Three squares filling the view at eye depths 4 (inside the ramp), 6 and 9 (beyond end 5)."""
    fog = (0.6, 0.5, 0.4)
    pictures = {}
    for depth in (4.0, 6.0, 9.0):
        with _open() as gl:
            _perspective(gl)
            gl.glEnable(gl.GL_FOG)
            gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
            gl.glFogf(gl.GL_FOG_START, 2.0)
            gl.glFogf(gl.GL_FOG_END, 5.0)
            gl.glFogfv(gl.GL_FOG_COLOR, (*fog, 1.0))
            gl.glColor3f(0.9, 0.1, 0.1)
            _square(gl, -depth, half=depth)
            pictures[depth] = gl.read_image()
    expected = np.round(np.array(fog) * 255).astype(int)
    is_fog = {d: bool(np.all(np.abs(p[..., :3].astype(int) - expected) <= 1)) for d, p in pictures.items()}
    ok = is_fog[6.0] and is_fog[9.0] and not is_fog[4.0] and np.array_equal(pictures[6.0], pictures[9.0])
    return entry(
        20,
        "linear fog",
        "a red square at eye depth 4, 6 and 9; GL_FOG_START 2, GL_FOG_END 5",
        "the linear factor (end − z)/(end − start) clamps to 0 beyond the end: everything farther is the "
        "fog colour, and its depth cue is gone",
        "depth 4 partly red; depths 6 and 9 exactly the fog colour and identical to each other",
        "; ".join(f"depth {d:g}: {'fog colour' if f else 'not fog colour'}" for d, f in is_fog.items()),
        ok,
        finite=all(finite(p) for p in pictures.values()),
        fog_colour=is_fog,
    )


def _two_quads(order, factors) -> np.ndarray:
    with _open() as gl:
        gl.glClearColor(0.1, 0.1, 0.1, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(*(getattr(gl, f) for f in factors))
        quads = {
            "red": ((0.8, 0.1, 0.1, 0.5), (-0.8, -0.8, 0.4, 0.4)),
            "blue": ((0.1, 0.2, 0.7, 0.5), (-0.4, -0.4, 0.8, 0.8)),
        }
        for name in order:
            color, (x0, y0, x1, y1) = quads[name]
            gl.glColor4f(*color)
            gl.glBegin(gl.GL_QUADS)
            for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
                gl.glVertex2f(x, y)
            gl.glEnd()
        return gl.read_image()


def blending_order_row() -> dict:
    over = ("GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA")
    add = ("GL_ONE", "GL_ONE")
    diff = {}
    pictures = []
    for name, factors in (("over", over), ("additive", add)):
        a, b = _two_quads(("red", "blue"), factors), _two_quads(("blue", "red"), factors)
        pictures += [a, b]
        diff[name] = int(np.abs(a.astype(int) - b.astype(int)).max())
    ok = diff["over"] > 20 and diff["additive"] == 0
    return entry(
        21,
        "alpha blending",
        "two overlapping half-transparent squares drawn red-then-blue and blue-then-red",
        "the over operator is not commutative: without sorting by depth the overlap's colour depends on "
        "the drawing order",
        "over: the two orders differ in the overlap; additive (ONE, ONE): identical",
        f"largest difference between the orders: over {diff['over']}/255, additive {diff['additive']}/255",
        ok,
        finite=all(finite(p) for p in pictures),
        order_difference=diff,
    )


def _coplanar(offset, second=True) -> np.ndarray:
    """The picture of a red square and, with `second`, a coplanar blue triangle drawn after it."""
    with _open() as gl:
        _perspective(gl, near=0.05)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glTranslatef(0.0, 0.0, -6.0)
        gl.glRotatef(70.0, 1.0, 0.2, 0.0)
        gl.glColor3f(1.0, 0.0, 0.0)
        _square(gl, 0.0, half=3.0)
        if offset is not None:
            gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
            gl.glPolygonOffset(*offset)
        if second:
            gl.glColor3f(0.0, 0.0, 1.0)
            gl.glBegin(gl.GL_TRIANGLES)  # the same plane, other vertices: other depth rounding
            for x, y in ((-3.0, -3.0), (9.0, -3.0), (-3.0, 9.0)):
                gl.glVertex3f(x, y, 0.0)
            gl.glEnd()
        return gl.read_image()


def z_fighting_row() -> dict:
    square = _coplanar(None, second=False)[..., 0] > 128  # the pixels both faces cover
    shares = {}
    for name, offset in (
        ("no offset", None),
        ("offset (-1, -1)", (-1.0, -1.0)),
        ("offset (1, 1)", (1.0, 1.0)),
    ):
        shares[name] = float((_coplanar(offset)[..., 2] > 128)[square].mean())
    ok = (
        0.01 < shares["no offset"] < 0.99
        and shares["offset (-1, -1)"] == 1.0
        and shares["offset (1, 1)"] == 0.0
    )
    return entry(
        22,
        "depth buffer",
        "a square and a coplanar big triangle over it, GL_LESS, near 0.05, tilted 70°",
        "z-fighting: coplanar faces with different vertices round their depths differently, so the later "
        "one wins on some pixels and loses on others",
        "without offset a speckle of both; glPolygonOffset(-1, -1) on the later face: it wins everywhere; "
        "(1, 1): it loses everywhere",
        "; ".join(f"{k}: the later face on {100 * v:.1f}% of pixels" for k, v in shares.items()),
        ok,
        later_share=shares,
    )


def rows() -> list[dict]:
    return [fog_beyond_end_row(), blending_order_row(), z_fighting_row()]
