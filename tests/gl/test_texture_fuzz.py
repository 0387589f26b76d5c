"""Seeded random texture states — small random images in every base format, the min and mag
filters (mipmapped through gluBuild2DMipmaps), the wraps, the env modes, texgen and the texture
matrix — on top of the fragment fuzz's random lighting, fog, clip planes, blending, alpha test and
stipple (tests/gl/test_fragment_fuzz.py), drawn on a sphere with texture coordinates by the emulation
and by Mesa: every state must agree on at least 99.5% of pixels within 2/255.

Combinations the emulation refuses by name (app/gl/texturing.py: GL_CLAMP with different min and mag
filters, GL_DECAL on a texture without colour, the sphere map under GL_RESCALE_NORMAL) are not drawn:
their refusal has its own tests in tests/gl/test_textures.py."""

from __future__ import annotations

import math

import numpy as np
from fuzz_cases import tried

from app.context.shared import shared_contexts
from tests.gl.test_fragment_fuzz import mixed_program
from tests.lighting_harness import match

STATES = 80
SEED = 20261218
FORMATS = {"GL_RGB": 3, "GL_RGBA": 4, "GL_LUMINANCE": 1, "GL_LUMINANCE_ALPHA": 2, "GL_ALPHA": 1}
MIN_FILTERS = (
    "GL_NEAREST",
    "GL_LINEAR",
    "GL_NEAREST_MIPMAP_NEAREST",
    "GL_LINEAR_MIPMAP_NEAREST",
    "GL_NEAREST_MIPMAP_LINEAR",
    "GL_LINEAR_MIPMAP_LINEAR",
)
WRAPS = ("GL_REPEAT", "GL_CLAMP", "GL_CLAMP_TO_EDGE")
ENV_MODES = ("GL_MODULATE", "GL_DECAL", "GL_REPLACE", "GL_BLEND", "GL_ADD")
TEXGEN = ("GL_OBJECT_LINEAR", "GL_EYE_LINEAR", "GL_SPHERE_MAP")


def textured_sphere(repeats: tuple[float, float], offset: tuple[float, float]):
    """The harness's quad-strip sphere (tests/lighting_harness.py) with glTexCoord2f before each
    vertex: longitude and latitude times `repeats`, shifted by `offset` (below 0 and above 1 too,
    so the wraps show)."""

    def draw(gl, radius, slices, stacks) -> None:
        for i in range(stacks):
            lat0 = math.pi * (-0.5 + i / stacks)
            lat1 = math.pi * (-0.5 + (i + 1) / stacks)
            gl.glBegin(gl.GL_QUAD_STRIP)
            for j in range(slices + 1):
                lon = 2 * math.pi * j / slices
                for k, lat in ((i + 1, lat1), (i, lat0)):
                    x, y, z = math.cos(lat) * math.cos(lon), math.cos(lat) * math.sin(lon), math.sin(lat)
                    gl.glTexCoord2f(repeats[0] * j / slices + offset[0], repeats[1] * k / stacks + offset[1])
                    gl.glNormal3f(x, y, z)
                    gl.glVertex3f(radius * x, radius * y, radius * z)
            gl.glEnd()

    return draw


def random_texture(rng: np.random.Generator) -> dict:
    fmt = str(rng.choice(list(FORMATS)))
    width, height = (int(2 ** rng.integers(0, 4)) for _ in range(2))
    mag_filter = str(rng.choice(["GL_NEAREST", "GL_LINEAR"]))
    min_filter = mag_filter if rng.random() < 0.35 else str(rng.choice(MIN_FILTERS))
    wraps = [str(w) for w in rng.choice(WRAPS, 2)]
    if "GL_CLAMP" in wraps and min_filter != mag_filter:  # refused by name (app/gl/texturing.py)
        wraps = ["GL_CLAMP_TO_EDGE" if w == "GL_CLAMP" else w for w in wraps]
    env = str(rng.choice(ENV_MODES))
    if env == "GL_DECAL" and fmt not in ("GL_RGB", "GL_RGBA"):  # undefined in GL, refused by name
        env = "GL_MODULATE"
    texgen = [str(m) for m in rng.choice(TEXGEN, 2)] if rng.random() < 0.3 else None
    return {
        "format": fmt,
        "size": (width, height),
        "texels": rng.integers(0, 256, width * height * FORMATS[fmt], dtype=np.uint8).tobytes(),
        "min": min_filter,
        "mag": mag_filter,
        "wrap": wraps,
        "env": env,
        "env_color": tuple(float(v) for v in rng.uniform(0, 1, 4)),
        "texgen": texgen,
        "planes": [tuple(float(v) for v in rng.uniform(-1.5, 1.5, 4)) for _ in range(2)],
        "matrix": (float(rng.uniform(0, 90)), float(rng.uniform(0.5, 2.0))) if rng.random() < 0.3 else None,
        "repeats": tuple(float(v) for v in rng.uniform(0.5, 3.0, 2)),
        "offset": tuple(float(v) for v in rng.uniform(-0.5, 0.5, 2)),
    }


def textured_program(rng: np.random.Generator):
    texture = random_texture(rng)
    lit = mixed_program(rng, textured_sphere(texture["repeats"], texture["offset"]))
    if texture["texgen"] and "GL_SPHERE_MAP" in texture["texgen"]:
        if lit.description["options"]["normals"] == "GL_RESCALE_NORMAL":  # refused by name
            texture["texgen"] = ["GL_OBJECT_LINEAR" if m == "GL_SPHERE_MAP" else m for m in texture["texgen"]]

    def program(gl):
        fmt = getattr(gl, texture["format"])
        width, height = texture["size"]
        gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        if "MIPMAP" in texture["min"]:
            gl.gluBuild2DMipmaps(
                gl.GL_TEXTURE_2D, fmt, width, height, fmt, gl.GL_UNSIGNED_BYTE, texture["texels"]
            )
        else:
            gl.glTexImage2D(
                gl.GL_TEXTURE_2D, 0, fmt, width, height, 0, fmt, gl.GL_UNSIGNED_BYTE, texture["texels"]
            )
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, getattr(gl, texture["min"]))
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, getattr(gl, texture["mag"]))
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, getattr(gl, texture["wrap"][0]))
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_T, getattr(gl, texture["wrap"][1]))
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, getattr(gl, texture["env"]))
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, texture["env_color"])
        if texture["texgen"]:
            for coord, cap, mode, plane in zip(
                (gl.GL_S, gl.GL_T),
                (gl.GL_TEXTURE_GEN_S, gl.GL_TEXTURE_GEN_T),
                texture["texgen"],
                texture["planes"],
                strict=True,
            ):
                gl.glTexGeni(coord, gl.GL_TEXTURE_GEN_MODE, getattr(gl, mode))
                if mode == "GL_OBJECT_LINEAR":
                    gl.glTexGenfv(coord, gl.GL_OBJECT_PLANE, plane)
                elif mode == "GL_EYE_LINEAR":
                    gl.glTexGenfv(coord, gl.GL_EYE_PLANE, plane)
                gl.glEnable(cap)
        if texture["matrix"]:
            angle, scale = texture["matrix"]
            gl.glMatrixMode(gl.GL_TEXTURE)
            gl.glRotatef(angle, 0.0, 0.0, 1.0)
            gl.glScalef(scale, scale, 1.0)
            gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glEnable(gl.GL_TEXTURE_2D)
        lit(gl)

    program.description = {**lit.description, "texture": {k: v for k, v in texture.items() if k != "texels"}}
    return program


def lod_dependent(texture: dict) -> bool:
    """Whether a pixel's texel depends on its level of detail: mipmaps, or a min filter other than
    the mag filter (GL switches between them at λ = 0 or 0.5)."""
    return texture["min"] != texture["mag"]


def test_random_textured_states_match_native():
    """Every state matches Mesa on ≥ 99.5% of pixels, those whose filtering depends on the level of
    detail too (mipmaps, or min ≠ mag filter): pixels whose texture coordinates change fast (a
    sphere's silhouette, the inside seen through a clip plane) take Mesa's λ through the TEXTURE_LOD
    correction (`test_the_lod_correction_is_for_the_buffer_orientation`; before it, 14 of 125 such
    states fell below 99.5%, the worst 97.75%)."""
    rng = np.random.default_rng(SEED)
    exact_class, lod_class = [], []
    with shared_contexts():  # one EGL context for every emulated render (app/context/shared.py)
        for _ in range(STATES):
            program = textured_program(rng)
            texture = program.description["texture"]
            fraction = match(program, size=(32, 32))[0]
            (lod_class if lod_dependent(texture) else exact_class).append((fraction, texture))
            tried("texture states")
    print(f"texture fuzz: {len(exact_class)} LOD-free and {len(lod_class)} LOD-dependent states")
    bad = [(f, t) for f, t in exact_class + lod_class if f < 0.995]
    assert not bad, "\n".join(f"match {f:.4f}, texture {t}" for f, t in bad)
    assert len(exact_class) >= 10 and len(lod_class) >= 20  # both classes are really tried


def test_the_lod_correction_is_for_the_buffer_orientation():
    """Mesa's window-system buffer is upside down to the emulation's framebuffer object, so each
    2 × 2 quad takes its derivatives from the other row; the TEXTURE_LOD block moves the emulation's
    level of detail onto Mesa's (shaders/fixed_function.glsl). Drawn upright, a mipmapped sphere is
    then Mesa's picture exactly; drawn upside down (the projection flipped, the picture read back
    flipped) the correction is on the wrong rows and the silhouette differs."""
    texels = np.random.default_rng(1).integers(0, 256, 64, dtype=np.uint8).tobytes()

    def program(flip: bool):
        def draw(gl):
            gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
            gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
            gl.gluBuild2DMipmaps(
                gl.GL_TEXTURE_2D, gl.GL_LUMINANCE, 8, 8, gl.GL_LUMINANCE, gl.GL_UNSIGNED_BYTE, texels
            )
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR_MIPMAP_LINEAR)
            gl.glEnable(gl.GL_TEXTURE_2D)
            gl.glMatrixMode(gl.GL_PROJECTION)
            gl.glLoadIdentity()
            if flip:
                gl.glScalef(1.0, -1.0, 1.0)
                gl.glFrontFace(gl.GL_CW)
            gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 20.0)
            gl.glMatrixMode(gl.GL_MODELVIEW)
            gl.glTranslatef(0.0, 0.0, -4.0)
            gl.glRotatef(40.0, 1.0, 0.0, 0.0)
            textured_sphere((2.0, 2.0), (0.0, 0.0))(gl, 1.0, 12, 10)

        return draw

    from tests.lighting_harness import render

    native = render(program(False), (32, 32), "native")
    upright = render(program(False), (32, 32))
    flipped = render(program(True), (32, 32))[::-1]
    assert np.array_equal(upright, native)
    assert not np.array_equal(flipped, native)
