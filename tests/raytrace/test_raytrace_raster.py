"""`--compare-raster`: the GL 1.x drawing of a scene file, checked against Mesa, and what it lacks.

The raster picture (app/raytrace/raster_view.py) is ordinary lecture GL code, so Mesa's own
fixed-function pipeline must draw the same (>= 99.5 % of pixels within 2/255). Where the ray
tracer's floor lies in a sphere's shadow, the raster floor is lit: GL has no shadow rays (page 92).
"""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from app.cli.raytrace import main
from app.oracle.compare import compare_images
from app.raytrace.camera import primary_rays
from app.raytrace.cpu import to_uint8
from app.raytrace.gpu import GpuTracer
from app.raytrace.raster_view import render_raster
from app.raytrace.scene_file import Plane, Sphere, load_scene, parse_scene
from app.raytrace.shapes import checker_parity, hit_plane, hit_sphere
from tests.raytrace.test_raytrace_gpu_vs_cpu import random_scene_text

SIZE = (160, 120)


@pytest.mark.parametrize("name", ["whitted", "lecture"])
def test_raster_matches_native(name, xvfb):
    scene = load_scene(f"scenes/raytrace/{name}.toml").with_overrides(size=SIZE)
    emulated = render_raster(scene)
    native = render_raster(scene, fixed_function="native")
    metrics = compare_images(emulated, native)
    print(f"{name}: {100 * metrics['match']:.3f} % within 2/255, max {metrics['max']}")
    assert metrics["match"] >= 0.995


def test_random_scenes_match_native(xvfb):
    """Boxes, triangles, checker planes seen at grazing angles, attenuated lights, light sources."""
    worst = 1.0
    for seed in range(8):
        scene = parse_scene(random_scene_text(seed), f"random-{seed}").with_overrides(size=(96, 72))
        metrics = compare_images(render_raster(scene), render_raster(scene, fixed_function="native"))
        worst = min(worst, metrics["match"])
        assert metrics["match"] >= 0.995, (seed, metrics)
    print(f"random scenes: worst {100 * worst:.3f} % within 2/255")


def test_more_lights_than_gl_has(tmp_path, capsys):
    lights = "".join(f"[[light]]\nposition = [{i}.0, 5.0, 0.0]\n" for i in range(9))
    scene = tmp_path / "nine.toml"
    scene.write_text(
        "[camera]\neye = [0.0, 1.0, 5.0]\nlook_at = [0.0, 0.0, 0.0]\nsize = [8, 6]\n"
        + lights
        + '[[material]]\nname = "m"\n[[object]]\ntype = "sphere"\ncenter = [0.0, 0.0, 0.0]\n'
        + 'radius = 1.0\nmaterial = "m"\n'
    )
    assert main([str(scene), "--compare-raster", "-o", str(tmp_path / "x.png")]) == 1
    assert "9 lights; GL 1.x has 8" in capsys.readouterr().err
    assert not (tmp_path / "x.png").exists()


def floor_pixels(scene):
    """Per pixel: whether the eye ray's first hit is the floor, whether that point is in the shadow
    of light 0, and its checker parity (from the CPU tracer's own hit functions)."""
    origins, directions = primary_rays(scene.camera)
    eps = scene.render.epsilon
    floor = next(obj for obj in scene.objects if isinstance(obj, Plane))
    spheres = [obj for obj in scene.objects if isinstance(obj, Sphere)]
    t_floor = hit_plane(floor, origins, directions, eps)
    t_spheres = np.min([hit_sphere(s, origins, directions, eps) for s in spheres], axis=0)
    on_floor = np.isfinite(t_floor) & (t_floor < t_spheres)
    points = origins + np.where(on_floor, t_floor, 0.0)[:, None] * directions
    to_light = np.asarray(scene.lights[0].position) - points
    distance = np.linalg.norm(to_light, axis=1)
    start = points + eps * np.asarray(floor.normal)
    shadow = (
        np.min([hit_sphere(s, start, to_light / distance[:, None], eps) for s in spheres], axis=0) < distance
    )
    shape = (scene.camera.size[1], scene.camera.size[0])
    parity = checker_parity(floor, points)
    return on_floor.reshape(shape), (on_floor & shadow).reshape(shape), parity.reshape(shape)


def interior(mask: np.ndarray, parity: np.ndarray, margin: int = 2) -> np.ndarray:
    """Pixels whose whole (2 margin + 1)^2 neighbourhood is in `mask` on the same checker square
    colour: away from shadow and square edges, where Gouraud and per-pixel differ most."""
    keep = mask.copy()
    for dy in range(-margin, margin + 1):
        for dx in range(-margin, margin + 1):
            shifted_mask = np.roll(np.roll(mask, dy, axis=0), dx, axis=1)
            shifted_parity = np.roll(np.roll(parity, dy, axis=0), dx, axis=1)
            keep &= shifted_mask & (shifted_parity == parity)
    keep[:margin], keep[-margin:], keep[:, :margin], keep[:, -margin:] = False, False, False, False
    return keep


def test_raster_lacks_the_shadow(core_context):
    scene = load_scene("scenes/raytrace/whitted.toml").with_overrides(size=SIZE)
    traced = to_uint8(GpuTracer(core_context).render(scene, stats=False)[0]).astype(int)
    raster = render_raster(scene).astype(int)
    on_floor, shadowed, parity = floor_pixels(scene)
    in_shadow = np.argwhere(interior(shadowed, parity))
    assert len(in_shadow) > 20, "whitted.toml should show a shadow of light 0 on the floor"
    y, x = in_shadow[len(in_shadow) // 2]
    print(f"shadow probe at column {x}, row {y}: traced {traced[y, x]}, raster {raster[y, x]}")
    # Light 0 (I_e 0.8, k_d 0.8 or 0.9 in red) reaches the raster floor there; the tracer's is dark.
    assert raster[y, x].sum() - traced[y, x].sum() > 100
    # Where light 0 reaches both, the floor is one lighting model, Gouraud against per-pixel.
    lit = np.argwhere(interior(on_floor & ~shadowed, parity, margin=3))
    y, x = lit[len(lit) // 2]
    assert np.abs(raster[y, x] - traced[y, x]).max() <= 12, (traced[y, x], raster[y, x])


def test_cli_compare_raster_writes_the_strip(tmp_path, capsys):
    out = tmp_path / "strip.png"
    assert main(["scenes/raytrace/whitted.toml", "--compare-raster", "-o", str(out), "--size", "96x72"]) == 0
    width, height = Image.open(out).size
    assert width > 2 * 96 and height > 72  # two pictures side by side under their labels
    assert "rays: primary" in capsys.readouterr().out
