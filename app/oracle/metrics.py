"""Image metrics for emulated vs native vs analytic comparisons, and the diff image the views show.

All pixel metrics are on the 0–255 scale of the uint8 images GL reads back, over every channel given
(RGBA images compare alpha too). `flip` is NVIDIA's perceptual FLIP (LDR, on RGB), through the
`flip-evaluator` package; that package calls `sys.exit` on bad arguments, which must never end a test
run or the CLI, so the wrapper turns it into a ValueError.
"""

from __future__ import annotations

import contextlib
import io
import math

import numpy as np

MATCH_TOLERANCE = 2  # "within 2/255 on every channel", the project's match criterion


def _pair(a, b) -> tuple[np.ndarray, np.ndarray]:
    a = np.asarray(a)
    b = np.asarray(b)
    if a.shape != b.shape:
        raise ValueError(f"images differ in shape: {a.shape} vs {b.shape}")
    if a.ndim not in (2, 3) or a.size == 0:
        raise ValueError(f"an image must be (h, w) or (h, w, channels) and not empty, got {a.shape}")
    return a, b


def compare(a, b, flip: bool = True) -> dict:
    """Metrics of image `b` against reference `a` (uint8, same shape).

    match: fraction of pixels within 2/255 on every channel; mean_abs, max_abs, rmse: 0–255 scale;
    psnr: dB against a peak of 255, inf when the images are equal; flip: FLIP mean (0 = identical),
    None when `flip=False` (it costs ~0.2 s at 512×512).
    """
    a, b = _pair(a, b)
    difference = np.abs(a.astype(np.float64) - b.astype(np.float64))
    per_pixel = difference if difference.ndim == 2 else difference.max(axis=-1)
    rmse = float(np.sqrt(np.mean(difference**2)))
    return {
        "match": float(np.mean(per_pixel <= MATCH_TOLERANCE)),
        "mean_abs": float(difference.mean()),
        "max_abs": float(difference.max()),
        "rmse": rmse,
        "psnr": psnr_from_rmse(rmse),
        "flip": flip_mean(a, b) if flip else None,
    }


def psnr_from_rmse(rmse: float, peak: float = 255.0) -> float:
    return math.inf if rmse == 0 else 20.0 * math.log10(peak / rmse)


def _as_flip_input(image: np.ndarray) -> np.ndarray:
    """uint8 (or [0, 1] float) image → float32 (h, w, 3) in [0, 1], as LDR-FLIP wants it."""
    image = np.asarray(image)
    values = image.astype(np.float32) / 255.0 if image.dtype == np.uint8 else image.astype(np.float32)
    if values.ndim == 2:
        values = np.repeat(values[:, :, None], 3, axis=2)
    if values.ndim != 3 or values.shape[2] not in (1, 3, 4):
        raise ValueError(f"FLIP needs an (h, w), (h, w, 3) or (h, w, 4) image, got {image.shape}")
    if values.shape[2] == 1:
        values = np.repeat(values, 3, axis=2)
    return np.ascontiguousarray(np.clip(values[:, :, :3], 0.0, 1.0))


def flip_mean(reference, test, dynamic_range: str = "LDR", **parameters) -> float:
    """Mean FLIP error of `test` against `reference` (RGB; alpha is ignored).

    `parameters` go to flip_evaluator.evaluate ("ppd", "vc", "tonemapper", …). Whatever the package
    rejects — by `sys.exit`, a RuntimeError, or a message on stdout — comes back as a ValueError.
    """
    import flip_evaluator

    reference, test = _pair(reference, test)
    ref = _as_flip_input(reference)
    tst = _as_flip_input(test)
    printed = io.StringIO()
    try:
        with contextlib.redirect_stdout(printed):
            _, mean, _ = flip_evaluator.evaluate(
                ref, tst, dynamic_range, applyMagma=False, computeMeanError=True, parameters=dict(parameters)
            )
    except SystemExit as exc:  # flip_evaluator exits the process on bad arguments
        message = printed.getvalue().replace("Exiting.", "").strip() or f"exit status {exc.code}"
        raise ValueError(f"FLIP refused its arguments: {message}") from None
    except (RuntimeError, TypeError) as exc:
        raise ValueError(f"FLIP failed: {exc}") from exc
    return float(mean)


def diff_image(a, b, gain: float = 8) -> np.ndarray:
    """|a − b| × gain as a uint8 image (alpha, if any, set opaque so the difference is visible)."""
    a, b = _pair(a, b)
    difference = np.abs(a.astype(np.float64) - b.astype(np.float64)) * gain
    out = np.clip(np.rint(difference), 0, 255).astype(np.uint8)
    if out.ndim == 3 and out.shape[2] == 4:
        out[:, :, 3] = 255
    return out


# --- Silhouettes -----------------------------------------------------------------------------------


def outline(mask) -> np.ndarray:
    """Pixels of `mask` with a 4-neighbour outside it. The image border is not an outline: an object
    cut off by the frame has no silhouette there (the border pixels are padded with themselves)."""
    mask = np.asarray(mask, dtype=bool)
    padded = np.pad(mask, 1, mode="edge")
    inner = padded[:-2, 1:-1] & padded[2:, 1:-1] & padded[1:-1, :-2] & padded[1:-1, 2:]
    return mask & ~inner


def distance_transform(features, chunk: int = 64) -> np.ndarray:
    """Exact Euclidean distance (pixels) from every pixel to the nearest True pixel of `features`.

    Squared distance separates: first the distance g along each column to the nearest feature
    (forward and backward index sweeps), then per row d²(y, x) = min over x' of (x − x')² + g(y, x')².
    The second step is O(h w²), vectorised in row chunks — exact, and fast enough for the ≤ 512²
    images the project compares (no SciPy needed). Without any feature the distance is inf.
    """
    features = np.asarray(features, dtype=bool)
    h, w = features.shape
    if not features.any():
        return np.full((h, w), np.inf)
    rows = np.arange(h)[:, None]
    big = h + w  # beyond any in-image distance; stands for "no feature in this column"
    last = np.where(features, rows, -big)
    last = np.maximum.accumulate(last, axis=0)
    following = np.where(features, rows, 2 * big)
    following = np.minimum.accumulate(following[::-1], axis=0)[::-1]
    column = np.minimum(rows - last, following - rows).astype(np.float64)
    column_sq = column**2
    x = np.arange(w, dtype=np.float64)
    offsets_sq = (x[:, None] - x[None, :]) ** 2  # [x, x']
    out = np.empty((h, w))
    for start in range(0, h, chunk):
        block = column_sq[start : start + chunk]  # [y, x']
        out[start : start + chunk] = np.min(block[:, None, :] + offsets_sq[None, :, :], axis=2)
    return np.sqrt(out)


def outline_distances(mask_a, mask_b) -> dict:
    """Distances between the outlines of two masks: `mean` (symmetric: the average of A's outline
    pixels' distance to B's outline and B's to A's) and `max` (the symmetric Hausdorff distance)."""
    edge_a, edge_b = outline(mask_a), outline(mask_b)
    if edge_a.shape != edge_b.shape:
        raise ValueError(f"masks differ in shape: {edge_a.shape} vs {edge_b.shape}")
    if not edge_a.any() and not edge_b.any():
        return {"mean": 0.0, "max": 0.0}
    if not edge_a.any() or not edge_b.any():
        return {"mean": math.inf, "max": math.inf}
    a_to_b = _nearest_distances(edge_a, edge_b)
    b_to_a = _nearest_distances(edge_b, edge_a)
    return {
        "mean": float((a_to_b.mean() + b_to_a.mean()) / 2),
        "max": float(max(a_to_b.max(), b_to_a.max())),
    }


def _nearest_distances(queries, features, pairs_limit: int = 20_000_000) -> np.ndarray:
    """Distance from each True pixel of `queries` to the nearest True pixel of `features`.

    Outlines are thin, so comparing the point sets pairwise (in chunks) is usually far cheaper than a
    full distance transform; the transform takes over when the point sets are large (noisy masks).
    """
    query_points = np.argwhere(queries).astype(np.float64)
    feature_points = np.argwhere(features).astype(np.float64)
    if len(query_points) * len(feature_points) > pairs_limit:
        return distance_transform(features)[queries]
    out = np.empty(len(query_points))
    step = max(1, 2_000_000 // len(feature_points))
    for start in range(0, len(query_points), step):
        block = query_points[start : start + step]
        squared = ((block[:, None, :] - feature_points[None, :, :]) ** 2).sum(axis=-1)
        out[start : start + step] = np.sqrt(squared.min(axis=1))
    return out


def silhouette_error(mask_a, mask_b) -> float:
    """Silhouette error in pixels: the symmetric mean distance between the two masks' outlines.

    Binary masks resolve an outline to the pixel, so a sub-pixel shift shows as 0 or about 1; for
    sub-pixel differences compare coverage counts instead.
    """
    return outline_distances(mask_a, mask_b)["mean"]
