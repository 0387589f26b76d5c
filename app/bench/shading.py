"""`bench shading`: flat / Gouraud / Phong × tessellation, ms per frame against error.

For each scene kind of `app.stability.shading_cases` (smooth sphere 4…256 slices, a highlight inside
a large face, the teapot) and each tessellation n, the emulation's three shadings and Mesa's own flat
and Gouraud are timed with the harness (`app.bench.harness.measure`, finish before every clock read) in one
process, and each frame is compared with the reference: the analytic ray-cast shape (sphere, plane),
or for the teapot the emulation's per-fragment rendering of the finest grid. One row per (kind, n):
`ms` per method, `reference` "gouraud" (GL's default GL_SMOOTH, so `ratio` is Phong's cost over it),
and `error` = {method: {rmse, flip, silhouette, match}}. A last row reports the shader variants the
emulation generated and how long each takes to compile.
"""

from __future__ import annotations

from app.bench.harness import measure, row
from app.oracle.metrics import compare, silhouette_error
from app.stability import shading_cases as sc

SIZE = (512, 512)
EMULATED = ("phong", "gouraud", "flat")  # phong first: `row` takes the first non-reference as "ours"
NATIVE = ("gouraud", "flat")  # Mesa has no per-fragment lighting


def method_name(pipeline: str, shading: str) -> str:
    return shading if pipeline == "emulated" else f"native {shading}"


def errors_of(reference, image, flip: bool = True) -> dict:
    metrics = compare(reference.image, image, flip=flip)
    return {
        "rmse": metrics["rmse"],
        "flip": metrics["flip"],
        "match": metrics["match"],
        "silhouette": silhouette_error(reference.mask, sc.mask_of(image)),
    }


class _Image:
    """A rendered reference in the shape `errors_of` reads (`image`, `mask`)."""

    def __init__(self, image):
        self.image = image
        self.mask = sc.mask_of(image)


def render_once(gl, case, size, shading: str, n: int):
    """One frame of `case` at tessellation n, read back."""
    sc.setup(gl, case, size, shading)
    sc.frame(gl, sc.compile_mesh(gl, case.mesh_of(n)))
    return gl.read_image()


def reference_for(case, size):
    """The analytic rendering, or (no closed form) the emulation's Phong at the finest grid."""
    if case.shapes:
        return sc.analytic(case, size)
    from app.scene.offscreen import open_headless

    with open_headless(size, fixed_function="emulated") as gl:
        return _Image(render_once(gl, case, size, "phong", case.reference_n))


def _measure_pipeline(pipeline, case, size, ladder, shadings, repeats, warmup, flip, reference):
    """{(n, method): (samples, errors)} for one pipeline, in one context."""
    from app.scene.offscreen import open_headless

    out = {}
    with open_headless(size, fixed_function=pipeline) as gl:
        for n in ladder:
            mesh = case.mesh_of(n)
            draw = None
            for shading in shadings:
                try:
                    sc.setup(gl, case, size, shading)
                except NotImplementedError:
                    continue
                draw = draw or sc.compile_mesh(gl, mesh)
                samples = measure(lambda: sc.frame(gl, draw), gl.finish, repeats, warmup)  # noqa: B023
                image = gl.read_image()
                out[(n, method_name(pipeline, shading))] = (samples, errors_of(reference, image, flip))
    return out


def shader_row(size=(64, 64)) -> dict:
    """The variants the emulation generates for the three shadings, and each one's compile time."""
    from app.gl.programs import compile_times
    from app.scene.offscreen import open_headless

    case = sc.cases()["sphere"]
    with open_headless(size, fixed_function="emulated") as gl:
        for shading in sc.SHADINGS:
            render_once(gl, case, size, shading, 8)
        cache = getattr(gl, "programs", None)
        variants = cache.variants() if cache is not None else []
        compile_ms = {_variant_label(v): ms for v, ms in compile_times(gl.ctx, variants).items()}
    samples = {"compile": list(compile_ms.values()) or [0.0]}
    return row(
        f"shader variants ({len(variants)})",
        "compile",
        samples,
        variants=len(variants),
        compile_ms=compile_ms,
    )


def _variant_label(variant) -> str:
    return variant.file + " " + (",".join(f"{k}={v}" for k, v in variant.defines) or "default")


def bench_shading(
    size=SIZE,
    kinds=None,
    ladder=None,
    repeats: int = 10,
    warmup: int = 2,
    flip: bool = True,
    native: bool = True,
) -> list[dict]:
    """Rows as described in the module docstring. `kinds`, `ladder` (one for every kind) and the
    repeat counts shrink the run for tests."""
    rows = []
    all_cases = sc.cases()
    for kind in kinds or all_cases:
        case = all_cases[kind]
        rungs = tuple(ladder or case.ladder)
        reference = reference_for(case, size)
        measured = _measure_pipeline(
            "emulated", case, size, rungs, EMULATED, repeats, warmup, flip, reference
        )
        if native:
            measured.update(
                _measure_pipeline("native", case, size, rungs, NATIVE, repeats, warmup, flip, reference)
            )
        for n in rungs:
            methods = [m for (k, m) in measured if k == n]
            samples = {m: measured[(n, m)][0] for m in methods}
            errors = {m: measured[(n, m)][1] for m in methods}
            reference_method = "gouraud" if "gouraud" in samples else methods[0]
            rows.append(
                row(
                    f"{kind} n={n}",
                    reference_method,
                    samples,
                    kind=kind,
                    n=n,
                    size=list(size),
                    error=errors,
                    error_reference="analytic" if case.shapes else f"phong n={case.reference_n}",
                )
            )
    rows.append(shader_row())
    return rows


if __name__ == "__main__":
    from app.bench.harness import table

    print(table(bench_shading(size=(128, 128), ladder=(4, 16), repeats=3)))
