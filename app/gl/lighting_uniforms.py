"""The values behind a shader variant: matrices, lights, materials, packed as fixed_function.glsl
declares them and written only when they changed since the program last received them.

Per draw the work is a few version compares. The packed blocks are built once per state version
and shared by every program: matrices per (modelview, projection) version — the normal matrix
only when the modelview's upper 3x3 changed, so a glTranslate between draws inverts nothing —
lights per `Lighting.light_version` (lights, light model, enables) and materials per
`Lighting.material_version`, so the nine glMaterial calls of a nine-sphere scene repack only the
ten-vec4 material block. Each program remembers the stamps and the bytes it was last given, and a
uniform whose bytes are unchanged is not written."""

from __future__ import annotations

import math
import struct

import moderngl
import numpy as np

from app.gl.clip_planes import plane_block
from app.gl.lighting import enabled_lights
from app.gl.lighting_state import MATERIAL_PROPERTIES


def half_vector(direction: tuple[float, float, float]) -> tuple[float, float, float, float]:
    """A directional light's H for an infinite viewer, normalize(normalize(P) + (0, 0, 1)), in float32
    as Mesa's STATE_LIGHT_HALF_VECTOR computes it (prog_statevars.c); the same at every vertex."""
    h = np.asarray(direction, dtype=np.float32) + np.float32([0.0, 0.0, 1.0])
    length = np.sqrt(np.float32(h @ h))
    h = h / length if length > 0 else h
    return (float(h[0]), float(h[1]), float(h[2]), 0.0)


def light_block(lights) -> bytes:
    """Seven vec4 per light (see `u_light` in fixed_function.glsl), in the variant's light order."""
    rows = []
    for light in lights:
        x, y, z, w = light.position
        if w == 0.0:
            length = math.sqrt(x * x + y * y + z * z) or 1.0
            position = (x / length, y / length, z / length, 0.0)
            half = half_vector(np.float32(position[:3]))
        else:
            position = (x / w, y / w, z / w, 1.0)
            half = (0.0, 0.0, 0.0, 0.0)
        sx, sy, sz = light.spot_direction
        length = math.sqrt(sx * sx + sy * sy + sz * sz) or 1.0
        cos_cutoff = max(math.cos(math.radians(light.spot_cutoff)), 0.0)
        rows += [light.ambient, light.diffuse, light.specular, position]
        rows += [(sx / length, sy / length, sz / length, cos_cutoff)]
        rows += [(light.spot_exponent, *light.attenuation), half]
    return np.array(rows, dtype=np.float32).tobytes()


def material_block(lighting) -> bytes:
    """Ten vec4: front then back ambient, diffuse, specular, emission, (shininess, 0, 0, 0). A scene
    changes the material per object, so this packs with struct, a third of numpy's time for 40
    floats; struct and numpy both round a double to the nearest float32 (and overflow to inf)."""
    values: list[float] = []
    for material in (lighting.front, lighting.back):
        for name in MATERIAL_PROPERTIES:
            values += getattr(material, name)
        values += (material.shininess, 0.0, 0.0, 0.0)
    return struct.pack("40f", *values)


def normal_matrix(modelview: np.ndarray) -> tuple[np.ndarray, float]:
    """The inverse transpose of the upper 3x3, and GL_RESCALE_NORMAL's factor: one over the length
    of the inverse's third row (Mesa's _ModelViewInvScale)."""
    upper = modelview[:3, :3]
    try:
        inverse = np.linalg.inv(upper)
    except np.linalg.LinAlgError:
        inverse = np.linalg.pinv(upper)
    length = float(np.linalg.norm(inverse[2]))
    return inverse.T, (1.0 / length if length > 1e-6 else 1.0)


# Every uniform a geometry program may declare (fixed_function.glsl).
UNIFORM_NAMES = (
    "u_clip_from_object",
    "u_eye_from_object",
    "u_normal_matrix",
    "u_normal_scale",
    "u_point_size",
    "u_viewport",
    "u_color",
    "u_scene_ambient",
    "u_material",
    "u_light",
    "u_fog",
    "u_alpha_ref",
    "u_clip_plane",
    "u_stipple",
)


class ProgramUniforms:
    """One program's uniforms (those the compiler kept), the bytes each last received, and the
    state stamps of its last upload."""

    def __init__(self, program: moderngl.Program) -> None:
        self.slots: dict[str, list] = {}
        for name in UNIFORM_NAMES:
            if name in program:
                uniform = program[name]
                # An array the compiler trimmed (only the front material read) takes its used prefix.
                self.slots[name] = [uniform, uniform.array_length * uniform.dimension * 4, None]
        self.stamps: dict[str, object] = {}

    def write(self, name: str, data: bytes) -> None:
        slot = self.slots.get(name)
        if slot is None:  # unused by this variant (e.g. the eye matrix without positional lights)
            return
        uniform, size, last = slot
        if len(data) > size:
            data = data[:size]
        if data != last:
            uniform.write(data)
            slot[2] = data


def _f32(*values: float) -> bytes:
    return struct.pack(f"{len(values)}f", *values)


class UniformCache:
    """The packed blocks of the current state (built once per version, shared by all programs) and,
    per program, what it last received."""

    def __init__(self) -> None:
        self._programs: dict[int, ProgramUniforms] = {}
        self._matrix_stamp: object = None
        self._matrices: tuple[bytes, bytes, bytes, bytes] = (b"", b"", b"", b"")
        self._upper: bytes | None = None
        self._normals: tuple[bytes, bytes] = (b"", b"")
        self._light_stamp: object = None
        self._lights: tuple[bytes, bytes] = (b"", b"")
        self._material_stamp: object = None
        self._material: bytes = b""
        self._point_size: float | None = None  # glPointSize's value and its bytes, packed once
        self._point_size_bytes = b""

    def forget(self, program: moderngl.Program) -> None:
        self._programs.pop(program.glo, None)

    def clear(self) -> None:
        self._programs.clear()

    # --- shared, per state version -------------------------------------------------------
    def _matrix_bytes(self, state) -> tuple[bytes, bytes, bytes, bytes]:
        """(clip, eye, normal matrix, normal scale) as float32 bytes for the current matrices."""
        mv, proj = state.modelview, state.projection
        stamp = (id(mv), mv.version, id(proj), proj.version)
        if stamp != self._matrix_stamp:
            top = mv.top
            clip = (proj.top @ top).T.astype(np.float32).tobytes()
            eye = top.T.astype(np.float32).tobytes()
            upper = top[:3, :3].tobytes()
            if upper != self._upper:
                normals, scale = normal_matrix(top)
                self._upper = upper
                self._normals = (normals.T.astype(np.float32).tobytes(), _f32(scale))
            self._matrices = (clip, eye, *self._normals)
            self._matrix_stamp = stamp
        return self._matrices

    def _light_bytes(self, state) -> tuple[bytes, bytes]:
        lighting = state.lighting
        stamp = (id(lighting), lighting.light_version)
        if stamp != self._light_stamp:
            self._lights = (_f32(*lighting.model_ambient), light_block(enabled_lights(state)))
            self._light_stamp = stamp
        return self._lights

    def _material_bytes(self, lighting) -> bytes:
        stamp = (id(lighting), lighting.material_version, id(lighting.front), id(lighting.back))
        if stamp != self._material_stamp:
            self._material = material_block(lighting)
            self._material_stamp = stamp
        return self._material

    # --- per draw ------------------------------------------------------------------------
    def upload(self, program: moderngl.Program, state, lit: bool, color=None) -> None:
        uniforms = self._programs.get(program.glo)
        if uniforms is None:
            uniforms = self._programs[program.glo] = ProgramUniforms(program)
        stamps = uniforms.stamps
        matrices = self._matrix_bytes(state)
        given = stamps.get("matrices")
        if given is not matrices:
            stamps["matrices"] = matrices
            clip, eye, normals, scale = matrices
            uniforms.write("u_clip_from_object", clip)
            uniforms.write("u_eye_from_object", eye)  # lighting's, or fog's eye z (absent otherwise)
            # the same bytes object while the upper 3x3 stays (a glTranslate between draws)
            if lit and (given is None or given[2] is not normals):
                uniforms.write("u_normal_matrix", normals)
                uniforms.write("u_normal_scale", scale)
        slots = uniforms.slots
        if "u_point_size" in slots:
            if state.point_size != self._point_size:
                self._point_size, self._point_size_bytes = state.point_size, _f32(state.point_size)
            uniforms.write("u_point_size", self._point_size_bytes)
        if "u_viewport" in slots:
            uniforms.write("u_viewport", _f32(*state.viewport))
        if color is not None and "u_color" in slots:
            uniforms.write("u_color", _f32(*color))
        if "u_fog" in slots:
            uniforms.write("u_fog", state.fog.packed())
        if "u_clip_plane" in slots:
            uniforms.write("u_clip_plane", plane_block(state))
        if "u_stipple" in slots:
            uniforms.write("u_stipple", state.fragment.polygon_stipple)
        if "u_alpha_ref" in slots:
            uniforms.write("u_alpha_ref", _f32(state.fragment.alpha_ref))
        if lit:
            ambient, lights = self._light_bytes(state)
            material = self._material_bytes(state.lighting)
            if stamps.get("lights") is not lights:
                stamps["lights"] = lights
                uniforms.write("u_scene_ambient", ambient)
                uniforms.write("u_light", lights)
            if stamps.get("material") is not material:
                stamps["material"] = material
                uniforms.write("u_material", material)
