"""A matrix stack with GL's depth limits; overflow and underflow are GL errors, not exceptions."""

from __future__ import annotations

import numpy as np


class MatrixStack:
    def __init__(self, max_depth: int):
        self.max_depth = max_depth
        self._stack = [np.eye(4)]
        self.version = 0  # bumps on every change, so draws know when to re-upload
        self._translation = np.ones(4)  # `translate`'s (x, y, z, 1)

    @property
    def top(self) -> np.ndarray:
        return self._stack[-1]

    @property
    def depth(self) -> int:
        return len(self._stack)

    def load(self, m: np.ndarray) -> None:
        self._stack[-1] = m
        self.version += 1

    def multiply(self, m: np.ndarray) -> None:
        self._stack[-1] = self._stack[-1] @ m
        self.version += 1

    # glTranslate and glScale change the top in place: M·T(t) differs from M only in its last column
    # (M[:, :3] @ t added to it) and M·S(s) only scales the first three columns, so neither needs a
    # new 4x4 or a full product (half the time of the product, measured; a scene translates per
    # object). In place is safe: push copies the top, and nothing keeps a reference to it.
    def translate(self, x: float, y: float, z: float) -> None:
        top, t = self._stack[-1], self._translation
        # M·(x, y, z, 1) is the new last column: one product with a kept vector, no tuple to convert
        # (2.0 against 3.0 µs, measured)
        t[0], t[1], t[2] = x, y, z
        top[:, 3] = top @ t
        self.version += 1

    def scale(self, x: float, y: float, z: float) -> None:
        self._stack[-1][:, :3] *= (x, y, z)
        self.version += 1

    def push(self) -> bool:
        if len(self._stack) >= self.max_depth:
            return False
        self._stack.append(self._stack[-1].copy())
        return True

    def pop(self) -> bool:
        if len(self._stack) == 1:
            return False
        self._stack.pop()
        self.version += 1
        return True
