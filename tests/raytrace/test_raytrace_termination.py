"""Each of the ways a path ends (page 102: background, too deep, too weakly reflecting, an emitting
material; plus total internal reflection) happens in one constructed scene and is counted alike by
both tracers."""

from __future__ import annotations

from app.raytrace.cpu import render_cpu
from app.raytrace.gpu import GpuTracer
from app.raytrace.scene_file import parse_scene
from app.raytrace.stats import REASONS

SCENE = """
[camera]
eye = [0.0, 0.0, 0.5]            # inside a glass block: rays leaving it steeply reflect totally
look_at = [0.0, 0.0, -1.0]
fov_y = 110.0
size = [64, 48]
[render]
max_depth = 3
min_weight = 0.05
background = [0.2, 0.3, 0.5]
[[light]]
position = [0.0, 3.0, -2.0]
[[material]]
name = "glass"
diffuse = [0.0, 0.0, 0.0]
reflect = 0.04
transmit = 0.9
ior = 1.5
[[material]]
name = "mirror"
diffuse = [0.1, 0.1, 0.1]
reflect = 0.9
[[material]]
name = "matte"
diffuse = [0.7, 0.6, 0.2]
[[material]]
name = "lamp"
emission = [1.0, 0.9, 0.6]
light = true
[[object]]
type = "box"
min = [-1.0, -1.0, -1.0]
max = [1.0, 1.0, 1.0]
material = "glass"
[[object]]
type = "sphere"
center = [-1.2, 0.0, -3.0]
radius = 0.8
material = "mirror"
[[object]]
type = "sphere"
center = [1.3, -0.3, -3.0]
radius = 0.7
material = "lamp"
[[object]]
type = "plane"
point = [0.0, -2.0, 0.0]
normal = [0.0, 1.0, 0.0]
material = "matte"
"""


def test_every_reason_is_counted_by_both_tracers(core_context):
    scene = parse_scene(SCENE, "termination")
    _, cpu_stats = render_cpu(scene, progress=False)
    _, gpu_stats = GpuTracer(core_context).render(scene)
    cpu_totals, gpu_totals = cpu_stats.totals(), gpu_stats.totals()
    print("cpu:", {r: cpu_totals[r] for r in REASONS})
    print("gpu:", {r: gpu_totals[r] for r in REASONS})
    for reason in REASONS:
        assert cpu_totals[reason] > 0, reason
        assert abs(gpu_totals[reason] - cpu_totals[reason]) <= 0.005 * 64 * 48 + 0.01 * cpu_totals[reason]
    # Every non-shadow ray ends exactly once, or hands on to its children.
    rays = cpu_totals["primary"] + cpu_totals["reflected"] + cpu_totals["refracted"]
    ends = sum(cpu_totals[r] for r in ("background", "depth", "weight", "emission"))
    children = cpu_totals["reflected"] + cpu_totals["refracted"]
    assert rays == sum(cpu_stats.depth_totals())
    assert ends <= rays and ends + children >= rays


def test_zero_depth_stops_every_mirror_ray_by_depth():
    scene = parse_scene(SCENE, "termination").with_overrides(max_depth=0)
    _, stats = render_cpu(scene, progress=False)
    totals = stats.totals()
    assert totals["reflected"] == totals["refracted"] == 0
    assert totals["depth"] > 0 and stats.depth_totals() == [64 * 48]
