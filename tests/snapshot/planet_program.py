"""A student's program for the snapshot tests: a yellow sun with a blue planet going round it, ten
degrees a frame, 'd' moves it on by thirty. Its pixels follow from its geometry (`planet_pixel`), so
tests can check what was rendered without trusting the code under test."""

from __future__ import annotations

PLANET = """
from app.scene.base import Param, Scene


class Planet(Scene):
    name = "planet"
    size = (40, 30)
    params = {"color": Param((0.2, 0.4, 1.0), "the planet's colour")}

    def init(self, gl):
        self.angle = 0.0
        gl.glClearColor(0.0, 0.0, 0.0, 1.0)

    def idle(self, t):
        self.angle = 600.0 * t

    def key(self, k):
        if k == "d":
            self.angle += 30.0

    def reshape(self, gl, width, height):
        gl.glViewport(0, 0, width, height)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(-2.0, 2.0, -1.5, 1.5, -1.0, 1.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)

    def square(self, gl, half):
        gl.glBegin(gl.GL_QUADS)
        for x, y in ((-half, -half), (half, -half), (half, half), (-half, half)):
            gl.glVertex2f(x, y)
        gl.glEnd()

    def display(self, gl):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glLoadIdentity()
        gl.glColor3f(1.0, 0.8, 0.0)
        self.square(gl, 0.3)
        gl.glRotatef(self.angle, 0.0, 0.0, 1.0)
        gl.glTranslatef(1.2, 0.0, 0.0)
        gl.glColor3f(*self["color"])
        self.square(gl, 0.15)
"""

SUN = (255, 204, 0, 255)
BLUE = (51, 102, 255, 255)
BLACK = (0, 0, 0, 255)


def planet_pixel(angle_degrees: float, size=(40, 30)) -> tuple[int, int]:
    """(x, y) from the top left of the planet's centre at `angle_degrees` (the program's glOrtho)."""
    import math

    width, height = size
    x = 1.2 * math.cos(math.radians(angle_degrees))
    y = 1.2 * math.sin(math.radians(angle_degrees))
    return int((x + 2.0) / 4.0 * width), int((1.5 - y) / 3.0 * height)
