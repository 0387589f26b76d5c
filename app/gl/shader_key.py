"""GL state → shader variant, as Mesa's ffvertex_prog.c does it: a frozen key with only the bits that
shape the code, turned into `#define`s for shaders/fixed_function.glsl. Values (colours, positions,
exponents) are uniforms (app/gl/lighting_uniforms.py), so changing them never compiles a program.

The key is built in two steps, and the program cache is keyed by the first one's result:
  `key_inputs(state, shape)`  reads the state: a tuple of plain values (and the lighting part,
                              `lighting_inputs`, which app/gl/program_selection.py keeps per
                              `Lighting.light_version`);
  `key_from_inputs(inputs)`   a pure function of that tuple alone builds the `ShaderKey`.
Since the key is made from nothing but the inputs, the inputs are a complete stamp: a state that
shapes the key has to be read in `key_inputs`, and is then part of the cache's lookup as well.

Key fields (`ShaderKey`):
  lighting          GL_LIGHTING on; when off every lighting field keeps its neutral value
  shading           "flat" | "smooth" | "phong" (glShadeModel, PHONG being the project's own)
  constant_color    unlit and smooth, with each primitive's vertices of one colour (or the colour a
                    uniform): the colour is a flat input, since interpolating equal values gives
                    that value, and llvmpipe then does no per-fragment interpolation for it (8
                    blended full-view quads: 1.62 -> 1.26 ms a frame on one thread, measured)
  lights            the enabled lights' kinds, grouped in KINDS order (e.g. ("directional", "spot"))
  two_side, local_viewer, separate_specular
  specular          "half" (GL's N·H) | "reflect" (the lecture's R·V)
  normals           "as-given" | "normalize" | "rescale"
  color_material    ((face, property), ...) the material properties the current colour replaces
  material_per_vertex   glMaterial was called between glBegin and glEnd: materials are attributes
  color_uniform     the current colour is a uniform (cached meshes) rather than an attribute
  shininess_zero_quirk  Mesa's shininess-0 specialisation (app/oracle/lighting_model.py explains it)
  point_snap        points, placed as GL 1.x places non-sprite points (a size-1 point on a pixel
                    corner, glVertex2i's, would otherwise be a sprite tie between four pixels)
  polygon_lines     quads and polygons in line mode: a geometry stage draws only their own edges
  texture           () with texturing off on every unit (or the bound textures incomplete), else
                    (each unit's (env mode, base internal format, clamp s, clamp t, texgen s, t,
                    normalize) or None, texcoords as uniforms): app/gl/texturing.py
  alpha_test        GL_ALPHA_TEST's comparison ("less", ...; "" when off or GL_ALWAYS)
  polygon_stipple   GL_POLYGON_STIPPLE on filled polygons: a discard where the pattern's bit is 0
  clip_planes       how many GL_CLIP_PLANEi are enabled (their planes are uploaded in plane order)
  fog               GL_FOG's mode, "linear" | "exp" | "exp2", or "" with fog off (app/gl/fog_state.py)
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import NamedTuple

from app.enums import GL, extensions
from app.gl.clip_planes import CLIP_PLANE_CAPS
from app.gl.fog_state import FOG_MODES
from app.gl.lighting import KINDS, lighting_inputs
from app.gl.primitives import POINTS, TRIANGLES
from app.gl.programs import Variant
from app.gl.texturing import texture_defines, texture_field, texture_inputs

PROGRAM_FILE = "fixed_function.glsl"
GL_LIGHTING, GL_FLAT, GL_FOG = GL["GL_LIGHTING"], GL["GL_FLAT"], GL["GL_FOG"]
GL_ALPHA_TEST, GL_ALWAYS = GL["GL_ALPHA_TEST"], GL["GL_ALWAYS"]
GL_POLYGON_STIPPLE, FILLED = GL["GL_POLYGON_STIPPLE"], (GL["GL_FILL"], GL["GL_FILL"])
ALPHA_TESTS = {
    GL[f"GL_{n}"]: n.lower() for n in ("NEVER", "LESS", "EQUAL", "LEQUAL", "GREATER", "NOTEQUAL", "GEQUAL")
}


class DrawShape(NamedTuple):
    """What the draw itself, rather than the GL state, brings to the key."""

    kind: str  # TRIANGLES, LINES or POINTS (app/gl/primitives.py)
    material_per_vertex: bool = False  # the vertices carry materials (glMaterial inside glBegin)
    color_uniform: bool = False  # the current colour comes as a uniform (GLUT meshes)
    polygon_lines: bool = False  # the outline pass of polygons in line mode
    texcoords: bool = False  # the vertices carry texture coordinates (else the current one is a uniform)
    constant_color: bool = False  # each primitive's vertices carry one colour (app/gl/constant_color.py)


@dataclass(frozen=True)
class ShaderKey:
    lighting: bool = False
    shading: str = "smooth"
    constant_color: bool = False
    lights: tuple[str, ...] = ()
    two_side: bool = False
    local_viewer: bool = False
    separate_specular: bool = False
    specular: str = "half"
    normals: str = "as-given"
    color_material: tuple[tuple[str, str], ...] = ()
    material_per_vertex: bool = False
    color_uniform: bool = False
    shininess_zero_quirk: bool = False
    point_snap: bool = False
    polygon_lines: bool = False
    texture: tuple = ()
    fog: str = ""
    alpha_test: str = ""
    clip_planes: int = 0
    polygon_stipple: bool = False

    def defines(self) -> tuple[tuple[str, str], ...]:
        """Only what is on: an absent feature is an absent #define and so no code."""
        out: list[tuple[str, str]] = []
        if self.shading == "flat":
            out.append(("FLAT_SHADING", "1"))
        if self.constant_color:
            out.append(("CONSTANT_COLOR", "1"))
        if self.color_uniform:
            out.append(("COLOR_UNIFORM", "1"))
        if self.point_snap:
            out.append(("POINT_SNAP", "1"))
        if self.polygon_lines:
            out.append(("POLYGON_LINES", "1"))
        out += texture_defines(self.texture)
        if self.fog:
            out += [("FOG", "1"), (f"FOG_{self.fog.upper()}", "1")]
        if self.polygon_stipple:
            out.append(("POLYGON_STIPPLE", "1"))
        if self.clip_planes:
            out.append(("CLIP_PLANES", str(self.clip_planes)))
        if self.alpha_test:
            out += [("ALPHA_TEST", "1"), (f"ALPHA_{self.alpha_test.upper()}", "1")]
        if not self.lighting:
            return tuple(out)
        out.append(("LIGHTING", "1"))
        if self.shading == "phong":
            out.append(("PHONG_SHADING", "1"))
        for kind in KINDS:
            count = self.lights.count(kind)
            if count:
                out.append((f"LIGHTS_{kind.upper()}", str(count)))
        flags = {
            "TWO_SIDE": self.two_side,
            "LOCAL_VIEWER": self.local_viewer,
            "SEPARATE_SPECULAR": self.separate_specular,
            "SPECULAR_REFLECT": self.specular == "reflect",
            "NORMALIZE": self.normals == "normalize",
            "RESCALE_NORMAL": self.normals == "rescale",
            "MATERIAL_PER_VERTEX": self.material_per_vertex,
            "SHININESS_ZERO_QUIRK": self.shininess_zero_quirk,
        }
        out += [(name, "1") for name, on in flags.items() if on]
        out += [
            (f"COLOR_MATERIAL_{face.upper()}_{prop.upper()}", "true") for face, prop in self.color_material
        ]
        return tuple(out)

    def variant(self) -> Variant:
        return Variant(PROGRAM_FILE, self.defines(), geometry=self.polygon_lines)


def key_inputs(state, shape: DrawShape, lighting_part=None) -> tuple:
    """Everything the key is made of, read from the state: (shape, shade model, lighting part or None,
    front and back shininess is 0, texture part or None, fog mode or 0, alpha test function or
    GL_ALWAYS, the number of enabled clip planes, polygon stipple on filled polygons).
    `lighting_part` is `lighting_inputs(state)` where the caller keeps it (it is computed here
    otherwise)."""
    texture = texture_inputs(state)
    fog = state.fog.mode if GL_FOG in state.enabled else 0
    enabled = state.enabled
    alpha = state.fragment.alpha_func if GL_ALPHA_TEST in enabled else GL_ALWAYS
    stipple = (
        GL_POLYGON_STIPPLE in enabled
        and shape.kind == TRIANGLES
        and not shape.polygon_lines
        and state.polygon_mode == FILLED
    )
    fragment = (texture, fog, alpha, len(enabled.intersection(CLIP_PLANE_CAPS)), stipple)
    if GL_LIGHTING not in enabled:
        return (shape, state.shade_model, None, False, False, *fragment)
    lit = state.lighting
    if lighting_part is None:
        lighting_part = lighting_inputs(state)
    shininess_zero = (lit.front.shininess == 0.0, lit.back.shininess == 0.0)
    return (shape, state.shade_model, lighting_part, *shininess_zero, *fragment)


@lru_cache(maxsize=1024)
def key_from_inputs(inputs: tuple) -> ShaderKey:
    """The key from `key_inputs`' tuple and nothing else."""
    shape, shade_model, lighting_part, front_shininess_zero, back_shininess_zero, *fragment = inputs
    texture, fog, alpha, planes, stipple = fragment
    shading = "flat" if shade_model == GL_FLAT else "phong" if shade_model == extensions.PHONG else "smooth"
    common = {
        "color_uniform": shape.color_uniform,
        "point_snap": shape.kind == POINTS,
        "polygon_lines": shape.polygon_lines,
        "texture": texture_field(texture, shape.texcoords),
        "fog": FOG_MODES.get(fog, ""),
        "alpha_test": ALPHA_TESTS.get(alpha, ""),
        "clip_planes": planes,
        "polygon_stipple": stipple,
    }
    if lighting_part is None:
        shading = "smooth" if shading == "phong" else shading
        constant = shading == "smooth" and (shape.constant_color or shape.color_uniform)
        return ShaderKey(shading=shading, constant_color=constant, **common)
    lights, two_side, local_viewer, separate_specular, specular, normals, tracked = lighting_part
    quirk = (
        not shape.material_per_vertex
        and front_shininess_zero
        and (not two_side or back_shininess_zero)
        and any(kind != "directional" and kind != "point" for kind in lights)
    )
    return ShaderKey(
        lighting=True,
        shading=shading,
        lights=lights,
        two_side=two_side,
        local_viewer=local_viewer,
        separate_specular=separate_specular,
        specular=specular,
        normals=normals,
        color_material=tracked,
        material_per_vertex=shape.material_per_vertex,
        shininess_zero_quirk=quirk,
        **common,
    )


def shader_key(state, shape: DrawShape) -> ShaderKey:
    """The key of the program that draws `shape` in `state`."""
    return key_from_inputs(key_inputs(state, shape))
