"""Export a scene file to POV-Ray 3.7 (lecture page 103: POV-Ray is a ray tracer whose model is a text file).

The mapping, and why it is exact for opaque scenes:

- camera: POV-Ray's ray through screen point (x, y) in [-½, ½]² is direction + x·right + y·up, so
  `direction`, `right` and `up` are given explicitly (no `look_at`, whose handedness rules differ).
- our light: emission + k_a·I_ambient + Σ I_e (k_d (N·L) + k_s (R·V)^n). POV-Ray's: pigment ×
  (ambient × ambient_light + diffuse × (N·L) × light) + phong × (R·V)^phong_size × light. With pigment
  = k_d, diffuse 1, ambient_light 1 and ambient = (k_a·I_ambient + emission) / k_d per channel, and
  phong = k_s, the two are the same whenever k_s is grey and k_d has no zero channel (else: warned).
- reflection k_r is `reflection`, max_depth is `max_trace_level` − 1, min_weight is `adc_bailout`.
- refraction: POV-Ray mixes (1 − transmit)·surface + transmit·refracted and lets light through
  transparent objects in shadow tests; we add k_t·refracted on top and block. The pigment is divided
  by (1 − k_t) to restore the surface term; the shadow difference remains (warned).
- Blinn's (N·H)^n (`specular = "half"`) is POV-Ray's `specular` with `roughness` 1/n.

Every place where the export is not exact gets a `// not exact:` comment in the file and a line in
the returned warnings (the CLI prints them on stderr).
"""

from __future__ import annotations

import numpy as np

from app.raytrace.camera import camera_frame
from app.raytrace.scene_file import Box, Plane, SceneDescription, Sphere, TracerMaterial, Triangle
from app.raytrace.shapes import plane_axes


def _v(values) -> str:
    return "<" + ", ".join(f"{float(x):.9g}" for x in values) + ">"


class _Export:
    def __init__(self, scene: SceneDescription) -> None:
        self.scene = scene
        self.warnings: list[str] = []
        self.lines: list[str] = []

    def inexact(self, where: str, why: str) -> str:
        self.warnings.append(f"{where}: {why}")
        return f"// not exact: {why}"

    def texture(self, m: TracerMaterial) -> list[str]:
        render = self.scene.render
        where = f"material {m.name!r}"
        notes: list[str] = []
        if m.light:
            return [f"texture {{ pigment {{ rgb {_v(m.emission)} }} finish {{ ambient 1 diffuse 0 }} }}"]
        kd = np.asarray(m.diffuse)
        glow = np.asarray(m.ambient) * np.asarray(render.ambient) + np.asarray(m.emission)
        ambient = np.divide(glow, kd, out=np.zeros(3), where=kd > 0)
        if np.any((kd == 0) & (glow > 0)):
            notes.append(self.inexact(where, "ambient/emission on a channel with k_d = 0 is lost"))
        transmit = m.transmit
        pigment = kd / (1.0 - transmit) if transmit < 1.0 else kd
        if transmit > 0:
            if transmit >= 1.0:
                notes.append(self.inexact(where, "transmit 1 leaves POV-Ray no surface colour"))
            notes.append(
                self.inexact(where, "POV-Ray lets light through transparent objects; ours blocks shadow rays")
            )
        ks = np.asarray(m.specular)
        finish = [f"ambient rgb {_v(ambient)}", "diffuse 1"]
        if ks.any():
            amount = float(ks.mean())
            if np.ptp(ks) > 1e-9:
                shown = ", ".join(f"{x:.4g}" for x in ks)
                notes.append(self.inexact(where, f"coloured k_s ({shown}) as grey {amount:.4g}"))
            if m.shininess == 0:
                notes.append(self.inexact(where, "shininess 0 (flat highlight) has no POV-Ray equivalent"))
            if render.specular == "half":
                finish.append(f"specular {amount:.9g} roughness {1.0 / max(m.shininess, 1e-6):.9g}")
            else:
                finish.append(f"phong {amount:.9g} phong_size {m.shininess:.9g}")
        if m.reflect > 0:
            finish.append(f"reflection {{ {m.reflect:.9g} }}")
        lines = [f"// {m.name}" + (f" (table: {m.table})" if m.table else ""), *notes]
        pigment_text = f"rgbt <{', '.join(f'{x:.9g}' for x in pigment)}, {transmit:.9g}>"
        lines.append(f"texture {{ pigment {{ {pigment_text} }} finish {{ {' '.join(finish)} }} }}")
        return lines

    def interior(self, m: TracerMaterial) -> str:
        return f" interior {{ ior {m.ior:.9g} }}" if m.transmit > 0 else ""

    def object(self, obj) -> list[str]:
        mat = self.scene.materials[obj.material]
        if isinstance(obj, Sphere):
            head = f"sphere {{ {_v(obj.center)}, {obj.radius:.9g}"
        elif isinstance(obj, Box):
            head = f"box {{ {_v(obj.min)}, {_v(obj.max)}"
        elif isinstance(obj, Triangle):
            head = f"triangle {{ {_v(obj.a)}, {_v(obj.b)}, {_v(obj.c)}"
        else:
            n = np.asarray(obj.normal) / np.linalg.norm(obj.normal)
            head = f"plane {{ {_v(n)}, {float(n @ np.asarray(obj.point)):.9g}"
        body = self.texture(mat)
        if isinstance(obj, Plane) and obj.checker:
            body = self.checker(obj)
        return [head, *("  " + line for line in body), f" {self.interior(mat)} }}".rstrip() + ""]

    def checker(self, plane: Plane) -> list[str]:
        """POV-Ray's checker is 3-D (parity of ⌊x⌋ + ⌊y⌋ + ⌊z⌋); a matrix puts the plane's two axes
        on x and z, scaled by the square, and the plane half a square up y so ⌊y⌋ is constant."""
        u, v = plane_axes(plane)
        n = np.asarray(plane.normal) / np.linalg.norm(plane.normal)
        s = plane.square
        origin = np.asarray(plane.point) - 0.5 * s * n
        rows = [s * u, s * n, s * v, origin]
        matrix = ", ".join(f"{float(x):.9g}" for row in rows for x in row)
        first = self.texture(self.scene.materials[plane.material])
        second = self.texture(self.scene.materials[plane.checker])
        return [
            "texture { checker",
            *("  " + line for line in first),
            *("  " + line for line in second),
            f"  matrix <{matrix}>",
            "}",
        ]

    def build(self) -> str:
        scene, render = self.scene, self.scene.render
        frame = camera_frame(scene.camera)
        out = [
            "// POV-Ray 3.7 export of " + scene.path + " (python -m app raytrace --pov)",
            "#version 3.7;",
            "global_settings {",
            "  assumed_gamma 1.0",
            "  ambient_light rgb <1, 1, 1>",
            f"  max_trace_level {render.max_depth + 1}",
            f"  adc_bailout {max(render.min_weight, 1e-6):.9g}",
            "}",
            f"background {{ rgb {_v(render.background)} }}",
            "camera {",
            "  perspective",
            f"  location {_v(frame.eye)}",
            f"  direction {_v(frame.forward)}",
            f"  right {_v(2.0 * frame.right)}",
            f"  up {_v(2.0 * frame.up)}",
            "}",
        ]
        for i, light in enumerate(scene.lights):
            line = f"light_source {{ {_v(light.position)} color rgb {_v(light.color)} }}"
            a, b, c = light.attenuation
            if b or c:
                why = f"attenuation 1/({a} + {b} d + {c} d^2) dropped: POV-Ray's fade has another form"
                out.append(self.inexact(f"light #{i + 1}", why))
            elif a != 1.0:
                line = line[:-2] + f" * {1.0 / a:.9g} }}"  # a constant attenuation is a dimmer light
            out.append(line)
        if render.max_depth > 0:
            out.append("// rays past max_trace_level are not traced, like ours past max_depth")
        for obj in scene.objects:
            out.extend(self.object(obj))
        return "\n".join(out) + "\n"


def export_pov(scene: SceneDescription) -> tuple[str, list[str]]:
    """The POV-Ray 3.7 scene text and the list of places where it is not exact."""
    export = _Export(scene)
    return export.build(), export.warnings
