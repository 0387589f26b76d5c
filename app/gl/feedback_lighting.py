"""The lit colour a feedback vertex carries (GL_3D_COLOR and the other colour types with GL_LIGHTING
on): the lighting equation the shader evaluates (shaders/fixed_function.glsl), per vertex in
float64 numpy, on the vertices the render-mode pipeline reports (app/gl/render_mode_pipeline.py).

GL 2.1 §2.14.1: emission + global ambient × material ambient + for each enabled light its
attenuation × spotlight × (ambient + diffuse (n·L) + specular (n·Ĥ)^shininess, the specular only
where n·L > 0), with Blinn's half vector (L + (0, 0, 1), or L − P̂ with a local viewer), 0^0 = 1,
clamped to 0..1, alpha the diffuse material's. GL_COLOR_MATERIAL replaces the tracked properties
by the vertex colour. What the emulation's feedback does not light is refused by name: two-sided
lighting (the face picks the colour after clipping), a separate specular colour, glMaterial inside
glBegin/glEnd and the lecture's own Phong extensions."""

from __future__ import annotations

import math

import numpy as np

from app.enums import GL, extensions
from app.gl.commands import unsupported
from app.gl.lighting import enabled_lights
from app.gl.lighting_state import COLOR_MATERIAL_PROPERTIES


def refuse_unlit_cases(state, material_per_vertex: bool) -> None:
    lit = state.lighting
    for refused, what in (
        (lit.two_side, "GL_LIGHT_MODEL_TWO_SIDE"),
        (lit.separate_specular, "GL_SEPARATE_SPECULAR_COLOR"),
        (lit.specular_form != "half", "the lecture's R·V specular"),
        (state.shade_model == extensions.PHONG, "per-fragment (Phong) shading"),
        (material_per_vertex, "glMaterial between glBegin and glEnd"),
    ):
        if refused:
            raise unsupported("glRenderMode", f"GL_FEEDBACK colour with lighting and {what}")


def lit_colors(state, positions: np.ndarray, normals: np.ndarray, colors: np.ndarray) -> np.ndarray:
    """(n, 4) lit colours of vertices at object-space `positions` (n, 4) with `normals` (n, 3) and
    vertex `colors` (n, 4, read by GL_COLOR_MATERIAL)."""
    lit = state.lighting
    modelview = state.modelview.top.astype(np.float64)
    eye = positions.astype(np.float64) @ modelview.T
    p = eye[:, :3] / eye[:, 3:4]
    n = normals.astype(np.float64) @ np.linalg.inv(modelview[:3, :3])  # by the inverse transpose
    if GL["GL_NORMALIZE"] in state.enabled:
        n = n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)
    elif GL["GL_RESCALE_NORMAL"] in state.enabled:
        row = np.linalg.inv(modelview[:3, :3])[:, 2]
        n = n / max(np.linalg.norm(row), 1e-300)
    count = len(positions)
    material = {
        name: np.tile(np.asarray(getattr(lit.front, name), dtype=np.float64), (count, 1))
        for name in ("ambient", "diffuse", "specular", "emission")
    }
    if GL["GL_COLOR_MATERIAL"] in state.enabled and lit.color_material_face != GL["GL_BACK"]:
        for name in COLOR_MATERIAL_PROPERTIES[lit.color_material_mode]:
            material[name] = colors.astype(np.float64)
    shininess = float(lit.front.shininess)
    color = material["emission"][:, :3] + material["ambient"][:, :3] * np.asarray(lit.model_ambient[:3])
    for light in enabled_lights(state):
        color += _one_light(light, lit.local_viewer, p, n, material, shininess)
    out = np.empty((count, 4))
    out[:, :3] = np.clip(color, 0.0, 1.0)
    out[:, 3] = np.clip(material["diffuse"][:, 3], 0.0, 1.0)
    return out


def _one_light(light, local_viewer: bool, p, n, material, shininess: float) -> np.ndarray:
    position = np.asarray(light.position, dtype=np.float64)
    if position[3] == 0.0:
        to_light = np.tile(position[:3] / max(np.linalg.norm(position[:3]), 1e-300), (len(p), 1))
        attenuation = np.ones(len(p))
    else:
        vector = position[:3] / position[3] - p
        distance = np.linalg.norm(vector, axis=1)
        to_light = vector / np.maximum(distance, 1e-300)[:, None]
        k0, k1, k2 = light.attenuation
        attenuation = 1.0 / (k0 + k1 * distance + k2 * distance * distance)
    if light.spot_cutoff != 180.0:
        direction = np.asarray(light.spot_direction, dtype=np.float64)
        cosine = -(to_light @ (direction / max(np.linalg.norm(direction), 1e-300)))
        inside = cosine >= math.cos(math.radians(light.spot_cutoff))
        attenuation = attenuation * np.where(
            inside, _power(np.maximum(cosine, 0.0), light.spot_exponent), 0.0
        )
    n_dot_l = np.einsum("ij,ij->i", n, to_light)
    viewer = (
        -p / np.maximum(np.linalg.norm(p, axis=1, keepdims=True), 1e-300)
        if local_viewer
        else np.array([0, 0, 1.0])
    )
    half = to_light + viewer
    half = half / np.maximum(np.linalg.norm(half, axis=1, keepdims=True), 1e-300)
    n_dot_h = np.maximum(np.einsum("ij,ij->i", n, half), 0.0)
    specular = np.where(n_dot_l > 0.0, _power(n_dot_h, shininess), 0.0)
    term = (
        material["ambient"][:, :3] * np.asarray(light.ambient[:3])
        + np.maximum(n_dot_l, 0.0)[:, None] * material["diffuse"][:, :3] * np.asarray(light.diffuse[:3])
        + specular[:, None] * material["specular"][:, :3] * np.asarray(light.specular[:3])
    )
    return attenuation[:, None] * term


def _power(base: np.ndarray, exponent: float) -> np.ndarray:
    """base^exponent with 0^0 = 1, as ARB_vertex_program's LIT (Mesa's) has it."""
    return np.ones_like(base) if exponent == 0.0 else np.power(base, exponent)
