"""The lighting state of GL 1.x (state tables 6.11–6.13): eight lights, front and back material,
the light model and colour material, with the specification's initial values.

Light positions and spot directions are stored in eye coordinates, as GL stores them: the
modelview matrix current at the glLight call has already been applied. The versions bump on
change so that draws rebuild keys and re-upload uniforms only when something they read changed.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from app.enums import GL
from app.models.lights import Light
from app.models.materials import MaterialState

MAX_LIGHTS = 8
WHITE = (1.0, 1.0, 1.0, 1.0)
BLACK = (0.0, 0.0, 0.0, 1.0)
# The order of a material's properties in uniforms and per-vertex attributes.
MATERIAL_PROPERTIES = ("ambient", "diffuse", "specular", "emission")
# glColorMaterial's mode -> the material properties the current colour replaces.
COLOR_MATERIAL_PROPERTIES = {
    GL["GL_AMBIENT"]: ("ambient",),
    GL["GL_DIFFUSE"]: ("diffuse",),
    GL["GL_SPECULAR"]: ("specular",),
    GL["GL_EMISSION"]: ("emission",),
    GL["GL_AMBIENT_AND_DIFFUSE"]: ("ambient", "diffuse"),
}


@dataclass
class Lighting:
    lights: list[Light] = field(default_factory=lambda: [Light.gl_default(i) for i in range(MAX_LIGHTS)])
    front: MaterialState = field(default_factory=MaterialState)
    back: MaterialState = field(default_factory=MaterialState)
    model_ambient: tuple = (0.2, 0.2, 0.2, 1.0)
    local_viewer: bool = False
    two_side: bool = False
    separate_specular: bool = False
    specular_form: str = "half"  # "half" (GL's N·H) or "reflect" (the lecture's R·V)
    color_material_face: int = GL["GL_FRONT_AND_BACK"]
    color_material_mode: int = GL["GL_AMBIENT_AND_DIFFUSE"]
    version: int = 0  # any change
    light_version: int = 0  # lights, light model, enables: the shader key and the light block
    material_version: int = 0  # the front and back materials: the material block

    def touch(self) -> None:
        """Something changed (anything: every derived value is rebuilt)."""
        self.version += 1
        self.light_version += 1
        self.material_version += 1

    def touch_material(self) -> None:
        """Only a material value changed: the shader key and the light block stand."""
        self.version += 1
        self.material_version += 1

    def materials(self, face: int) -> list[MaterialState]:
        if face == GL["GL_FRONT"]:
            return [self.front]
        if face == GL["GL_BACK"]:
            return [self.back]
        return [self.front, self.back]

    def take_tracked_color(self, color: tuple) -> None:
        """GL_COLOR_MATERIAL kept lazily: while it is on, the tracked properties *are* the current
        colour (the shader reads the vertex colour); they catch up with `color` only where GL would
        let anyone see it — glGetMaterial, disabling it, or changing glColorMaterial."""
        for material in self.materials(self.color_material_face):
            for name in COLOR_MATERIAL_PROPERTIES[self.color_material_mode]:
                setattr(material, name, tuple(color))
        self.touch_material()
