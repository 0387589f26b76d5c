"""GLU's NURBS renderer on the emulated namespace, with PyOpenGL's names: gluNewNurbsRenderer and
its properties, gluBeginSurface/gluNurbsSurface/gluEndSurface and gluBeginCurve/gluNurbsCurve/
gluEndCurve, gluNurbsCallback. At the end call the surface is tessellated as libGLU does it
(app/models/nurbs.py) and handed to primitive assembly with the values Mesa's evaluators would
compute, so it goes where libGLU's goes: into the batch, or into the display list being compiled;
in GLU_NURBS_TESSELLATOR mode its primitives go to the program's callbacks instead, as libGLU's own
evaluator makes them.

Not emulated, refused by name: trimming (gluBeginTrim, gluPwlCurve)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from app.enums import GL
from app.gl.batch import LIT_LAYOUTS, TEXTURED, texcoord_columns
from app.gl.commands import unsupported
from app.models import nurbs
from app.models.nurbs_sampling import DOMAIN_DISTANCE, PARAMETRIC_ERROR, PATH_LENGTH, Sampling

NURBS_CONSTANTS = {
    "GLU_AUTO_LOAD_MATRIX": 100200,
    "GLU_CULLING": 100201,
    "GLU_PARAMETRIC_TOLERANCE": 100202,
    "GLU_SAMPLING_TOLERANCE": 100203,
    "GLU_DISPLAY_MODE": 100204,
    "GLU_SAMPLING_METHOD": 100205,
    "GLU_U_STEP": 100206,
    "GLU_V_STEP": 100207,
    "GLU_NURBS_MODE": 100160,
    "GLU_NURBS_TESSELLATOR": 100161,
    "GLU_NURBS_RENDERER": 100162,
    "GLU_PATH_LENGTH": 100215,
    "GLU_PARAMETRIC_ERROR": 100216,
    "GLU_DOMAIN_DISTANCE": 100217,
    "GLU_OUTLINE_POLYGON": 100240,
    "GLU_OUTLINE_PATCH": 100241,
    "GLU_MAP1_TRIM_2": 100210,
    "GLU_MAP1_TRIM_3": 100211,
    "GLU_NURBS_ERROR": 100103,
    "GLU_NURBS_BEGIN": 100164,
    "GLU_NURBS_VERTEX": 100165,
    "GLU_NURBS_NORMAL": 100166,
    "GLU_NURBS_COLOR": 100167,
    "GLU_NURBS_TEXTURE_COORD": 100168,
    "GLU_NURBS_END": 100169,
    "GLU_NURBS_BEGIN_DATA": 100170,
    "GLU_NURBS_VERTEX_DATA": 100171,
    "GLU_NURBS_NORMAL_DATA": 100172,
    "GLU_NURBS_COLOR_DATA": 100173,
    "GLU_NURBS_TEXTURE_COORD_DATA": 100174,
    "GLU_NURBS_END_DATA": 100175,
}
# the tessellator's callbacks by GLU name: (kind, with the user data)
CALLBACKS = {
    NURBS_CONSTANTS[f"GLU_NURBS_{kind}{data}"]: (kind.lower(), bool(data))
    for kind in ("BEGIN", "VERTEX", "NORMAL", "COLOR", "TEXTURE_COORD", "END")
    for data in ("", "_DATA")
}
C = NURBS_CONSTANTS
FILL = 100012  # GLU_FILL
NURBS_ERROR1 = 100251  # GLU_NURBS_ERROR1: "spline order un-supported"
DISPLAY = {FILL: "fill", C["GLU_OUTLINE_POLYGON"]: "polygon", C["GLU_OUTLINE_PATCH"]: "patch"}
METHODS = {
    C["GLU_PATH_LENGTH"]: PATH_LENGTH,
    C["GLU_PARAMETRIC_ERROR"]: PARAMETRIC_ERROR,
    C["GLU_DOMAIN_DISTANCE"]: DOMAIN_DISTANCE,
}
MAPS = {
    "VERTEX_3": "vertex3",
    "VERTEX_4": "vertex4",
    "NORMAL": "normal",
    "COLOR_4": "color4",
    "TEXTURE_COORD_1": "texcoord1",
    "TEXTURE_COORD_2": "texcoord2",
    "TEXTURE_COORD_3": "texcoord3",
    "TEXTURE_COORD_4": "texcoord4",
}
SURFACE_TARGETS = {GL[f"GL_MAP2_{name}"]: target for name, target in MAPS.items()}
CURVE_TARGETS = {GL[f"GL_MAP1_{name}"]: target for name, target in MAPS.items()}
PROPERTIES = ", ".join(
    name for name in C if name.endswith(("MATRIX", "CULLING", "TOLERANCE", "MODE", "METHOD", "_STEP"))
)
# GL_AUTO_NORMAL: Mesa's evaluators derive the normal from the vertex map (glEnable'd here so
# NURBS surfaces can use it; GL's own evaluators share it)
NURBS_CAPS = {GL["GL_AUTO_NORMAL"]}


@dataclass
class NurbsRenderer:
    """libGLU's GLUnurbs: gluNewNurbsRenderer's properties (libnurbs/interface/glrenderer.cc)."""

    sampling: Sampling = field(default_factory=Sampling)
    display: int = FILL
    culling: bool = False
    auto_load: bool = True
    smat: np.ndarray | None = None  # gluLoadSamplingMatrices' (auto_load off)
    cmat: np.ndarray | None = None
    kind: str | None = None  # "surface" or "curve" between its begin and end
    maps: list = field(default_factory=list)
    error_callback: object = None  # gluNurbsCallback(GLU_NURBS_ERROR)
    tessellator: bool = False  # GLU_NURBS_MODE GLU_NURBS_TESSELLATOR: primitives to callbacks
    callbacks: dict = field(default_factory=dict)  # (kind, with data) -> function
    user_data: object = None  # gluNurbsCallbackData

    def call(self, kind: str, *args) -> None:
        """libGLU's OpenGLSurfaceEvaluator::*CallBack: the _DATA callback if set, else the plain."""
        function = self.callbacks.get((kind, True))
        if function is not None:
            function(*args, self.user_data)
        elif (function := self.callbacks.get((kind, False))) is not None:
            function(*args)

    def valid(self, knots, order: int) -> bool:
        """libGLU drops a map whose knots are invalid, reporting GLU_NURBS_ERROR1 + n - 1 to the
        error callback (NurbsTessellator::do_check_knots)."""
        error = nurbs.knot_error(knots, order)
        if error and self.error_callback is not None:
            self.error_callback(NURBS_ERROR1 + error - 1)
        return error == 0


@dataclass
class _Current:
    color: tuple
    normal: tuple
    texcoord: tuple


def _renderer(function: str, nurb) -> NurbsRenderer:
    if not isinstance(nurb, NurbsRenderer):
        raise TypeError(
            f"{function}: {nurb!r} is not a NURBS renderer; accepted: what gluNewNurbsRenderer returned"
        )
    return nurb


def _column_major(m) -> np.ndarray:
    return np.asarray(m, np.float64).reshape(4, 4).T


def _matrices(clip_from_object: np.ndarray, viewport) -> tuple[np.ndarray, np.ndarray]:
    """GLUnurbs::loadGLMatrices: the culling matrix (object to clip, for row vectors) and the
    sampling one (x, y scaled to half the viewport in pixels, z dropped)."""
    cmat = clip_from_object.T.astype(np.float32)
    smat = cmat.copy()
    smat[:, 0] *= np.float32(0.5 * viewport[2])
    smat[:, 1] *= np.float32(0.5 * viewport[3])
    smat[:, 2] = 0.0
    return smat, cmat


class GluNurbsCalls:
    def gluNewNurbsRenderer(self) -> NurbsRenderer:
        return NurbsRenderer()

    def gluDeleteNurbsRenderer(self, nurb) -> None:
        _renderer("gluDeleteNurbsRenderer", nurb)

    def gluNurbsProperty(self, nurb, prop, value) -> None:
        r = _renderer("gluNurbsProperty", nurb)
        value = float(value)
        if prop == C["GLU_AUTO_LOAD_MATRIX"]:
            r.auto_load = value != 0.0
        elif prop == C["GLU_CULLING"]:
            r.culling = value != 0.0
        elif prop == C["GLU_SAMPLING_METHOD"]:
            if value not in METHODS:
                raise unsupported(
                    "gluNurbsProperty",
                    f"GLU_SAMPLING_METHOD {value:g} (path length, parametric error and domain distance are)",
                )
            r.sampling.method = METHODS[value]
        elif prop == C["GLU_SAMPLING_TOLERANCE"]:
            r.sampling.tolerance = value
        elif prop == C["GLU_PARAMETRIC_TOLERANCE"]:
            r.sampling.error = value
        elif prop == C["GLU_DISPLAY_MODE"]:
            if value in (FILL, C["GLU_OUTLINE_PATCH"], C["GLU_OUTLINE_POLYGON"]):
                r.display = int(value)  # libGLU ignores other values (GLU_INVALID_VALUE)
        elif prop == C["GLU_U_STEP"]:
            r.sampling.u_step = max(value, 0.0)
        elif prop == C["GLU_V_STEP"]:
            r.sampling.v_step = max(value, 0.0)
        elif prop == C["GLU_NURBS_MODE"]:
            if value in (C["GLU_NURBS_TESSELLATOR"], C["GLU_NURBS_RENDERER"]):
                r.tessellator = value == C["GLU_NURBS_TESSELLATOR"]
        else:
            raise ValueError(f"gluNurbsProperty: property {prop!r} is not one of {PROPERTIES}")

    def gluGetNurbsProperty(self, nurb, prop, value=None) -> float:
        r = _renderer("gluGetNurbsProperty", nurb)
        methods = {v: k for k, v in METHODS.items()}
        table = {
            C["GLU_AUTO_LOAD_MATRIX"]: float(r.auto_load),
            C["GLU_CULLING"]: float(r.culling),
            C["GLU_SAMPLING_METHOD"]: float(methods[r.sampling.method]),
            C["GLU_SAMPLING_TOLERANCE"]: r.sampling.tolerance,
            C["GLU_PARAMETRIC_TOLERANCE"]: r.sampling.error,
            C["GLU_DISPLAY_MODE"]: float(r.display),
            C["GLU_U_STEP"]: r.sampling.u_step,
            C["GLU_V_STEP"]: r.sampling.v_step,
            C["GLU_NURBS_MODE"]: float(C["GLU_NURBS_TESSELLATOR" if r.tessellator else "GLU_NURBS_RENDERER"]),
        }
        if prop not in table:
            raise ValueError(f"gluGetNurbsProperty: property {prop!r} is not one of {PROPERTIES}")
        if value is not None:
            value[0] = table[prop]
        return table[prop]

    def gluLoadSamplingMatrices(self, nurb, model, projection, viewport) -> None:
        r = _renderer("gluLoadSamplingMatrices", nurb)
        r.smat, r.cmat = _matrices(_column_major(projection) @ _column_major(model), list(viewport))

    def gluNurbsCallback(self, nurb, which, function) -> None:
        r = _renderer("gluNurbsCallback", nurb)
        if which == C["GLU_NURBS_ERROR"]:
            r.error_callback = function
        elif which in CALLBACKS:
            r.callbacks[CALLBACKS[which]] = function
        else:
            raise ValueError(f"gluNurbsCallback: {which!r} is not a GLU_NURBS_* callback name")

    def gluNurbsCallbackData(self, nurb, data) -> None:
        _renderer("gluNurbsCallbackData", nurb).user_data = data

    gluNurbsCallbackDataEXT = gluNurbsCallbackData

    def gluBeginSurface(self, nurb) -> None:
        r = _renderer("gluBeginSurface", nurb)
        r.kind, r.maps = "surface", []

    def gluBeginCurve(self, nurb) -> None:
        r = _renderer("gluBeginCurve", nurb)
        r.kind, r.maps = "curve", []

    def gluBeginTrim(self, nurb) -> None:
        raise unsupported("gluBeginTrim", "trimming curves")

    def gluEndTrim(self, nurb) -> None:
        raise unsupported("gluEndTrim", "trimming curves")

    def gluPwlCurve(self, nurb, *args) -> None:
        raise unsupported("gluPwlCurve", "trimming curves")

    def gluNurbsSurface(self, nurb, s_knots, t_knots, control, target, *rest) -> None:
        r = _renderer("gluNurbsSurface", nurb)
        if rest:  # the C spelling: (nurb, sCount, sKnots, tCount, tKnots, sStride, tStride, ctl, sOrder, tOrder, type)
            raise TypeError("gluNurbsSurface: takes (nurb, sKnots, tKnots, control, type), PyOpenGL's form")
        if r.kind == "curve":
            raise unsupported("gluNurbsSurface", "a surface inside gluBeginCurve")
        if target not in SURFACE_TARGETS:
            raise unsupported(
                "gluNurbsSurface",
                f"map type {target!r} (the GL_MAP2_* vertex, normal, colour and texture maps are)",
            )
        control = np.asarray(control, np.float32)
        s, t = np.asarray(s_knots, np.float32).ravel(), np.asarray(t_knots, np.float32).ravel()
        if control.ndim != 3 or len(s) <= control.shape[0] or len(t) <= control.shape[1]:
            raise ValueError(
                "gluNurbsSurface: control must be (s count, t count, coordinates) with more knots than points each way"
            )
        if not (r.valid(s, len(s) - control.shape[0]) and r.valid(t, len(t) - control.shape[1])):
            return
        if r.kind != "surface":  # outside begin/end libGLU draws it as its own surface
            self.gluBeginSurface(r)
            r.maps.append(nurbs.Map(SURFACE_TARGETS[target], (s, t), control))
            return self.gluEndSurface(r)
        r.maps.append(nurbs.Map(SURFACE_TARGETS[target], (s, t), control))

    def gluNurbsCurve(self, nurb, knots, control, target, *rest) -> None:
        r = _renderer("gluNurbsCurve", nurb)
        if rest:
            raise TypeError("gluNurbsCurve: takes (nurb, knots, control, type), PyOpenGL's form")
        if r.kind == "surface":
            raise unsupported("gluNurbsCurve", "a trimming curve (gluNurbsCurve inside gluBeginTrim)")
        if target not in CURVE_TARGETS:
            raise unsupported(
                "gluNurbsCurve",
                f"map type {target!r} (the GL_MAP1_* vertex, normal, colour and texture maps are)",
            )
        control = np.asarray(control, np.float32)
        knots = np.asarray(knots, np.float32).ravel()
        if control.ndim != 2 or len(knots) <= control.shape[0]:
            raise ValueError(
                "gluNurbsCurve: control must be (count, coordinates) with more knots than points"
            )
        if not r.valid(knots, len(knots) - control.shape[0]):
            return
        if r.kind != "curve":
            self.gluBeginCurve(r)
            r.maps.append(nurbs.Map(CURVE_TARGETS[target], (knots,), control))
            return self.gluEndCurve(r)
        r.maps.append(nurbs.Map(CURVE_TARGETS[target], (knots,), control))

    def gluEndSurface(self, nurb) -> None:
        r = _renderer("gluEndSurface", nurb)
        maps, r.kind, r.maps = r.maps, None, []
        display = DISPLAY[r.display]
        if r.tessellator:  # no GL drawing: libGLU's own strips to the callbacks
            normals = ("normal", False) in r.callbacks or ("normal", True) in r.callbacks
            has_map = any(m.target == "normal" for m in maps)
            return self._call_back_nurbs(
                "gluEndSurface",
                r,
                maps,
                lambda *a: nurbs.surface(
                    *a, display=display, auto_normal=normals and not has_map, tessellator=True
                ),
                surface=True,
            )
        # libGLU sets both polygon modes for the surface (glsurfeval.cc: polymode), GL_FILL for
        # GLU_FILL, and puts back the front and back modes it read before (endmap2f)
        saved = self.state.polygon_mode
        auto_normal = GL["GL_AUTO_NORMAL"] in self.state.enabled
        wanted = GL["GL_FILL"] if display == "fill" else GL["GL_LINE"]
        always = self.lists.compiling is not None  # a list keeps libGLU's calls
        if always or saved != (wanted, wanted):
            self.glPolygonMode(GL["GL_FRONT_AND_BACK"], wanted)
        try:
            self._draw_nurbs(
                "gluEndSurface",
                r,
                maps,
                lambda *a: nurbs.surface(*a, display=display, auto_normal=auto_normal),
            )
        finally:
            if always or saved != (wanted, wanted):
                self.glPolygonMode(GL["GL_FRONT"], saved[0])
                self.glPolygonMode(GL["GL_BACK"], saved[1])

    def gluEndCurve(self, nurb) -> None:
        r = _renderer("gluEndCurve", nurb)
        maps, r.kind, r.maps = r.maps, None, []
        if r.tessellator:
            tessellate = lambda *a: nurbs.curve(*a, tessellator=True)  # noqa: E731
            return self._call_back_nurbs("gluEndCurve", r, maps, tessellate, surface=False)
        self._draw_nurbs("gluEndCurve", r, maps, nurbs.curve)

    def _tessellate_nurbs(self, function, r: NurbsRenderer, maps, tessellate):
        if r.auto_load:
            smat, cmat = _matrices(self.state.clip_from_object(), self.state.viewport)
        elif r.smat is None:  # never loaded: libnurbs' identity matrices (Mapdesc::identify)
            smat = cmat = np.eye(4, dtype=np.float32)
        else:
            smat, cmat = r.smat, r.cmat
        try:
            return tessellate(maps, r.sampling, smat, cmat, r.culling)
        except nurbs.Unsupported as e:
            raise unsupported(function, str(e)) from None

    def _call_back_nurbs(self, function, r: NurbsRenderer, maps, tessellate, surface: bool) -> None:
        """GLU_NURBS_TESSELLATOR: each primitive to the callbacks as libGLU's inBPMEvalEM (surfaces)
        and inMapMesh1f (curves) make them: begin(mode), per vertex the texture coordinate, colour
        and normal callbacks, then the vertex (a surface's divided by w), then end."""
        for mode, values in self._tessellate_nurbs(function, r, maps, tessellate):
            r.call("begin", GL[mode])
            vertex = values.get("vertex4", values.get("vertex3")).astype(np.float32)
            if surface and vertex.shape[1] == 4:
                vertex = vertex[:, :3] / vertex[:, 3:]
            columns = [
                (kind, values[t].astype(np.float32))
                for kind, t in (
                    ("texture_coord", next((t for t in values if t.startswith("texcoord")), None)),
                    ("color", "color4"),
                    ("normal", "normal"),
                )
                if t in values
            ]
            for k in range(len(vertex)):
                for kind, a in columns:
                    r.call(kind, a[k].copy())
                r.call("vertex", vertex[k].copy())
            r.call("end")

    def _draw_nurbs(self, function, r: NurbsRenderer, maps, tessellate) -> None:
        if self.assembly.mode is not None:
            return self.errors.record("GL_INVALID_OPERATION", f"{function} between glBegin and glEnd")
        self._issue_nurbs(self._tessellate_nurbs(function, r, maps, tessellate))

    def _issue_nurbs(self, primitives) -> None:
        """Each primitive to assembly as one array of vertices, per vertex what Mesa's glEvalCoord
        issues: the attribute maps' values (normal, colour, texture coordinate) in the layout's
        columns, the current values in the others, then the vertex."""
        current, assembly = self.current, self.assembly
        before = _Current(current.color, current.normal, tuple(current.texcoord))
        for mode, values in primitives:
            assembly.begin(GL[mode])
            layout = assembly.layout
            tail = np.array(current.values, dtype=np.float32)
            vertex = values.get("vertex4", values.get("vertex3"))
            rows = np.empty((len(vertex), 4 + tail.size), np.float32)
            rows[:, 4:] = tail
            rows[:, 3] = 1.0
            rows[:, : vertex.shape[1]] = vertex
            lit = layout in LIT_LAYOUTS
            if "normal" in values:
                at = 4 if lit else 8  # the normal's columns (app/gl/batch.py)
                rows[:, at : at + 3] = values["normal"][:, :3]
            if "color4" in values and not lit:
                rows[:, 4:8] = values["color4"][:, :4]
            coords = next((v for t, v in values.items() if t.startswith("texcoord")), None)
            if coords is not None and layout in TEXTURED:
                at = texcoord_columns(layout).start
                rows[:, at : at + 4] = (0.0, 0.0, 0.0, 1.0)
                rows[:, at : at + coords.shape[1]] = coords
            assembly.end(vertices=rows)
        # GL's evaluators do not change the current values (Mesa saves and restores its vertex
        # around each glEvalCoord): put back what was current (in a list its view, so what it left
        # unknown stays unknown and the list does not set it)
        current.load(before.color, before.normal)
        current.set_texcoord(before.texcoord)
