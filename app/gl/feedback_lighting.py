"""The lit colour a feedback vertex carries (GL_3D_COLOR and the other colour types with GL_LIGHTING
on): the lighting equation the shader evaluates (shaders/fixed_function.glsl), per vertex in
float64 numpy, on the vertices the render-mode pipeline reports (app/gl/render_mode_pipeline.py).

GL 2.1 §2.14.1: emission + global ambient × material ambient + for each enabled light its
attenuation × spotlight × (ambient + diffuse (n·L) + specular (n·Ĥ)^shininess, the specular only
where n·L > 0), with Blinn's half vector (L + (0, 0, 1), or L − P̂ with a local viewer), 0^0 = 1,
clamped to 0..1, alpha the diffuse material's. GL_COLOR_MATERIAL replaces the tracked properties
by the vertex colour, glMaterial inside glBegin/glEnd gives each vertex its own materials, and
two-sided lighting computes the back colour too (the pipeline picks by the face after clipping).
The lecture's own Phong extensions are refused by name."""

from __future__ import annotations

import math

import numpy as np

from app.enums import GL, extensions
from app.gl.commands import unsupported
from app.gl.lighting import enabled_lights
from app.gl.lighting_state import COLOR_MATERIAL_PROPERTIES


def refuse_unlit_cases(state) -> None:
    lit = state.lighting
    for refused, what in (
        (lit.specular_form != "half", "the lecture's R·V specular"),
        (state.shade_model == extensions.PHONG, "per-fragment (Phong) shading"),
    ):
        if refused:
            raise unsupported("glRenderMode", f"GL_FEEDBACK colour with lighting and {what}")


def lit_colors(state, positions, normals, colors, per_vertex=None, back: bool = False) -> np.ndarray:
    """(n, 4) lit colours of vertices at object-space `positions` (n, 4) with `normals` (n, 3) and
    vertex `colors` (n, 4, read by GL_COLOR_MATERIAL); `per_vertex`: (n, 34) front and back
    materials where glMaterial was called inside glBegin/glEnd (app/gl/batch.py's layout);
    `back`: the back face's colour (the back material, the normal negated). With a separate
    specular colour the specular term is left out: feedback reports the primary colour."""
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
    if back:
        n = -n
    count = len(positions)
    face = lit.back if back else lit.front
    names = ("ambient", "diffuse", "specular", "emission")
    material = {
        name: np.tile(np.asarray(getattr(face, name), dtype=np.float64), (count, 1)) for name in names
    }
    shininess = np.full(count, float(face.shininess))
    if per_vertex is not None:
        start = 17 if back else 0
        for k, name in enumerate(names):
            material[name] = per_vertex[:, start + 4 * k : start + 4 * k + 4].astype(np.float64)
        shininess = per_vertex[:, start + 16].astype(np.float64)
    tracked = lit.color_material_face in (GL["GL_FRONT_AND_BACK"], GL["GL_BACK"] if back else GL["GL_FRONT"])
    if GL["GL_COLOR_MATERIAL"] in state.enabled and tracked:
        for name in COLOR_MATERIAL_PROPERTIES[lit.color_material_mode]:
            material[name] = colors.astype(np.float64)
    color = material["emission"][:, :3] + material["ambient"][:, :3] * np.asarray(lit.model_ambient[:3])
    for light in enabled_lights(state):
        color += _one_light(light, lit, p, n, material, shininess)
    out = np.empty((count, 4))
    out[:, :3] = np.clip(color, 0.0, 1.0)
    out[:, 3] = np.clip(material["diffuse"][:, 3], 0.0, 1.0)
    return out


def _one_light(light, lit, p, n, material, shininess: np.ndarray) -> np.ndarray:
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
        spot = _power(np.maximum(cosine, 0.0), np.full(len(p), float(light.spot_exponent)))
        attenuation = attenuation * np.where(inside, spot, 0.0)
    n_dot_l = np.einsum("ij,ij->i", n, to_light)
    term = material["ambient"][:, :3] * np.asarray(light.ambient[:3])
    term = term + np.maximum(n_dot_l, 0.0)[:, None] * material["diffuse"][:, :3] * np.asarray(
        light.diffuse[:3]
    )
    if not lit.separate_specular:
        if lit.local_viewer:
            viewer = -p / np.maximum(np.linalg.norm(p, axis=1, keepdims=True), 1e-300)
        else:
            viewer = np.array([0.0, 0.0, 1.0])
        half = to_light + viewer
        half = half / np.maximum(np.linalg.norm(half, axis=1, keepdims=True), 1e-300)
        n_dot_h = np.maximum(np.einsum("ij,ij->i", n, half), 0.0)
        specular = np.where(n_dot_l > 0.0, _power(n_dot_h, shininess), 0.0)
        term = term + specular[:, None] * material["specular"][:, :3] * np.asarray(light.specular[:3])
    return attenuation[:, None] * term


def _power(base: np.ndarray, exponent: np.ndarray) -> np.ndarray:
    """base^exponent with 0^0 = 1, as ARB_vertex_program's LIT (Mesa's) has it."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(exponent == 0.0, 1.0, np.power(base, exponent))
