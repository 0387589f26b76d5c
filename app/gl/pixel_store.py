"""glPixelStore state and what a pixel rectangle needs of the client's memory.

The driver does the unpacking itself; this module only checks the caller's buffer is long
enough (GL would read past its end) and turns Python objects into pointers."""

from __future__ import annotations

import ctypes
from dataclasses import dataclass

import numpy as np

from app.enums import GL

COMPONENTS = {
    GL["GL_RGB"]: 3,
    GL["GL_RGBA"]: 4,
    GL["GL_LUMINANCE"]: 1,
    GL["GL_LUMINANCE_ALPHA"]: 2,
    GL["GL_RED"]: 1,
    GL["GL_GREEN"]: 1,
    GL["GL_BLUE"]: 1,
    GL["GL_ALPHA"]: 1,
    GL["GL_DEPTH_COMPONENT"]: 1,
}
TYPES = {  # GL type -> numpy dtype of one component
    GL["GL_UNSIGNED_BYTE"]: np.uint8,
    GL["GL_BYTE"]: np.int8,
    GL["GL_UNSIGNED_SHORT"]: np.uint16,
    GL["GL_SHORT"]: np.int16,
    GL["GL_UNSIGNED_INT"]: np.uint32,
    GL["GL_INT"]: np.int32,
    GL["GL_FLOAT"]: np.float32,
}
PARAMETERS = ("ALIGNMENT", "ROW_LENGTH", "SKIP_PIXELS", "SKIP_ROWS")


@dataclass
class PixelStore:
    """One direction's parameters (GL_PACK_* or GL_UNPACK_*)."""

    prefix: str
    alignment: int = 4
    row_length: int = 0
    skip_pixels: int = 0
    skip_rows: int = 0

    def items(self):
        return [(GL[f"GL_{self.prefix}_{name}"], getattr(self, name.lower())) for name in PARAMETERS]

    def bytes_needed(self, width: int, height: int, fmt: int, gl_type: int) -> int:
        """The span from the first byte GL touches to the last, per the spec's unpacking rules."""
        if width <= 0 or height <= 0:
            return 0
        size = np.dtype(TYPES[gl_type]).itemsize
        group = COMPONENTS[fmt] * size
        row_pixels = self.row_length or width
        row_bytes = row_pixels * group
        stride = row_bytes if size >= self.alignment else -(-row_bytes // self.alignment) * self.alignment
        return (self.skip_rows + height - 1) * stride + (self.skip_pixels + width) * group


def set_store(store: PixelStore, pname: int, value: int) -> bool:
    """Apply glPixelStorei; False when pname or value is not accepted (the caller sets the error)."""
    for name in PARAMETERS:
        if pname == GL[f"GL_{store.prefix}_{name}"]:
            if name == "ALIGNMENT" and value not in (1, 2, 4, 8):
                return False
            if value < 0:
                return False
            setattr(store, name.lower(), int(value))
            return True
    return False


def readable_pointer(data, gl_type: int, needed: int, function: str):
    """A pointer to at least `needed` bytes of `data`, and the object keeping them alive."""
    if isinstance(data, (bytes, bytearray, memoryview)):
        holder = np.frombuffer(data, dtype=np.uint8)
    elif isinstance(data, ctypes.Array):
        holder = np.ctypeslib.as_array(data).view(np.uint8).reshape(-1)
    elif isinstance(data, np.ndarray):
        holder = np.ascontiguousarray(data)
    else:
        try:  # None would become one NaN as a float array: refused with the rest
            holder = None if data is None else np.asarray(data, dtype=TYPES[gl_type])
        except (TypeError, ValueError):
            holder = None
        if holder is None or holder.ndim == 0:  # a lone number is no pixel data either
            raise TypeError(
                f"{function}: the pixel data is {type(data).__name__}; accepted: bytes, bytearray, "
                "memoryview, a numpy or ctypes array, or a sequence of numbers"
            )
        holder = np.ascontiguousarray(holder)
    if holder.nbytes < needed:
        raise ValueError(f"{function}: the pixel data has {holder.nbytes} bytes, the call needs {needed}")
    return holder.ctypes.data_as(ctypes.c_void_p), holder


def writable_pointer(array, needed: int, function: str):
    """A pointer into the caller's own memory, which GL writes as C's glReadPixels does."""
    if isinstance(array, ctypes.Array):
        size = ctypes.sizeof(array)
        pointer = ctypes.cast(array, ctypes.c_void_p)
    elif isinstance(array, bytearray):
        size = len(array)
        pointer = ctypes.cast((ctypes.c_char * size).from_buffer(array), ctypes.c_void_p)
    elif isinstance(array, np.ndarray):
        if not (array.flags.c_contiguous and array.flags.writeable):
            raise ValueError(f"{function}: the output array must be writable and C-contiguous")
        size = array.nbytes
        pointer = array.ctypes.data_as(ctypes.c_void_p)
    else:
        raise ValueError(
            f"{function}: write into a numpy array, bytearray or ctypes array, not {type(array).__name__}"
        )
    if size < needed:
        raise ValueError(f"{function}: the output array has {size} bytes, the call needs {needed}")
    return pointer
