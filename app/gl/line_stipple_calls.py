"""glLineStipple: the factor and pattern of app/gl/line_stipple.py, which cuts stippled lines into
their drawn pieces when a batch or a display list draws them (GL_LINE_STIPPLE is a capability of
app/gl/state_calls.py)."""

from __future__ import annotations

from app.gl.commands import command


class LineStippleCalls:
    @command()
    def glLineStipple(self, factor, pattern) -> None:
        stipple = self.state.line_stipple
        stipple.factor = min(max(int(factor), 1), 256)  # GL clamps the factor to [1, 256]
        stipple.pattern = int(pattern) & 0xFFFF
