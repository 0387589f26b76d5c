"""Image scaling as libGLU does it (src/libutil/mipmap.c of Mesa's GLU), for gluScaleImage and for
gluBuild2DMipmaps of an image whose sides are not powers of two.

The two are different box filters. gluScaleImage widens the bytes to 16 bits (b·257), filters in
`scale_internal` (boxes centred on each output texel, wrapping around the edges, rounded) and keeps
the high byte. gluBuild2DMipmaps filters the bytes themselves in `scale_internal_ubyte` (boxes from
the left and bottom edges, truncated), including its quirk: the rows between a box's first and last
ones read their first and last columns one texel further right per row. Both sum in single precision
in libGLU's order, which the vectorised sums here keep: every output texel runs the same sequence
of steps, a step it does not have adding an exact 0."""

from __future__ import annotations

import numpy as np

F = np.float32


def nearest_power(value: int) -> int:
    """libGLU's nearestPower: a power of two, rounding up from 1.5 times the one below."""
    power = 1
    while value not in (1, 3):
        value >>= 1
        power *= 2
    return power * 4 if value == 3 else power


def _edges(size_in: int, size_out: int, clamp: bool) -> list[tuple[int, F, int, F]]:
    """(low int, low fraction, high int, high fraction) of each output texel's box on one axis,
    stepped as scale_internal_ubyte steps them (in single precision)."""
    conv = F(size_in) / F(size_out)
    conv_int = int(np.floor(conv))
    conv_float = F(conv - F(conv_int))
    low_int, low_float, high_int, high_float = 0, F(0), conv_int, conv_float
    out = []
    for _ in range(size_out):
        if clamp and high_int >= size_in:
            high_int = size_in - 1  # rows only: libGLU clamps y and not x
        out.append((low_int, low_float, high_int, high_float))
        low_int, low_float = high_int, high_float
        high_int += conv_int
        high_float = F(high_float + conv_float)
        if high_float > 1:
            high_float = F(high_float - F(1))
            high_int += 1
    return out


def scale_ubyte(
    flat: np.ndarray,
    row_bytes: int,
    width: int,
    height: int,
    components: int,
    width_out: int,
    height_out: int,
) -> np.ndarray:
    """scale_internal_ubyte: `flat` the caller's bytes from the image's first texel, rows
    `row_bytes` apart; (height_out, width_out, components) uint8."""
    if width == 2 * width_out and height == 2 * height_out:
        rows = [flat[y * row_bytes : y * row_bytes + width * components] for y in range(height)]
        image = np.stack(rows).reshape(height, width, components).astype(np.uint32)
        box = image[0::2, 0::2] + image[0::2, 1::2] + image[1::2, 0::2] + image[1::2, 1::2]
        return ((box + 2) // 4).astype(np.uint8)
    padded = np.concatenate([flat, np.zeros(row_bytes * 2 + width * components * 2 + 8, np.uint8)])
    ys = np.array(_edges(height, height_out, clamp=True), dtype=object)
    xs = np.array(_edges(width, width_out, clamp=False), dtype=object)
    ly, lyf, hy, hyf = (
        np.array(ys[:, n].tolist(), dt)[:, None, None] for n, dt in enumerate((int, F, int, F))
    )
    lx, lxf, hx, hxf = (
        np.array(xs[:, n].tolist(), dt)[None, :, None] for n, dt in enumerate((int, F, int, F))
    )
    k = np.arange(components)[None, None, :]

    def texel(row, col):
        index = row * row_bytes + col * components + k
        return padded[np.clip(index, 0, len(padded) - 1)].astype(F)

    total = np.zeros((height_out, width_out, components), F)

    def add(mask, value) -> None:
        nonlocal total
        total = np.where(mask, F(total + value), total).astype(F)

    shape = (height_out, width_out, 1)
    tall, wide = np.broadcast_to(hy > ly, shape), np.broadcast_to(hx > lx, shape)
    max_cols = int((hx - lx).max()) - 1
    max_rows = int((hy - ly).max()) - 1
    one = F(1)
    # both ways more than one texel: first row, last row, then the first and last columns
    both = tall & wide
    for row, weight in ((ly, one - lyf), (hy, hyf)):
        add(both, texel(row, lx) * F(weight * (one - lxf)))
        for step in range(max_cols):
            add(both & (lx + 1 + step < hx), texel(row, lx + 1 + step) * weight)
        add(both, texel(row, hx) * F(weight * hxf))
    for step in range(max_rows):
        inside = both & (ly + 1 + step < hy)
        add(
            inside,
            F(texel(ly + 1 + step, lx + step) * (one - lxf)) + F(texel(ly + 1 + step, hx + step) * hxf),
        )
    # one column: down it
    column = tall & ~wide
    x_percent = F(hxf - lxf)
    add(column, texel(ly, lx) * F((one - lyf) * x_percent))
    for step in range(max_rows):
        add(column & (ly + 1 + step < hy), texel(ly + 1 + step, lx) * x_percent)
    add(column, texel(hy, lx) * F(x_percent * hyf))
    # one row: along it
    row_only = ~tall & wide
    y_percent = F(hyf - lyf)
    add(row_only, texel(ly, lx) * F((one - lxf) * y_percent))
    for step in range(max_cols):
        add(row_only & (lx + 1 + step < hx), texel(ly, lx + 1 + step) * y_percent)
    add(row_only, texel(ly, hx) * F(y_percent * hxf))
    # within one texel
    add(~tall & ~wide, texel(ly, lx) * F(F(hyf - lyf) * F(hxf - lxf)))
    # the body: every box
    for row_step in range(max_rows):
        for col_step in range(max_cols):
            inside = (ly + 1 + row_step < hy) & (lx + 1 + col_step < hx)
            add(inside, texel(ly + 1 + row_step, lx + 1 + col_step))
    area = F(F(width) / F(width_out)) * F(F(height) / F(height_out))
    return np.trunc(total / area).astype(np.uint8)


def _boxes(size_in: int, size_out: int) -> list[list[tuple[int, F]]]:
    """Each output texel's (input index, weight) steps on one axis, as scale_internal walks them."""
    conv = F(size_in) / F(size_out)
    half = F(conv / F(2))
    out = []
    for i in range(size_out):
        centre = F(float(conv) * (i + 0.5))
        if size_in > size_out:
            high, low = F(centre + half), F(centre - half)
        else:
            high, low = F(float(centre) + 0.5), F(float(centre) - 0.5)
        steps = []
        position = low
        whole = int(np.floor(position))
        while position < high:
            index = (whole + size_in) % size_in
            percent = F(high - position) if high < whole + 1 else F(F(whole + 1) - position)
            steps.append((index, percent))
            whole += 1
            position = F(whole)
        out.append(steps)
    return out


def scale_ushort(image: np.ndarray, width_out: int, height_out: int) -> np.ndarray:
    """scale_internal: (height, width, components) uint16 to (height_out, width_out, components)."""
    height, width = image.shape[:2]
    if width == 2 * width_out and height == 2 * height_out:
        wide = image.astype(np.uint32)
        box = wide[0::2, 0::2] + wide[0::2, 1::2] + wide[1::2, 0::2] + wide[1::2, 1::2]
        return ((box + 2) // 4).astype(np.uint16)
    rows, cols = _boxes(height, height_out), _boxes(width, width_out)
    components = image.shape[2]
    total = np.zeros((height_out, width_out, components), F)
    area = np.zeros((height_out, width_out, 1), F)
    values = image.astype(F)
    for y_step in range(max(len(s) for s in rows)):
        y_index = np.array([s[y_step][0] if y_step < len(s) else 0 for s in rows])[:, None]
        y_weight = np.array([s[y_step][1] if y_step < len(s) else 0 for s in rows], F)[:, None, None]
        y_has = np.array([y_step < len(s) for s in rows])[:, None, None]
        for x_step in range(max(len(s) for s in cols)):
            x_index = np.array([s[x_step][0] if x_step < len(s) else 0 for s in cols])[None, :]
            x_weight = np.array([s[x_step][1] if x_step < len(s) else 0 for s in cols], F)[None, :, None]
            x_has = np.array([x_step < len(s) for s in cols])[None, :, None]
            has = y_has & x_has
            percent = F(x_weight * y_weight)
            area = np.where(has, F(area + percent), area).astype(F)
            total = np.where(has, F(total + values[y_index, x_index] * percent), total).astype(F)
    return np.trunc((total.astype(np.float64) + 0.5) / area.astype(np.float64)).astype(np.uint16)


def user_bytes(data, width: int, components: int, store) -> tuple[np.ndarray, int]:
    """The caller's bytes from the image's first texel, and the bytes from one row to the next, as
    libGLU finds them under the GL_UNPACK_* state (GL_UNSIGNED_BYTE components)."""
    raw = np.frombuffer(memoryview(np.ascontiguousarray(data)).cast("B"), dtype=np.uint8)
    row_bytes = (store.row_length or width) * components
    if row_bytes % store.alignment:
        row_bytes += store.alignment - row_bytes % store.alignment
    start = store.skip_rows * row_bytes + store.skip_pixels * components
    return raw[start:], row_bytes
