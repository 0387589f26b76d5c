"""The float64 lighting model: hand-computed terms, then Mesa's real fixed-function pipeline as judge."""

from __future__ import annotations

import math
from dataclasses import replace
from types import SimpleNamespace

import numpy as np
import pytest

from app.oracle.lighting_model import Light, LightModel, apply_light, evaluate, gl_default_material, quantize


def material(**changes):
    return SimpleNamespace(**{**vars(gl_default_material()), **changes})


def rgb(terms_array):
    return np.asarray(terms_array)[0, :3]


UP = [(0.0, 0.0, 1.0)]
ORIGIN = [(0.0, 0.0, -3.0)]


def test_gl_defaults_give_ambient_plus_full_diffuse():
    result = evaluate(ORIGIN, UP, [Light.gl_default(0)], gl_default_material())
    # global ambient 0.2 × material ambient 0.2, light 0 diffuse 1 × material diffuse 0.8, no specular.
    np.testing.assert_allclose(rgb(result.global_ambient), [0.04] * 3)
    np.testing.assert_allclose(rgb(result.lights[0].diffuse), [0.8] * 3)
    np.testing.assert_allclose(rgb(result.lights[0].specular), [0.0] * 3)
    np.testing.assert_allclose(result.color[0], [0.84, 0.84, 0.84, 1.0])
    assert Light.gl_default(1).diffuse == (0.0, 0.0, 0.0, 1.0)
    assert Light.gl_default(1).ambient == (0.0, 0.0, 0.0, 1.0)
    assert Light().position == (0.0, 0.0, 1.0, 0.0) and Light().spot_direction == (0.0, 0.0, -1.0)
    assert LightModel().ambient == (0.2, 0.2, 0.2, 1.0)


def test_emission_and_ambient_terms():
    mat = material(emission=(0.1, 0.2, 0.3, 1.0), ambient=(0.5, 0.4, 0.3, 1.0))
    light = Light(ambient=(0.2, 0.4, 0.6, 1.0))
    result = evaluate(ORIGIN, UP, [light], mat, LightModel(ambient=(0.1, 0.1, 0.1, 1.0)))
    np.testing.assert_allclose(rgb(result.emission), [0.1, 0.2, 0.3])
    np.testing.assert_allclose(rgb(result.global_ambient), [0.05, 0.04, 0.03])
    np.testing.assert_allclose(rgb(result.lights[0].ambient), [0.1, 0.16, 0.18])


def test_diffuse_is_cosine_and_independent_of_the_eye():
    theta = math.radians(60)
    light = Light(diffuse=(1.0, 0.5, 0.25, 1.0), position=(math.sin(theta), 0.0, math.cos(theta), 0.0))
    for local_viewer in (False, True):
        result = evaluate([(1.0, 2.0, -5.0)], UP, [light], material(), LightModel(local_viewer=local_viewer))
        np.testing.assert_allclose(rgb(result.lights[0].diffuse), [0.4, 0.2, 0.1])


def test_attenuation_applies_to_every_term_of_a_positional_light_only():
    mat = material(specular=(1.0, 1.0, 1.0, 1.0))
    light = Light.gl_default(0, ambient=(1, 1, 1, 1), position=(0, 0, -1, 1), attenuation=(1.0, 0.5, 0.25))
    result = evaluate(ORIGIN, UP, [light], mat)  # distance 2: 1 / (1 + 1 + 1)
    assert result.lights[0].attenuation[0] == pytest.approx(1 / 3)
    np.testing.assert_allclose(rgb(result.lights[0].ambient), [0.2 / 3] * 3)
    np.testing.assert_allclose(rgb(result.lights[0].diffuse), [0.8 / 3] * 3)
    np.testing.assert_allclose(rgb(result.lights[0].specular), [1 / 3] * 3)  # shininess 0: factor 1
    directional = Light.gl_default(0, attenuation=(1.0, 0.5, 0.25))
    assert evaluate(ORIGIN, UP, [directional], mat).lights[0].attenuation[0] == 1.0


def test_spot_cone_edges_and_exponent():
    # A spot at the origin pointing down -z; points on a circle at 44° and 46° off the axis.
    light = Light.gl_default(0, ambient=(1, 1, 1, 1), position=(0, 0, 0, 1), spot_cutoff=45, spot_exponent=2)
    angles = np.radians([0.0, 44.0, 46.0])
    points = np.column_stack([np.sin(angles), np.zeros(3), -np.cos(angles)]) * 4.0
    result = evaluate(points, [(0, 0, 1)] * 3, [light], material())
    np.testing.assert_allclose(result.lights[0].spot, [1.0, math.cos(angles[1]) ** 2, 0.0])
    # Outside the cone the light adds nothing at all, its ambient included: only the global ambient.
    np.testing.assert_allclose(result.color[2, :3], [0.04] * 3)
    off = evaluate(points, [(0, 0, 1)] * 3, [Light.gl_default(0, position=(0, 0, 0, 1))], material())
    np.testing.assert_allclose(off.lights[0].spot, [1.0, 1.0, 1.0])  # cutoff 180: no spotlight


def test_spot_exponent_zero_inside_and_cutoff_90_boundary():
    light = Light.gl_default(0, position=(0, 0, 0, 1), spot_cutoff=90, spot_exponent=0)
    points = [(0.0, 0.0, -1.0), (1.0, 0.0, -1e-9), (1.0, 0.0, 0.5)]
    result = evaluate(points, UP * 3, [light], material())
    np.testing.assert_allclose(result.lights[0].spot, [1.0, 1.0, 0.0])
    assert np.isfinite(result.color).all()


def test_specular_gated_when_light_is_behind_the_surface():
    # L slightly behind the surface: n·L < 0 but n·H > 0. GL sets f = 0, so no specular at all.
    mat = material(specular=(1, 1, 1, 1), shininess=10)
    light = Light.gl_default(0, position=(1.0, 0.0, -0.1, 0.0))
    result = evaluate(ORIGIN, UP, [light], mat)
    assert result.lights[0].n_dot_l[0] < 0
    np.testing.assert_allclose(rgb(result.lights[0].specular), [0.0] * 3)
    np.testing.assert_allclose(rgb(result.lights[0].diffuse), [0.0] * 3)


@pytest.mark.parametrize("shininess", [0.0, 128.0])
def test_shininess_extremes_have_no_nan(shininess):
    mat = material(specular=(1, 1, 1, 1), shininess=shininess)
    # n·L > 0 (tiny) with n·H ≈ 0.7, a light exactly along the surface, and one behind it.
    positions = [(1.0, 0.0, 1e-6, 0.0), (1.0, 0.0, 0.0, 0.0), (0.0, 0.0, -1.0, 0.0), (0.0, 0.0, 1.0, 0.0)]
    for position in positions:
        result = evaluate(ORIGIN, UP, [Light.gl_default(0, position=position)], mat)
        assert np.isfinite(result.color).all()
    grazing = evaluate(ORIGIN, UP, [Light.gl_default(0, position=positions[0])], mat).lights[0].specular
    expected = 1.0 if shininess == 0 else (math.cos(math.radians(45)) ** 128)
    np.testing.assert_allclose(rgb(grazing), [expected] * 3, rtol=1e-3)
    along = evaluate(ORIGIN, UP, [Light.gl_default(0, position=positions[1])], mat).lights[0].specular
    np.testing.assert_allclose(rgb(along), [0.0] * 3)  # n·L = 0 exactly: gated


def test_half_vector_against_reflect_form():
    theta = math.radians(60)
    light = Light.gl_default(0, position=(math.sin(theta), 0.0, math.cos(theta), 0.0))
    mat = material(specular=(1, 1, 1, 1), shininess=8)
    half = evaluate(ORIGIN, UP, [light], mat, LightModel(specular_form="half")).lights[0].specular
    reflect = evaluate(ORIGIN, UP, [light], mat, LightModel(specular_form="reflect")).lights[0].specular
    np.testing.assert_allclose(rgb(half), [math.cos(theta / 2) ** 8] * 3)  # H is 30° from N
    np.testing.assert_allclose(rgb(reflect), [math.cos(theta) ** 8] * 3)  # R is 60° from V
    with pytest.raises(ValueError, match="specular_form"):
        evaluate(ORIGIN, UP, [light], mat, LightModel(specular_form="cook-torrance"))


def test_local_viewer_uses_direction_to_the_eye():
    mat = material(specular=(1, 1, 1, 1), shininess=1)
    light = Light.gl_default(0, position=(0.0, 0.0, 1.0, 0.0))
    point = [(1.0, 0.0, -1.0)]
    local = evaluate(point, UP, [light], mat, LightModel(local_viewer=True)).lights[0].specular
    h = np.array([0.0, 0.0, 1.0]) + np.array([-1.0, 0.0, 1.0]) / math.sqrt(2)
    np.testing.assert_allclose(rgb(local), [h[2] / np.linalg.norm(h)] * 3)
    infinite = evaluate(point, UP, [light], mat, LightModel(local_viewer=False)).lights[0].specular
    np.testing.assert_allclose(rgb(infinite), [1.0] * 3)


def test_clamping_and_alpha_from_diffuse():
    mat = material(emission=(0.9, 0.0, 0.0, 1.0), diffuse=(0.8, 0.8, 0.8, 0.25))
    result = evaluate(ORIGIN, UP, [Light.gl_default(0)], mat)
    assert result.total[0, 0] > 1.0
    np.testing.assert_allclose(result.color[0], [1.0, 0.84, 0.84, 0.25])


def test_separate_specular_clamps_primary_and_secondary_apart():
    mat = material(emission=(0.9, 0.9, 0.9, 1.0), specular=(0.5, 0.5, 0.5, 1.0))
    light = Light.gl_default(0)
    single = evaluate(ORIGIN, UP, [light], mat, LightModel(separate_specular=False))
    separate = evaluate(ORIGIN, UP, [light], mat, LightModel(separate_specular=True))
    np.testing.assert_allclose(separate.secondary[0], [0.5, 0.5, 0.5, 0.0])
    np.testing.assert_allclose(separate.primary[0], [1.0, 1.0, 1.0, 1.0])
    np.testing.assert_allclose(single.secondary[0], [0.0] * 4)
    np.testing.assert_allclose(single.color[0], separate.color[0])  # both saturate here


def test_two_sided_is_the_callers_negated_normal_and_back_material():
    front = material(diffuse=(0.0, 0.8, 0.0, 1.0))
    back = material(diffuse=(0.0, 0.0, 0.8, 1.0))
    light = Light.gl_default(0, position=(0.0, 0.0, -1.0, 0.0))  # behind a polygon facing +z
    seen_from_back = evaluate(ORIGIN, -np.array(UP), [light], back, LightModel(two_side=True))
    np.testing.assert_allclose(seen_from_back.lights[0].diffuse[0], [0.0, 0.0, 0.8])
    one_sided = evaluate(ORIGIN, UP, [light], front)
    np.testing.assert_allclose(one_sided.lights[0].diffuse[0], [0.0, 0.0, 0.0])


def test_terms_sum_to_the_colour_and_dict_lights():
    rng = np.random.default_rng(3)
    points = rng.uniform(-2, 2, (20, 3)) - [0, 0, 5]
    normals = rng.normal(size=(20, 3))
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    lights = [
        {"diffuse": (0.3, 0.2, 0.1, 1), "specular": (0.2, 0.2, 0.2, 1), "position": (1, 2, 3, 1)},
        Light(ambient=(0.1, 0.1, 0.1, 1), diffuse=(0.2, 0.3, 0.1, 1), position=(0, 1, 1, 0)),
    ]
    mat = material(specular=(0.4, 0.4, 0.4, 1), shininess=20, emission=(0.05, 0, 0, 1))
    result = evaluate(points, normals, lights, mat)
    np.testing.assert_allclose(result.color[:, :3], np.clip(result.total, 0, 1))
    with pytest.raises(ValueError, match="unknown light key"):
        evaluate(points, normals, [{"colour": (1, 1, 1, 1)}], mat)


def test_quantize_rounds_to_nearest():
    np.testing.assert_array_equal(quantize([0.0, 0.5, 1.0, 1.5, -1.0, 0.5 / 255]), [0, 128, 255, 255, 0, 1])


# --- Against Mesa's fixed-function pipeline --------------------------------------------------------

CELL = 8  # pixels per case; each case is one flat-shaded polygon drawn into its own viewport cell


def random_case(rng):
    """A seeded random lighting state and one vertex (eye space) with a unit normal."""
    point = np.array([rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-8, -1)])
    normal = rng.normal(size=3)
    normal[2] = abs(normal[2]) if rng.random() < 0.8 else normal[2]
    normal /= np.linalg.norm(normal)

    def colour(top):
        return (*rng.uniform(0, top, 3), 1.0)

    lights = []
    for _ in range(rng.integers(1, 4)):
        kind = rng.choice(["directional", "point", "spot", "directional-spot"])
        attenuation = (1.0, 0.0, 0.0)
        if kind.startswith("directional"):
            direction = rng.normal(size=3)
            position = (*(direction / np.linalg.norm(direction)), 0.0)
        else:
            offset = rng.normal(size=3)
            offset *= rng.uniform(0.5, 5.0) / np.linalg.norm(offset)
            position = (*(point + offset), 1.0)
            if rng.random() < 0.6:
                attenuation = (rng.uniform(0.5, 1.5), rng.uniform(0, 0.5), rng.uniform(0, 0.2))
        spot = {}
        if kind.endswith("spot"):
            towards = (
                -np.array(position[:3]) if kind == "directional-spot" else point - np.array(position[:3])
            )
            towards = towards / np.linalg.norm(towards) + rng.normal(scale=0.4, size=3)
            spot = dict(
                spot_direction=tuple(towards),
                spot_cutoff=float(rng.uniform(5, 90)),
                spot_exponent=float(rng.choice([0.0, rng.uniform(0, 64)])),
            )
        lights.append(
            Light(
                ambient=colour(0.3),
                diffuse=colour(0.7),
                specular=colour(0.7),
                position=position,
                attenuation=attenuation,
                **spot,
            )
        )
    mat = SimpleNamespace(
        ambient=colour(0.5),
        diffuse=(*rng.uniform(0, 0.8, 3), rng.uniform(0.2, 1.0)),
        specular=colour(0.8),
        emission=colour(0.15),
        shininess=float(rng.choice([0.0, 1.0, 128.0, rng.uniform(0, 128), rng.uniform(0, 20)])),
    )
    model = LightModel(
        ambient=colour(0.3),
        local_viewer=bool(rng.random() < 0.5),
        separate_specular=bool(rng.random() < 0.3),
    )
    return point, normal, lights, mat, model


def render_native_flat(cases, columns=8):
    """Each case as a flat-shaded GL_POLYGON whose provoking (first) vertex is the case's point.

    The modelview is the identity, so light positions, spot directions and normals are given in eye
    space as they are. A per-case projection maps the point to near the cell's lower-left corner
    and the other two vertices far outside it, so the cell's centre pixel has the colour of exactly
    one lighting evaluation: the one at the provoking vertex.
    """
    import app

    rows = -(-len(cases) // columns)
    width, height = columns * CELL, rows * CELL
    with app.headless((width, height), fixed_function="native") as gl:
        gl.glClearColor(0, 0, 0, 0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glShadeModel(gl.GL_FLAT)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        face = gl.GL_FRONT_AND_BACK
        for index, (point, normal, lights, mat, model) in enumerate(cases):
            row, column = divmod(index, columns)
            gl.glViewport(column * CELL, height - (row + 1) * CELL, CELL, CELL)
            for i in range(8):
                gl.glDisable(gl.GL_LIGHT0 + i)
            for i, light in enumerate(lights):
                apply_light(gl, i, light)
                gl.glEnable(gl.GL_LIGHT0 + i)
            gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, model.ambient)
            gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, int(model.local_viewer))
            control = gl.GL_SEPARATE_SPECULAR_COLOR if model.separate_specular else gl.GL_SINGLE_COLOR
            gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, control)
            gl.glMaterialfv(face, gl.GL_AMBIENT, mat.ambient)
            gl.glMaterialfv(face, gl.GL_DIFFUSE, mat.diffuse)
            gl.glMaterialfv(face, gl.GL_SPECULAR, mat.specular)
            gl.glMaterialfv(face, gl.GL_EMISSION, mat.emission)
            gl.glMaterialf(face, gl.GL_SHININESS, mat.shininess)
            k = 3.9  # the unit offsets below land at NDC −0.9 + 3.9 = 3.0, beyond the cell
            projection = np.array(
                [[k, 0, 0, -k * point[0] - 0.9], [0, k, 0, -k * point[1] - 0.9], [0, 0, 0, 0], [0, 0, 0, 1.0]]
            )
            gl.glMatrixMode(gl.GL_PROJECTION)
            gl.glLoadMatrixd(projection.T)  # GL takes column-major
            gl.glMatrixMode(gl.GL_MODELVIEW)
            gl.glBegin(gl.GL_POLYGON)
            for vertex in (point, point + (1.0, 0.0, 0.0), point + (0.0, 1.0, 0.0)):
                gl.glNormal3dv(normal)
                gl.glVertex3dv(vertex)
            gl.glEnd()
            assert gl.glGetError() == gl.GL_NO_ERROR
        image = gl.read_image()
    centres = [divmod(i, columns) for i in range(len(cases))]
    return np.array([image[r * CELL + CELL // 2, c * CELL + CELL // 2] for r, c in centres])


def model_pixels(cases, mesa_shininess_zero):
    pixels = []
    for point, normal, lights, mat, model in cases:
        model = replace(model, mesa_shininess_zero=mesa_shininess_zero)
        pixels.append(quantize(evaluate([point], [normal], lights, mat, model).color)[0])
    return np.array(pixels, dtype=int)


def test_model_matches_mesa_fixed_function_within_one_step():
    rng = np.random.default_rng(20240601)
    cases = [random_case(rng) for _ in range(128)]
    native = render_native_flat(cases).astype(int)
    error = np.abs(native - model_pixels(cases, mesa_shininess_zero=True))
    worst = int(np.argmax(error.max(axis=1)))
    assert error.max() <= 1, f"case {worst}: native {native[worst]} vs model {error[worst]} off"
    # The specification's letter differs from Mesa only where Mesa's shininess-0 shortcut applies.
    spec_error = np.abs(native - model_pixels(cases, mesa_shininess_zero=False)).max(axis=1)
    assert all(cases[i][3].shininess == 0 for i in np.nonzero(spec_error > 1)[0])
    # The cases exercise what they claim to: some lit, some gated, some outside a spot cone.
    lights_seen = [light for case in cases for light in case[2]]
    assert sum(light.spot_cutoff != 180 for light in lights_seen) >= 30
    assert sum(case[3].shininess == 0 for case in cases) >= 10


def test_mesa_shininess_zero_quirk_is_pinned():
    """Shininess 0: Mesa gives GL's factor 1 for a plain light but (n·L)^(n·L) for a spot light."""
    mat = SimpleNamespace(
        ambient=(0, 0, 0, 1),
        diffuse=(0, 0, 0, 1),
        specular=(1, 1, 1, 1),
        emission=(0, 0, 0, 1),
        shininess=0.0,
    )
    normal = np.array([0.8, 0.0, 0.6])  # n·L = 0.6 for a light straight from +z
    point = np.array([0.0, 0.0, -3.0])
    plain = Light.gl_default(0, position=(0, 0, 1, 0))
    spot = Light.gl_default(0, position=(0, 0, 1, 0), spot_cutoff=60.0, spot_direction=(0, 0, -1))
    cases = [(point, normal, [light], mat, LightModel(ambient=(0, 0, 0, 1))) for light in (plain, spot)]
    native = render_native_flat(cases).astype(int)
    assert native[0, 0] == 255  # GL: 0^0 = 1
    assert abs(native[1, 0] - round(255 * 0.6**0.6)) <= 1
    np.testing.assert_array_equal(native, model_pixels(cases, mesa_shininess_zero=True))
