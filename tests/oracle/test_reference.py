"""The analytic reference renderer against hand computation and against Mesa drawing a fine sphere."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from app.gl.glu import perspective
from app.gl.transforms import ortho
from app.oracle.lighting_model import Light, LightModel, apply_light, evaluate, quantize
from app.oracle.metrics import compare, silhouette_error
from app.oracle.reference import Plane, Sphere, Torus, pixel_rays, render, torus_distance


def translate(x, y, z):
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def material(**changes):
    values = dict(
        ambient=(0.2, 0.2, 0.2, 1.0),
        diffuse=(0.5, 0.5, 0.5, 1.0),
        specular=(0.0, 0.0, 0.0, 1.0),
        emission=(0.0, 0.0, 0.0, 1.0),
        shininess=0.0,
    )
    values.update(changes)
    return SimpleNamespace(**values)


SIZE = 65  # odd, so the centre pixel's ray is the optical axis
FOVY, DISTANCE, RADIUS = 40.0, 5.0, 1.0


def test_exact_sphere_outline_and_pixels_by_hand():
    projection = perspective(FOVY, 1.0, 1.0, 20.0)
    mat = material(specular=(0.3, 0.3, 0.3, 1.0), shininess=10)
    result = render(
        [Sphere(radius=RADIUS, material=mat)],
        translate(0, 0, -DISTANCE),
        projection,
        (0, 0, SIZE, SIZE),
        [Light.gl_default(0)],
        clear_color=(0.1, 0.2, 0.3, 1.0),
    )
    # A pixel is covered iff its ray is within the cone of half-angle asin(R/d) around the axis.
    f = 1.0 / math.tan(math.radians(FOVY) / 2)
    centres = (np.arange(SIZE) + 0.5) * 2 / SIZE - 1
    x_eye = centres[None, :] / f
    y_eye = centres[::-1, None] / f  # row 0 is the top
    expected = x_eye**2 + y_eye**2 < RADIUS**2 / (DISTANCE**2 - RADIUS**2)
    np.testing.assert_array_equal(result.mask, expected)
    np.testing.assert_array_equal(result.image[0, 0], [26, 51, 77, 255])  # the clear colour, rounded

    # Centre: hit (0, 0, −4), normal (0, 0, 1): 0.2·0.2 + 0.5 + 0.3·1^10 = 0.84.
    centre = SIZE // 2
    np.testing.assert_allclose(result.points[centre, centre], [0, 0, -DISTANCE + RADIUS], atol=1e-12)
    np.testing.assert_array_equal(result.image[centre, centre], [214, 214, 214, 255])

    # An off-centre pixel by hand: the ray (x, y, −1) from the eye meets |p − c|² = R².
    row, col = centre - 5, centre + 9
    ray = np.array([centres[col] / f, centres[::-1][row] / f, -1.0])
    c = np.array([0.0, 0.0, -DISTANCE])
    a, b, cc = ray @ ray, -2 * ray @ c, c @ c - RADIUS**2
    t = (-b - math.sqrt(b * b - 4 * a * cc)) / (2 * a)
    point = t * ray
    normal = (point - c) / RADIUS
    np.testing.assert_allclose(result.points[row, col], point, rtol=1e-9)
    np.testing.assert_allclose(result.normals[row, col], normal, atol=1e-9)
    half = np.array([0.0, 0.0, 1.0]) + np.array([0.0, 0.0, 1.0])
    half /= np.linalg.norm(half)
    by_hand = 0.04 + 0.5 * normal[2] + 0.3 * (normal @ half) ** 10
    assert result.image[row, col, 0] == math.floor(by_hand * 255 + 0.5)


def test_viewport_and_pixel_centres():
    rows, cols, origin, direction = pixel_rays(ortho(0, 4, 0, 2, -1, 1), (2, 1, 4, 2), (8, 4))
    assert sorted(set(cols)) == [2, 3, 4, 5] and sorted(set(rows)) == [1, 2]  # row 0 at the top
    np.testing.assert_allclose(sorted(set(origin[:, 0])), [0.5, 1.5, 2.5, 3.5])  # centres at +0.5
    np.testing.assert_allclose(direction, np.tile([0.0, 0.0, -2.0], (8, 1)))


def test_rectangle_under_orthographic_view_and_two_sided_back():
    front = material(diffuse=(0.0, 0.8, 0.0, 1.0))
    back = material(diffuse=(0.0, 0.0, 0.8, 1.0))
    rectangle = Plane(half_size=(1.0, 0.5), material=front, back_material=back)
    projection = ortho(-2, 2, -2, 2, -5, 5)
    light = Light.gl_default(0)
    seen = render([rectangle], np.eye(4), projection, (0, 0, 16, 16), [light])
    assert seen.mask.sum() == 8 * 4 and seen.mask[6:10, 4:12].all()
    np.testing.assert_array_equal(np.unique(seen.image[seen.mask], axis=0), [[10, 214, 10, 255]])
    # Turned around (rotated 180° about y): one-sided lighting keeps the normal, now facing away.
    flip = np.diag([-1.0, 1.0, -1.0, 1.0])
    one_sided = render([rectangle], flip, projection, (0, 0, 16, 16), [light])
    assert one_sided.back_facing[one_sided.mask].all()
    np.testing.assert_array_equal(np.unique(one_sided.image[one_sided.mask], axis=0), [[10, 10, 10, 255]])
    two_sided = render([rectangle], flip, projection, (0, 0, 16, 16), [light], LightModel(two_side=True))
    np.testing.assert_array_equal(np.unique(two_sided.image[two_sided.mask], axis=0), [[10, 10, 214, 255]])


def torus_roots(origin, direction, major, minor):
    """The quartic (|p|² + R² − r²)² − 4R²(x² + y²) = 0 along p = o + t d, solved with numpy.roots."""
    a, b, c = direction @ direction, 2 * origin @ direction, origin @ origin + major**2 - minor**2
    a2, b2, c2 = (
        direction[:2] @ direction[:2],
        2 * origin[:2] @ direction[:2],
        origin[:2] @ origin[:2],
    )
    k = 4 * major**2
    coefficients = [a * a, 2 * a * b, b * b + 2 * a * c - k * a2, 2 * b * c - k * b2, c * c - k * c2]
    roots = np.roots(coefficients)
    real = roots[np.abs(roots.imag) < 1e-7].real
    real = real[(real >= 0) & (real <= 1)]
    return real.min() if len(real) else np.inf


def test_torus_hits_match_the_quartic_solved_per_ray():
    projection = perspective(45, 1.0, 1.0, 10.0)
    tilt = np.eye(4)
    tilt[1:3, 1:3] = [[math.cos(1.1), -math.sin(1.1)], [math.sin(1.1), math.cos(1.1)]]
    modelview = translate(0.1, -0.05, -4) @ tilt
    torus = Torus(inner_radius=0.3, outer_radius=0.9)
    result = render([torus], modelview, projection, (0, 0, 48, 48), [Light.gl_default(0)])
    assert result.unresolved == 0
    rows, cols, origin, direction = pixel_rays(projection, (0, 0, 48, 48), (48, 48))
    to_object = np.linalg.inv(modelview)
    object_origin = origin @ to_object[:3, :3].T + to_object[:3, 3]
    object_direction = direction @ to_object[:3, :3].T
    disagreements = 0
    for i in range(0, len(rows), 7):
        t = torus_roots(object_origin[i], object_direction[i], 0.9, 0.3)
        covered = result.mask[rows[i], cols[i]]
        if np.isfinite(t) != covered:
            disagreements += 1  # only a ray grazing the surface to ~1e-7 could flip either way
            continue
        if covered:
            hit = origin[i] + t * direction[i]
            np.testing.assert_allclose(result.points[rows[i], cols[i]], hit, atol=1e-7)
    assert disagreements == 0
    points = result.points[result.mask] @ to_object[:3, :3].T + to_object[:3, 3]
    assert np.abs(torus_distance(points, 0.9, 0.3)).max() < 1e-12


def fine_sphere_arrays(radius, slices, stacks):
    """Vertices and exact unit normals of a sphere as `stacks` quad strips (GL_QUAD_STRIP each)."""
    phi = np.linspace(0.0, math.pi, stacks + 1)
    theta = np.linspace(0.0, 2.0 * math.pi, slices + 1)
    strips = []
    for i in range(stacks):
        ring = []
        for theta_j in theta:
            for phi_i in (phi[i + 1], phi[i]):  # counter-clockwise seen from outside
                ring.append(
                    (
                        math.sin(phi_i) * math.cos(theta_j),
                        math.sin(phi_i) * math.sin(theta_j),
                        math.cos(phi_i),
                    )
                )
        strips.append(ring)
    normals = np.array(strips, dtype=np.float64).reshape(-1, 3)
    return normals * radius, normals, 2 * (slices + 1)


def render_native_sphere(size, modelview, projection, lights, mat, slices, stacks):
    import app

    vertices, normals, per_strip = fine_sphere_arrays(RADIUS, slices, stacks)
    with app.headless((size, size), fixed_function="native") as gl:
        gl.glClearColor(0, 0, 0, 0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glShadeModel(gl.GL_SMOOTH)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadMatrixd(projection.T)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()  # lights are given in eye space
        for i, light in enumerate(lights):
            apply_light(gl, i, light)
            gl.glEnable(gl.GL_LIGHT0 + i)
        face = gl.GL_FRONT_AND_BACK
        gl.glMaterialfv(face, gl.GL_AMBIENT, mat.ambient)
        gl.glMaterialfv(face, gl.GL_DIFFUSE, mat.diffuse)
        gl.glMaterialfv(face, gl.GL_SPECULAR, mat.specular)
        gl.glMaterialfv(face, gl.GL_EMISSION, mat.emission)
        gl.glMaterialf(face, gl.GL_SHININESS, mat.shininess)
        gl.glLoadMatrixd(modelview.T)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
        gl.glVertexPointer(3, gl.GL_DOUBLE, 0, vertices)
        gl.glNormalPointer(gl.GL_DOUBLE, 0, normals)
        for strip in range(stacks):
            gl.glDrawArrays(gl.GL_QUAD_STRIP, strip * per_strip, per_strip)
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
        gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
        assert gl.glGetError() == gl.GL_NO_ERROR
        return gl.read_image()


@pytest.fixture(scope="module")
def sphere_pair():
    size = 128
    projection = perspective(30.0, 1.0, 1.0, 20.0)
    modelview = translate(0.3, -0.2, -DISTANCE)
    lights = [Light.gl_default(0, position=(0.5, 0.6, 0.8, 0.0), ambient=(0.1, 0.1, 0.1, 1.0))]
    mat = material(diffuse=(0.7, 0.3, 0.2, 1.0), specular=(0.5, 0.5, 0.5, 1.0), shininess=12)
    native = render_native_sphere(size, modelview, projection, lights, mat, slices=256, stacks=128)
    reference = render(
        [Sphere(radius=RADIUS, material=mat)], modelview, projection, (0, 0, size, size), lights
    )
    return native, reference


def sphere_figures(native, reference):
    """Coverage and colour figures of a native render against the reference (colour where both cover)."""
    native_mask = native[..., 3] > 0
    both = native_mask & reference.mask
    colour = compare(reference.image[both][None], native[both][None], flip=False)
    return {
        "flip": compare(reference.image, native)["flip"],
        "coverage_reference": int(reference.mask.sum()),
        "coverage_native": int(native_mask.sum()),
        "coverage_differs": int((native_mask != reference.mask).sum()),
        "silhouette_px": silhouette_error(native_mask, reference.mask),
        **{f"colour_{key}": value for key, value in colour.items()},
    }


def test_reference_sphere_against_mesa_fine_tessellation(sphere_pair):
    figures = sphere_figures(*sphere_pair)
    # 256 slices inscribe the outline within 40 px · (1 − cos(π/256)) ≈ 0.003 px: a few pixel centres.
    assert figures["coverage_differs"] <= 0.002 * figures["coverage_reference"], figures
    assert figures["silhouette_px"] <= 0.1, figures
    # Gouraud over 256 × 128 quads against per-pixel lighting: the highlight differs by a step or two.
    assert figures["colour_match"] >= 0.995, figures
    assert figures["colour_max_abs"] <= 3 and figures["colour_rmse"] <= 0.5, figures
    assert figures["flip"] <= 0.01, figures


def test_coarse_tessellation_is_caught(sphere_pair):
    _, reference = sphere_pair
    projection = perspective(30.0, 1.0, 1.0, 20.0)
    modelview = translate(0.3, -0.2, -DISTANCE)
    lights = [Light.gl_default(0, position=(0.5, 0.6, 0.8, 0.0), ambient=(0.1, 0.1, 0.1, 1.0))]
    mat = material(diffuse=(0.7, 0.3, 0.2, 1.0), specular=(0.5, 0.5, 0.5, 1.0), shininess=12)
    coarse = render_native_sphere(128, modelview, projection, lights, mat, slices=10, stacks=5)
    figures = sphere_figures(coarse, reference)
    assert figures["silhouette_px"] > 0.5 and figures["colour_rmse"] > 3.0 and figures["flip"] > 0.02, figures


def test_reference_pixels_are_the_lighting_model_at_the_hit(sphere_pair):
    _, reference = sphere_pair
    lights = [Light.gl_default(0, position=(0.5, 0.6, 0.8, 0.0), ambient=(0.1, 0.1, 0.1, 1.0))]
    mat = material(diffuse=(0.7, 0.3, 0.2, 1.0), specular=(0.5, 0.5, 0.5, 1.0), shininess=12)
    rows, cols = np.nonzero(reference.mask)
    lit = evaluate(reference.points[rows, cols], reference.normals[rows, cols], lights, mat)
    np.testing.assert_array_equal(reference.image[rows, cols], quantize(lit.color))
    assert np.isfinite(reference.color).all()


def test_silhouette_tolerance_choice_holds_on_mesa(sphere_pair):
    """lod's slice count for τ = 0.5 px, drawn by Mesa, is within τ of the exact outline."""
    from app.models.lod import projected_radius_px, slices_for_sphere

    _, reference = sphere_pair
    projection = perspective(30.0, 1.0, 1.0, 20.0)
    centre = (0.3, -0.2, -DISTANCE)
    radius_px = projected_radius_px(centre, RADIUS, projection, (0, 0, 128, 128))
    assert radius_px == pytest.approx(math.sqrt(reference.mask.sum() / math.pi), rel=0.02)
    slices, stacks = slices_for_sphere(centre, RADIUS, projection, (0, 0, 128, 128), tolerance_px=0.5)
    lights = [Light.gl_default(0, position=(0.5, 0.6, 0.8, 0.0))]
    native = render_native_sphere(128, translate(*centre), projection, lights, material(), slices, stacks)
    assert silhouette_error(native[..., 3] > 0, reference.mask) <= 0.5


def test_torus_normals_are_the_distance_gradient():
    tilt = np.eye(4)
    tilt[1:3, 1:3] = [[math.cos(0.7), -math.sin(0.7)], [math.sin(0.7), math.cos(0.7)]]
    modelview = translate(0, 0, -4) @ tilt
    result = render(
        [Torus(0.3, 0.9)], modelview, perspective(45, 1, 1, 10), (0, 0, 40, 40), [Light.gl_default(0)]
    )
    to_object = np.linalg.inv(modelview)
    points = result.points[result.mask] @ to_object[:3, :3].T + to_object[:3, 3]
    h = 1e-6
    gradient = np.column_stack(
        [
            (torus_distance(points + h * e, 0.9, 0.3) - torus_distance(points - h * e, 0.9, 0.3)) / (2 * h)
            for e in np.eye(3)
        ]
    )
    eye_gradient = gradient @ modelview[:3, :3].T
    np.testing.assert_allclose(result.normals[result.mask], eye_gradient, atol=1e-6)
