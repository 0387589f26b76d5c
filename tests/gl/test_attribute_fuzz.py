"""Seeded random sequences of glPushAttrib (random groups), random state changes and glPopAttrib,
nested up to the stack's depth, run by the emulation and by Mesa: afterwards every query
(tests/gl/test_state_queries.py's table) must equal Mesa's.

Two of Mesa 22.3's bugs are kept out of the sequences, as tests/gl/test_attribute_stacks.py pins
them: GL_ENABLE_BIT is pushed only with GL_LIGHTING_BIT (Mesa restores the lights' enables only
with the latter), and the current colour is never changed (Mesa gives a colour set inside a push
back after the pop). Colour material is left off: its lazy tracking is the lighting's own
subject (tests/gl/test_lighting_states.py)."""

from __future__ import annotations

import numpy as np

from tests.fuzz_cases import tried
from tests.gl import attribute_scene as scene
from tests.gl.test_state_queries import differences, queries

SEQUENCES = 30
SEED = 20261217
GROUPS = (
    "GL_CURRENT_BIT", "GL_POINT_BIT", "GL_LINE_BIT", "GL_POLYGON_BIT", "GL_POLYGON_STIPPLE_BIT",
    "GL_PIXEL_MODE_BIT", "GL_LIGHTING_BIT", "GL_FOG_BIT", "GL_DEPTH_BUFFER_BIT",
    "GL_STENCIL_BUFFER_BIT", "GL_VIEWPORT_BIT", "GL_TRANSFORM_BIT", "GL_ENABLE_BIT",
    "GL_COLOR_BUFFER_BIT", "GL_HINT_BIT", "GL_LIST_BIT", "GL_TEXTURE_BIT", "GL_SCISSOR_BIT",
)  # fmt: skip
CAPS = (
    "GL_LIGHTING", "GL_LIGHT0", "GL_LIGHT2", "GL_DEPTH_TEST", "GL_CULL_FACE", "GL_FOG", "GL_BLEND",
    "GL_ALPHA_TEST", "GL_STENCIL_TEST", "GL_SCISSOR_TEST", "GL_TEXTURE_2D", "GL_TEXTURE_GEN_S",
    "GL_CLIP_PLANE1", "GL_NORMALIZE", "GL_POLYGON_OFFSET_LINE", "GL_COLOR_LOGIC_OP", "GL_DITHER",
)  # fmt: skip


def _change(rng: np.random.Generator):
    """One random state change, as a function of the namespace."""
    v = [float(x) for x in rng.uniform(0.05, 0.95, 4)]
    k = int(rng.integers(0, 1 << 30))
    pick = int(rng.integers(0, 20))
    if pick == 0:
        cap = CAPS[k % len(CAPS)]
        return lambda gl: (gl.glEnable if k % 2 else gl.glDisable)(getattr(gl, cap))
    if pick == 1:
        return lambda gl: gl.glPointSize(1.0 + 8 * v[0])
    if pick == 2:
        return lambda gl: gl.glLineWidth(1.0 + 4 * v[1])
    if pick == 3:
        mode = ("GL_LINEAR", "GL_EXP", "GL_EXP2")[k % 3]
        return lambda gl: (gl.glFogi(gl.GL_FOG_MODE, getattr(gl, mode)), gl.glFogf(gl.GL_FOG_START, v[0]),
                           gl.glFogf(gl.GL_FOG_DENSITY, v[1]), gl.glFogfv(gl.GL_FOG_COLOR, v))  # fmt: skip
    if pick == 4:
        light = ("GL_LIGHT0", "GL_LIGHT2")[k % 2]
        return lambda gl: (gl.glLightfv(getattr(gl, light), gl.GL_DIFFUSE, v),
                           gl.glLightfv(getattr(gl, light), gl.GL_POSITION, (v[0], v[1], 1.0, k % 2)))  # fmt: skip
    if pick == 5:
        return lambda gl: (gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 100 * v[2]),
                           gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, v), gl.glShadeModel(
                               gl.GL_FLAT if k % 2 else gl.GL_SMOOTH))  # fmt: skip
    if pick == 6:
        func = ("GL_LESS", "GL_GREATER", "GL_LEQUAL", "GL_ALWAYS")[k % 4]
        return lambda gl: (gl.glDepthFunc(getattr(gl, func)), gl.glDepthMask(k % 2), gl.glClearDepth(v[3]))
    if pick == 7:
        return lambda gl: (gl.glStencilFunc(gl.GL_NOTEQUAL, k % 256, k % 255), gl.glStencilMask(k % 253),
                           gl.glStencilOp(gl.GL_INCR, gl.GL_KEEP, gl.GL_INVERT), gl.glClearStencil(k % 7))  # fmt: skip
    if pick == 8:
        return lambda gl: gl.glViewport(k % 5, k % 3, 10 + k % 13, 8 + k % 11)
    if pick == 9:
        return lambda gl: (gl.glDepthRange(v[0], v[1]), gl.glScissor(k % 4, 1, 5 + k % 9, 6))
    if pick == 10:
        return lambda gl: (gl.glPixelZoom(1 + v[0], 2 - v[1]), gl.glListBase(k % 100))
    if pick == 11:
        hint = ("GL_FOG_HINT", "GL_PERSPECTIVE_CORRECTION_HINT", "GL_LINE_SMOOTH_HINT")[k % 3]
        return lambda gl: gl.glHint(getattr(gl, hint), gl.GL_NICEST if k % 2 else gl.GL_FASTEST)
    if pick == 12:
        return lambda gl: (gl.glBindTexture(gl.GL_TEXTURE_2D, 1 + k % 2),
                           gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER,
                                              gl.GL_LINEAR if k % 3 else gl.GL_NEAREST))  # fmt: skip
    if pick == 13:
        mode = ("GL_MODULATE", "GL_REPLACE", "GL_DECAL", "GL_BLEND", "GL_ADD")[k % 5]
        return lambda gl: (gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, getattr(gl, mode)),
                           gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, v),
                           gl.glTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE, v))  # fmt: skip
    if pick == 14:
        return lambda gl: (gl.glClipPlane(gl.GL_CLIP_PLANE1, v),
                           gl.glMatrixMode(gl.GL_PROJECTION if k % 2 else gl.GL_MODELVIEW))  # fmt: skip
    if pick == 15:
        return lambda gl: (gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE if k % 2 else gl.GL_POINT),
                           gl.glCullFace(gl.GL_FRONT_AND_BACK), gl.glFrontFace(gl.GL_CW),
                           gl.glPolygonOffset(v[0], -v[1]))  # fmt: skip
    if pick == 16:
        return lambda gl: gl.glPolygonStipple(bytes((k + i) % 256 for i in range(128)))
    if pick == 17:
        return lambda gl: (gl.glClearColor(*v), gl.glColorMask(k % 2, 1, 0, 1),
                           gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA),
                           gl.glBlendColor(*v), gl.glAlphaFunc(gl.GL_LESS, v[2]))  # fmt: skip
    if pick == 18:
        return lambda gl: (
            gl.glLogicOp(gl.GL_XOR if k % 2 else gl.GL_AND),
            gl.glBlendEquation(gl.GL_FUNC_SUBTRACT),
        )
    # Unlit and without texgen: GL lights the raster colour and generates its texture coordinate,
    # which the emulation refuses to answer.
    return lambda gl: (gl.glDisable(gl.GL_LIGHTING), gl.glDisable(gl.GL_TEXTURE_GEN_S),
                       gl.glRasterPos2f(v[0] - 0.5, v[1] - 0.5))  # fmt: skip


def random_sequence(rng: np.random.Generator):
    """(operations, description): pushes of 1–3 random groups, changes and pops, the stack never
    past 16 and left with some entries on it now and then."""
    operations, description, depth = [], [], 0
    for _ in range(int(rng.integers(6, 20))):
        roll = rng.random()
        if roll < 0.3 and depth < 16:
            names = {str(n) for n in rng.choice(GROUPS, int(rng.integers(1, 4)), replace=False)}
            if "GL_ENABLE_BIT" in names:
                names.add("GL_LIGHTING_BIT")
            mask_names = sorted(names)
            operations.append(lambda gl, m=mask_names: gl.glPushAttrib(_mask(gl, m)))
            description.append(f"push {'|'.join(mask_names)}")
            depth += 1
        elif roll < 0.5 and depth:
            operations.append(lambda gl: gl.glPopAttrib())
            description.append("pop")
            depth -= 1
        else:
            operations.append(_change(rng))
            description.append("change")
    return operations, description


def _mask(gl, names) -> int:
    mask = 0
    for name in names:
        mask |= getattr(gl, name)
    return mask


def test_random_push_change_pop_sequences_answer_as_mesa():
    rng = np.random.default_rng(SEED)
    failures = []
    for index in range(SEQUENCES):
        operations, description = random_sequence(rng)

        def program(gl, operations=operations):
            scene.base(gl)
            for operation in operations:
                operation(gl)

        tried("attribute stack sequences")
        wrong = differences(queries(program, (24, 16)), queries(program, (24, 16), "native"))
        if wrong:
            failures.append(f"sequence {index} ({', '.join(description)}):\n  " + "\n  ".join(wrong[:6]))
    assert not failures, "\n".join(failures)
