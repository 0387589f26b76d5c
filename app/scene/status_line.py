"""The status line along the bottom of the window: what is on screen, for the person at the back.

Scene name and lecture page, the parameter values that differ from the scene's defaults (they are
what the teacher changed), frames per second and milliseconds per frame, emulated or native, and
the driver (llvmpipe, or the GPU's name) — plus the pixel zoom and a recording in progress.
"""

from __future__ import annotations

import numpy as np
from PIL import Image, ImageDraw

from app.scene.labels import font
from app.scene.panel import format_value

BACKGROUND = (18, 20, 28, 230)
TEXT = (235, 235, 220, 255)
RECORDING = (255, 90, 80, 255)


def changed_values(scene) -> str:
    changed = [
        f"{name}={format_value(value)}"
        for name, value in scene.values.items()
        if name in scene.params and value != scene.params[name].default
    ]
    return " ".join(changed) or "defaults"


def status_text(
    scene, frame_ms: float, fixed_function: str, driver: str, zoom: int = 1, extra: str = ""
) -> str:
    page = f"page {scene.page}" if scene.page else "no lecture page"
    fps = 1000.0 / frame_ms if frame_ms > 0 else 0.0
    parts = [
        f"{scene.name}",
        page,
        changed_values(scene),
        f"{fps:.0f} fps {frame_ms:.1f} ms",
        fixed_function,
        driver,
    ]
    if zoom is not None:
        parts.insert(3, f"zoom {zoom}x")
    if extra:
        parts.insert(0, extra)
    return "  |  ".join(parts)


def status_picture(
    text: str, width: int, text_px: int, recording: bool = False, background=BACKGROUND
) -> np.ndarray:
    """The line as an RGBA strip `width` wide (text cut at the window's edge, never wrapped)."""
    face = font(max(text_px, 6))
    pad = max(text_px // 4, 1)
    height = int(round(text_px * 1.35)) + 2 * pad
    image = Image.new("RGBA", (max(width, 1), height), tuple(background))
    ImageDraw.Draw(image).text((pad * 2, pad), text, font=face, fill=RECORDING if recording else TEXT)
    return np.asarray(image)


def driver_name(ctx) -> str:
    """The renderer string, shortened to what tells machines apart ("llvmpipe", "NVIDIA H100 …")."""
    renderer = str(ctx.info.get("GL_RENDERER", "unknown"))
    return renderer.split(" (")[0].strip() or renderer
