"""The GPU tracer (float32 GLSL) computes what the CPU reference (float64 numpy) computes.

Shipped scenes and seeded random scenes: at least 99.5 % of pixels within 2/255 on every channel,
and the same statistics. The rest are pixels whose centre lies within float32 rounding of an edge
(a silhouette, a shadow or checker border, a TIR boundary); the worst fraction is printed.
"""

from __future__ import annotations

import random

import numpy as np
import pytest

from app.raytrace.cpu import render_cpu, to_uint8
from app.raytrace.gpu import GpuTracer
from app.raytrace.scene_file import load_scene, parse_scene

SMALL = (96, 72)
SHIPPED = ["lecture", "whitted", "materials"]


@pytest.fixture(scope="module")
def gpu(core_context):
    return GpuTracer(core_context)


def match_fraction(a: np.ndarray, b: np.ndarray) -> float:
    diff = np.abs(to_uint8(a).astype(int) - to_uint8(b).astype(int)).max(axis=2)
    return float((diff <= 2).mean())


def compare(gpu, scene):
    cpu_image, cpu_stats = render_cpu(scene, progress=False)
    gpu_image, gpu_stats = gpu.render(scene)
    return match_fraction(cpu_image, gpu_image), cpu_stats, gpu_stats


def assert_stats_close(cpu_stats, gpu_stats, tolerance=0.005):
    """Counts agree up to the same few edge pixels (exactly, on the shipped scenes here)."""
    cpu_totals, gpu_totals = cpu_stats.totals(), gpu_stats.totals()
    pixels = cpu_stats.width * cpu_stats.height
    for name, value in cpu_totals.items():
        assert abs(gpu_totals[name] - value) <= tolerance * max(value, pixels), (
            name,
            value,
            gpu_totals[name],
        )


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_scene(gpu, name):
    scene = load_scene(f"scenes/raytrace/{name}.toml").with_overrides(size=SMALL)
    fraction, cpu_stats, gpu_stats = compare(gpu, scene)
    print(f"{name}: {100 * fraction:.3f} % of pixels within 2/255")
    assert fraction >= 0.995
    assert_stats_close(cpu_stats, gpu_stats)
    assert cpu_stats.depth_totals() == gpu_stats.depth_totals()


def _vec(rng, low, high):
    return "[" + ", ".join(f"{rng.uniform(low, high):.4f}" for _ in range(3)) + "]"


def random_scene_text(seed: int) -> str:
    """A scene with every shape, material kind and option drawn from a seeded generator."""
    rng = random.Random(seed)
    lines = [
        "[camera]",
        f"eye = [{rng.uniform(-3, 3):.3f}, {rng.uniform(0.5, 3):.3f}, {rng.uniform(5, 8):.3f}]",
        f"look_at = {_vec(rng, -0.5, 0.5)}",
        f"fov_y = {rng.uniform(35, 60):.2f}",
        f"size = [{SMALL[0]}, {SMALL[1]}]",
        "[render]",
        f"max_depth = {rng.randint(0, 5)}",
        f"min_weight = {rng.choice([0.0, 0.013, 0.05])}",
        f"background = {_vec(rng, 0, 0.6)}",
        f"ambient = {_vec(rng, 0, 0.4)}",
        f'specular = "{rng.choice(["reflect", "half"])}"',
    ]
    for _ in range(rng.randint(1, 3)):
        lines += [
            "[[light]]",
            f"position = [{rng.uniform(-6, 6):.3f}, {rng.uniform(2, 8):.3f}, {rng.uniform(-2, 7):.3f}]",
            f"color = {_vec(rng, 0.2, 0.9)}",
            f"attenuation = [1.0, {rng.choice([0.0, 0.05])}, {rng.choice([0.0, 0.01])}]",
        ]
    names = []
    for i in range(rng.randint(2, 5)):
        name = f"m{i}"
        names.append(name)
        kind = rng.choice(["matte", "shiny", "mirror", "glass", "lamp"])
        lines += [
            "[[material]]",
            f'name = "{name}"',
            f"ambient = {_vec(rng, 0, 0.5)}",
            f"diffuse = {_vec(rng, 0, 0.9)}",
        ]
        lines += [f"specular = {_vec(rng, 0, 0.8)}", f"shininess = {rng.uniform(0, 100):.2f}"]
        if kind == "mirror":
            lines.append(f"reflect = {rng.uniform(0.3, 0.9):.3f}")
        if kind == "glass":
            lines += [f"transmit = {rng.uniform(0.5, 0.9):.3f}", f"reflect = {rng.uniform(0, 0.2):.3f}"]
            lines.append(f"ior = {rng.uniform(1.2, 1.9):.3f}")
        if kind == "lamp":
            lines += [f"emission = {_vec(rng, 0.3, 1)}", "light = true"]
    lines += [
        "[[object]]",
        'type = "plane"',
        "point = [0.0, -1.0, 0.0]",
        f"normal = {_vec(rng, -0.1, 0.1)[:-1]}]",
    ]
    lines[-1] = f"normal = [{rng.uniform(-0.1, 0.1):.3f}, 1.0, {rng.uniform(-0.1, 0.1):.3f}]"
    lines += [
        f'material = "{rng.choice(names)}"',
        f'checker = "{rng.choice(names)}"',
        f"square = {rng.uniform(0.4, 1.5):.3f}",
    ]
    for _ in range(rng.randint(2, 5)):
        kind = rng.choice(["sphere", "sphere", "box", "triangle"])
        lines += ["[[object]]", f'type = "{kind}"', f'material = "{rng.choice(names)}"']
        c = [rng.uniform(-2, 2), rng.uniform(-0.5, 1.5), rng.uniform(-2, 1.5)]
        if kind == "sphere":
            lines += [
                f"center = [{c[0]:.3f}, {c[1]:.3f}, {c[2]:.3f}]",
                f"radius = {rng.uniform(0.3, 1.0):.3f}",
            ]
        elif kind == "box":
            half = [rng.uniform(0.2, 0.8) for _ in range(3)]
            lines.append("min = [" + ", ".join(f"{c[i] - half[i]:.3f}" for i in range(3)) + "]")
            lines.append("max = [" + ", ".join(f"{c[i] + half[i]:.3f}" for i in range(3)) + "]")
        else:
            for corner in "abc":
                p = [c[i] + rng.uniform(-1, 1) for i in range(3)]
                lines.append(f"{corner} = [{p[0]:.3f}, {p[1]:.3f}, {p[2]:.3f}]")
    return "\n".join(lines) + "\n"


def test_random_scenes(gpu):
    fractions = []
    for seed in range(24):
        scene = parse_scene(random_scene_text(seed), f"random-{seed}")
        fraction, cpu_stats, gpu_stats = compare(gpu, scene)
        fractions.append(fraction)
        assert fraction >= 0.995, (seed, fraction)
        assert_stats_close(cpu_stats, gpu_stats)
    print(f"random scenes: worst {100 * min(fractions):.3f} %, mean {100 * np.mean(fractions):.3f} %")
