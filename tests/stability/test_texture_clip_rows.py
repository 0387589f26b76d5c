"""Rows 23–24 (app/stability/texture_clip.py): minification without mipmaps aliases and the mipmap
chain cures it; a clip plane stays in the eye space of its glClipPlane call. Each also against Mesa."""

from __future__ import annotations

from app.stability import texture_clip
from tests.stability.test_stability import check


def test_row23_minification_aliases_without_mipmaps_and_mipmaps_cure_it():
    row = texture_clip.minification_row()
    check(row)
    assert row["spread"]["GL_NEAREST"] == 255  # full black and full white pixels side by side
    assert row["match"]["GL_NEAREST"] == 1.0


def test_row24_a_clip_plane_stays_where_glclipplane_put_it_in_eye_space():
    row = texture_clip.clip_space_row()
    check(row)
    assert row["kept"] == {"plane before the rotation": "top", "plane after the rotation": "left"}
