"""Material values for glMaterial: the lecture's four and McReynolds & Blythe's table (lecture page 96).

The lecture (page 92) says lit objects have material properties, not colours: ambient, diffuse and
specular reflection factors per R, G, B and a specular concentration (shininess). Page 96 prints four
materials from McReynolds & Blythe's SIGGRAPH course "Advanced Graphics Programming Techniques Using
OpenGL"; the course gives a fuller table, reproduced here.

The published table gives shininess as a fraction of 128 (e.g. 0.4); GL wants the exponent itself
(0..128), so every value here is already multiplied by 128 (0.4 -> 51.2, as the lecture prints it).
"""

from __future__ import annotations

from dataclasses import dataclass

RGBA = tuple[float, float, float, float]

# GL enum values, so that `apply` needs no GL import (the values are fixed by the GL specification).
GL_FRONT = 0x0404
GL_BACK = 0x0405
GL_FRONT_AND_BACK = 0x0408
GL_AMBIENT = 0x1200
GL_DIFFUSE = 0x1201
GL_SPECULAR = 0x1202
GL_EMISSION = 0x1600
GL_SHININESS = 0x1601


@dataclass(frozen=True)
class Material:
    """One glMaterial parameter set: RGBA reflection factors and GL shininess (0..128). The lighting
        model (app/oracle/lighting_model.py) evaluates these; the ray tracer's surfaces add mirror and
        refraction to RGB factors (`TracerMaterial` in app/raytrace/scene_file.py); GL's own per-face state,
    which glMaterial changes property by property, is a `MaterialState` (below)."""

    name: str
    ambient: RGBA
    diffuse: RGBA
    specular: RGBA
    emission: RGBA = (0.0, 0.0, 0.0, 1.0)
    shininess: float = 0.0


@dataclass
class MaterialState:
    """One face's glMaterial state as GL keeps it (state table 6.13), GL's initial values: mutable,
    since glMaterial, GL_COLOR_MATERIAL and display lists change single properties of it
    (app/gl/lighting_state.py). A `Material` is a named, frozen set of the same values to apply;
    the lighting model (app/oracle/lighting_model.py) evaluates either."""

    ambient: RGBA = (0.2, 0.2, 0.2, 1.0)
    diffuse: RGBA = (0.8, 0.8, 0.8, 1.0)
    specular: RGBA = (0.0, 0.0, 0.0, 1.0)
    emission: RGBA = (0.0, 0.0, 0.0, 1.0)
    shininess: float = 0.0

    def copy(self) -> MaterialState:
        return MaterialState(self.ambient, self.diffuse, self.specular, self.emission, self.shininess)

    def values(self) -> tuple[float, ...]:
        """17 floats: ambient, diffuse, specular, emission (RGBA each), shininess."""
        return self.ambient + self.diffuse + self.specular + self.emission + (self.shininess,)


def _material(name: str, ambient, diffuse, specular, shininess_fraction: float, alpha: float = 1.0):
    """A table row: RGB triples, the published shininess fraction, and the row's alpha."""

    def rgba(rgb) -> RGBA:
        return (float(rgb[0]), float(rgb[1]), float(rgb[2]), float(alpha))

    return Material(
        name=name,
        ambient=rgba(ambient),
        diffuse=rgba(diffuse),
        specular=rgba(specular),
        emission=(0.0, 0.0, 0.0, 1.0),
        shininess=shininess_fraction * 128.0,
    )


# McReynolds & Blythe's table. The gems carry the alpha the course gives them (they are meant to be
# drawn translucent); the metals, plastics and rubbers are opaque.
_TABLE = (
    _material(
        "emerald", (0.0215, 0.1745, 0.0215), (0.07568, 0.61424, 0.07568), (0.633, 0.727811, 0.633), 0.6, 0.55
    ),
    _material("jade", (0.135, 0.2225, 0.1575), (0.54, 0.89, 0.63), (0.316228, 0.316228, 0.316228), 0.1, 0.95),
    _material(
        "obsidian",
        (0.05375, 0.05, 0.06625),
        (0.18275, 0.17, 0.22525),
        (0.332741, 0.328634, 0.346435),
        0.3,
        0.82,
    ),
    _material(
        "pearl", (0.25, 0.20725, 0.20725), (1.0, 0.829, 0.829), (0.296648, 0.296648, 0.296648), 0.088, 0.922
    ),
    _material(
        "ruby",
        (0.1745, 0.01175, 0.01175),
        (0.61424, 0.04136, 0.04136),
        (0.727811, 0.626959, 0.626959),
        0.6,
        0.55,
    ),
    _material(
        "turquoise",
        (0.1, 0.18725, 0.1745),
        (0.396, 0.74151, 0.69102),
        (0.297254, 0.30829, 0.306678),
        0.1,
        0.8,
    ),
    _material(
        "brass",
        (0.329412, 0.223529, 0.027451),
        (0.780392, 0.568627, 0.113725),
        (0.992157, 0.941176, 0.807843),
        0.21794872,
    ),
    _material(
        "bronze", (0.2125, 0.1275, 0.054), (0.714, 0.4284, 0.18144), (0.393548, 0.271906, 0.166721), 0.2
    ),
    _material(
        "polished_bronze", (0.25, 0.148, 0.06475), (0.4, 0.2368, 0.1036), (0.774597, 0.458561, 0.200621), 0.6
    ),
    _material("chrome", (0.25, 0.25, 0.25), (0.4, 0.4, 0.4), (0.774597, 0.774597, 0.774597), 0.6),
    _material(
        "copper", (0.19125, 0.0735, 0.0225), (0.7038, 0.27048, 0.0828), (0.256777, 0.137622, 0.086014), 0.1
    ),
    _material(
        "polished_copper",
        (0.2295, 0.08825, 0.0275),
        (0.5508, 0.2118, 0.066),
        (0.580594, 0.223257, 0.0695701),
        0.4,
    ),
    _material(
        "gold", (0.24725, 0.1995, 0.0745), (0.75164, 0.60648, 0.22648), (0.628281, 0.555802, 0.366065), 0.4
    ),
    _material(
        "polished_gold",
        (0.24725, 0.2245, 0.0645),
        (0.34615, 0.3143, 0.0903),
        (0.797357, 0.723991, 0.208006),
        0.65,
    ),
    _material(
        "pewter",
        (0.105882, 0.058824, 0.113725),
        (0.427451, 0.470588, 0.541176),
        (0.333333, 0.333333, 0.521569),
        0.076923,
    ),
    _material("silver", (0.19225,) * 3, (0.50754,) * 3, (0.508273,) * 3, 0.4),
    _material("polished_silver", (0.23125,) * 3, (0.2775,) * 3, (0.773911,) * 3, 0.7),
    _material("black_plastic", (0.0, 0.0, 0.0), (0.01, 0.01, 0.01), (0.5, 0.5, 0.5), 0.25),
    _material("cyan_plastic", (0.0, 0.1, 0.06), (0.0, 0.50980392, 0.50980392), (0.50196078,) * 3, 0.25),
    _material("green_plastic", (0.0, 0.0, 0.0), (0.1, 0.35, 0.1), (0.45, 0.55, 0.45), 0.25),
    _material("red_plastic", (0.0, 0.0, 0.0), (0.5, 0.0, 0.0), (0.7, 0.6, 0.6), 0.25),
    _material("white_plastic", (0.0, 0.0, 0.0), (0.55, 0.55, 0.55), (0.7, 0.7, 0.7), 0.25),
    _material("yellow_plastic", (0.0, 0.0, 0.0), (0.5, 0.5, 0.0), (0.6, 0.6, 0.5), 0.25),
    _material("black_rubber", (0.02, 0.02, 0.02), (0.01, 0.01, 0.01), (0.4, 0.4, 0.4), 0.078125),
    _material("cyan_rubber", (0.0, 0.05, 0.05), (0.4, 0.5, 0.5), (0.04, 0.7, 0.7), 0.078125),
    _material("green_rubber", (0.0, 0.05, 0.0), (0.4, 0.5, 0.4), (0.04, 0.7, 0.04), 0.078125),
    _material("red_rubber", (0.05, 0.0, 0.0), (0.5, 0.4, 0.4), (0.7, 0.04, 0.04), 0.078125),
    _material("white_rubber", (0.05, 0.05, 0.05), (0.5, 0.5, 0.5), (0.7, 0.7, 0.7), 0.078125),
    _material("yellow_rubber", (0.05, 0.05, 0.0), (0.5, 0.5, 0.4), (0.7, 0.7, 0.04), 0.078125),
)

MATERIALS: dict[str, Material] = {material.name: material for material in _TABLE}

# The lecture's print (page 96), one column per k_a, k_d, k_s; where a material has one row the
# value holds for R, G and B alike. Silver, gold and brass agree with the published table. Copper's
# printed ambient red is 0.19225 where the published table has 0.19125 — a typo in the lecture (0.19225
# is silver's ambient, the line above it). Both are kept: MATERIALS["copper"] is the published value,
# LECTURE_MATERIALS["copper"] is what the lecture prints.
LECTURE_MATERIALS: dict[str, Material] = {
    "silver": _material("silver", (0.19225,) * 3, (0.50754,) * 3, (0.508273,) * 3, 51.2 / 128.0),
    "copper": _material(
        "copper",
        (0.19225, 0.0735, 0.0225),
        (0.7038, 0.27048, 0.0828),
        (0.256777, 0.137622, 0.086014),
        12.8 / 128.0,
    ),
    "gold": _material(
        "gold",
        (0.24725, 0.1995, 0.0745),
        (0.75164, 0.60648, 0.22648),
        (0.628281, 0.555802, 0.366065),
        51.2 / 128.0,
    ),
    "brass": _material(
        "brass",
        (0.329412, 0.223529, 0.027451),
        (0.780392, 0.568627, 0.113725),
        (0.992157, 0.941176, 0.807843),
        27.8974 / 128.0,
    ),
}


def apply(gl, material: Material, face: int = GL_FRONT_AND_BACK) -> None:
    """Issue the glMaterialfv / glMaterialf calls for `material` on `face`, on any GL namespace.

    `gl` is anything with PyOpenGL's names: `OpenGL.GL`, the native oracle or the emulation.
    """
    gl.glMaterialfv(face, GL_AMBIENT, material.ambient)
    gl.glMaterialfv(face, GL_DIFFUSE, material.diffuse)
    gl.glMaterialfv(face, GL_SPECULAR, material.specular)
    gl.glMaterialfv(face, GL_EMISSION, material.emission)
    gl.glMaterialf(face, GL_SHININESS, material.shininess)
