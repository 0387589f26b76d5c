"""The process heap keeps a few MB at its top when memory is freed, instead of giving it back to the
kernel at once.

llvmpipe (Mesa's, in this process) allocates and frees about a megabyte at the heap's top for every
frame of the emulation's joined draws (a sphere's vertices shaded in one draw); glibc's default
trims the heap after each such free, so every frame faulted the same pages in again (about 240
page faults a frame of nine fogged gluSpheres in a program of its own, native's frames none):
median 2.96–3.15 → 2.48–2.57 ms a frame. M_TOP_PAD keeps that much of the top: the pages stay
mapped, pictures are unchanged. Without glibc (no mallopt) nothing is tuned."""

from __future__ import annotations

import ctypes

M_TOP_PAD = -2  # glibc's <malloc.h>
TOP_PAD = 4 << 20  # several frames' worth; the most the heap keeps unused at its top


def keep_heap_top() -> None:
    """mallopt(M_TOP_PAD, TOP_PAD) where the C library has it: a process-wide setting, and setting it
    again (each emulation made) changes nothing, so no flag is kept."""
    try:
        mallopt = ctypes.CDLL(None).mallopt
    except (OSError, AttributeError, TypeError):  # not glibc (or no C library by that name)
        return
    mallopt.argtypes = (ctypes.c_int, ctypes.c_int)
    mallopt(M_TOP_PAD, TOP_PAD)
