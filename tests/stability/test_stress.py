"""Row 15 in small: a few hundred frames on one context and a few dozen context cycles. Memory is
what the row asserts here (frame time is the bench's to measure, not a unit test's); the full row,
10,000 frames and 1,000 cycles, is `stability --stress`."""

from __future__ import annotations

from app.stability.stress import cycles_figures, frames_figures, resident_kb


def test_frames_on_one_context_keep_memory_flat():
    figures = frames_figures(400)
    assert figures["finite"]
    assert figures["kb_per_frame"] < 2.0, figures


def test_shared_contexts_keep_nothing_per_render():
    """moderngl's own EGL context keeps ~39 KB per open/close (measured, reported); renders inside
    shared_contexts() keep nothing."""
    figures = cycles_figures(40)
    assert figures["kb_shared"] < 4.0, figures
    assert figures["cycles"] == 40 and figures["ms_shared"] > 0


def test_resident_memory_is_read():
    assert resident_kb() > 1000  # a Python with numpy and moderngl loaded is well over 1 MB
