"""Seeded random lighting states (tests/gl/test_lighting_fuzz.py's) mixed with random fog, clip
planes, blending, the alpha test and the polygon stipple, each drawn by the emulation and by Mesa:
every state must agree on at least 99.5% of pixels within 2/255."""

from __future__ import annotations

import numpy as np

from app.context.shared import shared_contexts
from tests.gl.test_lighting_fuzz import random_program
from tests.lighting_harness import match, sphere

STATES = 60
SEED = 20261217
FACTORS = ("GL_ONE", "GL_ZERO", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA", "GL_DST_COLOR", "GL_CONSTANT_COLOR")


def mixed_program(rng: np.random.Generator, shape=sphere):
    lit = random_program(rng, shape)
    fog = str(rng.choice(["none", "GL_LINEAR", "GL_EXP", "GL_EXP2"]))
    fog_values = tuple(float(v) for v in rng.uniform(0.1, 1.0, 4))
    planes = [tuple(float(v) for v in rng.uniform(-1, 1, 3)) + (float(rng.uniform(0.0, 1.0)),)]
    planes = planes * int(rng.integers(0, 3))
    blend = tuple(str(f) for f in rng.choice(FACTORS, 2)) if rng.random() < 0.4 else None
    alpha = (str(rng.choice(["GL_LESS", "GL_GREATER", "GL_GEQUAL"])), float(rng.uniform(0, 1)))
    alpha = alpha if rng.random() < 0.3 else None
    stipple = rng.integers(0, 256, 128, dtype=np.uint8).tobytes() if rng.random() < 0.2 else None

    def program(gl):
        if fog != "none":
            gl.glEnable(gl.GL_FOG)
            gl.glFogi(gl.GL_FOG_MODE, getattr(gl, fog))
            gl.glFogf(gl.GL_FOG_START, 2.5 + fog_values[0])
            gl.glFogf(gl.GL_FOG_END, 4.0 + 2 * fog_values[1])
            gl.glFogf(gl.GL_FOG_DENSITY, 0.4 * fog_values[2])
            gl.glFogfv(gl.GL_FOG_COLOR, (fog_values[3], 0.5, 1 - fog_values[3], 1.0))
        for i, plane in enumerate(planes):
            gl.glClipPlane(gl.GL_CLIP_PLANE0 + i, plane)
            gl.glEnable(gl.GL_CLIP_PLANE0 + i)
        if blend is not None:
            gl.glEnable(gl.GL_BLEND)
            gl.glBlendColor(0.3, 0.6, 0.2, 0.5)
            gl.glBlendFunc(*(getattr(gl, f) for f in blend))
        if alpha is not None:
            gl.glEnable(gl.GL_ALPHA_TEST)
            gl.glAlphaFunc(getattr(gl, alpha[0]), alpha[1])
        if stipple is not None:
            gl.glEnable(gl.GL_POLYGON_STIPPLE)
            gl.glPolygonStipple(stipple)
        lit(gl)

    program.description = {**lit.description, "fog": fog, "planes": planes, "blend": blend, "alpha": alpha}
    return program


def test_random_mixed_states_match_native():
    rng = np.random.default_rng(SEED)
    with shared_contexts():  # one EGL context for every emulated render (app/context/shared.py)
        fractions = np.array([match(mixed_program(rng), size=(32, 32))[0] for _ in range(STATES)])
    bad = np.nonzero(fractions < 0.995)[0]
    assert not len(bad), f"states {bad.tolist()} match only {fractions[bad].round(4).tolist()}"
