"""Vertex arrays' client state (GL 1.1 §2.8): what each glXxxPointer named, which arrays are enabled,
and reading their elements as floats for a draw.

A pointer keeps the caller's object, not a copy, as GL keeps the address: a numpy array changed
after glVertexPointer and before glDrawArrays draws its new values, as it does on Mesa. Numpy
arrays and lists are converted to the declared type as PyOpenGL converts them (a float64 array
given as GL_FLOAT becomes float32); bytes, bytearrays, memoryviews and ctypes arrays are read as
the raw bytes they are, so a stride can step through interleaved records.

Elements are read with numpy in one pass per array (a strided view over the bytes, then the
indices taken), never per vertex in Python; integer colours and normals map to [0, 1] / [-1, 1]
as glColor's and glNormal's integer spellings do (app/gl/current.py)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from app.enums import GL
from app.gl.array_draw_cache import ArrayDrawCache
from app.gl.current import SIGNED_SCALE, UNSIGNED_SCALE

# GL's data types and the numpy type and glColor suffix (for normalisation) of each.
TYPES = {
    GL["GL_BYTE"]: (np.int8, "b"),
    GL["GL_UNSIGNED_BYTE"]: (np.uint8, "ub"),
    GL["GL_SHORT"]: (np.int16, "s"),
    GL["GL_UNSIGNED_SHORT"]: (np.uint16, "us"),
    GL["GL_INT"]: (np.int32, "i"),
    GL["GL_UNSIGNED_INT"]: (np.uint32, "ui"),
    GL["GL_FLOAT"]: (np.float32, "f"),
    GL["GL_DOUBLE"]: (np.float64, "d"),
}
VERTEX_ARRAY, NORMAL_ARRAY = GL["GL_VERTEX_ARRAY"], GL["GL_NORMAL_ARRAY"]
COLOR_ARRAY, TEXTURE_COORD_ARRAY = GL["GL_COLOR_ARRAY"], GL["GL_TEXTURE_COORD_ARRAY"]
ARRAYS = (VERTEX_ARRAY, NORMAL_ARRAY, COLOR_ARRAY, TEXTURE_COORD_ARRAY)
# The other client-state arrays of GL 1.1, which the emulation does not draw with.
UNSUPPORTED_ARRAYS = {GL["GL_INDEX_ARRAY"]: "GL_INDEX_ARRAY", GL["GL_EDGE_FLAG_ARRAY"]: "GL_EDGE_FLAG_ARRAY"}


@dataclass
class Pointer:
    """One glXxxPointer: `size` components of `type` every `stride` bytes (0: tightly packed) from
    byte `offset` of `source`."""

    size: int
    type: int
    stride: int
    source: object
    offset: int = 0
    as_bytes: bool = False  # glInterleavedArrays: one record of mixed types, read as it lies

    def raw(self) -> np.ndarray:
        """The source's bytes, as uint8."""
        source = self.source
        dtype = TYPES[self.type][0]
        if isinstance(source, (bytes, bytearray, memoryview)):
            return np.frombuffer(source, dtype=np.uint8)
        if isinstance(source, np.ndarray):
            if self.as_bytes:
                return np.ascontiguousarray(source).reshape(-1).view(np.uint8)
            array = source if source.dtype == dtype else source.astype(dtype)
        elif hasattr(source, "_type_") or hasattr(source, "_length_"):  # a ctypes array
            return np.frombuffer(source, dtype=np.uint8)
        else:
            array = np.asarray(source, dtype=np.float32 if self.as_bytes else dtype)
        return np.ascontiguousarray(array).reshape(-1).view(np.uint8)

    def read(self, indices: np.ndarray, function: str) -> np.ndarray:
        """(len(indices), size) float64 (float32 for a float32 array, which every reader stores as
        float32 anyway): the elements at `indices` (an index array, or a range of them read as one
        slice), integers normalised as given
        (no normalisation: positions and texture coordinates keep their integer values)."""
        dtype = np.dtype(TYPES[self.type][0])
        raw = self.raw()[self.offset :]
        element = self.size * dtype.itemsize
        stride = self.stride or element
        available = 0 if raw.size < element else (raw.size - element) // stride + 1
        span = isinstance(indices, range)  # glDrawArrays: a slice of the array, no gather
        if len(indices):
            largest = indices[-1] if span else int(indices.max())
            if largest >= available:
                raise ValueError(
                    f"{function}: the array holds {available} elements, the draw reads element "
                    f"{largest}; accepted: indices below the array's length"
                )
        if available == 0:
            return np.zeros((0, self.size))
        view = np.ndarray((available, self.size), dtype, buffer=raw, strides=(stride, dtype.itemsize))
        chosen = view[indices.start : indices.stop] if span else np.take(view, indices, axis=0)
        if dtype == np.float32:  # float32 already: what every reader stores it as (no rounding)
            return chosen
        return chosen.astype(np.float64)

    def normalised(self, indices: np.ndarray, function: str) -> np.ndarray:
        """As `read`, integers mapped to [0, 1] or [-1, 1] as GL maps colours and normals."""
        values = self.read(indices, function)
        suffix = TYPES[self.type][1]
        if suffix in SIGNED_SCALE:
            return (2.0 * values + 1.0) / SIGNED_SCALE[suffix]
        if suffix in UNSIGNED_SCALE:
            return values / UNSIGNED_SCALE[suffix]
        return values


@dataclass
class ClientArrays:
    """The pointers given, and the arrays enabled with glEnableClientState."""

    pointers: dict[int, Pointer] = field(default_factory=dict)
    enabled: set[int] = field(default_factory=set)
    # What the last draws built from the arrays (app/gl/array_draw_cache.py); not client state, so
    # glPushClientAttrib leaves it alone.
    built: ArrayDrawCache = field(default_factory=ArrayDrawCache)

    def active(self, array: int) -> Pointer | None:
        """The array's pointer where it is enabled and given; None otherwise (`array`: an enum, or
        `slot`'s key of another unit's texture-coordinate array)."""
        if array in self.enabled:
            return self.pointers.get(array)
        return None

    def is_enabled(self, array: int, unit: int = 0) -> bool:
        return slot(array, unit) in self.enabled


def slot(array: int, unit: int = 0):
    """Where `array` is kept when texture unit `unit` is glClientActiveTexture's: each unit has its own
    texture-coordinate array (app/gl/texture_units.py); unit 0's is keyed by its enum, as before."""
    return (TEXTURE_COORD_ARRAY, unit) if array == TEXTURE_COORD_ARRAY and unit else array
