"""Rows 20–22 (app/stability/fragment_ops.py): fog beyond its end, blending order, z-fighting."""

from __future__ import annotations

from app.stability import fragment_ops
from tests.stability.test_stability import check


def test_row20_linear_fog_beyond_end_is_the_fog_colour():
    check(fragment_ops.fog_beyond_end_row())


def test_row21_over_blending_depends_on_order_additive_does_not():
    row = fragment_ops.blending_order_row()
    check(row)
    assert row["order_difference"]["additive"] == 0


def test_row22_z_fighting_and_polygon_offset():
    row = fragment_ops.z_fighting_row()
    check(row)
    assert 0.01 < row["later_share"]["no offset"] < 0.99
