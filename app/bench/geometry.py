"""`bench geometry`: a lit sphere drawn from vertex arrays (glDrawArrays, glDrawElements) and the
same vertices in immediate mode, and GLU's sphere and cylinder, emulated and on Mesa's native pipeline
(libGLU there), side by side in one process.

The sphere is a latitude-longitude grid of `SLICES` × `STACKS` quads as triangles (6 vertices each,
6144 for 32 × 32), with unit normals. The emulation reads an array draw with numpy in one pass
(app/gl/vertex_array_calls.py), where immediate mode makes one Python call per glNormal and
glVertex. Rows follow app/bench/harness.py: each row's methods are "emulated" and "native", `ratio`
emulated / native; the last row compares the emulation's arrays with its own immediate mode."""

from __future__ import annotations

import numpy as np

from app.bench.camera import frustum_camera
from app.bench.harness import measure, row
from app.scene.offscreen import open_headless

SIZE = (256, 256)
SLICES, STACKS = 32, 32


def sphere_triangles(slices: int = SLICES, stacks: int = STACKS) -> tuple[np.ndarray, np.ndarray]:
    """(positions, normals) float32, (6 · slices · stacks, 3) each: a unit sphere as triangles, the
    corners of `sphere_grid`'s triangles each written out."""
    points, indices = sphere_grid(slices, stacks)
    triangles = points[indices]
    return triangles, triangles.copy()


def sphere_grid(slices: int = SLICES, stacks: int = STACKS) -> tuple[np.ndarray, np.ndarray]:
    """(points (float32, ((stacks + 1) · (slices + 1), 3)), uint16 indices, three a triangle, two
    triangles a quad of the latitude-longitude grid): each corner stored once and shared by up to six
    triangles, as an indexed mesh is."""
    lat = np.linspace(-np.pi / 2, np.pi / 2, stacks + 1)
    lon = np.linspace(0.0, 2 * np.pi, slices + 1)
    la, lo = np.meshgrid(lat, lon, indexing="ij")
    points = np.stack([np.cos(la) * np.cos(lo), np.cos(la) * np.sin(lo), np.sin(la)], axis=-1)
    i, j = np.meshgrid(np.arange(stacks), np.arange(slices), indexing="ij")
    corners = [(i, j), (i, j + 1), (i + 1, j + 1), (i, j), (i + 1, j + 1), (i + 1, j)]
    indices = np.stack([a * (slices + 1) + b for a, b in corners], axis=2).reshape(-1)
    return points.reshape(-1, 3).astype(np.float32), indices.astype(np.uint16)


def _setup(gl) -> None:
    frustum_camera(gl, SIZE, far=10.0, distance=3.0)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_DEPTH_TEST)


def _methods(positions: np.ndarray, normals: np.ndarray):
    count = len(positions)
    indices = np.arange(count, dtype=np.uint16)
    pairs = [tuple(map(float, p)) for p in positions]

    def clear(gl):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)

    def arrays(gl):
        clear(gl)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, positions)
        gl.glNormalPointer(gl.GL_FLOAT, 0, normals)
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, count)
        gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)

    def elements(gl):
        clear(gl)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, positions)
        gl.glNormalPointer(gl.GL_FLOAT, 0, normals)
        gl.glDrawElements(gl.GL_TRIANGLES, count, gl.GL_UNSIGNED_SHORT, indices)
        gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)

    grid, grid_indices = sphere_grid()

    def shared_elements(gl):
        clear(gl)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, grid)
        gl.glNormalPointer(gl.GL_FLOAT, 0, grid)
        gl.glDrawElements(gl.GL_TRIANGLES, len(grid_indices), gl.GL_UNSIGNED_SHORT, grid_indices)
        gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)

    def immediate(gl):
        clear(gl)
        normal, vertex = gl.glNormal3f, gl.glVertex3f
        gl.glBegin(gl.GL_TRIANGLES)
        for p in pairs:  # the normal is the position on a unit sphere
            normal(*p)
            vertex(*p)
        gl.glEnd()

    def glu_sphere(gl):
        clear(gl)
        gl.gluSphere(quadric(gl), 1.0, SLICES, STACKS)

    def glu_cylinder(gl):
        clear(gl)
        gl.glPushMatrix()
        gl.glTranslatef(0.0, 0.0, -1.0)
        gl.gluCylinder(quadric(gl), 1.0, 0.5, 2.0, SLICES, 8)
        gl.glPopMatrix()

    return {
        "glDrawArrays": arrays,
        "glDrawElements": elements,
        f"glDrawElements, {len(grid)} shared vertices": shared_elements,
        "immediate": immediate,
        f"gluSphere {SLICES}x{STACKS}": glu_sphere,
        f"gluCylinder {SLICES}x8": glu_cylinder,
    }


_QUADRICS: dict[int, object] = {}


def quadric(gl):
    """One quadric per context, made on first use (gluNewQuadric)."""
    key = id(gl)
    if key not in _QUADRICS:
        _QUADRICS[key] = gl.gluNewQuadric()
    return _QUADRICS[key]


def bench_geometry(repeats: int = 20, rounds: int = 9) -> list[dict]:
    """The two pipelines take turns `rounds` times (a slow spell of the shared machine then falls on
    both); each row pools its `repeats` × `rounds` frames per pipeline."""
    positions, normals = sphere_triangles()
    methods = _methods(positions, normals)
    samples: dict[str, dict[str, list[float]]] = {name: {"emulated": [], "native": []} for name in methods}
    for _ in range(rounds):
        for pipeline in ("emulated", "native"):
            with open_headless(SIZE, fixed_function=pipeline) as gl:
                _setup(gl)
                for name, frame in methods.items():
                    timed = measure(lambda frame=frame, gl=gl: frame(gl), gl.glFinish, repeats)
                    samples[name][pipeline] += timed
                _QUADRICS.pop(id(gl), None)
    rows = []
    for name in methods:
        label = (
            name
            if name.startswith("glu")
            else f"sphere {SLICES}x{STACKS} ({len(positions)} vertices), {name}"
        )
        rows.append(row(label, "native", samples[name]))
    side = {"emulated": samples["glDrawArrays"]["emulated"], "immediate": samples["immediate"]["emulated"]}
    rows.append(row("emulated: glDrawArrays (emulated) vs immediate mode", "immediate", side))
    return rows


if __name__ == "__main__":
    from app.bench.harness import table

    print(table(bench_geometry()))
