"""The project's own names beyond GL 1.x, for the lecture's Phong shading and Phong specular.

The values lie in an enum range no GL implementation uses (above 0x1F0000, below the vendor
ranges), so they cannot be mistaken for a real GL enum.
"""

PHONG = 0x1F0001  # glShadeModel(PHONG): lighting per fragment with interpolated normals
LIGHT_MODEL_SPECULAR = 0x1F0010  # glLightModeli(LIGHT_MODEL_SPECULAR, ...)
SPECULAR_HALF_VECTOR = 0x1F0011  # OpenGL's own (N·H)^n, H = L + V (the default)
SPECULAR_REFLECT = 0x1F0012  # the lecture's (R·V)^n, R = 2(N·L)N − L

NAMES = ("PHONG", "LIGHT_MODEL_SPECULAR", "SPECULAR_HALF_VECTOR", "SPECULAR_REFLECT")
