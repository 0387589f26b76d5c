"""A ray-tracing scene as a text file (lecture page 103: POV-Ray's model is a text file; so is ours).

The file is TOML, read with the standard library's `tomllib`, and turned into frozen dataclasses.
Validation is strict because a student's typo must not silently render something else: an unknown
key, a missing field, a wrong type or an unknown material is a `SceneFileError` whose message is one
line naming the file, the table, the key and what is expected.

Tables: `[camera]`, `[render]`, `[[light]]`, `[[material]]`, `[[object]]` (see docs/raytrace.md).
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import MISSING, dataclass, field, fields, replace
from pathlib import Path
from typing import Any

Vec3 = tuple[float, float, float]

SPECULAR_MODES = ("reflect", "half")
OBJECT_TYPES = ("sphere", "plane", "triangle", "box")

# The default ε is this fraction of the scene's size (the diagonal of the box around the eye and all
# bounded objects). 1e-4 keeps float32 self-hits away (float32 resolves ~1e-7 of the size) while
# being far below any feature a scene would model.
EPSILON_FRACTION = 1e-4

# Limits that keep a bad file from costing more than a message: the largest file read (a scene of
# ten thousand objects is about 1 MB), the deepest nesting of arrays and tables (a scene needs 3),
# the largest image (the CLI's --size limit) and the largest coordinate (float32, which the GPU
# tracer computes in, keeps 7 digits: beyond 1e6 an ε of 1e-4 of the scene no longer resolves).
MAX_FILE_BYTES = 4 * 1024 * 1024
MAX_NESTING = 8
MAX_IMAGE_SIDE = 8192
MAX_COORDINATE = 1e6


class SceneFileError(ValueError):
    """A scene file that cannot be read; the message is one line for the user."""


@dataclass(frozen=True)
class Camera:
    eye: Vec3
    look_at: Vec3
    up: Vec3 = (0.0, 1.0, 0.0)
    fov_y: float = 45.0
    size: tuple[int, int] = (320, 240)


@dataclass(frozen=True)
class Render:
    max_depth: int = 5
    min_weight: float = 0.01
    background: Vec3 = (0.0, 0.0, 0.0)
    ambient: Vec3 = (0.2, 0.2, 0.2)
    specular: str = "reflect"
    epsilon: float = -1.0  # < 0: EPSILON_FRACTION of the scene's size (resolved by `load_scene`)


@dataclass(frozen=True)
class PointLight:
    """A `[[light]]` of the scene file: a point in world coordinates with one RGB intensity for every
    term (the GL light of app/oracle/lighting_model.py, `Light`, has separate ambient, diffuse and
    specular colours, directions and spots)."""

    position: Vec3
    color: Vec3 = (1.0, 1.0, 1.0)
    attenuation: Vec3 = (1.0, 0.0, 0.0)


@dataclass(frozen=True)
class TracerMaterial:
    """A `[[material]]` of the scene file: the lighting model's RGB coefficients (the GL material of
    app/models/materials.py, `Material`, holds them as RGBA) plus what only a ray tracer has, mirror
    reflection, transmission with an index of refraction, and extended light sources."""

    name: str
    ambient: Vec3 = (0.2, 0.2, 0.2)
    diffuse: Vec3 = (0.8, 0.8, 0.8)
    specular: Vec3 = (0.0, 0.0, 0.0)
    shininess: float = 0.0
    emission: Vec3 = (0.0, 0.0, 0.0)
    reflect: float = 0.0
    transmit: float = 0.0
    ior: float = 1.0
    light: bool = False  # an extended light source (page 102): a hit returns its emission and stops
    table: str = ""  # the name of the materials-table entry it started from, if any


@dataclass(frozen=True)
class Sphere:
    center: Vec3
    radius: float
    material: str


@dataclass(frozen=True)
class Plane:
    point: Vec3
    normal: Vec3
    material: str
    checker: str = ""  # a second material: squares alternate between `material` and this
    square: float = 1.0


@dataclass(frozen=True)
class Triangle:
    a: Vec3
    b: Vec3
    c: Vec3
    material: str


@dataclass(frozen=True)
class Box:
    min: Vec3
    max: Vec3
    material: str


SceneObject = Sphere | Plane | Triangle | Box
OBJECT_CLASSES = {"sphere": Sphere, "plane": Plane, "triangle": Triangle, "box": Box}


@dataclass(frozen=True)
class SceneDescription:
    path: str
    camera: Camera
    render: Render
    lights: tuple[PointLight, ...]
    materials: dict[str, TracerMaterial]
    objects: tuple[SceneObject, ...]
    material_order: tuple[str, ...] = field(default=())

    def with_overrides(self, *, size=None, max_depth=None, epsilon=None) -> SceneDescription:
        """The same scene with a different image size, recursion depth or ε (CLI and tests)."""
        camera = self.camera if size is None else replace(self.camera, size=(int(size[0]), int(size[1])))
        render = self.render
        if max_depth is not None:
            render = replace(render, max_depth=int(max_depth))
        if epsilon is not None:
            render = replace(render, epsilon=float(epsilon))
        return replace(self, camera=camera, render=render)


# How each field is checked: the kind decides both the test and the words of "what is expected".
_KINDS = {
    "eye": "vec3",
    "look_at": "vec3",
    "up": "direction",
    "fov_y": "angle",
    "size": "size",
    "max_depth": "depth",
    "min_weight": "fraction",
    "background": "rgb",
    "ambient": "rgb",
    "specular": "rgb",
    "epsilon": "number",
    "position": "vec3",
    "color": "rgb",
    "attenuation": "attenuation",
    "name": "name",
    "diffuse": "rgb",
    "shininess": "shininess",
    "emission": "rgb",
    "reflect": "fraction",
    "transmit": "fraction",
    "ior": "ior",
    "light": "bool",
    "table": "name",
    "center": "vec3",
    "radius": "positive",
    "point": "vec3",
    "normal": "direction",
    "material": "name",
    "checker": "name",
    "square": "positive",
    "a": "vec3",
    "b": "vec3",
    "c": "vec3",
    "min": "vec3",
    "max": "vec3",
}

_EXPECTED = {
    "vec3": f"3 numbers [x, y, z] within ±{MAX_COORDINATE:g}",
    "direction": f"3 numbers within ±{MAX_COORDINATE:g}, not all zero",
    "angle": "a number of degrees between 0 and 180 (exclusive)",
    "size": f"2 positive integers [width, height], each at most {MAX_IMAGE_SIDE}",
    "depth": "an integer from 0 to 16",
    "fraction": "a number from 0 to 1",
    "rgb": f"3 non-negative numbers [r, g, b], at most {MAX_COORDINATE:g}",
    "number": f"a number within ±{MAX_COORDINATE:g}",
    "attenuation": f"3 non-negative numbers [a, b, c] at most {MAX_COORDINATE:g}, a + b + c > 0",
    "name": "a non-empty string",
    "shininess": "a number from 0 to 128",
    "ior": f"a positive number up to {MAX_COORDINATE:g}",
    "bool": "true or false",
    "positive": f"a positive number up to {MAX_COORDINATE:g}",
    "specular_mode": "one of " + ", ".join(f'"{m}"' for m in SPECULAR_MODES),
}


def _is_number(value: Any) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value)


def _numbers(value: Any, count: int) -> bool:
    return isinstance(value, list) and len(value) == count and all(_is_number(v) for v in value)


def _convert(kind: str, value: Any) -> Any:
    """The checked value in its dataclass form, or None when it does not fit the kind."""
    if kind in ("vec3", "direction", "rgb", "attenuation"):
        if not _numbers(value, 3):
            return None
        triple = tuple(float(v) for v in value)
        if max(abs(v) for v in triple) > MAX_COORDINATE:
            return None
        if kind == "direction" and not any(triple):
            return None
        if kind in ("rgb", "attenuation") and min(triple) < 0:
            return None
        if kind == "attenuation" and sum(triple) <= 0:
            return None
        return triple
    if kind == "size":
        ok = isinstance(value, list) and len(value) == 2
        ok = ok and all(
            isinstance(v, int) and not isinstance(v, bool) and 0 < v <= MAX_IMAGE_SIDE for v in value
        )
        return (value[0], value[1]) if ok else None
    if kind == "depth":
        ok = isinstance(value, int) and not isinstance(value, bool) and 0 <= value <= 16
        return value if ok else None
    if kind == "bool":
        return value if isinstance(value, bool) else None
    if kind in ("name", "specular_mode"):
        if not isinstance(value, str) or not value:
            return None
        return value if kind == "name" or value in SPECULAR_MODES else None
    if not _is_number(value):
        return None
    number = float(value)
    limits = {
        "angle": 0 < number < 180,
        "fraction": 0 <= number <= 1,
        "shininess": 0 <= number <= 128,
        "ior": 0 < number <= MAX_COORDINATE,
        "positive": 0 < number <= MAX_COORDINATE,
        "number": abs(number) <= MAX_COORDINATE,
    }
    return number if limits[kind] else None


class _Reader:
    """Builds dataclasses from TOML tables and words errors as `file: [table] key: expected …`."""

    def __init__(self, path: str) -> None:
        self.path = path

    def fail(self, table: str, key: str, message: str) -> SceneFileError:
        where = f"{self.path}: [{table}]" + (f" key {key!r}" if key else "")
        return SceneFileError(f"{where}: {message}")

    def build(self, cls, table: str, data: Any, skip: tuple[str, ...] = (), base: dict | None = None):
        if not isinstance(data, dict):
            raise self.fail(table, "", "expected a table of keys")
        known = {f.name: f for f in fields(cls)}
        for key in data:
            if key not in known and key not in skip:
                accepted = ", ".join(sorted(set(known) | set(skip)))
                raise self.fail(table, key, f"unknown key; accepted: {accepted}")
        values = dict(base or {})
        for name, spec in known.items():
            if name not in data:
                if name not in values and _required(spec):
                    raise self.fail(table, name, f"missing; expected {_EXPECTED[self.kind(cls, name)]}")
                continue
            converted = _convert(self.kind(cls, name), data[name])
            if converted is None:
                expected = _EXPECTED[self.kind(cls, name)]
                raise self.fail(table, name, f"expected {expected}, got {_show(data[name])}")
            values[name] = converted
        return cls(**values)

    @staticmethod
    def kind(cls, name: str) -> str:
        if cls is Render and name == "specular":
            return "specular_mode"
        return _KINDS[name]


def _required(spec) -> bool:
    return spec.default is MISSING and spec.default_factory is MISSING


def _show(value: Any) -> str:
    text = repr(value) if not isinstance(value, str) else f'"{value}"'
    return text if len(text) <= 40 else text[:37] + "..."


def _table_material(reader: _Reader, table: str, data: dict) -> dict:
    """The fields a `table = "gold"` entry starts from (explicit keys override them)."""
    name = data.get("table")
    if name is None:
        return {}
    from app.models.materials import MATERIALS  # the lecture's table (page 96)

    if not isinstance(name, str) or name not in MATERIALS:
        accepted = ", ".join(sorted(MATERIALS))
        raise reader.fail(table, "table", f"unknown table material {_show(name)}; accepted: {accepted}")
    entry = MATERIALS[name]
    return {
        "ambient": tuple(float(v) for v in entry.ambient[:3]),
        "diffuse": tuple(float(v) for v in entry.diffuse[:3]),
        "specular": tuple(float(v) for v in entry.specular[:3]),
        "emission": tuple(float(v) for v in entry.emission[:3]),
        "shininess": float(entry.shininess),
    }


def scene_size(camera: Camera, objects) -> float:
    """The diagonal of the box around the eye and every bounded object (planes count by their point)."""
    points = [camera.eye, camera.look_at]
    for obj in objects:
        if isinstance(obj, Sphere):
            r = obj.radius
            points += [tuple(c - r for c in obj.center), tuple(c + r for c in obj.center)]
        elif isinstance(obj, Plane):
            points.append(obj.point)
        elif isinstance(obj, Triangle):
            points += [obj.a, obj.b, obj.c]
        else:
            points += [obj.min, obj.max]
    low = [min(p[i] for p in points) for i in range(3)]
    high = [max(p[i] for p in points) for i in range(3)]
    return max(math.dist(low, high), 1e-6)


def parse_scene(text: str, path: str = "<string>") -> SceneDescription:
    """Parse and validate scene text; `path` is only used in messages."""
    reader = _Reader(path)
    deepest = _bracket_depth(text)
    if deepest > MAX_NESTING:
        raise SceneFileError(
            f"{path}: arrays or tables nested {deepest} deep; a scene file needs at most {MAX_NESTING}"
        )
    try:
        document = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise SceneFileError(f"{path}: not valid TOML: {exc}") from None
    except RecursionError:  # nesting the count above missed (it does not parse strings exactly)
        raise SceneFileError(f"{path}: arrays or tables nested too deep for a scene file") from None
    tables = {"camera", "render", "light", "material", "object"}
    for key in document:
        if key not in tables:
            raise reader.fail(key, "", "unknown table; accepted: " + ", ".join(sorted(tables)))
    if "camera" not in document:
        raise reader.fail("camera", "", "missing; expected eye, look_at and optionally up, fov_y, size")
    camera = reader.build(Camera, "camera", document["camera"])
    _check_camera_basis(reader, camera)
    render = reader.build(Render, "render", document.get("render", {}))

    lights = tuple(
        reader.build(PointLight, f"light #{i + 1}", data)
        for i, data in enumerate(_array(reader, document, "light"))
    )
    materials: dict[str, TracerMaterial] = {}
    for i, data in enumerate(_array(reader, document, "material")):
        table = f"material #{i + 1}"
        if isinstance(data, dict) and isinstance(data.get("name"), str):
            table = f"material {data['name']!r}"
        base = _table_material(reader, table, data) if isinstance(data, dict) else {}
        material = reader.build(TracerMaterial, table, data, base=base)
        if material.name in materials:
            raise reader.fail(table, "name", "expected a name not used by an earlier material")
        materials[material.name] = material

    objects = []
    for i, data in enumerate(_array(reader, document, "object")):
        table = f"object #{i + 1}"
        if not isinstance(data, dict):
            raise reader.fail(table, "", "expected a table of keys")
        kind = data.get("type")
        if not isinstance(kind, str) or kind not in OBJECT_CLASSES:
            expected = "one of " + ", ".join(f'"{t}"' for t in OBJECT_TYPES)
            got = "missing" if kind is None else f"got {_show(kind)}"
            raise reader.fail(table, "type", f"expected {expected}, {got}")
        table = f"object #{i + 1} ({kind})"
        obj = reader.build(OBJECT_CLASSES[kind], table, data, skip=("type",))
        for key in ("material", "checker"):
            name = getattr(obj, key, "")
            if name and name not in materials:
                accepted = ", ".join(sorted(materials)) or "none defined"
                raise reader.fail(table, key, f"unknown material {name!r}; accepted: {accepted}")
        if isinstance(obj, Box) and not all(lo < hi for lo, hi in zip(obj.min, obj.max, strict=True)):
            raise reader.fail(table, "max", "expected each coordinate greater than the one in 'min'")
        if isinstance(obj, Triangle) and _degenerate(obj):
            raise reader.fail(table, "c", "expected three corners not on one line")
        objects.append(obj)

    if render.epsilon < 0:
        render = replace(render, epsilon=EPSILON_FRACTION * scene_size(camera, objects))
    return SceneDescription(
        path=path,
        camera=camera,
        render=render,
        lights=lights,
        materials=materials,
        objects=tuple(objects),
        material_order=tuple(materials),
    )


def _bracket_depth(text: str) -> int:
    """The deepest nesting of [ and { in `text`, outside strings and comments: counted before
    tomllib recurses into it (5,000 nested arrays would end in a RecursionError)."""
    depth = deepest = 0
    quote, escaped, comment = "", False, False
    for char in text:
        if comment:
            comment = char != "\n"
        elif quote:
            if escaped:
                escaped = False
            elif char == "\\" and quote == '"':
                escaped = True
            elif char == quote:
                quote = ""
        elif char in "\"'":
            quote = char
        elif char == "#":
            comment = True
        elif char in "[{":
            depth += 1
            deepest = max(deepest, depth)
        elif char in "]}":
            depth = max(0, depth - 1)
    return deepest


def _check_camera_basis(reader: _Reader, camera: Camera) -> None:
    """The camera needs a direction of view and an up that is not along it: otherwise its frame has
    no right-hand axis and every ray is NaN (an all-black picture), as gluLookAt's matrix is singular."""
    view = [b - a for a, b in zip(camera.eye, camera.look_at, strict=True)]
    length = math.hypot(*view)
    if length <= 1e-9 * max(1.0, *map(abs, camera.eye)):
        raise reader.fail(
            "camera", "look_at", "expected a point other than eye (there is no direction of view)"
        )
    # As app/raytrace/camera.py builds the frame (unit view × up), with a margin over its 1e-12.
    unit = [v / length for v in view]
    up = camera.up
    cross = (
        unit[1] * up[2] - unit[2] * up[1],
        unit[2] * up[0] - unit[0] * up[2],
        unit[0] * up[1] - unit[1] * up[0],
    )
    if math.hypot(*cross) <= max(1e-10, 1e-6 * math.hypot(*up)):
        raise reader.fail("camera", "up", "expected a direction not parallel to look_at - eye")


def _degenerate(tri: Triangle) -> bool:
    u = [tri.b[i] - tri.a[i] for i in range(3)]
    v = [tri.c[i] - tri.a[i] for i in range(3)]
    cross = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
    return math.hypot(*cross) <= 1e-12 * max(math.hypot(*u) * math.hypot(*v), 1e-300)


def _array(reader: _Reader, document: dict, key: str) -> list:
    value = document.get(key, [])
    if not isinstance(value, list):
        raise reader.fail(key, "", f"expected an array of tables, written [[{key}]]")
    return value


def load_scene(path: str | Path) -> SceneDescription:
    """Read and validate a scene file; every failure is a one-line `SceneFileError`."""
    name = str(path)
    try:
        with open(path, "rb") as stream:
            data = stream.read(MAX_FILE_BYTES + 1)  # /dev/zero or a picture stops here
    except OSError as exc:
        raise SceneFileError(f"{name}: cannot read the scene file: {exc.strerror or exc}") from None
    if len(data) > MAX_FILE_BYTES:
        raise SceneFileError(
            f"{name}: larger than {MAX_FILE_BYTES // (1024 * 1024)} MB; a scene file is text"
        )
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        raise SceneFileError(f"{name}: not a UTF-8 text file") from None
    return parse_scene(text, name)
