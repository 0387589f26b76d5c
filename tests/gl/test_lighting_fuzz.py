"""Seeded random lighting states, each drawn by the emulation and by Mesa's fixed-function pipeline:
every state must agree on at least 99.5% of pixels within 2/255 (the issue's criterion).

Each state is tiny (32x32) so that 200+ states run in well under a minute."""

from __future__ import annotations

import numpy as np

from app.context.shared import shared_contexts
from tests.lighting_harness import camera, match, sphere

STATES = 220
SEED = 20050301


def random_program(rng: np.random.Generator, shape=sphere):
    """One random lighting state drawing `shape(gl, radius, slices, stacks)` (the harness's
    quad-strip sphere unless given: the texture fuzz gives one with texture coordinates)."""

    def colour(low=0.0, high=1.0):
        return tuple(float(v) for v in rng.uniform(low, high, 3)) + (1.0,)

    lights = []
    for index in rng.choice(8, size=int(rng.integers(0, 5)), replace=False):
        positional = rng.random() < 0.6
        light = {
            "index": int(index),
            "ambient": colour(0, 0.3),
            "diffuse": colour(0.2, 1),
            "specular": colour(0, 1),
            "position": (*rng.uniform(-2, 2, 2), float(rng.uniform(0.5, 3)), 1.0 if positional else 0.0),
        }
        if rng.random() < 0.3:
            light["spot"] = (float(rng.uniform(15, 90)), float(rng.uniform(0, 30)))
        if positional and rng.random() < 0.4:
            light["attenuation"] = tuple(float(v) for v in rng.uniform(0, 0.5, 3) + (0.5, 0, 0))
        lights.append(light)
    two_side = rng.random() < 0.4
    materials = {
        face: {
            "ambient": colour(0, 0.5),
            "diffuse": colour(0, 1),
            "specular": colour(0, 1),
            "emission": colour(0, 0.2) if rng.random() < 0.3 else (0.0, 0.0, 0.0, 1.0),
            "shininess": float(rng.choice([0.0, 1.0, 8.0, 32.0, 100.0])),
        }
        for face in ("GL_FRONT", "GL_BACK")
    }
    options = {
        "two_side": two_side,
        "local_viewer": rng.random() < 0.4,
        "separate": rng.random() < 0.3,
        "ambient": colour(0, 0.4),
        "color_material": rng.choice(
            ["none", "GL_DIFFUSE", "GL_AMBIENT_AND_DIFFUSE", "GL_SPECULAR", "GL_EMISSION"]
        )
        if rng.random() < 0.4
        else "none",
        "cm_face": str(rng.choice(["GL_FRONT", "GL_FRONT_AND_BACK"])),
        "normals": str(rng.choice(["none", "GL_NORMALIZE", "GL_RESCALE_NORMAL"])),
        "scale": tuple(float(v) for v in rng.uniform(0.5, 1.5, 3)) if rng.random() < 0.5 else (0.8, 0.8, 0.8),
        "flat": rng.random() < 0.3,
        "cw": rng.random() < 0.3,
        "angles": tuple(float(v) for v in rng.uniform(0, 360, 2)),
        "colour": colour(0, 1),
        "slices": int(rng.integers(6, 14)),
    }

    def program(gl):
        gl.glClearColor(0.05, 0.05, 0.1, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        camera(gl)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, options["ambient"])
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, int(options["two_side"]))
        gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, int(options["local_viewer"]))
        if options["separate"]:
            gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
        for light in lights:
            name = gl.GL_LIGHT0 + light["index"]
            gl.glEnable(name)
            for pname in ("ambient", "diffuse", "specular", "position"):
                gl.glLightfv(name, getattr(gl, f"GL_{pname.upper()}"), light[pname])
            if "spot" in light:
                gl.glLightfv(name, gl.GL_SPOT_DIRECTION, tuple(-v for v in light["position"][:3]))
                gl.glLightf(name, gl.GL_SPOT_CUTOFF, light["spot"][0])
                gl.glLightf(name, gl.GL_SPOT_EXPONENT, light["spot"][1])
            if "attenuation" in light:
                for pname, k in zip(("CONSTANT", "LINEAR", "QUADRATIC"), light["attenuation"], strict=True):
                    gl.glLightf(name, getattr(gl, f"GL_{pname}_ATTENUATION"), k)
        for face, material in materials.items():
            for pname, value in material.items():
                if pname == "shininess":
                    gl.glMaterialf(getattr(gl, face), gl.GL_SHININESS, value)
                else:
                    gl.glMaterialfv(getattr(gl, face), getattr(gl, f"GL_{pname.upper()}"), value)
        if options["color_material"] != "none":
            gl.glColorMaterial(getattr(gl, options["cm_face"]), getattr(gl, options["color_material"]))
            gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glColor4f(*options["colour"])
        if options["normals"] != "none":
            gl.glEnable(getattr(gl, options["normals"]))
        gl.glShadeModel(gl.GL_FLAT if options["flat"] else gl.GL_SMOOTH)
        gl.glFrontFace(gl.GL_CW if options["cw"] else gl.GL_CCW)
        gl.glRotatef(options["angles"][0], 1.0, 0.0, 0.0)
        gl.glRotatef(options["angles"][1], 0.0, 1.0, 0.0)
        gl.glScalef(*options["scale"])
        shape(gl, 1.0, options["slices"], max(options["slices"] - 2, 4))

    program.description = {"lights": lights, "materials": materials, "options": options}
    return program


def test_random_states_match_native():
    rng = np.random.default_rng(SEED)
    fractions = []
    with shared_contexts():  # one EGL context for every emulated render: half the time per state
        for _ in range(STATES):
            fraction, _, _ = match(random_program(rng), size=(32, 32))
            fractions.append(fraction)
    fractions = np.array(fractions)
    bad = np.nonzero(fractions < 0.995)[0]
    assert len(fractions) >= 200
    assert not len(bad), f"states {bad.tolist()} match only {fractions[bad].round(4).tolist()}"
