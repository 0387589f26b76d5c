"""Tolerances that mean something: the match fraction, the worst pixel and where it is."""

from __future__ import annotations

import numpy as np
import pytest

from app.snapshot.judge import as_rgba, judge
from app.snapshot.tolerance import Tolerance, format_percent, parse_channel, parse_fraction


def grey(h=10, w=100, value=100):
    return np.full((h, w, 4), value, np.uint8)


def test_one_pixel_in_a_thousand_may_differ_by_default():
    reference = grey()
    rendered = reference.copy()
    rendered[7, 42, 1] = 103  # 3/255 off: beyond 2/255, one pixel of 1000
    verdict = judge(reference, rendered, Tolerance())
    assert verdict.passed and verdict.match == 0.999
    rendered[2, 5] = 140
    verdict = judge(reference, rendered, Tolerance())
    assert not verdict.passed
    assert verdict.match == 0.998
    assert verdict.worst == (5, 2)
    assert "99.80 % of pixels within 2/255 (needs 99.90 %)" in verdict.summary
    assert "worst pixel x=5, y=2 (from the top left) is off by 40/255" in verdict.summary
    assert "reference (100, 100, 100, 100), rendered (140, 140, 140, 140)" in verdict.summary


def test_within_the_channel_tolerance_counts_as_matching():
    reference = grey()
    rendered = reference + 2
    assert judge(reference, rendered, Tolerance()).match == 1.0
    assert judge(reference, rendered, Tolerance(channel=1)).match == 0.0
    assert judge(reference, rendered + 1, Tolerance(channel=3)).passed


def test_identical_pictures_say_so():
    verdict = judge(grey(), grey(), Tolerance(0, 1.0))
    assert verdict.passed and verdict.summary.endswith("; identical") and verdict.worst is None


def test_a_size_change_is_named_not_compared():
    verdict = judge(grey(10, 100), grey(20, 50), Tolerance())
    assert not verdict.passed
    assert verdict.summary == "the reference is 100x10, the rendered picture 50x20"


def test_rgb_is_opaque_rgba():
    rgb = np.zeros((2, 3, 3), np.uint8)
    assert as_rgba(rgb).shape == (2, 3, 4) and (as_rgba(rgb)[:, :, 3] == 255).all()
    for bad in (np.zeros((2, 3), np.uint8), np.zeros((2, 3, 4), np.float32), np.zeros((0, 3, 4), np.uint8)):
        with pytest.raises(ValueError, match="must be an \\(h, w, 3\\|4\\) uint8 array"):
            as_rgba(bad)


def test_a_near_miss_never_reads_as_a_hundred_percent():
    assert format_percent(0.99999) == "99.9990 %"
    assert format_percent(1.0) == "100.00 %"
    assert format_percent(0.999) == "99.90 %"


def test_settings_are_parsed_or_refused_in_one_line():
    assert parse_channel(" 3 ", "snapshot_tolerance") == 3
    assert parse_fraction("99.5%", "snapshot_min_match") == pytest.approx(0.995)
    assert parse_fraction("0.98", "snapshot_min_match") == 0.98
    with pytest.raises(ValueError, match="snapshot_tolerance = '300' is not a whole number 0..255"):
        parse_channel("300", "snapshot_tolerance")
    with pytest.raises(ValueError, match="snapshot_min_match = 'most' is not a fraction 0..1"):
        parse_fraction("most", "snapshot_min_match")
    with pytest.raises(ValueError, match="is not a fraction"):
        parse_fraction("99.9", "snapshot_min_match")  # a percentage needs its % sign
