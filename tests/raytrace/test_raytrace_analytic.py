"""The tracers against closed-form answers: lighting of a true sphere, a mirror image, Snell's slab,
total internal reflection at the critical angle, and shadow acne at ε = 0 (and none at the default)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from app.raytrace.cpu import refract, render_cpu, to_uint8
from app.raytrace.gpu import GpuTracer
from app.raytrace.scene_file import parse_scene
from app.stability.raytrace import ACNE, unshadowed_floor


@pytest.fixture(scope="module")
def gpu(core_context):
    return GpuTracer(core_context)


def both(gpu, scene):
    cpu_image, cpu_stats = render_cpu(scene, progress=False)
    gpu_image, gpu_stats = gpu.render(scene)
    return (cpu_image, cpu_stats), (gpu_image, gpu_stats)


def within(a, b, levels=2):
    return float((np.abs(to_uint8(a).astype(int) - to_uint8(b).astype(int)).max(axis=2) <= levels).mean())


SPHERE = """
[camera]
eye = [0.0, 0.0, 4.0]
look_at = [0.0, 0.0, 0.0]
fov_y = 40.0
size = [96, 72]
[render]
max_depth = 0
background = [0.1, 0.2, 0.3]
ambient = [0.2, 0.2, 0.2]
specular = "{mode}"
[[light]]
position = [3.0, 4.0, 5.0]
color = [0.9, 0.8, 0.7]
[[material]]
name = "m"
ambient = [0.3, 0.2, 0.1]
diffuse = [0.6, 0.5, 0.4]
specular = [0.5, 0.5, 0.5]
shininess = 30.0
emission = [0.05, 0.0, 0.0]
[[object]]
type = "sphere"
center = [0.0, 0.0, 0.0]
radius = 1.0
material = "m"
"""


def analytic_sphere(mode: str) -> np.ndarray:
    """Per-pixel lighting of the unit sphere, written out from the definitions with no tracer code."""
    w, h, fov = 96, 72, math.radians(40.0)
    eye, light = np.array([0.0, 0.0, 4.0]), np.array([3.0, 4.0, 5.0])
    image = np.empty((h, w, 3))
    for j in range(h):
        for i in range(w):
            x = (2 * (i + 0.5) / w - 1) * math.tan(fov / 2) * w / h
            y = (1 - 2 * (j + 0.5) / h) * math.tan(fov / 2)
            d = np.array([x, y, -1.0]) / math.sqrt(x * x + y * y + 1)
            b = d @ eye
            disc = b * b - (eye @ eye - 1.0)
            if disc < 0:
                image[j, i] = (0.1, 0.2, 0.3)
                continue
            p = eye + (-b - math.sqrt(disc)) * d
            n, v = p, -d
            l_dir = (light - p) / np.linalg.norm(light - p)
            c = np.array([0.05, 0, 0]) + np.array([0.3, 0.2, 0.1]) * 0.2
            nl = n @ l_dir
            if nl > 0:  # a convex sphere cannot shadow itself where N·L > 0
                if mode == "reflect":
                    s = max((2 * nl * n - l_dir) @ v, 0.0)
                else:
                    s = max(n @ ((l_dir + v) / np.linalg.norm(l_dir + v)), 0.0)
                c = c + np.array([0.9, 0.8, 0.7]) * (np.array([0.6, 0.5, 0.4]) * nl + 0.5 * s**30)
            image[j, i] = np.minimum(c, 1.0)
    return image


@pytest.mark.parametrize("mode", ["reflect", "half"])
def test_single_sphere_depth_0_is_per_pixel_lighting(gpu, mode):
    scene = parse_scene(SPHERE.replace("{mode}", mode))
    (cpu_image, _), (gpu_image, _) = both(gpu, scene)
    truth = analytic_sphere(mode)
    assert np.abs(cpu_image - truth).max() < 1e-9
    assert within(gpu_image, truth) >= 0.995
    assert np.abs(gpu_image - truth).mean() < 1e-4


MIRROR = """
[camera]
eye = [0.0, 1.5, 6.0]
look_at = [0.0, 0.3, 0.0]
size = [96, 72]
[render]
max_depth = 1
background = [0.0, 0.0, 0.0]
ambient = [0.1, 0.1, 0.1]
[[light]]
position = [{lx}, {ly}, 4.0]
[[material]]
name = "mirror"
ambient = [0.0, 0.0, 0.0]
diffuse = [0.0, 0.0, 0.0]
reflect = 1.0
[[material]]
name = "red"
diffuse = [0.8, 0.2, 0.1]
specular = [0.5, 0.5, 0.5]
shininess = 20.0
{floor}
[[object]]
type = "sphere"
center = [0.3, {cy}, 0.0]
radius = 0.8
material = "red"
"""
FLOOR = '[[object]]\ntype = "plane"\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 1.0, 0.0]\nmaterial = "mirror"'


def test_mirror_shows_the_mirror_image_where_predicted(gpu):
    """Below the horizon, a mirror floor shows exactly the scene reflected in y = 0."""
    real = parse_scene(MIRROR.format(lx=2.0, ly=4.0, cy=1.2, floor=FLOOR))
    image = parse_scene(MIRROR.format(lx=2.0, ly=-4.0, cy=-1.2, floor=""))
    (cpu_real, _), (gpu_real, _) = both(gpu, real)
    mirrored, _ = render_cpu(image, progress=False)
    from app.raytrace.camera import primary_rays
    from app.raytrace.cpu import CpuTracer
    from app.raytrace.stats import TraceStats

    o, d = primary_rays(real.camera)
    _, which = CpuTracer(real, TraceStats(96, 72)).nearest(o, d)
    on_mirror = (which == 0).reshape(72, 96)
    assert on_mirror.mean() > 0.2  # the test sees a good part of the floor
    # Equal up to the ε offset of the reflected ray's origin (highlights have steep gradients).
    assert (np.abs(mirrored - cpu_real)[on_mirror] < 0.01).all()
    assert within(cpu_real[on_mirror][None], mirrored[on_mirror][None]) == 1.0
    assert within(gpu_real[on_mirror][None], mirrored[on_mirror][None]) >= 0.995
    assert (mirrored[on_mirror].max(axis=1) > 0.2).sum() > 150  # the red sphere is in the mirror


SLAB = """
[camera]
eye = [{ex}, 0.0, 2.0]
look_at = [{lx}, 0.0, 0.0]
size = [1, 1]
fov_y = 1.0
[render]
max_depth = 3
background = [0.0, 0.0, 0.0]
ambient = [0.0, 0.0, 0.0]
[[material]]
name = "glass"
ambient = [0.0, 0.0, 0.0]
diffuse = [0.0, 0.0, 0.0]
transmit = 1.0
ior = 1.5
[[material]]
name = "lamp"
emission = [1.0, 1.0, 1.0]
light = true
[[object]]
type = "box"
min = [-50.0, -50.0, -1.0]
max = [50.0, 50.0, 0.0]
material = "glass"
[[object]]
type = "sphere"
center = [{tx}, 0.0, {tz}]
radius = 0.05
material = "lamp"
"""


def slab_scene(target: str):
    """A ray at 40° to a 1-thick glass slab; a tiny lamp where Snell says it leaves, or where it
    would be without refraction (the straight line)."""
    theta = math.radians(40.0)
    theta_t = math.asin(math.sin(theta) / 1.5)
    ex = -2.0 * math.tan(theta)  # the ray enters at x = 0, z = 0
    exit_x = math.tan(theta_t) if target == "snell" else math.tan(theta)
    tx, tz = exit_x + 2 * math.sin(theta), -1.0 - 2 * math.cos(theta)
    return parse_scene(SLAB.format(ex=ex, lx=0.0, tx=tx, tz=tz))


def test_glass_slab_shifts_the_ray_as_snell_predicts(gpu):
    for target, expected in (("snell", 1.0), ("straight", 0.0)):
        (cpu_image, cpu_stats), (gpu_image, gpu_stats) = both(gpu, slab_scene(target))
        assert cpu_image[0, 0, 0] == pytest.approx(expected), target
        assert gpu_image[0, 0, 0] == pytest.approx(expected), target
        for stats in (cpu_stats, gpu_stats):
            assert stats.totals()["refracted"] == 2  # into the glass and out again
            assert stats.totals()["emission" if expected else "background"] == 1


def test_total_internal_reflection_exactly_past_the_critical_angle():
    critical = math.asin(1.0 / 1.5)
    n = np.array([[0.0, 0.0, 1.0]] * 2)
    angles = np.array([critical - 1e-9, critical + 1e-9])
    d = np.stack([np.sin(angles), np.zeros(2), -np.cos(angles)], axis=1)
    transmitted, tir = refract(d, n, np.array([1.5, 1.5]))
    assert tir.tolist() == [False, True]
    assert abs(transmitted[0, 2]) < 1e-3  # just below: leaves almost along the surface


INSIDE = """
[camera]
eye = [0.0, 0.0, 0.0]
look_at = [{x}, 0.0, -1.0]
size = [1, 1]
fov_y = 1.0
[render]
max_depth = 2
[[material]]
name = "glass"
diffuse = [0.0, 0.0, 0.0]
transmit = 0.9
ior = 1.5
[[object]]
type = "box"
min = [-5.0, -5.0, -1.0]
max = [5.0, 5.0, 1.0]
material = "glass"
"""


@pytest.mark.parametrize(("offset", "expected"), [(-0.2, 0), (0.2, 1)])
def test_tir_on_both_tracers_either_side_of_the_critical_angle(gpu, offset, expected):
    """From inside glass, a ray 0.2° below the critical angle leaves; 0.2° above it reflects."""
    angle = math.asin(1.0 / 1.5) + math.radians(offset)
    scene = parse_scene(INSIDE.format(x=math.tan(angle)))
    (_, cpu_stats), (_, gpu_stats) = both(gpu, scene)
    for stats in (cpu_stats, gpu_stats):
        first_hit_tir = stats.totals()["tir"] >= 1
        assert first_hit_tir == bool(expected)


def acne_scene(epsilon_line: str):
    """The stability catalogue's lit plane (app/stability/raytrace.py), here at 96×72."""
    return parse_scene(ACNE.replace("{eps}", epsilon_line)).with_overrides(size=(96, 72))


def test_no_acne_at_the_documented_epsilon_and_acne_at_zero(gpu):
    smooth = acne_scene("")
    truth = unshadowed_floor(smooth)
    (cpu_image, _), (gpu_image, _) = both(gpu, smooth)
    assert within(cpu_image, truth, 0) == 1.0
    assert within(gpu_image, truth, 1) == 1.0

    acne = acne_scene("epsilon = 0.0")
    (cpu_acne, _), (gpu_acne, _) = both(gpu, acne)
    for image in (cpu_acne, gpu_acne):
        speckled = (truth - image).max(axis=2) > 0.1  # a self-shadowed pixel keeps only its ambient
        print(f"acne at ε = 0: {100 * speckled.mean():.1f} % of pixels")
        assert 0.05 < speckled.mean() < 0.95
