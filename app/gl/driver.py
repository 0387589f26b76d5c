"""The few raw GL entry points moderngl does not expose, called through the context's own
`get_proc_address`. Pixel transfers go straight to the driver so that unpacking, packing and
type conversion are Mesa's own — bit for bit what the native pipeline does."""

from __future__ import annotations

import ctypes

_u, _i, _p, _f, _d = ctypes.c_uint, ctypes.c_int, ctypes.c_void_p, ctypes.c_float, ctypes.c_double

SIGNATURES = {
    "glPixelStorei": (None, [_u, _i]),
    "glReadPixels": (None, [_i, _i, _i, _i, _u, _u, _p]),
    "glTexSubImage2D": (None, [_u, _i, _i, _i, _i, _i, _u, _u, _p]),
    "glCopyTexSubImage2D": (None, [_u, _i, _i, _i, _i, _i, _i, _i]),
    "glCopyTexImage2D": (None, [_u, _i, _u, _i, _i, _i, _i, _i]),
    "glBindTexture": (None, [_u, _u]),
    "glTexParameteri": (None, [_u, _u, _i]),
    "glTexParameterfv": (None, [_u, _u, _p]),
    "glGetTexImage": (None, [_u, _i, _u, _u, _p]),
    "glGetTexLevelParameteriv": (None, [_u, _i, _u, _p]),
    "glTexImage2D": (None, [_u, _i, _i, _i, _i, _i, _u, _u, _p]),
    "glActiveTexture": (None, [_u]),
    "glBindFramebuffer": (None, [_u, _u]),
    "glBlitFramebuffer": (None, [_i, _i, _i, _i, _i, _i, _i, _i, _u, _u]),
    "glGetError": (_u, []),
    "glFinish": (None, []),
    "glFlush": (None, []),
    "glPolygonMode": (None, [_u, _u]),
    "glDepthFunc": (None, [_u]),
    "glLineWidth": (None, [_f]),
    "glEnable": (None, [_u]),
    "glDisable": (None, [_u]),
    "glPolygonOffset": (None, [_f, _f]),
    "glDepthRange": (None, [_d, _d]),
    "glBlendColor": (None, [_f, _f, _f, _f]),
    "glScissor": (None, [_i, _i, _i, _i]),
    "glColorMask": (None, [_u, _u, _u, _u]),
    "glDepthMask": (None, [_u]),
    "glLogicOp": (None, [_u]),
    "glGenRenderbuffers": (None, [_i, _p]),
    "glDeleteRenderbuffers": (None, [_i, _p]),
    "glBindRenderbuffer": (None, [_u, _u]),
    "glRenderbufferStorage": (None, [_u, _u, _i, _i]),
    "glFramebufferRenderbuffer": (None, [_u, _u, _u, _u]),
    "glStencilMask": (None, [_u]),
    "glClearStencil": (None, [_i]),
    "glClear": (None, [_u]),
    "glClearColor": (None, [_f, _f, _f, _f]),
    "glClearDepth": (None, [_d]),
    "glStencilFunc": (None, [_u, _i, _u]),
    "glStencilOp": (None, [_u, _u, _u]),
    # GLSL shader objects: glCompileShader's status and info log are the driver's compiler's.
    "glCreateShader": (_u, [_u]),
    "glShaderSource": (None, [_u, _i, _p, _p]),
    "glCompileShader": (None, [_u]),
    "glGetShaderiv": (None, [_u, _u, _p]),
    "glGetShaderInfoLog": (None, [_u, _i, _p, _p]),
    "glDeleteShader": (None, [_u]),
}


class Driver:
    """Attribute access gives the typed ctypes function, resolved once per context."""

    def __init__(self, get_proc_address):
        for name, (restype, argtypes) in SIGNATURES.items():
            address = get_proc_address(name)
            if not address:
                raise RuntimeError(f"the driver has no {name}")
            prototype = ctypes.CFUNCTYPE(restype, *argtypes)
            setattr(self, name, prototype(address))
