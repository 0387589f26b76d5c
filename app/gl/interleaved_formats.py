"""glInterleavedArrays' formats (GL 1.1 §2.8, table 2.5): for each, where the texture coordinates,
colour, normal and position lie in one record and how large it is, in bytes.

Each entry is ((texture size, offset) or None, (colour size, type, offset) or None, normal offset or
None, (vertex size, offset), record size). `F` is a float's size; `C` is the size of four unsigned
bytes rounded up to a multiple of F, as the table defines it."""

from __future__ import annotations

from app.enums import GL

F = 4
C = 4
FLOAT, UNSIGNED_BYTE = GL["GL_FLOAT"], GL["GL_UNSIGNED_BYTE"]

INTERLEAVED = {
    GL["GL_V2F"]: (None, None, None, (2, 0), 2 * F),
    GL["GL_V3F"]: (None, None, None, (3, 0), 3 * F),
    GL["GL_C4UB_V2F"]: (None, (4, UNSIGNED_BYTE, 0), None, (2, C), C + 2 * F),
    GL["GL_C4UB_V3F"]: (None, (4, UNSIGNED_BYTE, 0), None, (3, C), C + 3 * F),
    GL["GL_C3F_V3F"]: (None, (3, FLOAT, 0), None, (3, 3 * F), 6 * F),
    GL["GL_N3F_V3F"]: (None, None, 0, (3, 3 * F), 6 * F),
    GL["GL_C4F_N3F_V3F"]: (None, (4, FLOAT, 0), 4 * F, (3, 7 * F), 10 * F),
    GL["GL_T2F_V3F"]: ((2, 0), None, None, (3, 2 * F), 5 * F),
    GL["GL_T4F_V4F"]: ((4, 0), None, None, (4, 4 * F), 8 * F),
    GL["GL_T2F_C4UB_V3F"]: ((2, 0), (4, UNSIGNED_BYTE, 2 * F), None, (3, C + 2 * F), C + 5 * F),
    GL["GL_T2F_C3F_V3F"]: ((2, 0), (3, FLOAT, 2 * F), None, (3, 5 * F), 8 * F),
    GL["GL_T2F_N3F_V3F"]: ((2, 0), None, 2 * F, (3, 5 * F), 8 * F),
    GL["GL_T2F_C4F_N3F_V3F"]: ((2, 0), (4, FLOAT, 2 * F), 6 * F, (3, 9 * F), 12 * F),
    GL["GL_T4F_C4F_N3F_V4F"]: ((4, 0), (4, FLOAT, 4 * F), 8 * F, (4, 11 * F), 15 * F),
}
