"""The vertices an array draw last built, reused while what they were built from is unchanged.

GL reads client arrays at draw time, and a program may change an array between two draws, so the
arrays are read again at every draw; but a mesh drawn frame after frame from the same arrays
usually is unchanged. A draw therefore compares the bytes it would read (each array's bytes, the
indices, the current attributes standing in for disabled arrays) with those of the draw that built
the entry: equal, and the entry's vertices and index remap are what reading them would make again,
so layout, conversion and np.unique are skipped, and the vertex stream (app/gl/vertex_stream.py)
sees the same array object and leaves its buffer as it is. One comparison of a 6144-vertex
sphere's two arrays (72 KiB each, compared as 64-bit words) takes a few microseconds, where the
conversion and upload take about 0.1–0.2 ms.

An entry's vertices are read-only: whatever takes them (the batch, a display list, selection and
feedback) reads them without writing, and the next draw may hand the same array on."""

from __future__ import annotations

from collections import OrderedDict
from dataclasses import dataclass, field

import numpy as np

ENTRIES = 16  # a scene's distinct array draws per frame kept at once (least recently used dropped)
# Draws reading more bytes than this are not kept: the copy would double a large model's memory.
MAX_BYTES = 32 << 20


def same_bytes(a: np.ndarray, b: np.ndarray) -> bool:
    """Whether two uint8 arrays hold the same bytes; as 64-bit words where the length allows (the
    comparison's temporary is then an eighth the size)."""
    if a.size != b.size:
        return False
    if a.size % 8 == 0 and a.ctypes.data % 8 == 0 and b.ctypes.data % 8 == 0:
        a, b = a.view(np.uint64), b.view(np.uint64)
    return bool(np.array_equal(a, b))


@dataclass
class Built:
    """What one array draw built: its vertices and index remap (read-only), how often a later draw
    found them unchanged, and whether its triangles are a closed convex solid
    (app/gl/array_solids.py), checked once for the indices `solid_for`."""

    vertices: np.ndarray
    remap: np.ndarray | None
    hits: int = 0
    # Per triangle list drawn from these vertices (one per mode, by the id of its read-only index
    # array): [the indices, the solid or None, ((matrix bytes, depth range), the triangles kept)].
    solids: dict = field(default_factory=dict)


class ArrayDrawCache:
    def __init__(self, entries: int = ENTRIES) -> None:
        self._entries: OrderedDict[tuple, tuple[list[np.ndarray], Built]] = OrderedDict()
        self._limit = entries

    def find(self, key: tuple, sources: list[np.ndarray]) -> Built | None:
        """What was stored under `key` if every one of `sources` (uint8 arrays) has the bytes it had
        then (its `hits` counted); None otherwise."""
        found = self._entries.get(key)
        if found is None:
            return None
        stored, value = found
        if len(stored) != len(sources) or not all(map(same_bytes, stored, sources)):
            del self._entries[key]
            return None
        self._entries.move_to_end(key)
        value.hits += 1
        return value

    def store(self, key: tuple, sources: list[np.ndarray], value: Built) -> None:
        """Keep `value` with copies of `sources`' bytes (not where they exceed MAX_BYTES)."""
        if sum(source.nbytes for source in sources) > MAX_BYTES:
            return
        self._entries[key] = ([source.copy() for source in sources], value)
        self._entries.move_to_end(key)
        while len(self._entries) > self._limit:
            self._entries.popitem(last=False)

    def clear(self) -> None:
        self._entries.clear()
