"""The values of GLSL's compatibility built-in uniforms (OpenGL 2.1 §7.5: gl_ModelViewMatrix and its
inverses and transposes, gl_NormalMatrix, gl_LightSource[], gl_FrontMaterial, the light products,
gl_Fog, ...) from the emulated state, as Mesa derives them (its STATE_* parameters in
program/prog_statevars.c), written into a program's `dg_` uniforms (app/gl/glsl_source.py). Only the
uniforms a program really uses are computed and written."""

from __future__ import annotations

import math

import moderngl
import numpy as np

from app.gl.glsl_source import MAX_LIGHTS


def _mat4(m: np.ndarray) -> bytes:
    return np.ascontiguousarray(m.T, dtype=np.float32).tobytes()  # GLSL's column-major layout


def _vec(*values) -> bytes:
    return np.array(values, dtype=np.float32).tobytes()


def _normalized(v) -> np.ndarray:
    v = np.asarray(v, dtype=np.float64)
    n = np.linalg.norm(v)
    return v / n if n > 0 else v


def _matrices(state) -> dict:
    mv, p = state.modelview.top, state.projection.top
    mvp = p @ mv
    inv = {
        "dg_ModelViewMatrixInverse": lambda: np.linalg.inv(mv),
        "dg_ProjectionMatrixInverse": lambda: np.linalg.inv(p),
        "dg_ModelViewProjectionMatrixInverse": lambda: np.linalg.inv(mvp),
    }
    return {
        "dg_ModelViewMatrix": lambda: _mat4(mv),
        "dg_ProjectionMatrix": lambda: _mat4(p),
        "dg_ModelViewProjectionMatrix": lambda: _mat4(mvp),
        "dg_ModelViewMatrixTranspose": lambda: _mat4(mv.T),
        "dg_ProjectionMatrixTranspose": lambda: _mat4(p.T),
        "dg_ModelViewProjectionMatrixTranspose": lambda: _mat4(mvp.T),
        "dg_ModelViewMatrixInverseTranspose": lambda: _mat4(np.linalg.inv(mv).T),
        "dg_TextureMatrix": lambda: _mat4(state.texture.top),
        # The upper 3×3 of the inverse transpose: its column-major bytes are the inverse's rows.
        "dg_NormalMatrix": lambda: np.ascontiguousarray(np.linalg.inv(mv)[:3, :3], np.float32).tobytes(),
        "dg_NormalScale": lambda: _vec(1.0 / max(np.linalg.norm(np.linalg.inv(mv)[2, :3]), 1e-30)),
        **{name: (lambda f=f: _mat4(f())) for name, f in inv.items()},
    }


def _light_values(state) -> dict:
    lit = state.lighting
    out = {}
    for i in range(MAX_LIGHTS):
        light = lit.lights[i]
        base = f"dg_LightSource[{i}]."
        position = tuple(light.position)
        half = _normalized(_normalized(position[:3]) + np.array([0.0, 0.0, 1.0]))
        cutoff = float(light.spot_cutoff)
        k = light.attenuation
        out.update(
            {
                base + "ambient": lambda light=light: _vec(*light.ambient),
                base + "diffuse": lambda light=light: _vec(*light.diffuse),
                base + "specular": lambda light=light: _vec(*light.specular),
                base + "position": lambda position=position: _vec(*position),
                base + "halfVector": lambda half=half: _vec(*half, 1.0),
                base + "spotDirection": lambda light=light: _vec(*light.spot_direction),
                base + "spotExponent": lambda light=light: _vec(light.spot_exponent),
                base + "spotCutoff": lambda cutoff=cutoff: _vec(cutoff),
                base + "spotCosCutoff": lambda cutoff=cutoff: _vec(math.cos(math.radians(cutoff))),
                base + "constantAttenuation": lambda k=k: _vec(k[0]),
                base + "linearAttenuation": lambda k=k: _vec(k[1]),
                base + "quadraticAttenuation": lambda k=k: _vec(k[2]),
            }
        )
        for face, material in (("Front", lit.front), ("Back", lit.back)):
            for prop in ("ambient", "diffuse", "specular"):
                out[f"dg_{face}LightProduct[{i}].{prop}"] = lambda light=light, m=material, prop=prop: _vec(
                    *(np.array(getattr(light, prop)) * np.array(getattr(m, prop)))
                )
    for face, material in (("Front", lit.front), ("Back", lit.back)):
        for prop in ("emission", "ambient", "diffuse", "specular"):
            out[f"dg_{face}Material.{prop}"] = lambda m=material, prop=prop: _vec(*getattr(m, prop))
        out[f"dg_{face}Material.shininess"] = lambda m=material: _vec(m.shininess)
        out[f"dg_{face}LightModelProduct.sceneColor"] = lambda m=material: _vec(
            *(np.array(m.emission[:3]) + np.array(lit.model_ambient[:3]) * np.array(m.ambient[:3])),
            m.diffuse[3],
        )
    out["dg_LightModel.ambient"] = lambda: _vec(*lit.model_ambient)
    fog = state.fog
    out["dg_Fog.color"] = lambda: _vec(*fog.color)
    out["dg_Fog.density"] = lambda: _vec(fog.density)
    out["dg_Fog.start"] = lambda: _vec(fog.start)
    out["dg_Fog.end"] = lambda: _vec(fog.end)
    out["dg_Fog.scale"] = lambda: _vec(1.0 / (fog.end - fog.start) if fog.end != fog.start else 0.0)
    return out


def builtin_names(program: moderngl.Program) -> tuple[str, ...]:
    """The built-in uniforms `program` uses (the others were optimised away, or never read)."""
    return tuple(name for name in program if name.startswith("dg_") or name in ("u_color", "u_texcoord"))


def write_builtins(program: moderngl.Program, names: tuple[str, ...], state) -> None:
    if not names:
        return
    values = _matrices(state)
    if any(name.startswith(("dg_Light", "dg_Front", "dg_Back", "dg_Fog")) for name in names):
        values.update(_light_values(state))
    values["u_color"] = lambda: _vec(*state.current.color)
    values["u_texcoord"] = lambda: _vec(*state.current.texcoord)
    for name in names:
        value = values.get(name)
        if value is not None:
            program[name].write(value())
