"""Rows 1–2: Gouraud misses a highlight inside a large face (Phong shows it); flat shading facets a
smooth sphere, and its error falls with the tessellation (lecture page 97)."""

from __future__ import annotations

import numpy as np

from app.oracle.metrics import compare
from app.stability import shading_cases as sc
from app.stability.common import entry, finite, fmt

SIZE = (96, 96)


def render(case, shading: str, n: int, size=SIZE, fixed_function="emulated"):
    from app.scene.offscreen import open_headless

    with open_headless(size, fixed_function=fixed_function) as gl:
        sc.setup(gl, case, size, shading)
        sc.frame(gl, sc.compile_mesh(gl, case.mesh_of(n)))
        from app.stability.common import gl_state_finite

        return gl.read_image(), gl_state_finite(gl)


def highlight_peaks(images: dict) -> dict:
    """The brightest value (max over RGB) of each image: where the highlight is, if it is shown."""
    return {name: int(image[:, :, :3].max()) for name, image in images.items()}


def highlight_shown(peaks: dict, method: str, tolerance: int = 3) -> bool:
    return abs(peaks[method] - peaks["reference"]) <= tolerance


def highlight_row(render_fn=render) -> dict:
    """Row 1. `render_fn(case, shading, n)` is replaceable so a test can feed a broken variant."""
    case = sc.cases()["face-highlight"]
    reference = sc.analytic(case, SIZE).image
    (gouraud, g_ok), (phong, p_ok) = render_fn(case, "gouraud", 1), render_fn(case, "phong", 1)
    peaks = highlight_peaks({"reference": reference, "gouraud": gouraud, "phong": phong})
    missed = peaks["reference"] - peaks["gouraud"] > 60
    ok = missed and highlight_shown(peaks, "phong") and not highlight_shown(peaks, "gouraud")
    return entry(
        1,
        "Gouraud vs Phong",
        "point light over the middle of one large quad (no vertex under the highlight)",
        "Gouraud interpolates colours lit at the corners, so a highlight inside the face vanishes",
        "Gouraud peak far below the exact one; Phong's peak equal to it (±3)",
        f"peak exact {peaks['reference']}, Gouraud {peaks['gouraud']}, Phong {peaks['phong']}",
        ok,
        finite=g_ok and p_ok and finite(gouraud, phong),
        peaks=peaks,
        phong_rmse=compare(reference, phong, flip=False)["rmse"],
    )


def interior_jump(image: np.ndarray, mask: np.ndarray) -> int:
    """The largest step between horizontal neighbours inside the shape (facet edges show as steps)."""
    inner = mask[:, 1:] & mask[:, :-1]
    inner[1:-1] &= mask[2:, 1:] & mask[:-2, 1:]  # away from the outline
    steps = np.abs(np.diff(image[:, :, :3].astype(int), axis=1)).max(axis=2)
    return int(steps[inner].max()) if inner.any() else 0


def faceting_row(ladder=(8, 16, 32, 64)) -> dict:
    """Row 2."""
    case = sc.cases()["sphere"]
    size = (128, 128)
    reference = sc.analytic(case, size)
    flat_rmse, gouraud_rmse, all_finite = [], [], True
    jumps = {}
    for n in ladder:
        flat, f_ok = render(case, "flat", n, size)
        gouraud, g_ok = render(case, "gouraud", n, size)
        all_finite &= f_ok and g_ok and finite(flat, gouraud)
        flat_rmse.append(compare(reference.image, flat, flip=False)["rmse"])
        gouraud_rmse.append(compare(reference.image, gouraud, flip=False)["rmse"])
        jumps[n] = interior_jump(flat, reference.mask & sc.mask_of(flat))
    reference_jump = interior_jump(reference.image, reference.mask)
    falling = all(a > b for a, b in zip(flat_rmse, flat_rmse[1:], strict=False))
    worse = all(f > g for f, g in zip(flat_rmse, gouraud_rmse, strict=True))
    faceted = jumps[ladder[1]] > 4 * max(reference_jump, 1)
    return entry(
        2,
        "flat shading",
        f"smooth sphere, {ladder[0]}…{ladder[-1]} slices",
        "one colour per polygon: facets with steps at every edge (Mach bands make them look worse)",
        "steps inside the sphere far above the exact image's; RMSE falls as n grows, above Gouraud's",
        "flat RMSE "
        + ", ".join(f"n={n}: {fmt(e)}" for n, e in zip(ladder, flat_rmse, strict=True))
        + f"; largest step {jumps[ladder[1]]} at n={ladder[1]} (exact {reference_jump})",
        falling and worse and faceted,
        finite=all_finite,
        flat_rmse=flat_rmse,
        gouraud_rmse=gouraud_rmse,
        steps=jumps,
        reference_step=reference_jump,
    )


def rows() -> list[dict]:
    return [highlight_row(), faceting_row()]
