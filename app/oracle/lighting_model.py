"""The OpenGL 1.x lighting equation in float64 numpy, term by term: the numeric ground truth.

This is section 2.14.1 ("Lighting") of the OpenGL 2.1 specification, written so that every term the
lecture names (pages 93–95) can be shown on its own:

    c = e_cm                                              emission
      + a_cm * a_cs                                       global ambient × material ambient
      + Σ_i att_i * spot_i * ( a_cm * a_cli               per light: ambient
                             + (n ⊙ L_i) d_cm * d_cli     diffuse,  ⊙ = max(dot, 0)
                             + f_i (n ⊙ Ĥ_i)^s s_cm*s_cli )  specular, f_i = 0 when n·L_i ≤ 0

with H_i = L_i + V (V = (0, 0, 1) without a local viewer, else −P normalised) — Blinn's half vector,
OpenGL's own — or, as the lecture writes it on page 94, Phong's (R·V)^s with R = 2(N·L)N − L.

Everything is in eye coordinates: the caller has already transformed points, normals, light
positions and spot directions (GL transforms a light's position by the modelview matrix current at
the `glLight` call). Normals must be unit length (GL's `GL_NORMALIZE` is the caller's business).

Two-sided lighting is also the caller's choice: for a back-facing polygon GL evaluates this same
equation with the *negated* normal and the *back* material, so call `evaluate(points, -normals,
lights, back_material, model)`. `LightModel.two_side` is carried for the caller's bookkeeping only.

Where Mesa and the letter of the specification could differ, Mesa's behaviour is the one pinned by
tests/oracle/test_lighting_model.py against Mesa's real fixed-function pipeline:

- 0^0 is 1 (ARB_vertex_program's LIT): shininess 0 gives a specular factor of 1 wherever n·L > 0,
  and spot exponent 0 gives 1 inside the cone; never NaN.
- The spot cone applies to directional lights too (the specification's P_pli→V is then −L).
- A positional light's position with w ≠ 1 is divided by w (the specification's vector between
  homogeneous points).

One Mesa deviation from the specification is reproduced on request (`LightModel.mesa_shininess_zero`):
Mesa's fixed-function vertex program (src/mesa/main/ffvertex_prog.c) specialises shininess 0, and
for a light that has a spot cone or distance attenuation it feeds n·L into every input of LIT, so the
specular factor becomes (n·L)^(n·L) instead of GL's 1 (lights without either get 1, as GL says).
Mesa takes that path only when the front shininess is 0 and, with two-sided lighting, the back one too,
and no colour material or glMaterial-in-glBegin varies the shininess.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields

import numpy as np

from app.models.lights import Light
from app.models.materials import MaterialState

__all__ = ["Light", "LightModel", "apply_light", "as_light", "evaluate", "light_terms", "quantize"]

SPECULAR_FORMS = ("half", "reflect")
WHITE = (1.0, 1.0, 1.0, 1.0)
BLACK = (0.0, 0.0, 0.0, 1.0)


def apply_light(gl, index: int, light: Light) -> None:
    """Issue every parameter of `light` on GL_LIGHT<index> of any GL namespace (PyOpenGL's names:
    the native oracle or the emulation), as `app.models.materials.apply` does for a material. Positions and
    spot directions are transformed by the modelview current at the call, as in GL: give an identity
    modelview for a light already in eye coordinates. Enabling the light is the caller's."""
    name = gl.GL_LIGHT0 + index
    gl.glLightfv(name, gl.GL_AMBIENT, light.ambient)
    gl.glLightfv(name, gl.GL_DIFFUSE, light.diffuse)
    gl.glLightfv(name, gl.GL_SPECULAR, light.specular)
    gl.glLightfv(name, gl.GL_POSITION, light.position)
    gl.glLightfv(name, gl.GL_SPOT_DIRECTION, light.spot_direction)
    gl.glLightf(name, gl.GL_SPOT_EXPONENT, light.spot_exponent)
    gl.glLightf(name, gl.GL_SPOT_CUTOFF, light.spot_cutoff)
    for pname, value in zip(("CONSTANT", "LINEAR", "QUADRATIC"), light.attenuation, strict=True):
        gl.glLightf(name, getattr(gl, f"GL_{pname}_ATTENUATION"), value)


@dataclass(frozen=True)
class LightModel:
    """glLightModel state. `specular_form` "reflect" is the lecture's Phong (R·V)^n (not in GL)."""

    ambient: tuple = (0.2, 0.2, 0.2, 1.0)
    local_viewer: bool = False
    two_side: bool = False
    separate_specular: bool = False
    specular_form: str = "half"
    mesa_shininess_zero: bool = False  # reproduce Mesa's (n·L)^(n·L) quirk (module docstring)


def gl_default_material() -> MaterialState:
    """GL's initial material (front and back), mutable as GL's own state is
    (app/models/materials.py's `MaterialState`)."""
    return MaterialState()


def as_light(value) -> Light:
    """A `Light` from a Light, or a dict with Light's field names (unknown keys are an error)."""
    if isinstance(value, Light):
        return value
    if isinstance(value, dict):
        known = {f.name for f in fields(Light)}
        unknown = sorted(set(value) - known)
        if unknown:
            raise ValueError(f"unknown light key(s) {unknown}; accepted: {', '.join(sorted(known))}")
        return Light(**value)
    raise TypeError(f"a light must be a Light or a dict, not {type(value).__name__}")


@dataclass
class LightTerms:
    """One light's contribution, (N, 3) RGB each, attenuation and spot factor already applied."""

    ambient: np.ndarray
    diffuse: np.ndarray
    specular: np.ndarray
    attenuation: np.ndarray  # (N,)
    spot: np.ndarray  # (N,)
    n_dot_l: np.ndarray  # (N,), before clamping at 0: the gate for the specular term


@dataclass
class LightingTerms:
    """The lighting equation's terms for N points; `color` is what GL writes (clamped RGBA)."""

    emission: np.ndarray  # (N, 3)
    global_ambient: np.ndarray  # (N, 3)
    lights: list[LightTerms] = field(default_factory=list)
    alpha: np.ndarray = None  # (N,) the diffuse material's alpha
    primary: np.ndarray = None  # (N, 4) clamped; includes specular unless separate_specular
    secondary: np.ndarray = None  # (N, 4) clamped; the specular sum when separate_specular, else 0
    color: np.ndarray = None  # (N, 4) clamp(primary + secondary): the fragment colour without texture

    @property
    def total(self) -> np.ndarray:
        """The unclamped RGB sum of every term (N, 3)."""
        out = self.emission + self.global_ambient
        for term in self.lights:
            out = out + term.ambient + term.diffuse + term.specular
        return out


def _rgba(value, name: str) -> np.ndarray:
    array = np.asarray(value, dtype=np.float64).reshape(-1)
    if array.shape == (3,):
        array = np.append(array, 1.0)
    if array.shape != (4,):
        raise ValueError(f"{name} must be an RGBA 4-tuple, got {value!r}")
    return array


def _unit(v: np.ndarray) -> np.ndarray:
    """Rows normalised; zero rows stay zero rather than NaN (GL leaves them undefined)."""
    length = np.linalg.norm(v, axis=-1, keepdims=True)
    return np.divide(v, length, out=np.zeros_like(v), where=length > 0)


def _power(base: np.ndarray, exponent: float) -> np.ndarray:
    """max(base, 0) ** exponent with 0 ** 0 = 1, as LIT defines it; never NaN."""
    base = np.maximum(base, 0.0)
    if exponent == 0:
        return np.ones_like(base)
    return np.power(base, exponent)


def _points_normals(points, normals) -> tuple[np.ndarray, np.ndarray]:
    points = np.atleast_2d(np.asarray(points, dtype=np.float64))
    normals = np.atleast_2d(np.asarray(normals, dtype=np.float64))
    points, normals = np.broadcast_arrays(points, normals)
    if points.shape[-1] != 3:
        raise ValueError(f"points and normals must be (N, 3), got {points.shape}")
    return points, normals


def light_terms(points, normals, light, material, model: LightModel) -> LightTerms:
    """One light's ambient, diffuse and specular terms at each point (see the module docstring)."""
    light = as_light(light)
    points, normals = _points_normals(points, normals)
    n = len(points)
    position = np.asarray(light.position, dtype=np.float64)
    if position[3] == 0:
        to_light = np.broadcast_to(_unit(position[:3]), (n, 3))
        attenuation = np.ones(n)
    else:
        offset = position[:3] / position[3] - points
        distance = np.linalg.norm(offset, axis=-1)
        to_light = _unit(offset)
        k_c, k_l, k_q = (float(k) for k in light.attenuation)
        attenuation = 1.0 / (k_c + k_l * distance + k_q * distance * distance)

    if light.spot_cutoff == 180:
        spot = np.ones(n)
    else:
        # P_pli→V · ŝ: the direction from the light to the point against the spot direction.
        cos_angle = -(to_light @ _unit(np.asarray(light.spot_direction, dtype=np.float64)))
        inside = cos_angle >= np.cos(np.radians(light.spot_cutoff))
        spot = np.where(inside, _power(cos_angle, float(light.spot_exponent)), 0.0)

    n_dot_l = np.einsum("ij,ij->i", normals, to_light)
    lit = n_dot_l > 0  # f_i: no specular from a light behind the surface
    if model.local_viewer:
        to_eye = _unit(-points)
    else:
        to_eye = np.broadcast_to(np.array([0.0, 0.0, 1.0]), (n, 3))
    if model.specular_form == "half":
        spec_dot = np.einsum("ij,ij->i", normals, _unit(to_light + to_eye))
    elif model.specular_form == "reflect":
        reflected = 2.0 * n_dot_l[:, None] * normals - to_light
        spec_dot = np.einsum("ij,ij->i", reflected, to_eye)
    else:
        raise ValueError(
            f"unknown specular_form {model.specular_form!r}; accepted: {', '.join(SPECULAR_FORMS)}"
        )
    shininess = float(material.shininess)
    spec_factor = np.where(lit, _power(spec_dot, shininess), 0.0)
    attenuated = position[3] != 0 and tuple(float(k) for k in light.attenuation) != (1.0, 0.0, 0.0)
    if model.mesa_shininess_zero and shininess == 0 and (light.spot_cutoff != 180 or attenuated):
        positive = np.maximum(n_dot_l, 0.0)
        spec_factor = np.where(lit, np.power(positive, np.minimum(positive, 128.0)), 0.0)

    scale = (attenuation * spot)[:, None]
    ambient = (
        scale * (_rgba(material.ambient, "material ambient") * _rgba(light.ambient, "light ambient"))[:3]
    )
    diffuse_rgb = (_rgba(material.diffuse, "material diffuse") * _rgba(light.diffuse, "light diffuse"))[:3]
    specular_rgb = (_rgba(material.specular, "material specular") * _rgba(light.specular, "light specular"))[
        :3
    ]
    diffuse = scale * np.maximum(n_dot_l, 0.0)[:, None] * diffuse_rgb
    specular = scale * spec_factor[:, None] * specular_rgb
    return LightTerms(ambient, diffuse, specular, attenuation, spot, n_dot_l)


def evaluate(points, normals, lights, material, model: LightModel | None = None) -> LightingTerms:
    """GL's lit colour at each eye-space point with unit normal, every term kept separately.

    `lights` are the enabled lights (Light or dict), `material` any object with ambient, diffuse,
    specular, emission (RGBA) and shininess. Returns a `LightingTerms`; `.color` is the (N, 4)
    clamped RGBA GL would write before quantisation (`quantize`).
    """
    model = model or LightModel()
    points, normals = _points_normals(points, normals)
    n = len(points)
    emission = np.broadcast_to(_rgba(material.emission, "material emission")[:3], (n, 3)).copy()
    scene_ambient = _rgba(material.ambient, "material ambient") * _rgba(model.ambient, "light model ambient")
    global_ambient = np.broadcast_to(scene_ambient[:3], (n, 3)).copy()
    terms = [light_terms(points, normals, light, material, model) for light in lights]
    alpha = np.full(n, _rgba(material.diffuse, "material diffuse")[3])

    primary_rgb = emission + global_ambient
    specular_sum = np.zeros((n, 3))
    for term in terms:
        primary_rgb = primary_rgb + term.ambient + term.diffuse
        specular_sum = specular_sum + term.specular
    if model.separate_specular:
        # GL_SEPARATE_SPECULAR_COLOR: the specular sum becomes the secondary colour, clamped on its own
        # and added after texturing; its alpha is 0.
        secondary = np.clip(np.column_stack([specular_sum, np.zeros(n)]), 0.0, 1.0)
    else:
        primary_rgb = primary_rgb + specular_sum
        secondary = np.zeros((n, 4))
    primary = np.clip(np.column_stack([primary_rgb, alpha]), 0.0, 1.0)
    color = np.clip(primary + secondary, 0.0, 1.0)
    return LightingTerms(emission, global_ambient, terms, alpha, primary, secondary, color)


def quantize(color) -> np.ndarray:
    """Colours in [0, 1] to uint8 as GL's unorm conversion does: round to the nearest of 255 steps."""
    return np.floor(np.clip(np.asarray(color, dtype=np.float64), 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)
