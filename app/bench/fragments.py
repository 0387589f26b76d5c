"""`bench fragments`: the per-fragment features, emulated and on Mesa's native pipeline side by side in
one process — a textured quad grid (GL_NEAREST, GL_LINEAR, mipmapped with GL_LINEAR_MIPMAP_LINEAR),
blended quads, and fogged GLU spheres.

The grid is `GRID` × `GRID` quads in immediate mode (glTexCoord2f and glVertex3f per corner, as the
lecture draws a textured floor), tilted away from the camera so the far rows minify the 64 × 64
checker texture; the blended rows are `LAYERS` half-transparent full-view quads over each other
(SRC_ALPHA, ONE_MINUS_SRC_ALPHA); the fogged row is a 3 × 3 grid of lit gluSphere(0.5, 24, 16) in
GL_LINEAR fog. The two pipelines take turns `rounds` times; each row pools its frames per pipeline.
Rows follow app/bench/harness.py: methods "emulated" and "native", `ratio` emulated / native."""

from __future__ import annotations

import numpy as np

from app.bench.camera import frustum_camera
from app.bench.harness import measure, row
from app.scene.offscreen import open_headless

SIZE = (256, 256)
GRID = 16
LAYERS = 8
TEXTURE = 64


def checker(size: int = TEXTURE) -> bytes:
    """An RGB checker of 4-texel squares: fine enough to alias when minified."""
    i, j = np.meshgrid(np.arange(size), np.arange(size), indexing="ij")
    on = ((i // 4 + j // 4) % 2).astype(bool)
    image = np.where(on[..., None], (230, 200, 40), (30, 60, 160)).astype(np.uint8)
    return image.tobytes()


def _camera(gl) -> None:
    frustum_camera(gl, SIZE, far=30.0)


def _texture(gl, filter_name: str) -> None:
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    data = checker()
    if filter_name == "mipmapped":
        gl.gluBuild2DMipmaps(
            gl.GL_TEXTURE_2D, gl.GL_RGB, TEXTURE, TEXTURE, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, data
        )
        minify, magnify = gl.GL_LINEAR_MIPMAP_LINEAR, gl.GL_LINEAR
    else:
        gl.glTexImage2D(
            gl.GL_TEXTURE_2D, 0, gl.GL_RGB, TEXTURE, TEXTURE, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, data
        )
        minify = magnify = getattr(gl, f"GL_{filter_name.upper()}")
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, minify)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, magnify)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, gl.GL_REPEAT)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_T, gl.GL_REPEAT)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)


def grid_corners(n: int = GRID) -> list[tuple[float, float, float, float]]:
    """(s, t, x, z) of every quad's corners, counter-clockwise from above: a floor from z = −1 to
    −21, 8 texture repeats across."""
    corners = []
    for i in range(n):
        for j in range(n):
            for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                u, v = (i + di) / n, (j + dj) / n
                corners.append((8.0 * u, 8.0 * v, -4.0 + 8.0 * u, -1.0 - 20.0 * v))
    return corners


def textured_frame(corners):
    def frame(gl) -> None:
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        tex, vertex = gl.glTexCoord2f, gl.glVertex3f
        gl.glBegin(gl.GL_QUADS)
        for s, t, x, z in corners:
            tex(s, t)
            vertex(x, -1.0, z)
        gl.glEnd()

    return frame


def textured_setup(filter_name: str):
    def setup(gl) -> None:
        _camera(gl)
        _texture(gl, filter_name)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glColor3f(1.0, 1.0, 1.0)

    return setup


def blended_setup(gl) -> None:
    _camera(gl)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)


def blended_frame(gl) -> None:
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    for k in range(LAYERS):
        gl.glColor4f(0.1 * k, 0.8 - 0.08 * k, 0.5, 0.3)
        gl.glBegin(gl.GL_QUADS)
        for x, y in ((-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)):
            gl.glVertex3f(x, y, -2.0)
        gl.glEnd()


_QUADRICS: dict[int, object] = {}


def fogged_setup(gl) -> None:
    _camera(gl)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
    gl.glFogf(gl.GL_FOG_START, 3.0)
    gl.glFogf(gl.GL_FOG_END, 9.0)
    gl.glFogfv(gl.GL_FOG_COLOR, (0.5, 0.5, 0.55, 1.0))
    _QUADRICS[id(gl)] = gl.gluNewQuadric()


def fogged_frame(gl) -> None:
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    quadric = _QUADRICS[id(gl)]
    for i in range(3):
        for j in range(3):
            gl.glPushMatrix()
            gl.glTranslatef(1.2 * (i - 1), 1.2 * (j - 1), -3.0 - 2.0 * (i + j))
            gl.gluSphere(quadric, 0.5, 24, 16)
            gl.glPopMatrix()


def cases():
    """row name -> (setup(gl), frame(gl))."""
    corners = grid_corners()
    textured = f"textured quad grid {GRID}x{GRID} (immediate)"
    return {
        f"{textured}, GL_NEAREST": (textured_setup("nearest"), textured_frame(corners)),
        f"{textured}, GL_LINEAR": (textured_setup("linear"), textured_frame(corners)),
        f"{textured}, GL_LINEAR_MIPMAP_LINEAR": (textured_setup("mipmapped"), textured_frame(corners)),
        f"{LAYERS} blended full-view quads": (blended_setup, blended_frame),
        "9 lit gluSphere 24x16 in GL_LINEAR fog": (fogged_setup, fogged_frame),
    }


def bench_fragments(repeats: int = 15, rounds: int = 9, names=None) -> list[dict]:
    chosen = {k: v for k, v in cases().items() if not names or k in names}
    """Rows as the module docstring says, each with `match`: the fraction of pixels of the two
    pipelines' last frames within 2/255 (the timed frames draw what Mesa draws)."""
    from app.oracle.metrics import compare

    samples = {name: {"emulated": [], "native": []} for name in chosen}
    images: dict[tuple[str, str], np.ndarray] = {}
    for _ in range(rounds):
        for pipeline in ("emulated", "native"):
            for name, (setup, frame) in chosen.items():
                with open_headless(SIZE, fixed_function=pipeline) as gl:  # a fresh state per row
                    setup(gl)
                    samples[name][pipeline] += measure(lambda f=frame, g=gl: f(g), gl.glFinish, repeats)
                    images[name, pipeline] = gl.read_image()
                    _QUADRICS.pop(id(gl), None)
    return [
        row(
            name,
            "native",
            pair,
            size=list(SIZE),
            match=compare(images[name, "native"], images[name, "emulated"], flip=False)["match"],
        )
        for name, pair in samples.items()
    ]


if __name__ == "__main__":
    from app.bench.harness import table

    rows = bench_fragments()
    print(table(rows))
    print({r["name"]: round(r["match"], 4) for r in rows})
