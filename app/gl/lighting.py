"""GL state → shader variant, as Mesa's ffvertex_prog.c does it: a frozen key with only the bits that
shape the code, turned into `#define`s for shaders/fixed_function.glsl. Values (colours, positions,
exponents) are uniforms (app/gl/lighting_uniforms.py), so changing them never compiles a program.

Key fields (`ShaderKey`):
  lighting          GL_LIGHTING on; when off every lighting field keeps its neutral value
  shading           "flat" | "smooth" | "phong" (glShadeModel, PHONG being the project's own)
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
"""

from __future__ import annotations

from dataclasses import dataclass

from app.enums import GL, extensions
from app.gl.lighting_state import LightSource
from app.gl.programs import Variant

PROGRAM_FILE = "fixed_function.glsl"
# Light kinds in the order their uniforms are uploaded; each is a `LIGHTS_<KIND>` count.
KINDS = ("directional", "directional_spot", "point", "point_attenuated", "spot", "spot_attenuated")
LIGHT_ENUMS = tuple(GL["GL_LIGHT0"] + i for i in range(8))
COLOR_MATERIAL_PROPERTIES = {
    GL["GL_AMBIENT"]: ("ambient",),
    GL["GL_DIFFUSE"]: ("diffuse",),
    GL["GL_SPECULAR"]: ("specular",),
    GL["GL_EMISSION"]: ("emission",),
    GL["GL_AMBIENT_AND_DIFFUSE"]: ("ambient", "diffuse"),
}
FACES = {GL["GL_FRONT"]: ("front",), GL["GL_BACK"]: ("back",), GL["GL_FRONT_AND_BACK"]: ("front", "back")}


def light_kind(light: LightSource) -> str:
    if not light.positional:
        return "directional_spot" if light.spot else "directional"
    base = "spot" if light.spot else "point"
    return base + "_attenuated" if light.attenuated else base


@dataclass(frozen=True)
class ShaderKey:
    lighting: bool = False
    shading: str = "smooth"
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

    def defines(self) -> tuple[tuple[str, str], ...]:
        """Only what is on: an absent feature is an absent #define and so no code."""
        out: list[tuple[str, str]] = []
        if self.shading == "flat":
            out.append(("FLAT_SHADING", "1"))
        if self.color_uniform:
            out.append(("COLOR_UNIFORM", "1"))
        if self.point_snap:
            out.append(("POINT_SNAP", "1"))
        if self.polygon_lines:
            out.append(("POLYGON_LINES", "1"))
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


def enabled_lights(state) -> list[LightSource]:
    """The enabled lights grouped by kind (stable within a kind): the order of `u_light`."""
    lights = [
        light for enum, light in zip(LIGHT_ENUMS, state.lighting.lights, strict=True) if enum in state.enabled
    ]
    return sorted(lights, key=lambda light: KINDS.index(light_kind(light)))


def shader_key(state, material_per_vertex=False, color_uniform=False, points=False) -> ShaderKey:
    shade_model = state.shade_model
    shading = (
        "flat" if shade_model == GL["GL_FLAT"] else "phong" if shade_model == extensions.PHONG else "smooth"
    )
    point_snap = points
    if GL["GL_LIGHTING"] not in state.enabled:
        shading = "smooth" if shading == "phong" else shading
        return ShaderKey(shading=shading, color_uniform=color_uniform, point_snap=point_snap)
    lit = state.lighting
    lights = tuple(light_kind(light) for light in enabled_lights(state))
    if GL["GL_NORMALIZE"] in state.enabled:
        normals = "normalize"
    elif GL["GL_RESCALE_NORMAL"] in state.enabled:
        normals = "rescale"
    else:
        normals = "as-given"
    tracked: tuple[tuple[str, str], ...] = ()
    if GL["GL_COLOR_MATERIAL"] in state.enabled:
        tracked = tuple(
            (face, prop)
            for face in FACES[lit.color_material_face]
            for prop in COLOR_MATERIAL_PROPERTIES[lit.color_material_mode]
            if face == "front" or lit.two_side
        )
    quirk = (
        not material_per_vertex
        and lit.front.shininess == 0.0
        and (not lit.two_side or lit.back.shininess == 0.0)
        and any(kind != "directional" and kind != "point" for kind in lights)
    )
    return ShaderKey(
        lighting=True,
        shading=shading,
        lights=lights,
        two_side=lit.two_side,
        local_viewer=lit.local_viewer,
        separate_specular=lit.separate_specular,
        specular=lit.specular_form,
        normals=normals,
        color_material=tracked,
        material_per_vertex=material_per_vertex,
        color_uniform=color_uniform,
        shininess_zero_quirk=quirk,
        point_snap=point_snap,
    )
