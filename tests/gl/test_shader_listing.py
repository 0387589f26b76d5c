"""What `python -m app shader` lists: each generated stage expanded by a C preprocessor, which must be
the very program the driver compiles from the shader file and its #defines — same interface, and
no code of a feature the state does not use."""

from __future__ import annotations

import pytest

import app
from app.gl.programs import expanded
from scenes import all_scenes


def generated(scene_name: str):
    scene = all_scenes()[scene_name]()
    width, height = scene.size
    with app.headless((width, height)) as gl:
        scene.init(gl)
        scene.reshape(gl, width, height)
        scene.display(gl)
        return gl.generated_shaders()


@pytest.mark.parametrize("scene_name", ["gl-ljus", "shading", "gl-belys", "lighting-terms", "materials"])
def test_expanded_stages_compile_to_the_same_program(core_context, scene_name):
    ctx = core_context.ctx
    for key, vertex, fragment, _geometry in generated(scene_name):
        listed = [expanded(vertex), expanded(fragment)]
        for text in listed:
            directives = [line for line in text.splitlines() if line.lstrip().startswith("#")]
            assert directives == ["#version 330 core"], key
        source_program = ctx.program(vertex_shader=vertex, fragment_shader=fragment)
        listed_program = ctx.program(vertex_shader=listed[0], fragment_shader=listed[1])
        try:
            assert set(listed_program) == set(source_program), key
        finally:
            source_program.release()
            listed_program.release()


def test_unused_features_leave_no_code():
    """gl-ljus: one directional light, Gouraud, one-sided — no spot, attenuation, back colour or
    secondary colour, and a fragment stage that only passes the colour on."""
    programs = generated("gl-ljus")
    lit = [p for p in programs if "lighting=True" in p[0]]
    assert lit, "gl-ljus draws lit geometry"
    vertex, fragment = (expanded(text) for text in lit[0][1:3])
    # a back colour, a secondary colour, facing, a positional light, attenuation, a spot cone
    for absent in (
        "v_back_primary",
        "v_front_secondary",
        "gl_FrontFacing",
        "to_light",
        "k.y + k.z",
        "dot(-L",
    ):
        assert absent not in vertex, absent
    assert "dot(N, u_light[i * 7 + 6].xyz)" in vertex  # the uploaded half vector
    assert "shade(" not in fragment and "u_light" not in fragment
    assert "f_color = v_front_primary;" in fragment


def test_an_outline_program_lists_and_compiles_its_geometry_stage(core_context):
    """Quads in line mode draw through a geometry stage (app/gl/polygon_edges.py): it is listed,
    expands to plain GLSL and links with the other two stages."""
    with app.headless((32, 32)) as gl:
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glBegin(gl.GL_QUADS)
        for x, y in ((-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)):
            gl.glVertex2f(x, y)
        gl.glEnd()
        programs = gl.generated_shaders()
    outlines = [p for p in programs if p[3] is not None]
    assert outlines and "polygon_lines=True" in outlines[0][0]
    _, vertex, fragment, geometry = outlines[0]
    stages = {
        name: expanded(text)
        for name, text in (
            ("vertex_shader", vertex),
            ("geometry_shader", geometry),
            ("fragment_shader", fragment),
        )
    }
    assert "layout(line_strip, max_vertices = 6) out;" in stages["geometry_shader"]
    program = core_context.ctx.program(**stages)
    assert "u_line_faces" in program
    program.release()
