"""The Python examples run: examples/python/plan_circle.py writes the plan's files and its plot."""

import os
import subprocess
import sys

import sotp


def test_plan_circle_example(source_dir, tmp_path):
    env = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(sotp.__file__)))
    script = os.path.join(source_dir, "examples", "python", "plan_circle.py")
    p = subprocess.run([sys.executable, script, str(tmp_path)], capture_output=True, text=True,
                       env=env, timeout=240)
    assert p.returncode == 0, p.stdout + p.stderr
    assert "status ok" in p.stdout and "duration 1.870326 s" in p.stdout, p.stdout
    assert (tmp_path / "plan_circle.png").stat().st_size > 10000
    assert (tmp_path / "summary.json").exists() and (tmp_path / "trajectory.csv").exists()
