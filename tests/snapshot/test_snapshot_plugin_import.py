"""The plugin loads in every pytest run of an environment with the package: a run that never asks
for gl_snapshot must not pay for GL, numpy or PIL."""

from __future__ import annotations

import subprocess
import sys

HEAVY = ("moderngl", "numpy", "PIL", "OpenGL", "glfw", "matplotlib")


def test_a_run_without_snapshots_imports_nothing_heavy(tmp_path):
    (tmp_path / "test_plain.py").write_text("def test_plain():\n    assert 1 + 1 == 2\n")
    probe = (
        "import sys, pytest\n"
        f"code = pytest.main(['-q', '-p', 'no:cacheprovider', {str(tmp_path)!r}])\n"
        "assert 'app.snapshot.plugin' in sys.modules, 'the entry point loaded the plugin'\n"
        f"print(sorted(name for name in {HEAVY!r} if name in sys.modules), int(code))\n"
    )
    result = subprocess.run(
        [sys.executable, "-c", probe], capture_output=True, text=True, cwd=tmp_path, timeout=120
    )
    assert result.returncode == 0, result.stdout + result.stderr
    assert result.stdout.splitlines()[-1] == "[] 0"
