"""Scene files: the shipped ones load; each kind of mistake is one line naming file, table and key."""

from __future__ import annotations

from pathlib import Path

import pytest

from app.cli.raytrace import main
from app.raytrace.scene_file import SceneFileError, load_scene, parse_scene

SCENES = sorted(Path("scenes/raytrace").glob("*.toml"))

GOOD = """
[camera]
eye = [0.0, 0.0, 5.0]
look_at = [0.0, 0.0, 0.0]
size = [8, 6]

[[light]]
position = [1.0, 2.0, 3.0]

[[material]]
name = "red"
diffuse = [0.8, 0.1, 0.1]

[[object]]
type = "sphere"
center = [0.0, 0.0, 0.0]
radius = 1.0
material = "red"
"""


def test_shipped_scenes_load():
    assert {p.name for p in SCENES} >= {"lecture.toml", "whitted.toml", "materials.toml"}
    for path in SCENES:
        scene = load_scene(path)
        assert scene.objects and scene.lights
        assert scene.render.epsilon > 0


def test_table_material_comes_from_the_materials_table():
    from app.models.materials import MATERIALS

    scene = load_scene("scenes/raytrace/materials.toml")
    gold = scene.materials["gold"]
    assert gold.diffuse == tuple(MATERIALS["gold"].diffuse[:3])
    assert gold.shininess == MATERIALS["gold"].shininess


@pytest.mark.parametrize(
    ("old", "new", "words"),
    [
        (
            "radius = 1.0",
            "radius = 1.0\nradus = 2.0",
            ["[object #1 (sphere)]", "'radus'", "unknown key", "accepted"],
        ),
        ("radius = 1.0\n", "", ["[object #1 (sphere)]", "'radius'", "missing", "positive number"]),
        (
            "radius = 1.0",
            'radius = "big"',
            ["[object #1 (sphere)]", "'radius'", "expected a positive number"],
        ),
        ("size = [8, 6]", "size = [8.5, 6]", ["[camera]", "'size'", "2 positive integers"]),
        ('material = "red"', 'material = "blue"', ["'material'", "unknown material 'blue'", "accepted: red"]),
        ('name = "red"', 'name = "red"\ntable = "unobtainium"', ["[material 'red']", "'table'", "gold"]),
        ('type = "sphere"', 'type = "cone"', ["[object #1]", "'type'", '"sphere"', '"box"']),
        ("[[light]]", "[[lamp]]", ["[lamp]", "unknown table"]),
        ("[[light]]", '[render]\nspecular = "phong"\n[[light]]', ["[render]", "'specular'", '"reflect"']),
        ("eye = [0.0, 0.0, 5.0]", "eye = [0.0, 5.0]", ["[camera]", "'eye'", "3 numbers"]),
        ("[[light]]", "[[light]", ["not valid TOML"]),
    ],
)
def test_each_mistake_is_one_line_naming_table_and_key(old, new, words):
    assert old in GOOD
    with pytest.raises(SceneFileError) as caught:
        parse_scene(GOOD.replace(old, new, 1), "bad.toml")
    message = str(caught.value)
    assert "\n" not in message
    assert message.startswith("bad.toml: ")
    for word in words:
        assert word in message, message


def test_cli_bad_file_exits_2_with_one_line_and_writes_nothing(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text(GOOD.replace('material = "red"', 'material = "blue"'))
    out = tmp_path / "out.png"
    assert main([str(bad), "-o", str(out), "--device", "cpu"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "unknown material 'blue'" in err and "Traceback" not in err
    assert list(tmp_path.iterdir()) == [bad]


def test_cli_missing_file_and_bad_options(tmp_path, capsys):
    assert main([str(tmp_path / "none.toml"), "--check"]) == 2
    assert "cannot read the scene file" in capsys.readouterr().err
    good = tmp_path / "good.toml"
    good.write_text(GOOD)
    assert main([str(good), "-o", str(tmp_path / "x.jpg")]) == 2
    assert main([str(good), "-o", str(tmp_path / "x.png"), "--depth", "99"]) == 2
    assert main([str(good), "-o", str(tmp_path / "x.png"), "--size", "ax3"]) == 2
    errors = capsys.readouterr().err.strip().splitlines()
    assert len(errors) == 3
    assert main([str(good), "--compare-raster"]) == 2
    assert "--compare-raster needs -o" in capsys.readouterr().err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["good.toml"]


def test_cli_check_and_cpu_render(tmp_path, capsys):
    good = tmp_path / "good.toml"
    good.write_text(GOOD)
    assert main([str(good), "--check"]) == 0
    assert "ok" in capsys.readouterr().out
    out, stats, pov = tmp_path / "out.png", tmp_path / "stats.png", tmp_path / "out.pov"
    assert (
        main([str(good), "-o", str(out), "--device", "cpu", "--stats-image", str(stats), "--pov", str(pov)])
        == 0
    )
    printed = capsys.readouterr().out
    assert "rays: primary 48" in printed and "paths ended" in printed
    from PIL import Image

    assert Image.open(out).size == (8, 6) and Image.open(stats).size == (16, 6)
    assert "#version 3.7" in pov.read_text()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["good.toml", "out.png", "out.pov", "stats.png"]


# --- limits: each a one-line SceneFileError, before any work -------------------------------------
CAMERA = "[camera]\neye = [0.0, 0.0, 5.0]\nlook_at = [0.0, 0.0, 0.0]\n"


@pytest.mark.parametrize(
    ("text", "says"),
    [
        (
            "[camera]\neye = [0, 0, 5]\nlook_at = [0, 0, 5]\n",
            "key 'look_at': expected a point other than eye",
        ),
        (CAMERA + "up = [0.0, 0.0, -2.0]\n", "key 'up': expected a direction not parallel"),
        (CAMERA + "size = [100000, 100000]\n", "each at most 8192, got [100000, 100000]"),
        (CAMERA + "size = [0, 10]\n", "2 positive integers"),
        (CAMERA.replace("5.0]", "1e300]"), "within ±1e+06"),
        (CAMERA + "fov_y = nan\n", "key 'fov_y'"),
        (CAMERA + "fov_y = inf\n", "key 'fov_y'"),
        (CAMERA + "[render]\nmax_depth = 17\n", "an integer from 0 to 16"),
        (CAMERA + "[render]\nepsilon = -inf\n", "key 'epsilon'"),
        (CAMERA + "[render]\nbackground = " + "[" * 9 + "1" + "]" * 9 + "\n", "nested 9 deep"),
        (CAMERA + "x = " + "[" * 5000 + "]" * 5000 + "\n", "nested 5000 deep"),
    ],
)
def test_ranges_and_limits_are_one_line(text, says):
    with pytest.raises(SceneFileError) as refused:
        parse_scene(text, "t.toml")
    message = str(refused.value)
    assert says in message and "\n" not in message and message.startswith("t.toml: ")


def test_brackets_in_strings_and_comments_are_not_nesting():
    text = CAMERA + '# [[[[[[[[[[[[\n[[material]]\nname = "a[[[[[[[[[[\\"[[[[["\n'
    assert "a[[[" in next(iter(parse_scene(text, "t.toml").materials))


def test_reading_stops_at_the_size_limit(tmp_path):
    """/dev/zero would be read until memory ran out: the read itself is bounded."""
    from app.raytrace import scene_file

    with pytest.raises(SceneFileError, match="larger than 4 MB"):
        load_scene("/dev/zero")
    big = tmp_path / "big.toml"
    big.write_bytes(CAMERA.encode() + b"#" * scene_file.MAX_FILE_BYTES)
    with pytest.raises(SceneFileError, match="larger than 4 MB; a scene file is text"):
        load_scene(big)


def test_a_scene_larger_than_the_gpu_holds_says_so_and_offers_the_cpu(core_context):
    from app.raytrace.gpu import GpuTracer, SceneTooLarge
    from app.raytrace.uniforms import uniform_vectors

    limit = core_context.ctx.info["GL_MAX_FRAGMENT_UNIFORM_VECTORS"]
    spheres = "".join(
        f'[[object]]\ntype = "sphere"\ncenter = [{i % 50 * 0.1}, {i // 50 * 0.1}, 0.0]\nradius = 0.04\nmaterial = "m"\n'
        for i in range(limit // 5 + 1)
    )
    scene = parse_scene(CAMERA + 'size = [8, 6]\n[[material]]\nname = "m"\n' + spheres, "many.toml")
    assert uniform_vectors(scene) > limit
    with pytest.raises(SceneTooLarge) as refused:
        GpuTracer(core_context).render(scene, stats=False)
    message = str(refused.value)
    assert f"holds {limit}" in message and "--device cpu" in message and "\n" not in message
