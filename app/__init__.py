"""Datorgrafik: the OpenGL 1.x lecture material on a modern core-profile context.

`app.headless(size, backend, fixed_function)` yields a `gl` namespace with PyOpenGL's names:
`fixed_function="emulated"` is ours (moderngl + GLSL), `"native"` is Mesa's own fixed-function
pipeline through PyOpenGL. The same scene code runs on both; that is the accuracy oracle.
"""

from __future__ import annotations


def headless(size=(400, 300), backend="auto", fixed_function="emulated", checked=False):
    """Context manager yielding a `gl` namespace for an offscreen framebuffer of `size`."""
    from app.scene.offscreen import open_headless

    return open_headless(size=size, backend=backend, fixed_function=fixed_function, checked=checked)


__all__ = ["headless"]
