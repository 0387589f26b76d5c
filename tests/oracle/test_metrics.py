"""Metrics on images whose answers are known by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest

from app.oracle.metrics import (
    compare,
    diff_image,
    distance_transform,
    flip_mean,
    outline,
    outline_distances,
    silhouette_error,
)


def test_identical_images():
    image = np.random.default_rng(1).integers(0, 256, (32, 32, 4), dtype=np.uint8)
    result = compare(image, image)
    assert result == {
        "match": 1.0,
        "mean_abs": 0.0,
        "max_abs": 0.0,
        "rmse": 0.0,
        "psnr": math.inf,
        "flip": 0.0,
    }


def test_one_pixel_off_by_ten():
    a = np.zeros((10, 10, 3), np.uint8)
    b = a.copy()
    b[3, 4, 1] = 10
    result = compare(a, b, flip=False)
    assert result["match"] == pytest.approx(0.99)
    assert result["max_abs"] == 10
    assert result["mean_abs"] == pytest.approx(10 / 300)
    assert result["rmse"] == pytest.approx(math.sqrt(100 / 300))
    assert result["psnr"] == pytest.approx(20 * math.log10(255 / math.sqrt(100 / 300)))
    assert result["flip"] is None


def test_match_threshold_is_two_steps_on_every_channel():
    a = np.full((4, 4, 4), 100, np.uint8)
    assert compare(a, a + 2, flip=False)["match"] == 1.0
    assert compare(a, a + 2, flip=False)["rmse"] == pytest.approx(2.0)
    assert compare(a, a + 2, flip=False)["psnr"] == pytest.approx(20 * math.log10(127.5))
    off_in_alpha = a.copy()
    off_in_alpha[..., 3] += 3
    assert compare(a, off_in_alpha, flip=False)["match"] == 0.0


def test_shape_mismatch_is_a_value_error():
    with pytest.raises(ValueError, match="shape"):
        compare(np.zeros((4, 4, 3), np.uint8), np.zeros((4, 5, 3), np.uint8))


def test_flip_grows_with_the_difference():
    rng = np.random.default_rng(2)
    a = rng.integers(0, 256, (48, 48, 3), dtype=np.uint8)
    small = np.clip(a.astype(int) + 4, 0, 255).astype(np.uint8)
    large = np.clip(a.astype(int) + 60, 0, 255).astype(np.uint8)
    assert 0 < flip_mean(a, small) < flip_mean(a, large) < 1


@pytest.mark.parametrize(
    "arguments",
    [
        dict(dynamic_range="XDR"),  # flip_evaluator: sys.exit(1)
        dict(ppd=-1.0),  # sys.exit(1)
        dict(ppd=67.0, vc=[0.7, 3840, 0.7]),  # mutually exclusive: sys.exit(1)
        dict(tonemapper="sepia"),  # sys.exit(1)
    ],
)
def test_flip_wrapper_turns_exits_into_value_errors(arguments):
    a = np.zeros((8, 8, 3), np.uint8)
    with pytest.raises(ValueError, match="FLIP"):
        flip_mean(a, a, **arguments)
    with pytest.raises(ValueError):
        flip_mean(a, np.zeros((8, 9, 3), np.uint8))


def test_diff_image_amplifies():
    a = np.zeros((2, 2, 4), np.uint8)
    b = a.copy()
    b[0, 0] = (1, 2, 40, 7)
    out = diff_image(a, b, gain=8)
    assert out.dtype == np.uint8
    np.testing.assert_array_equal(out[0, 0], [8, 16, 255, 255])
    np.testing.assert_array_equal(out[1, 1], [0, 0, 0, 255])


def disc(radius, size=64, centre=(32.0, 32.0)):
    y, x = np.mgrid[0:size, 0:size] + 0.5
    return (x - centre[0]) ** 2 + (y - centre[1]) ** 2 <= radius**2


def test_distance_transform_is_exact_against_brute_force():
    rng = np.random.default_rng(4)
    features = rng.random((23, 31)) < 0.02
    features[5, 7] = True
    points = np.argwhere(features)
    grid = np.argwhere(np.ones_like(features)).astype(float)
    brute = np.sqrt(((grid[:, None, :] - points[None, :, :]) ** 2).sum(-1)).min(1).reshape(features.shape)
    np.testing.assert_allclose(distance_transform(features, chunk=5), brute)
    assert np.isinf(distance_transform(np.zeros((3, 3), bool))).all()


def test_silhouette_error_of_concentric_discs_is_the_radius_difference():
    assert silhouette_error(disc(20), disc(20)) == 0.0
    error = silhouette_error(disc(20), disc(23))
    assert 2.5 <= error <= 3.5
    shifted = outline_distances(disc(20), disc(20, centre=(36.0, 32.0)))
    assert shifted["max"] == pytest.approx(4.0)
    assert 0 < shifted["mean"] < 4.0
    assert silhouette_error(disc(20), np.zeros((64, 64), bool)) == math.inf


def test_both_nearest_distance_paths_agree():
    from app.oracle.metrics import _nearest_distances

    a, b = outline(disc(20)), outline(disc(17, centre=(30.0, 35.0)))
    np.testing.assert_allclose(_nearest_distances(a, b), _nearest_distances(a, b, pairs_limit=0))


def test_outline_ignores_the_image_border():
    full = np.ones((5, 5), bool)
    assert not outline(full).any()
    half = np.zeros((5, 5), bool)
    half[:, :2] = True
    np.testing.assert_array_equal(np.argwhere(outline(half))[:, 1], [1] * 5)
