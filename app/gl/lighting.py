"""What of the lighting state shapes a shader variant: the enabled lights' kinds in their upload order,
the light model's switches, the normal handling and the colour-material tracking. The key itself
is app/gl/shader_key.py's; the values behind it are uniforms (app/gl/lighting_uniforms.py).

`lighting_inputs` reads only `Lighting` and the lighting capabilities (GL_LIGHTING, the lights,
GL_NORMALIZE, GL_RESCALE_NORMAL, GL_COLOR_MATERIAL), and every change of those bumps
`Lighting.light_version` (app/gl/lighting_state.py `touch`, app/gl/state_calls.py), so its result
can be kept per version (app/gl/program_selection.py does)."""

from __future__ import annotations

from app.enums import GL
from app.gl.lighting_state import COLOR_MATERIAL_PROPERTIES
from app.models.lights import Light

# Light kinds in the order their uniforms are uploaded; each is a `LIGHTS_<KIND>` count.
KINDS = ("directional", "directional_spot", "point", "point_attenuated", "spot", "spot_attenuated")
LIGHT_ENUMS = tuple(GL["GL_LIGHT0"] + i for i in range(8))
FACES = {GL["GL_FRONT"]: ("front",), GL["GL_BACK"]: ("back",), GL["GL_FRONT_AND_BACK"]: ("front", "back")}
LIGHTING_CAPABILITIES = frozenset(
    {GL["GL_LIGHTING"], *LIGHT_ENUMS, GL["GL_NORMALIZE"], GL["GL_RESCALE_NORMAL"], GL["GL_COLOR_MATERIAL"]}
)


def light_kind(light: Light) -> str:
    if not light.positional:
        return "directional_spot" if light.spot else "directional"
    base = "spot" if light.spot else "point"
    return base + "_attenuated" if light.attenuated else base


def enabled_lights(state) -> list[Light]:
    """The enabled lights grouped by kind (stable within a kind): the order of `u_light`."""
    lights = [
        light for enum, light in zip(LIGHT_ENUMS, state.lighting.lights, strict=True) if enum in state.enabled
    ]
    return sorted(lights, key=lambda light: KINDS.index(light_kind(light)))


def lighting_inputs(state) -> tuple:
    """(light kinds, two-sided, local viewer, separate specular, specular form, normals, tracked
    colour-material properties): the lighting part of the shader key's inputs."""
    lit = state.lighting
    enabled = state.enabled
    if GL["GL_NORMALIZE"] in enabled:
        normals = "normalize"
    elif GL["GL_RESCALE_NORMAL"] in enabled:
        normals = "rescale"
    else:
        normals = "as-given"
    tracked: tuple[tuple[str, str], ...] = ()
    if GL["GL_COLOR_MATERIAL"] in enabled:
        tracked = tuple(
            (face, prop)
            for face in FACES[lit.color_material_face]
            for prop in COLOR_MATERIAL_PROPERTIES[lit.color_material_mode]
            if face == "front" or lit.two_side
        )
    lights = tuple(light_kind(light) for light in enabled_lights(state))
    return (
        lights,
        lit.two_side,
        lit.local_viewer,
        lit.separate_specular,
        lit.specular_form,
        normals,
        tracked,
    )
