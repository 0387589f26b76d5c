"""Geometry and materials, independent of any GL: GLUT's solids as freeglut builds them, the teapot,
meshes, normals, level of detail, sphere outlines and the materials table."""
