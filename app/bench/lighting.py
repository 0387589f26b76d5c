"""`bench lighting`: the emulation against Mesa's fixed-function pipeline, the same scene code, one process.

Rows (512×512 by default, `reference` "native", `ratio` = emulated ms / native ms):
  glutSolidSphere 64×64        one lit sphere from GLUT (the emulation draws a cached mesh)
  ..., every face drawn        the same with the emulation's hidden-face saving off (see below)
  immediate quad-strip 32×32   the lecture's style: glBegin(GL_QUAD_STRIP), glNormal3f + glVertex3f per
                               vertex; native is PyOpenGL's immediate mode, so this row is Python call
                               cost against Python call cost plus what each does with the vertices
  ... from a display list      that sphere's vertices compiled once: what both pipelines share of it
  immediate ..., 64 px         the same sphere about 64 pixels across: little fill, so the row measures
                               the per-vertex API cost rather than the shared rasterisation
  1 / 3 / 8 lights             a 3×3 grid of spheres, a material each, lit by directional, point
                               (attenuated) and spot lights in turn; once more with every face drawn
and a last row with the shader variants the scenes generate and each one's cold compile-and-link time,
measured in a subprocess with Mesa's shader cache off (MESA_SHADER_CACHE_DISABLE), so a warm disk
cache cannot hide the compile.

Scenes call both namespaces the lecture's way, `gl.glVertex3f(...)` on every call, with no functions
bound to locals: that attribute read is part of what a lecture program costs. It is a plain attribute
read on both sides — the native namespace stores each PyOpenGL function on itself at its first lookup
(app/oracle/native.py), as `from OpenGL.GL import *` code would have it. Vertex coordinates are
computed once (the lecture computes them inline; that cost is the same on both sides and would only
dilute the ratio). Native GLUT needs an X display (DISPLAY).

What bounds the rows (llvmpipe, 2 cores, measured; this machine's runs vary by ±10%, so the two
pipelines take turns and each figure is a median over the pooled frames). Both pipelines set up and
rasterise the same triangles into the same pixels, so a mesh drawn whole sits at parity less the
emulation's Python per draw — about 12 µs per sphere of the 9-sphere scenes, some 2% of a 5.5 ms
frame: the "every face drawn" rows, 0.84–1.08 over a dozen runs. The cached rows are faster than
that only because the emulation draws less: of a convex GLUT solid it leaves out the back faces the
depth test would discard anyway (app/gl/hidden_faces.py), about 58% of this 64×64 sphere's
triangles, for about 0.1 ms of numpy per draw (0.05 ms per 32×32 sphere), and the pixels stay the
same.
The immediate sphere has no such saving: nothing says the program's quads close a convex solid.
Its floor is the shared draw (the display-list row: about 1.5 ms, 0.3 of PyOpenGL's frame) plus
the scene's loop and calls (about 0.77 ms; 0.23 ms of that is the loop and the call dispatch, the
same with empty methods). A batch drawn early (app/gl/draw_batch.py, EARLY_DRAW_VERTICES) lets
llvmpipe's threads fill the first half while Python makes the second, but on two cores the work
adds up to about 3.7 core-ms — 0.77 of Python, 0.3 of packing, upload and vertex work, about 2.6 of
rasterising — so even a perfect overlap would leave about 0.36 of PyOpenGL's 5.2 ms; measured
0.46–0.57. At 64 px the fill nearly vanishes from both sides and the row is that Python against
PyOpenGL's per-call cost: 0.32–0.44 of native, under 0.35 in about half the runs.
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
import weakref

from app.bench.harness import measure, row

SIZE = (512, 512)
METHODS = ("emulated", "native")  # emulated first: `row` takes the first non-reference as "ours"


# --- the scenes: plain GL 1.x, the same code on both pipelines ---------------------------------
def setup_view(gl, size, lights: int = 1) -> None:
    width, height = size
    gl.glViewport(0, 0, width, height)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPerspective(40.0, width / height, 1.0, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.gluLookAt(0.0, 0.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glClearColor(0.1, 0.1, 0.15, 1.0)
    for i in range(lights):
        place_light(gl, i)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 40.0)


def place_light(gl, i: int) -> None:
    """Light i: directional, attenuated point and spot lights in turn, spread around the scene."""
    light = gl.GL_LIGHT0 + i
    angle = 2.0 * math.pi * i / 8.0
    x, y = 4.0 * math.cos(angle), 4.0 * math.sin(angle)
    scale = 1.0 / (1 + i // 3)
    gl.glLightfv(light, gl.GL_DIFFUSE, (0.9 * scale, 0.8 * scale, 0.7 * scale, 1.0))
    gl.glLightfv(light, gl.GL_SPECULAR, (scale, scale, scale, 1.0))
    gl.glLightfv(light, gl.GL_AMBIENT, (0.05, 0.05, 0.05, 1.0))
    kind = i % 3
    if kind == 0:
        gl.glLightfv(light, gl.GL_POSITION, (x, y, 3.0, 0.0))
    else:
        gl.glLightfv(light, gl.GL_POSITION, (x, y, 4.0, 1.0))
        gl.glLightf(light, gl.GL_LINEAR_ATTENUATION, 0.05)
        if kind == 2:
            gl.glLightfv(light, gl.GL_SPOT_DIRECTION, (-x, -y, -4.0))
            gl.glLightf(light, gl.GL_SPOT_CUTOFF, 35.0)
            gl.glLightf(light, gl.GL_SPOT_EXPONENT, 8.0)
    gl.glEnable(light)


def glut_sphere_frame(gl) -> None:
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE, (0.8, 0.5, 0.2, 1.0))
    gl.glutSolidSphere(1.8, 64, 64)


def sphere_strips(slices: int, stacks: int) -> list[list[tuple[float, ...]]]:
    """One quad strip per stack: (nx, ny, nz) pairs of the unit sphere, the lecture's parametrisation."""
    strips = []
    for j in range(stacks):
        strip = []
        phi0, phi1 = math.pi * j / stacks - math.pi / 2, math.pi * (j + 1) / stacks - math.pi / 2
        for i in range(slices + 1):
            theta = 2.0 * math.pi * i / slices
            for phi in (phi1, phi0):
                strip.append(
                    (math.cos(phi) * math.cos(theta), math.sin(phi), math.cos(phi) * math.sin(theta))
                )
        strips.append(strip)
    return strips


def immediate_sphere_frame(gl, strips, radius: float = 1.8, clear: bool = True) -> None:
    if clear:
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE, (0.2, 0.5, 0.8, 1.0))
    for strip in strips:
        gl.glBegin(gl.GL_QUAD_STRIP)
        for x, y, z in strip:
            gl.glNormal3f(x, y, z)
            gl.glVertex3f(radius * x, radius * y, radius * z)
        gl.glEnd()


def listed_sphere(strips, radius: float = 1.8):
    """A frame drawing the immediate sphere compiled once per context into a display list: the
    same vertices, lit and rasterised the same, without the per-vertex calls — the part of the
    immediate row both pipelines share."""
    names: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()

    def frame(gl) -> None:
        name = names.get(gl)
        if name is None:
            name = names[gl] = gl.glGenLists(1)
            gl.glNewList(name, gl.GL_COMPILE)
            immediate_sphere_frame(gl, strips, radius, clear=False)
            gl.glEndList()
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glCallList(name)

    return frame


def grid_frame(gl) -> None:
    """Nine spheres, a material each: state changes between draws, as a real scene has."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    for row_index in range(3):
        for column in range(3):
            gl.glPushMatrix()
            gl.glTranslatef(1.4 * (column - 1), 1.4 * (row_index - 1), 0.0)
            shade = 0.3 + 0.2 * column
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE, (shade, 0.6 - 0.15 * row_index, 0.4, 1.0))
            gl.glutSolidSphere(0.6, 32, 32)
            gl.glPopMatrix()


def every_face(frame):
    """The frame with the emulation's hidden-face saving switched off (app/gl/hidden_faces.py), so a
    row shows what drawing every face costs; native draws every face anyway."""

    def drawn(gl) -> None:
        if not hasattr(type(gl), "hide_back_faces"):
            return frame(gl)
        hide, gl.hide_back_faces = gl.hide_back_faces, False
        try:
            frame(gl)
        finally:
            gl.hide_back_faces = hide

    return drawn


def fogged(frame):
    """The frame under GL_EXP2 fog (a per-fragment factor and blend)."""

    def drawn(gl) -> None:
        gl.glEnable(gl.GL_FOG)
        gl.glFogi(gl.GL_FOG_MODE, gl.GL_EXP2)
        gl.glFogf(gl.GL_FOG_DENSITY, 0.15)
        gl.glFogfv(gl.GL_FOG_COLOR, (0.5, 0.5, 0.55, 1.0))
        frame(gl)
        gl.glDisable(gl.GL_FOG)

    return drawn


def blended(frame):
    """The frame blended over itself (SRC_ALPHA, ONE_MINUS_SRC_ALPHA)."""

    def drawn(gl) -> None:
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        frame(gl)
        gl.glDisable(gl.GL_BLEND)

    return drawn


def small_radius(size, pixels: float = 64.0) -> float:
    """The radius whose sphere is about `pixels` across at the origin in `setup_view`'s camera (eye
    6 away, 40° vertical field): the view is 2·6·tan 20° high there, spread over the height."""
    return 6.0 * math.tan(math.radians(20.0)) * pixels / size[1]


def scenes(size) -> list[tuple[str, int, object]]:
    """(row name, lights, frame(gl))."""
    strips = sphere_strips(32, 32)
    small = small_radius(size)
    return [
        ("glutSolidSphere 64×64", 1, glut_sphere_frame),
        ("glutSolidSphere 64×64, every face drawn", 1, every_face(glut_sphere_frame)),
        ("immediate quad-strip sphere 32×32", 1, lambda gl: immediate_sphere_frame(gl, strips)),
        ("the same sphere from a display list", 1, listed_sphere(strips)),
        (
            "immediate quad-strip sphere 32×32, 64 px",
            1,
            lambda gl: immediate_sphere_frame(gl, strips, small),
        ),
        ("1 light, 9 spheres", 1, grid_frame),
        ("3 lights, 9 spheres", 3, grid_frame),
        ("8 lights, 9 spheres", 8, grid_frame),
        ("1 light, 9 spheres, every face drawn", 1, every_face(grid_frame)),
        ("1 light, 9 fogged spheres (GL_EXP2)", 1, fogged(grid_frame)),
        ("1 light, 9 blended spheres", 1, blended(grid_frame)),
    ]


# --- measuring ---------------------------------------------------------------------------------
def _measure_pipeline(pipeline: str, size, repeats: int, warmup: int) -> dict:
    """{row name: (samples, variants)} for one pipeline, in one context."""
    from app.scene.offscreen import open_headless

    out = {}
    with open_headless(size, fixed_function=pipeline) as gl:
        for name, lights, frame in scenes(size):
            for i in range(8):
                gl.glDisable(gl.GL_LIGHT0 + i)
            setup_view(gl, size, lights)
            samples = measure(lambda: frame(gl), gl.finish, repeats, warmup)  # noqa: B023
            variants = len(gl.programs) if pipeline == "emulated" else None
            out[name] = (samples, variants)
    return out


def _draw_every_scene(gl, size) -> None:
    for _name, lights, frame in scenes(size):
        for i in range(8):
            gl.glDisable(gl.GL_LIGHT0 + i)
        setup_view(gl, size, lights)
        frame(gl)
    gl.finish()


def compile_times(size=(64, 64)) -> dict:
    """{variant label: ms} to compile and link each variant the scenes use, with a fresh cache."""
    from app.gl.programs import compile_times as cold_compiles
    from app.scene.offscreen import open_headless

    with open_headless(size, fixed_function="emulated") as gl:
        _draw_every_scene(gl, size)
        return {_variant_label(v): ms for v, ms in cold_compiles(gl.ctx, gl.programs.variants()).items()}


def _variant_label(variant) -> str:
    return ",".join(f"{k}={v}" for k, v in variant.defines) or "default"


def cold_compile_times() -> dict:
    """`compile_times` in a subprocess with Mesa's on-disk shader cache disabled."""
    env = dict(os.environ, MESA_SHADER_CACHE_DISABLE="true")
    code = "import json; from app.bench.lighting import compile_times; print(json.dumps(compile_times()))"
    done = subprocess.run(
        [sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True, timeout=300
    )
    return json.loads(done.stdout.strip().splitlines()[-1])


def shader_row(cold: bool = True) -> dict:
    compile_ms = cold_compile_times() if cold else compile_times()
    return row(
        f"shader variants ({len(compile_ms)})",
        "compile",
        {"compile": list(compile_ms.values()) or [0.0]},
        variants=len(compile_ms),
        compile_ms=compile_ms,
        compile_ms_total=sum(compile_ms.values()),
        cold=cold,
    )


def bench_lighting(
    size=SIZE, repeats: int = 20, warmup: int = 3, native: bool = True, cold: bool = True, rounds: int = 3
) -> list[dict]:
    """Rows as described in the module docstring; the arguments shrink the run for tests. The two
    pipelines take turns, `rounds` times `repeats` frames each, so a slow spell of the machine
    falls on both rather than on whichever ran then."""
    pipelines = ["emulated", "native"] if native else ["emulated"]
    measured: dict[str, dict] = {pipeline: {} for pipeline in pipelines}
    for _ in range(rounds):
        for pipeline in pipelines:
            for name, (samples, variants) in _measure_pipeline(pipeline, size, repeats, warmup).items():
                pooled = measured[pipeline].setdefault(name, ([], variants))[0]
                pooled += samples
    rows = []
    for name, _, _ in scenes(size):
        samples = {method: measured[method][name][0] for method in measured}
        rows.append(
            row(
                name,
                "native" if native else "emulated",
                samples,
                size=list(size),
                variants=measured["emulated"][name][1],
            )
        )
    rows.append(shader_row(cold))
    return rows


if __name__ == "__main__":
    from app.bench.harness import table

    print(table(bench_lighting()))
