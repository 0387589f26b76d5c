"""The parameter panel as a picture, and where its parts are for the mouse.

One row a parameter: its name, its value, a slider for a bounded number (a bar with a knob), the
value between arrows for a choice, and the accepted range. The selected row is highlighted; while
a value is typed, it shows in the row with a cursor. Text is the window's text size, shrunk only
as far as the panel needs to fit the window's height, so the panel is readable at any size.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from PIL import Image, ImageDraw

from app.scene.labels import font
from app.scene.panel import ParameterPanel, format_value, kind_of, range_text

BACKGROUND = (18, 20, 28, 225)
SELECTED = (60, 70, 110, 255)
TEXT = (235, 235, 220, 255)
DIM = (165, 170, 180, 255)
HEADING = (255, 210, 90, 255)
ERROR = (255, 120, 110, 255)
BAR = (90, 95, 110, 255)
KNOB = (255, 210, 90, 255)
LINE_SPACING = 1.4
SMALLEST = 6


@dataclass
class RowPlace:
    """Where a row is on the panel picture (pixels, top-left origin)."""

    name: str
    top: int
    bottom: int
    slider: tuple[int, int] | None = None  # x of the bar's ends
    choice: tuple[int, int] | None = None  # x of the value's left and right ends (the arrows)
    toggle: bool = False


@dataclass
class PanelPicture:
    image: np.ndarray
    rows: list[RowPlace] = field(default_factory=list)


def panel_lines(panel: ParameterPanel, scene) -> tuple[str, str]:
    heading = f"{scene.name}: parameters"
    if panel.message:
        return heading, panel.message
    if not scene.params:
        return heading, "this scene has no parameters  F2 close"
    if panel.typing is not None:
        return heading, "type a value, Enter sets it, Esc gives up"
    return heading, "Up/Down select  Left/Right change  Enter type  F2 close"


def fitted(text: str, face, width: float) -> str:
    """`text`, cut with an ellipsis where it would be wider than `width`."""
    if face.getlength(text) <= width:
        return text
    while text and face.getlength(text + "…") > width:
        text = text[:-1]
    return text + "…"


def draw_panel(panel: ParameterPanel, scene, width: int, height: int, text_px: int) -> PanelPicture:
    """The panel for a `width` x `height` window, text `text_px` high unless that does not fit."""
    rows = len(scene.params) + 3  # heading, footer, margin
    size = max(min(text_px, int(height / (rows * LINE_SPACING))), SMALLEST)
    face, small = font(size), font(max(int(size * 0.8), SMALLEST))
    step = int(round(size * LINE_SPACING))
    margin = max(size // 2, 2)
    names = list(scene.params)
    name_w = max((face.getlength(n) for n in names), default=0) + size
    values = {n: display_value(panel, scene, n) for n in names}
    value_w = max([face.getlength(v) for v in values.values()] + [face.getlength("0000.00")]) + 2 * size
    slider_w = 6 * size
    range_w = max((small.getlength(range_text(scene.params[n])) for n in names), default=0)
    heading, footer = panel_lines(panel, scene)
    # The rows and the heading set the width; the footer (keys, or a refusal's message) is fitted
    # into it, so a long message does not move the panel's sliders under the mouse.
    inner = max(name_w + value_w + slider_w + size + range_w, face.getlength(heading))
    footer = fitted(footer, small, inner)
    panel_w = min(int(inner) + 2 * margin, max(width, 1))
    panel_h = min(step * (len(names) + 2) + 2 * margin, max(height, 1))
    image = Image.new("RGBA", (panel_w, panel_h), BACKGROUND)
    draw = ImageDraw.Draw(image)
    draw.text((margin, margin), heading, font=face, fill=HEADING)
    places = []
    selected = panel.selected_name(scene)
    for i, name in enumerate(names):
        top = margin + (i + 1) * step
        param, value = scene.params[name], scene.values[name]
        if name == selected:
            draw.rectangle((0, top - step // 8, panel_w, top + step - step // 8), fill=SELECTED)
        x = margin
        draw.text((x, top), name, font=face, fill=TEXT)
        x += name_w
        place = RowPlace(name, top - step // 8, top + step - step // 8)
        kind = kind_of(param)
        text = values[name]
        if kind == "choice":
            draw.text((x, top), f"< {text} >", font=face, fill=HEADING if name == selected else TEXT)
            place.choice = (int(x), int(x + face.getlength(f"< {text} >")))
        else:
            draw.text((x, top), text, font=face, fill=TEXT)
            place.toggle = kind == "bool"
        x += value_w
        if kind == "number" and param.minimum is not None and param.maximum is not None:
            bar_y = top + size // 2 + 1
            draw.rectangle((x, bar_y - max(size // 8, 1), x + slider_w, bar_y + max(size // 8, 1)), fill=BAR)
            fraction = (value - param.minimum) / max(param.maximum - param.minimum, 1e-12)
            knob = x + min(max(fraction, 0.0), 1.0) * slider_w
            r = max(size // 3, 2)
            draw.ellipse((knob - r, bar_y - r, knob + r, bar_y + r), fill=KNOB)
            place.slider = (int(x), int(x + slider_w))
        x += slider_w + size
        draw.text((x, top + (size - small.size) // 2), range_text(param), font=small, fill=DIM)
        places.append(place)
    footer_top = margin + (len(names) + 1) * step
    draw.text((margin, footer_top), footer, font=small, fill=ERROR if panel.message else DIM)
    return PanelPicture(np.asarray(image), places)


def display_value(panel: ParameterPanel, scene, name: str) -> str:
    if panel.typing is not None and name == panel.selected_name(scene):
        return panel.typing + "|"
    return format_value(scene.values[name])
