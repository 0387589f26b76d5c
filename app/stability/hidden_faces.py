"""Row 14, the emulation's own method: leaving out the back faces of a convex GLUT solid that the
depth test must hide (app/gl/hidden_faces.py). Where that cannot be proven — front and back within
a few depth steps of each other, the eye inside the solid, the near plane cutting it — the method
must keep every face, and in every case the picture must be the one drawing every face gives."""

from __future__ import annotations

import numpy as np

from app.stability import shading_cases as sc
from app.stability.common import entry, finite, gl_state_finite

SIZE = (96, 96)
SPHERE = (1.0, 64, 64)

# (case, GL calls placing the sphere, after the sphere case's camera and light)
CASES = {
    "ordinary view": (),
    "squashed to 1e-6, face-on": (("glScalef", (1.0, 1.0, 1e-6)),),
    "squashed to 1e-6, tilted 60°": (("glRotatef", (60.0, 1.0, 0.0, 0.0)), ("glScalef", (1.0, 1.0, 1e-6))),
    "the eye inside": (("glTranslatef", (0.0, 0.0, 4.7)),),
    "the near plane through it": (("glTranslatef", (0.0, 0.0, 3.6)),),
}


def render(placing, hide: bool):
    """(picture, share of the sphere's triangles left out, GL state finite) for one case."""
    from app.gl.glut_calls import left_out_share
    from app.models import glut_solids
    from app.scene.offscreen import open_headless

    with open_headless(SIZE, fixed_function="emulated") as gl:
        gl.hide_back_faces = hide
        sc.setup(gl, sc.cases()["sphere"], SIZE, "gouraud")
        for function, arguments in placing:
            getattr(gl, function)(*arguments)
        share = left_out_share(gl, glut_solids.solid_sphere(*SPHERE)) if hide else 0.0
        sc.frame(gl, lambda: gl.glutSolidSphere(*SPHERE))
        return gl.read_image(), share, gl_state_finite(gl)


def hidden_faces_row() -> dict:
    shares, identical, all_finite = {}, {}, True
    for case, placing in CASES.items():
        left_out, share, ok = render(placing, hide=True)
        every, _, _ = render(placing, hide=False)
        all_finite &= ok and finite(left_out)
        shares[case] = share
        identical[case] = bool(np.array_equal(left_out, every))
    hard = [case for case in CASES if case != "ordinary view"]
    ok = shares["ordinary view"] > 0.4 and all(shares[c] == 0.0 for c in hard) and all(identical.values())
    return entry(
        14,
        "leaving hidden faces out",
        "glutSolidSphere(1, 64, 64): ordinary; squashed to 1e-6, face-on and tilted; the eye inside; "
        "the near plane through it",
        "squashed, front and back lie within a few depth steps; from inside or through the cut the back "
        "is what shows: leaving faces out there would change pixels",
        "faces left out only in the ordinary view (about half), none in the others; every picture "
        "identical to drawing every face",
        "; ".join(
            f"{case}: {100 * shares[case]:.0f}% left out, {'identical' if identical[case] else 'DIFFERENT'}"
            for case in CASES
        ),
        ok,
        finite=all_finite,
        left_out=shares,
        identical=identical,
    )


def rows() -> list[dict]:
    return [hidden_faces_row()]
