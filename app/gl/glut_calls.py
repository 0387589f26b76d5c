"""GLUT's solids on the emulated namespace, each one draw of the mesh stage (app/gl/meshes.py); in a
display list each is recorded as the call it is."""

from __future__ import annotations

from app.enums import GL
from app.gl.commands import command, unsupported
from app.models import glut_solids


def left_out_share(gl, mesh) -> float:
    """The share of `mesh`'s triangles that a draw in `gl`'s current state leaves out (0 where it
    draws them all): what the stability catalogue and the benchmark's notes report."""
    return gl.meshes.left_out_share(mesh)


class GlutCalls:
    @property
    def hide_back_faces(self) -> bool:
        """Whether convex solids leave out the back faces the depth test must hide
        (app/gl/hidden_faces.py); tests and the benchmark switch it off to show that nothing else
        changes."""
        return self.meshes.hide_back_faces

    @hide_back_faces.setter
    def hide_back_faces(self, on: bool) -> None:
        self.meshes.hide_back_faces = on

    @command()
    def glutSolidSphere(self, radius, slices, stacks) -> None:
        self.meshes.draw_mesh(glut_solids.solid_sphere(float(radius), int(slices), int(stacks)))

    @command()
    def glutWireSphere(self, radius, slices, stacks) -> None:
        self.meshes.draw_mesh(glut_solids.wire_sphere(float(radius), int(slices), int(stacks)))

    @command()
    def glutSolidCube(self, size) -> None:
        self.meshes.draw_mesh(glut_solids.solid_cube(float(size)))

    @command()
    def glutWireCube(self, size) -> None:
        self.meshes.draw_mesh(glut_solids.wire_cube(float(size)))

    @command()
    def glutSolidTorus(self, inner, outer, sides, rings) -> None:
        self.meshes.draw_mesh(glut_solids.solid_torus(float(inner), float(outer), int(sides), int(rings)))

    @command()
    def glutWireTorus(self, inner, outer, sides, rings) -> None:
        self.meshes.draw_mesh(glut_solids.wire_torus(float(inner), float(outer), int(sides), int(rings)))

    @command()
    def glutSolidCone(self, base, height, slices, stacks) -> None:
        self.meshes.draw_mesh(glut_solids.solid_cone(float(base), float(height), int(slices), int(stacks)))

    @command()
    def glutWireCone(self, base, height, slices, stacks) -> None:
        self.meshes.draw_mesh(glut_solids.wire_cone(float(base), float(height), int(slices), int(stacks)))

    @command()
    def glutSolidTeapot(self, size) -> None:
        if {
            GL["GL_TEXTURE_1D"],
            GL["GL_TEXTURE_2D"],
        } & self.state.enabled:  # freeglut gives the teapot its own coordinates
            raise unsupported("glutSolidTeapot", "GL_TEXTURE_2D enabled (the teapot's texture coordinates)")
        self.meshes.draw_mesh(glut_solids.solid_teapot(float(size)))

    @command()
    def glutWireTeapot(self, size) -> None:
        if {
            GL["GL_TEXTURE_1D"],
            GL["GL_TEXTURE_2D"],
        } & self.state.enabled:  # freeglut gives the teapot its own coordinates
            raise unsupported("glutWireTeapot", "GL_TEXTURE_2D enabled (the teapot's texture coordinates)")
        self.meshes.draw_mesh(glut_solids.wire_teapot(float(size)))

    @command()
    def glutSolidTetrahedron(self) -> None:
        self.meshes.draw_mesh(glut_solids.solid_tetrahedron())

    @command()
    def glutWireTetrahedron(self) -> None:
        self.meshes.draw_mesh(glut_solids.wire_tetrahedron())

    @command()
    def glutSolidOctahedron(self) -> None:
        self.meshes.draw_mesh(glut_solids.solid_octahedron())

    @command()
    def glutWireOctahedron(self) -> None:
        self.meshes.draw_mesh(glut_solids.wire_octahedron())

    @command()
    def glutSolidDodecahedron(self) -> None:
        self.meshes.draw_mesh(glut_solids.solid_dodecahedron())

    @command()
    def glutWireDodecahedron(self) -> None:
        self.meshes.draw_mesh(glut_solids.wire_dodecahedron())

    @command()
    def glutSolidIcosahedron(self) -> None:
        self.meshes.draw_mesh(glut_solids.solid_icosahedron())

    @command()
    def glutWireIcosahedron(self) -> None:
        self.meshes.draw_mesh(glut_solids.wire_icosahedron())
