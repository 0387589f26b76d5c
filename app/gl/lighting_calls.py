"""glLight, glMaterial, glLightModel, glColorMaterial and their glGet queries (GL 1.x §2.14).

Positions and spot directions are transformed by the modelview matrix current at the call and
stored in eye coordinates, as GL specifies. Material changes between glBegin and glEnd are legal
and travel with the vertices (app/gl/assembly.py, `before_material_change`).

GL_COLOR_MATERIAL is kept lazily (app/gl/lighting_state.py, `Lighting.take_tracked_color`).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from app.enums import GL, extensions
from app.gl.commands import IMMEDIATE, command, unsupported
from app.gl.lighting import COLOR_MATERIAL_PROPERTIES, LIGHT_ENUMS

COLORS = {GL["GL_AMBIENT"]: "ambient", GL["GL_DIFFUSE"]: "diffuse", GL["GL_SPECULAR"]: "specular"}
MATERIAL_COLORS = {**COLORS, GL["GL_EMISSION"]: "emission"}
FACES = (GL["GL_FRONT"], GL["GL_BACK"], GL["GL_FRONT_AND_BACK"])
ATTENUATIONS = {
    GL["GL_CONSTANT_ATTENUATION"]: 0,
    GL["GL_LINEAR_ATTENUATION"]: 1,
    GL["GL_QUADRATIC_ATTENUATION"]: 2,
}
SCALAR_LIGHT = (GL["GL_SPOT_EXPONENT"], GL["GL_SPOT_CUTOFF"], *ATTENUATIONS)


def _floats(params, n: int) -> tuple[float, ...]:
    if type(params) in (tuple, list) and len(params) >= n:  # the common spelling, without numpy
        try:
            return tuple(float(v) for v in params[:n])
        except TypeError:
            pass  # nested sequences: numpy flattens them below
    values = np.asarray(params, dtype=np.float64).reshape(-1)
    if values.size < n:
        raise TypeError(f"{n} values needed, got {values.size}")
    return tuple(float(v) for v in values[:n])


class LightingCalls:
    # --- glLight -----------------------------------------------------------------------
    @command()
    def glLightfv(self, light, pname, params) -> None:
        if light not in LIGHT_ENUMS:
            return self.errors.record("GL_INVALID_ENUM", f"glLight light {light}")
        index = light - GL["GL_LIGHT0"]
        if pname in COLORS:
            self._set_light(index, **{COLORS[pname]: _floats(params, 4)})
        elif pname == GL["GL_POSITION"]:
            eye = self.state.modelview.top @ np.array(_floats(params, 4))
            self._set_light(index, position=tuple(float(v) for v in eye))
        elif pname == GL["GL_SPOT_DIRECTION"]:
            eye = self.state.modelview.top[:3, :3] @ np.array(_floats(params, 3))
            self._set_light(index, spot_direction=tuple(float(v) for v in eye))
        elif pname in SCALAR_LIGHT:
            self._light_scalar(index, pname, _floats(params, 1)[0])
        else:
            self.errors.record("GL_INVALID_ENUM", f"glLight pname {pname}")

    def _set_light(self, index: int, **changes) -> None:
        """Lights are frozen (app/models/lights.py): a change replaces the light."""
        lights = self.state.lighting.lights
        lights[index] = replace(lights[index], **changes)
        self.state.lighting.touch()

    def _light_scalar(self, index: int, pname, value: float) -> None:
        # The range checks are written as Mesa's (value < low or value > high), so a NaN passes and
        # is stored, as Mesa stores it, instead of being refused.
        if pname == GL["GL_SPOT_EXPONENT"]:
            if value < 0.0 or value > 128.0:
                return self.errors.record("GL_INVALID_VALUE", f"GL_SPOT_EXPONENT {value}")
            self._set_light(index, spot_exponent=value)
        elif pname == GL["GL_SPOT_CUTOFF"]:
            if (value < 0.0 or value > 90.0) and value != 180.0:
                return self.errors.record("GL_INVALID_VALUE", f"GL_SPOT_CUTOFF {value}")
            self._set_light(index, spot_cutoff=value)
        else:
            if value < 0.0:
                return self.errors.record("GL_INVALID_VALUE", f"attenuation {value}")
            k = list(self.state.lighting.lights[index].attenuation)
            k[ATTENUATIONS[pname]] = value
            self._set_light(index, attenuation=tuple(k))

    @command()
    def glLightf(self, light, pname, param) -> None:
        if pname not in SCALAR_LIGHT:
            return self.errors.record("GL_INVALID_ENUM", f"glLightf pname {pname}")
        if light not in LIGHT_ENUMS:
            return self.errors.record("GL_INVALID_ENUM", f"glLight light {light}")
        self._light_scalar(light - GL["GL_LIGHT0"], pname, float(param))

    glLighti = glLightf

    def glLightiv(self, light, pname, params) -> None:
        values = np.asarray(params, dtype=np.float64).reshape(-1)
        if pname in COLORS:  # integer colours map to [-1, 1] (GL's signed conversion)
            values = np.maximum(values / 2147483647.0, -1.0)
        self.glLightfv(light, pname, values)

    @command(flush=False, compiled=IMMEDIATE)
    def glGetLightfv(self, light, pname):
        if light not in LIGHT_ENUMS:
            self.errors.record("GL_INVALID_ENUM", f"glGetLight light {light}")
            return None
        source = self.state.lighting.lights[light - GL["GL_LIGHT0"]]
        if pname in COLORS:
            value = getattr(source, COLORS[pname])
        elif pname == GL["GL_POSITION"]:
            value = source.position
        elif pname == GL["GL_SPOT_DIRECTION"]:
            value = source.spot_direction
        elif pname == GL["GL_SPOT_EXPONENT"]:
            value = (source.spot_exponent,)
        elif pname == GL["GL_SPOT_CUTOFF"]:
            value = (source.spot_cutoff,)
        elif pname in ATTENUATIONS:
            value = (source.attenuation[ATTENUATIONS[pname]],)
        else:
            self.errors.record("GL_INVALID_ENUM", f"glGetLight pname {pname}")
            return None
        return np.array(value, dtype=np.float32)

    # --- glMaterial --------------------------------------------------------------------
    @command(flush=False, inside_begin=True, attribute=True)
    def glMaterialfv(self, face, pname, params) -> None:
        if face not in FACES:
            return self.errors.record("GL_INVALID_ENUM", f"glMaterial face {face}")
        if pname in MATERIAL_COLORS or pname == GL["GL_AMBIENT_AND_DIFFUSE"]:
            value = _floats(params, 4)
            names = (
                ("ambient", "diffuse") if pname == GL["GL_AMBIENT_AND_DIFFUSE"] else (MATERIAL_COLORS[pname],)
            )
        elif pname == GL["GL_SHININESS"]:
            value = _floats(params, 1)[0]
            if value < 0.0 or value > 128.0:  # as Mesa: a NaN is stored, not refused
                return self.errors.record("GL_INVALID_VALUE", f"GL_SHININESS {value}")
            names = ("shininess",)
        elif pname == GL["GL_COLOR_INDEXES"]:
            raise unsupported("glMaterial", "GL_COLOR_INDEXES (colour-index mode)")
        else:
            return self.errors.record("GL_INVALID_ENUM", f"glMaterial pname {pname}")
        inside = self.assembly.mode is not None
        if inside:
            self.assembly.before_material_change()
        else:
            self.batch.flush()
        for material in self.state.lighting.materials(face):
            for name in names:
                setattr(material, name, value)
        self.state.lighting.touch_material()
        if inside:
            self.assembly.after_material_change()

    def glMaterialf(self, face, pname, param) -> None:
        if pname != GL["GL_SHININESS"]:
            return self.errors.record("GL_INVALID_ENUM", f"glMaterialf pname {pname}")
        self.glMaterialfv(face, pname, (float(param),))

    glMateriali = glMaterialf

    def glMaterialiv(self, face, pname, params) -> None:
        values = np.asarray(params, dtype=np.float64).reshape(-1)
        if pname != GL["GL_SHININESS"]:
            values = np.maximum(values / 2147483647.0, -1.0)
        self.glMaterialfv(face, pname, values)

    @command(flush=False, compiled=IMMEDIATE)
    def glGetMaterialfv(self, face, pname):
        if face not in (GL["GL_FRONT"], GL["GL_BACK"]):
            self.errors.record("GL_INVALID_ENUM", f"glGetMaterial face {face}")
            return None
        self._catch_up_color_material()
        material = self.state.lighting.materials(face)[0]
        if pname in MATERIAL_COLORS:
            return np.array(getattr(material, MATERIAL_COLORS[pname]), dtype=np.float32)
        if pname == GL["GL_SHININESS"]:
            return np.array([material.shininess], dtype=np.float32)
        self.errors.record("GL_INVALID_ENUM", f"glGetMaterial pname {pname}")
        return None

    # --- glColorMaterial and its lazy tracking -------------------------------------------
    @command()
    def glColorMaterial(self, face, mode) -> None:
        if face not in FACES or mode not in COLOR_MATERIAL_PROPERTIES:
            return self.errors.record("GL_INVALID_ENUM", f"glColorMaterial({face}, {mode})")
        self._catch_up_color_material()
        self.state.lighting.color_material_face = int(face)
        self.state.lighting.color_material_mode = int(mode)
        self.state.lighting.touch()

    def _catch_up_color_material(self) -> None:
        if GL["GL_COLOR_MATERIAL"] in self.state.enabled:
            self.state.lighting.take_tracked_color(self.state.current.color)

    # --- glLightModel ------------------------------------------------------------------
    @command()
    def glLightModelfv(self, pname, params) -> None:
        lit = self.state.lighting
        if pname == GL["GL_LIGHT_MODEL_AMBIENT"]:
            lit.model_ambient = _floats(params, 4)
        elif pname == GL["GL_LIGHT_MODEL_LOCAL_VIEWER"]:
            lit.local_viewer = _floats(params, 1)[0] != 0.0
        elif pname == GL["GL_LIGHT_MODEL_TWO_SIDE"]:
            lit.two_side = _floats(params, 1)[0] != 0.0
        elif pname == GL["GL_LIGHT_MODEL_COLOR_CONTROL"]:
            value = int(_floats(params, 1)[0])
            if value not in (GL["GL_SINGLE_COLOR"], GL["GL_SEPARATE_SPECULAR_COLOR"]):
                return self.errors.record("GL_INVALID_ENUM", f"GL_LIGHT_MODEL_COLOR_CONTROL {value}")
            lit.separate_specular = value == GL["GL_SEPARATE_SPECULAR_COLOR"]
        elif pname == extensions.LIGHT_MODEL_SPECULAR:
            value = int(_floats(params, 1)[0])
            forms = {extensions.SPECULAR_HALF_VECTOR: "half", extensions.SPECULAR_REFLECT: "reflect"}
            if value not in forms:
                return self.errors.record("GL_INVALID_ENUM", f"LIGHT_MODEL_SPECULAR {value}")
            lit.specular_form = forms[value]
        else:
            return self.errors.record("GL_INVALID_ENUM", f"glLightModel pname {pname}")
        lit.touch()

    def glLightModelf(self, pname, param) -> None:
        self.glLightModelfv(pname, (float(param),))

    glLightModeli = glLightModelf

    def glLightModeliv(self, pname, params) -> None:
        values = np.asarray(params, dtype=np.float64).reshape(-1)
        if pname == GL["GL_LIGHT_MODEL_AMBIENT"]:
            values = np.maximum(values / 2147483647.0, -1.0)
        self.glLightModelfv(pname, values)
