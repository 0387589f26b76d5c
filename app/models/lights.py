"""One GL light source (GL_LIGHT<i>'s parameters, GL 1.x state table 6.12), the one `Light` that the
emulation's light state (app/gl/lighting_state.py), the lighting model (app/oracle/lighting_model.py)
and the scenes use; the ray tracer's lights are points with one colour (`PointLight` in
app/raytrace/scene_file.py).

Positions and spot directions are in eye coordinates, as GL stores them: the modelview current at
the glLight call has already been applied. Frozen: the emulation replaces a light when glLight
changes it (its versions say when, app/gl/lighting_state.py)."""

from __future__ import annotations

from dataclasses import dataclass

WHITE = (1.0, 1.0, 1.0, 1.0)
BLACK = (0.0, 0.0, 0.0, 1.0)


@dataclass(frozen=True)
class Light:
    """GL's defaults for lights 1…7; `Light.gl_default(0)` for light 0's white diffuse and specular."""

    ambient: tuple = BLACK
    diffuse: tuple = BLACK
    specular: tuple = BLACK
    position: tuple = (0.0, 0.0, 1.0, 0.0)  # w = 0: a direction towards the light; w ≠ 0: a point
    spot_direction: tuple = (0.0, 0.0, -1.0)
    spot_exponent: float = 0.0
    spot_cutoff: float = 180.0  # degrees; 180 means no spotlight, else 0…90
    attenuation: tuple = (1.0, 0.0, 0.0)  # constant, linear, quadratic

    @classmethod
    def gl_default(cls, index: int = 0, **changes) -> Light:
        """GL's initial state of GL_LIGHT<index>: light 0 has white diffuse and specular."""
        if index == 0:
            changes = {"diffuse": WHITE, "specular": WHITE, **changes}
        return cls(**changes)

    @property
    def positional(self) -> bool:
        return self.position[3] != 0.0

    @property
    def spot(self) -> bool:
        return self.spot_cutoff != 180.0

    @property
    def attenuated(self) -> bool:
        # Directional lights are never attenuated (the specification's att_i = 1 for w = 0).
        return self.positional and tuple(self.attenuation) != (1.0, 0.0, 0.0)
