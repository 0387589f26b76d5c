"""When a rendered picture matches its reference: a per-channel tolerance and a minimum fraction of
pixels within it (judged in app/snapshot/judge.py), settable per check and in the ini file.

The defaults are the project's match criterion (app/oracle/metrics.py: within 2/255 on every
channel) and the 99.9 % its own scene snapshots have always needed: llvmpipe is deterministic, the
margin absorbs a rare rounding change.
"""

from __future__ import annotations

from dataclasses import dataclass

CHANNEL_TOLERANCE = 2  # of 255, on every channel
MIN_MATCH = 0.999


@dataclass(frozen=True)
class Tolerance:
    channel: int = CHANNEL_TOLERANCE
    min_match: float = MIN_MATCH

    def __post_init__(self):
        if (
            isinstance(self.channel, bool)
            or not isinstance(self.channel, int)
            or not 0 <= self.channel <= 255
        ):
            raise ValueError(f"tolerance must be a whole number 0..255 (of 255), not {self.channel!r}")
        if isinstance(self.min_match, bool) or not isinstance(self.min_match, int | float):
            raise ValueError(f"min_match must be a fraction 0..1, not {self.min_match!r}")
        if not 0.0 <= self.min_match <= 1.0:
            raise ValueError(f"min_match must be a fraction 0..1, not {self.min_match!r}")


def format_percent(fraction: float) -> str:
    """Enough digits that 99.95 % and 99.9 % are told apart, and a near miss never reads as 100 %."""
    text = f"{fraction * 100:.2f}"
    if fraction < 1.0 and text == "100.00":
        text = f"{fraction * 100:.4f}"
    return text + " %"


def parse_channel(text: str, source: str) -> int:
    try:
        return Tolerance(channel=int(str(text).strip())).channel
    except ValueError:
        raise ValueError(f"{source} = {text!r} is not a whole number 0..255 (of 255)") from None


def parse_fraction(text: str, source: str) -> float:
    """0.999 or 99.9%."""
    text = str(text).strip()
    try:
        value = float(text[:-1]) / 100 if text.endswith("%") else float(text)
        return Tolerance(min_match=value).min_match
    except ValueError:
        raise ValueError(f"{source} = {text!r} is not a fraction 0..1 (or a percentage, 99.9%)") from None
