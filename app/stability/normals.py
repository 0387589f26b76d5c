"""Rows 3–4: normals that are not unit length after glScale (page 99: glEnable(GL_NORMALIZE) when
glScale is in the chain), and normals or corner orders that face away (page 100, GL_BELYS)."""

from __future__ import annotations

from app.models import glut_solids
from app.oracle.metrics import compare
from app.stability import shading_cases as sc
from app.stability.common import entry, finite, gl_state_finite, lit_square_view

SIZE = (96, 96)


def scaled_sphere(scale, enable=None, fixed_function="emulated"):
    """A sphere of radius 1/scale[0] drawn under glScalef(*scale) with GLUT's unit normals."""
    from app.scene.offscreen import open_headless

    case = sc.cases()["sphere"]
    mesh = glut_solids.solid_sphere(1.0 / scale[0], 32, 16)
    with open_headless(SIZE, fixed_function=fixed_function) as gl:
        sc.setup(gl, case, SIZE, "gouraud")
        if enable is not None:
            gl.glEnable(enable)
        gl.glScalef(*scale)
        sc.frame(gl, lambda: sc.submit(gl, mesh))
        return gl.read_image(), gl_state_finite(gl)


def brightness(image) -> float:
    mask = sc.mask_of(image)
    return float(image[mask][:, :3].mean()) if mask.any() else 0.0


def scale_row() -> dict:
    """Row 3: uniform ×100 and non-uniform (1, 2, 1)/… scales, each without and with the remedies."""
    normalize, rescale = app_enums()
    right, _ = scaled_sphere((1.0, 1.0, 1.0))
    cases = {
        "×100 none": ((100.0, 100.0, 100.0), None),
        "×100 NORMALIZE": ((100.0, 100.0, 100.0), normalize),
        "×100 RESCALE_NORMAL": ((100.0, 100.0, 100.0), rescale),
        "(1,2,1) none": ((1.0, 2.0, 1.0), None),
        "(1,2,1) NORMALIZE": ((1.0, 2.0, 1.0), normalize),
        "(1,2,1) RESCALE_NORMAL": ((1.0, 2.0, 1.0), rescale),
    }
    measured, matches, all_finite = {}, {}, True
    for name, (scale, enable) in cases.items():
        ours, ok = scaled_sphere(scale, enable)
        mesa, _ = scaled_sphere(scale, enable, "native")
        all_finite &= ok and finite(ours)
        measured[name] = brightness(ours)
        matches[name] = compare(mesa, ours, flip=False)["match"]
    exact = brightness(right)
    ok = (
        measured["×100 none"] < 0.5 * exact  # normals 1/100 long: diffuse and specular all but gone
        and abs(measured["×100 NORMALIZE"] - exact) < 1.5
        and abs(measured["×100 RESCALE_NORMAL"] - exact) < 1.5
        and min(matches.values()) >= 0.99  # wrong exactly as Mesa is wrong
    )
    return entry(
        3,
        "normals under glScale",
        "glScalef(100) and glScalef(1, 2, 1) with GLUT's unit normals",
        "the normal matrix scales normals by 1/s: a darker (or brighter) surface unless renormalised",
        "×100 dark without GL_NORMALIZE / GL_RESCALE_NORMAL, right with either; every case = Mesa",
        f"mean brightness exact {exact:.1f}; "
        + ", ".join(f"{k} {v:.1f}" for k, v in measured.items())
        + f"; match with Mesa ≥ {min(matches.values()):.4f}",
        ok,
        finite=all_finite,
        brightness=measured,
        exact_brightness=exact,
        match=matches,
    )


def app_enums():
    from app.enums import GL

    return GL["GL_NORMALIZE"], GL["GL_RESCALE_NORMAL"]


GREEN_FRONT = {"ambient": (0.0, 0.2, 0.0, 1.0), "diffuse": (0.0, 0.8, 0.0, 1.0)}
BLUE_BACK = {"ambient": (0.0, 0.0, 0.2, 1.0), "diffuse": (0.0, 0.0, 0.8, 1.0)}


def belys_quad(ccw: bool, normal_z: float, two_side: bool, fixed_function="emulated"):
    """GL_BELYS: a quad in the xy-plane, green front, blue back, seen from +z, lit from the viewer."""
    from app.scene.offscreen import open_headless

    size = (32, 32)
    with open_headless(size, fixed_function=fixed_function) as gl:
        lit_square_view(gl, size)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1 if two_side else 0)
        for face, values in ((gl.GL_FRONT, GREEN_FRONT), (gl.GL_BACK, BLUE_BACK)):
            gl.glMaterialfv(face, gl.GL_AMBIENT, values["ambient"])
            gl.glMaterialfv(face, gl.GL_DIFFUSE, values["diffuse"])
        corners = [(-0.8, -0.8), (0.8, -0.8), (0.8, 0.8), (-0.8, 0.8)]
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glBegin(gl.GL_QUADS)
        gl.glNormal3f(0.0, 0.0, normal_z)
        for x, y in corners if ccw else corners[::-1]:
            gl.glVertex3f(x, y, 0.0)
        gl.glEnd()
        image = gl.read_image()
        return tuple(int(v) for v in image[16, 16, :3]), gl_state_finite(gl)


def belys_row() -> dict:
    """Row 4: every combination of corner order, normal direction and one-/two-sided lighting."""
    colours, agree, all_finite = {}, True, True
    for two_side in (False, True):
        for ccw in (True, False):
            for normal_z in (1.0, -1.0):
                name = f"{'two' if two_side else 'one'}-sided {'ccw' if ccw else 'cw'} n{'+' if normal_z > 0 else '−'}z"
                ours, ok = belys_quad(ccw, normal_z, two_side)
                mesa, _ = belys_quad(ccw, normal_z, two_side, "native")
                colours[name] = ours
                all_finite &= ok
                agree &= max(abs(a - b) for a, b in zip(ours, mesa, strict=True)) <= 2
    intended = colours["one-sided ccw n+z"]
    bright_green = intended[1] > 150 and intended[0] < 10 and intended[2] < 10
    dark = [name for name, c in colours.items() if max(c) < 0.5 * intended[1]]
    wrong_material = [name for name, c in colours.items() if c[2] > c[1]]
    ok = bright_green and agree and len(dark) >= 3 and colours["two-sided ccw n+z"] == intended
    return entry(
        4,
        "normals and front faces",
        "GL_BELYS: quad corners ccw/cw × normal toward/away × one-/two-sided, seen from the front",
        "ccw corners with an outward normal give the intended colour; most other combinations a "
        "black (ambient-only) or wrong-material face",
        "ccw + n toward the viewer bright green; normals away dark; two-sided cw shows the blue back; = Mesa",
        "; ".join(f"{k} {v}" for k, v in colours.items()),
        ok,
        finite=all_finite,
        colours={k: list(v) for k, v in colours.items()},
        dark=dark,
        wrong_material=wrong_material,
        agrees_with_mesa=bool(agree),
    )


def rows() -> list[dict]:
    return [scale_row(), belys_row()]
