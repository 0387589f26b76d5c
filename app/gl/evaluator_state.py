"""The evaluators' state (GL 1.x §5.1, table 6.27): one map per GL_MAP1_* and GL_MAP2_* target, its
control points copied as float32 the way Mesa copies them (src/mesa/main/eval.c: the components
the target has, read at the caller's strides, doubles rounded to float), its domain and Mesa's
stored reciprocal of it, and the two grids of glMapGrid. Whether a map is enabled, and
GL_AUTO_NORMAL, are capabilities in `State.enabled` like every other (EVALUATOR_CAPS)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from app.enums import GL

F32 = np.float32

# Components per control point, and the map's initial single control point (GL's table 5.1 and
# the initial values of table 6.27).
MAP_TARGETS = {
    "VERTEX_3": (3, (0.0, 0.0, 0.0)),
    "VERTEX_4": (4, (0.0, 0.0, 0.0, 1.0)),
    "INDEX": (1, (1.0,)),
    "COLOR_4": (4, (1.0, 1.0, 1.0, 1.0)),
    "NORMAL": (3, (0.0, 0.0, 1.0)),
    "TEXTURE_COORD_1": (1, (0.0,)),
    "TEXTURE_COORD_2": (2, (0.0, 0.0)),
    "TEXTURE_COORD_3": (3, (0.0, 0.0, 0.0)),
    "TEXTURE_COORD_4": (4, (0.0, 0.0, 0.0, 1.0)),
}
MAP1 = {GL[f"GL_MAP1_{name}"]: name for name in MAP_TARGETS}
MAP2 = {GL[f"GL_MAP2_{name}"]: name for name in MAP_TARGETS}
GL_AUTO_NORMAL = GL["GL_AUTO_NORMAL"]
EVALUATOR_CAPS = {*MAP1, *MAP2, GL_AUTO_NORMAL}
MAX_EVAL_ORDER = 30


@dataclass
class Map:
    """One map: control points (order, dim) for a curve, (uorder, vorder, dim) for a surface."""

    points: np.ndarray
    u1: np.float32 = F32(0.0)  # the domain, in float as Mesa keeps it (glMap*d rounds it)
    u2: np.float32 = F32(1.0)
    v1: np.float32 = F32(0.0)
    v2: np.float32 = F32(1.0)

    @property
    def du(self) -> np.float32:  # Mesa stores 1 / (u2 - u1) in float and multiplies by it
        return F32(1.0) / (self.u2 - self.u1)

    @property
    def dv(self) -> np.float32:
        return F32(1.0) / (self.v2 - self.v1)

    def mapped_u(self, u: np.ndarray) -> np.ndarray:
        return (u - self.u1) * self.du

    def mapped_v(self, v: np.ndarray) -> np.ndarray:
        return (v - self.v1) * self.dv


def _initial(surface: bool) -> dict[str, Map]:
    out = {}
    for name, (_, point) in MAP_TARGETS.items():
        shape = (1, 1, len(point)) if surface else (1, len(point))
        out[name] = Map(np.array(point, dtype=F32).reshape(shape))
    return out


@dataclass
class Evaluators:
    map1: dict[str, Map] = field(default_factory=lambda: _initial(False))
    map2: dict[str, Map] = field(default_factory=lambda: _initial(True))
    # glMapGrid1: (un, u1, u2); glMapGrid2: (un, u1, u2, vn, v1, v2), the ends as float32
    grid1: tuple = (1, F32(0.0), F32(1.0))
    grid2: tuple = (1, F32(0.0), F32(1.0), 1, F32(0.0), F32(1.0))
    # Evaluations of glEvalCoord/glEvalPoint primitives by the maps and parameters they used
    # (app/gl/evaluator_vertices.py); a map is replaced, never changed, so its id keys it.
    cache: dict = field(default_factory=dict)

    def active(self, enabled: set, surface: bool) -> dict[str, tuple[Map, int]]:
        """The maps an evaluation uses, by the attribute they give: "position", "color",
        "normal", "texcoord", each with its size. As Mesa chooses (src/mesa/vbo/vbo_exec_eval.c):
        VERTEX_4 before VERTEX_3, the texture coordinate map with the most components first;
        GL_MAP*_INDEX is never evaluated in RGBA mode."""
        maps, prefix = (self.map2, "GL_MAP2_") if surface else (self.map1, "GL_MAP1_")
        on = {name for name in MAP_TARGETS if GL[prefix + name] in enabled}
        out: dict[str, tuple[Map, int]] = {}
        if "COLOR_4" in on:
            out["color"] = (maps["COLOR_4"], 4)
        for n in (4, 3, 2, 1):
            if f"TEXTURE_COORD_{n}" in on:
                out["texcoord"] = (maps[f"TEXTURE_COORD_{n}"], n)
                break
        if "NORMAL" in on:
            out["normal"] = (maps["NORMAL"], 3)
        if "VERTEX_4" in on:
            out["position"] = (maps["VERTEX_4"], 4)
        elif "VERTEX_3" in on:
            out["position"] = (maps["VERTEX_3"], 3)
        return out

    def has_vertex_map(self, enabled: set, surface: bool) -> bool:
        prefix = "GL_MAP2_" if surface else "GL_MAP1_"
        return GL[prefix + "VERTEX_3"] in enabled or GL[prefix + "VERTEX_4"] in enabled


def copied_points(values, dim: int, orders: tuple[int, ...], strides: tuple[int, ...]) -> np.ndarray:
    """The control points as Mesa copies them: `dim` components of each point, the points read at
    `strides` (in values) from one flat array, rounded to float32. (uorder, dim) or (uorder,
    vorder, dim). Raises ValueError where the array is too short."""
    flat = np.asarray(values, dtype=np.float64).reshape(-1)
    if len(orders) == 1:
        index = np.arange(orders[0])[:, None] * strides[0] + np.arange(dim)[None, :]
    else:
        index = (
            np.arange(orders[0])[:, None, None] * strides[0]
            + np.arange(orders[1])[None, :, None] * strides[1]
            + np.arange(dim)[None, None, :]
        )
    if index.max() >= flat.size:
        raise ValueError(f"{flat.size} values, and the orders and strides read {index.max() + 1}")
    return flat[index].astype(F32)


# glGet* of the evaluators' state (app/gl/state_calls.py merges them into its QUERIES).
EVALUATOR_QUERIES = {
    GL["GL_MAP1_GRID_DOMAIN"]: lambda s: np.array(s.evaluators.grid1[1:], dtype=np.float64),
    GL["GL_MAP1_GRID_SEGMENTS"]: lambda s: s.evaluators.grid1[0],
    GL["GL_MAP2_GRID_DOMAIN"]: lambda s: np.array(
        [s.evaluators.grid2[i] for i in (1, 2, 4, 5)], dtype=np.float64
    ),
    GL["GL_MAP2_GRID_SEGMENTS"]: lambda s: np.array(
        [s.evaluators.grid2[0], s.evaluators.grid2[3]], dtype=np.float64
    ),
    GL["GL_MAX_EVAL_ORDER"]: lambda s: MAX_EVAL_ORDER,
}
