"""Wrong Python types in GL calls raise TypeError naming the function and the argument — not a
struct.error at some later flush, read or context close.

The hot spellings (glVertex3f, glColor3f, glNormal3f … bound as vertex specification's own methods,
app/gl/entry_points.py) keep the caller's numbers unchecked: a check there would cost more than
10 % of glVertex3f. Their numbers are checked where the batch packs them into float32
(app/gl/batch.py, `to_array`), which already refuses anything that is not a number; the refusal is
turned into a TypeError naming the call that set the value (glVertex, glColor, glNormal,
glMaterial: its place in the vertex layout says which), and the batch is dropped so later draws
work. The other spellings convert their arguments at the call and check them there."""

from __future__ import annotations

import struct
from numbers import Real

# The GL call that sets each attribute of a vertex layout (app/gl/batch.py, LAYOUTS).
SETTERS = {"in_position": "glVertex", "in_color": "glColor", "in_normal": "glNormal"}


def _describe(value) -> str:
    return f"{value!r} ({type(value).__name__})"


def checked_numbers(function: str, values) -> None:
    """TypeError unless every value is a real number (int, float, numpy scalar; not a string)."""
    for index, value in enumerate(values):
        kind = type(value)
        if kind is not float and kind is not int and not isinstance(value, Real):
            raise TypeError(
                f"{function}: argument {index + 1} is {_describe(value)}; a number is accepted "
                "(int, float or a numpy scalar)"
            )


def vertex_type_error(values: list, attributes: list[tuple[str, int]]) -> TypeError:
    """The TypeError for the first value of a batch's flat vertex list that is not a number;
    `attributes` is the layout, (name, floats) in order."""
    width = sum(n for _, n in attributes)
    index = next(i for i, value in enumerate(values) if not _packs(value))
    offset, name = index % width, attributes[-1][0]
    for attribute, n in attributes:
        if offset < n:
            name = attribute
            break
        offset -= n
    value = values[index]
    setter = SETTERS.get(name, "glMaterial")
    return TypeError(
        f"{setter}: component {offset + 1} of vertex {index // width + 1} in the batch is "
        f"{_describe(value)}; a number is accepted (int, float or a numpy scalar)"
    )


def _packs(value) -> bool:
    try:
        struct.pack("f", value)
    except struct.error:
        return False
    return True
