"""The virtual clock a program runs on: one turn of the main loop is 1/60 s, whatever the machine's
speed, so frame 30 is the same picture on the emulation, on Mesa and on any computer.

`glutGet(GLUT_ELAPSED_TIME)`, `glutTimerFunc` and the program's `time` module all read it."""

from __future__ import annotations

import time as _real_time
import types

TURN_S = 1.0 / 60.0


class VirtualClock:
    def __init__(self) -> None:
        self.now = 0.0  # seconds since glutInit
        self.epoch = _real_time.time()  # time.time() = the wall clock at the start, plus virtual time

    def advance(self, seconds: float = TURN_S) -> None:
        self.now += seconds

    def elapsed_ms(self) -> int:
        return int(self.now * 1000.0 + 1e-6)

    def time_module(self) -> types.ModuleType:
        """A `time` module for the program: the clocks follow the virtual time; sleep returns at once
        (a frame-rate limiter would only slow a headless run, and the clock advances per turn)."""
        module = types.ModuleType("time", _real_time.__doc__)
        for name in dir(_real_time):
            if not name.startswith("__"):
                setattr(module, name, getattr(_real_time, name))
        module.time = lambda: self.epoch + self.now
        module.time_ns = lambda: int((self.epoch + self.now) * 1e9)
        for name in ("monotonic", "perf_counter", "process_time", "clock"):
            setattr(module, name, lambda: self.now)
        for name in ("monotonic_ns", "perf_counter_ns", "process_time_ns"):
            setattr(module, name, lambda: int(self.now * 1e9))
        module.sleep = lambda seconds: None
        return module
