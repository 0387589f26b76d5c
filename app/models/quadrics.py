"""GLU's quadrics as libGLU (SGI's GLU, Mesa's GLU 9.0, quad.c) makes them: gluSphere, gluCylinder and
gluPartialDisk (gluDisk is a full one) in the GLU_FILL, GLU_LINE and GLU_SILHOUETTE draw styles, vertex for vertex and
call for call.

Each shape is a list of primitives `(mode, calls)`: the glBegin mode and, in order, the calls libGLU
makes inside it — ("n", x, y, z) for glNormal3f, ("v", x, y, z) for glVertex3f — and ("n", …) before
a primitive where libGLU sets the normal before glBegin. Where libGLU sets no normal (GLU_NONE, the
first vertices of a GLU_FLAT fan), the vertex takes the caller's current normal, as it does in C.

quad.c computes in single precision where its variables are GLfloat and in double where the
expression is (its angles are GLfloat, then passed to the double sin/cos; its radii and heights are
the caller's GLdouble): the float32/float64 steps below follow it expression by expression, so the
vertices are libGLU's to the bit. Texture coordinates are left out (no texturing yet); gluQuadricTexture
still changes the sphere's tessellation as in libGLU (no fans at the poles).

Each shape is a pure function of its arguments and kept (`lru_cache`): a program drawing the same
gluSphere every frame pays its tessellation (7 ms for 32 × 32 in Python) once, then only the calls.
The lists returned are shared: callers must not change them."""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

PI = 3.14159265358979323846
CACHE_SIZE = 240
GL_LINE_STRIP, GL_TRIANGLE_FAN, GL_QUAD_STRIP = 0x0003, 0x0006, 0x0008
SMOOTH, FLAT, NONE = 100000, 100001, 100002  # GLU_SMOOTH, GLU_FLAT, GLU_NONE
OUTSIDE, INSIDE = 100020, 100021  # GLU_OUTSIDE, GLU_INSIDE
f32 = np.float32


def _f(x) -> float:
    """A C float's value, as a Python float."""
    return float(f32(x))


def _sin(angle_f32: float) -> float:
    return math.sin(float(angle_f32))


def _cos(angle_f32: float) -> float:
    return math.cos(float(angle_f32))


def _mul(a: float, b: float) -> float:
    """float * float in C: the product rounded to single precision."""
    return float(f32(a) * f32(b))


@lru_cache(maxsize=64)
def sphere(
    radius: float, slices: int, stacks: int, normals=SMOOTH, orientation=OUTSIDE, texture=False, style="fill"
):
    """gluSphere(GLU_FILL): fans at the poles (quad strips there too when texturing), quad strips between."""
    slices, stacks = min(slices, CACHE_SIZE - 1), min(stacks, CACHE_SIZE - 1)
    outside = orientation == OUTSIDE
    sign = 1.0 if outside else -1.0
    angles_a = [_f(2 * PI * i / slices) for i in range(slices)]
    sin1a = [_f(_sin(a)) for a in angles_a]
    cos1a = [_f(_cos(a)) for a in angles_a]
    angles_b = [_f(PI * j / stacks) for j in range(stacks + 1)]
    sin2b = [_f(sign * _sin(a)) for a in angles_b]
    cos2b = [_f(sign * _cos(a)) for a in angles_b]
    sin1b = [_f(radius * _sin(a)) for a in angles_b]
    cos1b = [_f(radius * _cos(a)) for a in angles_b]
    sin1b[0] = sin1b[stacks] = 0.0  # "Make sure it comes to a point"
    angles_3a = [_f(2 * PI * (i - 0.5) / slices) for i in range(slices)]
    sin3a = [_f(_sin(a)) for a in angles_3a]
    cos3a = [_f(_cos(a)) for a in angles_3a]
    angles_3b = [_f(PI * (j - 0.5) / stacks) for j in range(stacks + 1)]
    sin3b = [_f(sign * _sin(a)) for a in angles_3b]
    cos3b = [_f(sign * _cos(a)) for a in angles_3b]
    for cache in (sin1a, cos1a, sin3a, cos3a):
        cache.append(cache[0])
    sin2a, cos2a = sin1a, cos1a
    if style != "fill":  # GLU_LINE and GLU_SILHOUETTE: the inner parallels, then the meridians
        out = []
        for j in range(1, stacks):
            s1, c1, s2, c2 = sin1b[j], cos1b[j], sin2b[j], cos2b[j]
            calls = []
            for i in range(slices + 1):
                if normals == FLAT:
                    calls.append(("n", _mul(sin3a[i], s2), _mul(cos3a[i], s2), c2))
                elif normals == SMOOTH:
                    calls.append(("n", _mul(sin2a[i], s2), _mul(cos2a[i], s2), c2))
                calls.append(("v", _mul(s1, sin1a[i]), _mul(s1, cos1a[i]), c1))
            out.append((GL_LINE_STRIP, calls))
        for i in range(slices):
            s1, c1, s2, c2 = sin1a[i], cos1a[i], sin2a[i], cos2a[i]
            calls = []
            for j in range(stacks + 1):
                if normals == FLAT:
                    calls.append(("n", _mul(s2, sin3b[j]), _mul(c2, sin3b[j]), cos3b[j]))
                elif normals == SMOOTH:
                    calls.append(("n", _mul(s2, sin2b[j]), _mul(c2, sin2b[j]), cos2b[j]))
                calls.append(("v", _mul(s1, sin1b[j]), _mul(c1, sin1b[j]), cos1b[j]))
            out.append((GL_LINE_STRIP, calls))
        return out

    def smooth_normal(i: int, s: float, c: float) -> tuple:
        return ("n", _mul(sin2a[i], s), _mul(cos2a[i], s), c)

    out = []
    if not texture:
        start, finish = 1, stacks - 1
        for low_end in (True, False):
            row = 1 if low_end else stacks - 1
            s2, z = sin1b[row], cos1b[row]
            calls = []
            if normals == FLAT:
                s3, c3 = (sin3b[1], cos3b[1]) if low_end else (sin3b[stacks], cos3b[stacks])
            elif normals == SMOOTH:
                s3, c3 = sin2b[row], cos2b[row]
                pole = 0 if low_end else stacks
                # libGLU indexes the slice cache by the pole's stack here; sin2b there is ~0 anyway
                pole_sin = sin2a[pole] if pole <= slices else 0.0
                pole_cos = cos2a[pole] if pole <= slices else 0.0
                out.append(
                    (None, [("n", _mul(pole_sin, sin2b[pole]), _mul(pole_cos, sin2b[pole]), cos2b[pole])])
                )
            calls.append(("v", 0.0, 0.0, _f(radius if low_end else -radius)))
            backwards = outside == low_end  # the low fan runs slices..0 outside, the high one inside
            order = range(slices, -1, -1) if backwards else range(slices + 1)
            for i in order:
                if normals == SMOOTH:
                    calls.append(smooth_normal(i, s3, c3))
                elif normals == FLAT:
                    if backwards and i != slices:
                        calls.append(("n", _mul(sin3a[i + 1], s3), _mul(cos3a[i + 1], s3), c3))
                    elif not backwards and i != 0:
                        calls.append(("n", _mul(sin3a[i], s3), _mul(cos3a[i], s3), c3))
                calls.append(("v", _mul(s2, sin1a[i]), _mul(s2, cos1a[i]), z))
            out.append((GL_TRIANGLE_FAN, calls))
    else:
        start, finish = 0, stacks
    strips = []
    for j in range(start, finish):
        z_low, z_high = cos1b[j], cos1b[j + 1]
        s1, s2 = sin1b[j], sin1b[j + 1]
        if normals == FLAT:
            s4, c4 = sin3b[j + 1], cos3b[j + 1]
        elif normals == SMOOTH:
            if outside:
                s3, c3, s4, c4 = sin2b[j + 1], cos2b[j + 1], sin2b[j], cos2b[j]
            else:
                s3, c3, s4, c4 = sin2b[j], cos2b[j], sin2b[j + 1], cos2b[j + 1]
        calls = []
        for i in range(slices + 1):
            if normals == SMOOTH:
                calls.append(smooth_normal(i, s3, c3))
            first, second = ((s2, z_high), (s1, z_low)) if outside else ((s1, z_low), (s2, z_high))
            calls.append(("v", _mul(first[0], sin1a[i]), _mul(first[0], cos1a[i]), first[1]))
            if normals == SMOOTH:
                calls.append(smooth_normal(i, s4, c4))
            elif normals == FLAT:
                calls.append(("n", _mul(sin3a[i], s4), _mul(cos3a[i], s4), c4))
            calls.append(("v", _mul(second[0], sin1a[i]), _mul(second[0], cos1a[i]), second[1]))
        strips.append((GL_QUAD_STRIP, calls))
    if texture:
        return strips
    # libGLU draws the low fan, the high fan, then the strips
    return out + strips


@lru_cache(maxsize=64)
def cylinder(
    base: float,
    top: float,
    height: float,
    slices: int,
    stacks: int,
    normals=SMOOTH,
    orientation=OUTSIDE,
    style="fill",
):
    """gluCylinder(GLU_FILL): one quad strip per stack, from z = 0 (radius `base`) to `height`."""
    slices = min(slices, CACHE_SIZE - 1)
    outside = orientation == OUTSIDE
    delta = _f(base - top)
    length = _f(math.sqrt(float(_mul(delta, delta)) + height * height))
    if length == 0.0:
        return []
    z_normal = float(f32(delta) / f32(length))
    ratio = _f(height / length)
    sign = 1.0 if outside else -1.0
    angles = [_f(2 * PI * i / slices) for i in range(slices)]
    sin_c = [_f(_sin(a)) for a in angles]
    cos_c = [_f(_cos(a)) for a in angles]
    sin2 = [_f(sign * ratio * _sin(a)) for a in angles]
    cos2 = [_f(sign * ratio * _cos(a)) for a in angles]
    angles3 = [_f(2 * PI * (i - 0.5) / slices) for i in range(slices)]
    sin3 = [_f(sign * ratio * _sin(a)) for a in angles3]
    cos3 = [_f(sign * ratio * _cos(a)) for a in angles3]
    for cache in (sin_c, cos_c, sin2, cos2, sin3, cos3):
        cache.append(cache[0])
    out = []

    def ring(j: int) -> tuple[float, float]:
        return _f(j * height / stacks), _f(base - float(f32(delta) * (f32(j) / f32(stacks))))

    if style != "fill":  # GLU_LINE: a circle per stack boundary, then (GLU_SILHOUETTE: only) the slices
        for j in range(stacks + 1 if style == "line" else 0):
            z, r = ring(j)
            calls = []
            for i in range(slices + 1):
                if normals == FLAT:
                    calls.append(("n", sin3[i], cos3[i], z_normal))
                elif normals == SMOOTH:
                    calls.append(("n", sin2[i], cos2[i], z_normal))
                calls.append(("v", _mul(r, sin_c[i]), _mul(r, cos_c[i]), z))
            out.append((GL_LINE_STRIP, calls))
        for i in range(slices):
            if normals in (FLAT, SMOOTH):
                out.append((None, [("n", sin2[i], cos2[i], 0.0)]))
            calls = []
            for j in range(stacks + 1):
                z, r = ring(j)
                calls.append(("v", _mul(r, sin_c[i]), _mul(r, cos_c[i]), z))
            out.append((GL_LINE_STRIP, calls))
        return out
    for j in range(stacks):
        z_low, z_high = _f(j * height / stacks), _f((j + 1) * height / stacks)
        r_low = _f(base - float(f32(delta) * (f32(j) / f32(stacks))))
        r_high = _f(base - float(f32(delta) * (f32(j + 1) / f32(stacks))))
        calls = []
        for i in range(slices + 1):
            if normals == FLAT:
                calls.append(("n", sin3[i], cos3[i], z_normal))
            elif normals == SMOOTH:
                calls.append(("n", sin2[i], cos2[i], z_normal))
            low = ("v", _mul(r_low, sin_c[i]), _mul(r_low, cos_c[i]), z_low)
            high = ("v", _mul(r_high, sin_c[i]), _mul(r_high, cos_c[i]), z_high)
            calls += [low, high] if outside else [high, low]
        out.append((GL_QUAD_STRIP, calls))
    return out


@lru_cache(maxsize=64)
def partial_disk(
    inner: float,
    outer: float,
    slices: int,
    loops: int,
    start: float,
    sweep: float,
    normals=SMOOTH,
    orientation=OUTSIDE,
    style="fill",
):
    """gluPartialDisk(GLU_FILL) (gluDisk: start 0, sweep 360): a fan in the middle where the inner
    radius is 0, quad strips for the loops outside it, the normal +z (-z inside) set once before."""
    slices = min(slices, CACHE_SIZE - 1)
    outside = orientation == OUTSIDE
    sweep = min(360.0 if sweep < -360.0 else sweep, 360.0)
    if sweep < 0:
        start, sweep = start + sweep, -sweep
    delta = _f(outer - inner)
    offset = _f(start / 180.0 * PI)
    angles = [_f(offset + ((PI * sweep) / 180.0) * i / slices) for i in range(slices + 1)]
    sin_c = [_f(_sin(a)) for a in angles]
    cos_c = [_f(_cos(a)) for a in angles]
    if sweep == 360.0:
        sin_c[slices], cos_c[slices] = sin_c[0], cos_c[0]
    out = []
    if normals in (FLAT, SMOOTH):
        out.append((None, [("n", 0.0, 0.0, 1.0 if outside else -1.0)]))

    def radius_at(j: int) -> float:
        return _f(outer - float(f32(delta) * (f32(j) / f32(loops))))

    if style == "silhouette":  # the outer and inner circles, and the two edges of a partial disk
        if sweep < 360.0:
            for i in (0, slices):
                out.append(
                    (
                        GL_LINE_STRIP,
                        [
                            ("v", _mul(radius_at(j), sin_c[i]), _mul(radius_at(j), cos_c[i]), 0.0)
                            for j in range(loops + 1)
                        ],
                    )
                )
        for j in (0, loops):
            r = radius_at(j)
            out.append(
                (GL_LINE_STRIP, [("v", _mul(r, sin_c[i]), _mul(r, cos_c[i]), 0.0) for i in range(slices + 1)])
            )
            if inner == outer:
                break
        return out
    if style == "line":  # the loops' circles, then the spokes
        if inner == outer:
            circle = [("v", _f(inner * sin_c[i]), _f(inner * cos_c[i]), 0.0) for i in range(slices + 1)]
            return out + [(GL_LINE_STRIP, circle)]
        for j in range(loops + 1):
            r = radius_at(j)
            out.append(
                (GL_LINE_STRIP, [("v", _mul(r, sin_c[i]), _mul(r, cos_c[i]), 0.0) for i in range(slices + 1)])
            )
        spokes = slices if sweep == 360.0 else slices + 1
        for i in range(spokes):
            calls = [
                ("v", _mul(radius_at(j), sin_c[i]), _mul(radius_at(j), cos_c[i]), 0.0)
                for j in range(loops + 1)
            ]
            out.append((GL_LINE_STRIP, calls))
        return out
    if inner == 0.0:
        finish = loops - 1
        r = radius_at(loops - 1)
        order = range(slices, -1, -1) if outside else range(slices + 1)
        fan = [("v", 0.0, 0.0, 0.0)] + [("v", _mul(r, sin_c[i]), _mul(r, cos_c[i]), 0.0) for i in order]
        out.append((GL_TRIANGLE_FAN, fan))
    else:
        finish = loops
    for j in range(finish):
        r_low, r_high = radius_at(j), radius_at(j + 1)
        calls = []
        for i in range(slices + 1):
            low = ("v", _mul(r_low, sin_c[i]), _mul(r_low, cos_c[i]), 0.0)
            high = ("v", _mul(r_high, sin_c[i]), _mul(r_high, cos_c[i]), 0.0)
            calls += [low, high] if outside else [high, low]
        out.append((GL_QUAD_STRIP, calls))
    return out
