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


def test_nearest_texel_ties_on_a_texel_edge_go_the_other_way_than_mesas(monkeypatch):
    """Pinned difference (README): at 3.6 texels a pixel every fifth row of pixel centres falls
    exactly on a texel edge in t, and there the emulation takes the other texel than Mesa; every
    other row (and every column) is Mesa's exactly. Row 23 uses 3.7 texels a pixel for that reason."""
    import numpy as np

    monkeypatch.setattr(texture_clip, "REACH", 0.9)
    emulated = texture_clip._minified("emulated", "GL_NEAREST")
    native = texture_clip._minified("native", "GL_NEAREST")
    rows_apart = np.nonzero((emulated != native).any(axis=(1, 2)))[0]
    height = emulated.shape[0]
    assert sorted(height - 1 - rows_apart) == [2, 7, 12, 17, 22, 27]  # bottom-up: (y + 0.5) · 3.6 whole
