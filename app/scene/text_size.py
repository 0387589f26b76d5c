"""How big text is: a share of the window's height, so the back row of a classroom can read it.

At 1920x1080 the default is 2.2 % of the height (24 px), never below 12 px on small windows; the
user's Ctrl+plus / Ctrl+minus multiply it (`TextSize.grow` / `shrink`). The scenes' own labels
(app/scene/labels.py) follow the same factor above the height they were designed at.
"""

from __future__ import annotations

from dataclasses import dataclass

SHARE_OF_HEIGHT = 0.022
SMALLEST = 12
STEP = 1.25
SCALES = (0.4, 4.0)  # from a tenth of a 1080-line screen down to fine print, and no further


def pixels_for(height: int, scale: float = 1.0) -> int:
    """The font size in pixels for a window `height` pixels high at the user's `scale`."""
    return max(int(round(max(SMALLEST, SHARE_OF_HEIGHT * height) * scale)), 6)


@dataclass
class TextSize:
    scale: float = 1.0

    def grow(self) -> None:
        self.scale = min(self.scale * STEP, SCALES[1])

    def shrink(self) -> None:
        self.scale = max(self.scale / STEP, SCALES[0])

    def pixels(self, height: int) -> int:
        return pixels_for(height, self.scale)
