"""A scene as the arrays shaders/raytrace.glsl reads: float64 geometry prepared once, sent as float32.

Derived values (unit normals, triangle edges, checker axes) are computed here in float64 so that
the GPU starts from the same numbers as the CPU reference, rounded once. Objects go to the shader
sorted by type, so that it loops over each type with a compile-time count (`shape_counts`).
"""

from __future__ import annotations

import numpy as np

from app.raytrace.camera import camera_frame
from app.raytrace.scene_file import Box, Plane, SceneDescription, Sphere
from app.raytrace.shapes import plane_axes

TYPE_CODES = {"Sphere": 0, "Plane": 1, "Triangle": 2, "Box": 3}
# The shader's #define for each type's count, in the order the objects are sent.
COUNT_DEFINES = {"Sphere": "SPHERES", "Plane": "PLANES", "Triangle": "TRIANGLES", "Box": "BOXES"}


def array_size(count: int, least: int) -> int:
    """Array sizes are powers of two (at least `least`) so that few program variants are compiled."""
    size = least
    while size < count:
        size *= 2
    return size


def sorted_objects(scene: SceneDescription) -> list:
    """The objects by type (stable within a type), the order the shader's loops expect."""
    return sorted(scene.objects, key=lambda obj: TYPE_CODES[type(obj).__name__])


def shape_counts(scene: SceneDescription) -> dict[str, int]:
    """SPHERES, PLANES, TRIANGLES, BOXES and LIGHTS: the exact loop counts the shader is built for.

    Exact counts make one program per scene layout (compiled in milliseconds, cached), but let the
    compiler unroll every loop; a uniform count would leave a type switch per object per ray."""
    counts = dict.fromkeys(COUNT_DEFINES.values(), 0)
    for obj in scene.objects:
        counts[COUNT_DEFINES[type(obj).__name__]] += 1
    counts["LIGHTS"] = len(scene.lights)
    return counts


def array_sizes(scene: SceneDescription) -> dict[str, int]:
    return {
        "MAX_OBJECTS": max(1, len(scene.objects)),
        "MAX_MATERIALS": array_size(len(scene.materials), 8),
        "MAX_LIGHTS": max(1, len(scene.lights)),
    }


SCALAR_UNIFORMS = 10  # u_size … u_ambient, each taking at most one vec4 slot


def uniform_vectors(scene: SceneDescription) -> int:
    """The vec4 slots the shader's uniforms take for this scene: five per object, three per light,
    five per material, and the scalars. A fragment shader holds GL_MAX_FRAGMENT_UNIFORM_VECTORS."""
    sizes = array_sizes(scene)
    return 5 * sizes["MAX_OBJECTS"] + 3 * sizes["MAX_LIGHTS"] + 5 * sizes["MAX_MATERIALS"] + SCALAR_UNIFORMS


def _vec4(rows, size: int) -> np.ndarray:
    out = np.zeros((size, 4), np.float32)
    for i, row in enumerate(rows):
        out[i, : len(row)] = row
    return out


def scene_uniforms(scene: SceneDescription) -> dict[str, object]:
    """Uniform name -> value (scalars and tuples) or numpy array (whole uniform arrays)."""
    sizes = array_sizes(scene)
    frame = camera_frame(scene.camera)
    render = scene.render
    names = list(scene.materials)
    mats = [scene.materials[n] for n in names]
    index = {n: i for i, n in enumerate(names)}
    values: dict[str, object] = {
        "u_size": tuple(scene.camera.size),
        "u_eye": tuple(frame.eye),
        "u_forward": tuple(frame.forward),
        "u_right": tuple(frame.right),
        "u_up": tuple(frame.up),
        "u_max_depth": render.max_depth,
        "u_min_weight": render.min_weight,
        "u_eps": render.epsilon,
        "u_background": render.background,
        "u_ambient": render.ambient,
        "u_light_position": _vec4([lt.position for lt in scene.lights], sizes["MAX_LIGHTS"]),
        "u_light_color": _vec4([lt.color for lt in scene.lights], sizes["MAX_LIGHTS"]),
        "u_light_attenuation": _vec4([lt.attenuation for lt in scene.lights], sizes["MAX_LIGHTS"]),
        "u_mat_ambient": _vec4([m.ambient for m in mats], sizes["MAX_MATERIALS"]),
        "u_mat_diffuse": _vec4([m.diffuse for m in mats], sizes["MAX_MATERIALS"]),
        "u_mat_specular": _vec4([m.specular for m in mats], sizes["MAX_MATERIALS"]),
        "u_mat_emission": _vec4([(*m.emission, float(m.light)) for m in mats], sizes["MAX_MATERIALS"]),
        "u_mat_params": _vec4(
            [(m.shininess, m.reflect, m.transmit, m.ior) for m in mats], sizes["MAX_MATERIALS"]
        ),
    }
    info = np.zeros((sizes["MAX_OBJECTS"], 4), np.int32)
    a, b, c, d = ([] for _ in range(4))
    for k, obj in enumerate(sorted_objects(scene)):
        checker = getattr(obj, "checker", "")
        info[k] = (TYPE_CODES[type(obj).__name__], index[obj.material], index[checker] if checker else -1, 0)
        if isinstance(obj, Sphere):
            rows = [(*obj.center, obj.radius), (), (), ()]
        elif isinstance(obj, Plane):
            n = np.asarray(obj.normal) / np.linalg.norm(obj.normal)
            u, v = plane_axes(obj)
            rows = [n, (*obj.point, obj.square), u, v]
        elif isinstance(obj, Box):
            rows = [obj.min, obj.max, (), ()]
        else:
            corner = np.asarray(obj.a)
            e1, e2 = np.asarray(obj.b) - corner, np.asarray(obj.c) - corner
            n = np.cross(e1, e2)
            rows = [corner, e1, e2, n / np.linalg.norm(n)]
        for column, row in zip((a, b, c, d), rows, strict=True):
            column.append(tuple(row))
    values["u_obj_info"] = info
    for name, column in zip(("u_obj_a", "u_obj_b", "u_obj_c", "u_obj_d"), (a, b, c, d), strict=True):
        values[name] = _vec4(column, sizes["MAX_OBJECTS"])
    return values
