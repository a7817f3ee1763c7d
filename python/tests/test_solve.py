"""sotp.solve on built-in problems against `sotp solve`: the same summary.json and files; a solver
failure is a result with a status; bad keys are sotp.InputError naming the key."""

import json

import numpy as np
import pytest

import sotp
from test_plan import strip_times

CONFIG = {"problem": "brachistochrone", "transcription": "hermite-simpson", "intervals": 12}


def write_yaml(path, cfg):
    path.write_text("".join(f"{k}: {v}\n" for k, v in cfg.items()))
    return path


def test_builtin_problem_equals_cli(cli, tmp_path):
    config = write_yaml(tmp_path / "brach.yaml", CONFIG)
    cli("solve", config, "--out", tmp_path / "cli")
    ref = json.loads((tmp_path / "cli" / "summary.json").read_text())
    for given in (CONFIG, str(config)):
        r = sotp.solve(given)
        assert r.success and r.status == "solved"
        assert strip_times(r.summary) == strip_times(ref)
        assert r.objective == pytest.approx(1.8016, rel=1e-4)
    r.save(tmp_path / "py")
    assert (tmp_path / "py" / "solution.csv").read_text() == \
        (tmp_path / "cli" / "solution.csv").read_text()
    ph = r.phases[0]
    assert ph["x"].shape == (13, 3) and ph["u"].shape == (13, 1) and ph["tf"] == r.objective


def test_overrides_select_transcription_and_backend(cli, tmp_path):
    sets = {"transcription": "radau", "solver.name": "nlopt-slsqp", "intervals": 8}
    r = sotp.solve(CONFIG, sets)
    config = write_yaml(tmp_path / "brach.yaml", CONFIG)
    # SLSQP ends this one just short of the constraint tolerance: both report the same failure.
    cli("solve", config, "--out", tmp_path, check=False, *sum((["--set", f"{k}={v}"] for k, v in sets.items()), []))
    ref = json.loads((tmp_path / "summary.json").read_text())
    assert r.summary["transcription"] == "radau" and r.summary["solver"] == "nlopt-slsqp"
    assert strip_times(r.summary) == strip_times(ref)


def test_solver_failure_is_a_status_not_an_exception():
    r = sotp.solve(CONFIG, {"solver.options.max_iterations": 2})
    assert r.status == "max-iterations"
    assert not r.success
    assert r.summary["status"] == "max-iterations"


def test_bad_input_names_the_key():
    with pytest.raises(sotp.InputError, match="intervals"):
        sotp.solve(CONFIG, {"intervals": 0})
    with pytest.raises(sotp.InputError, match="transcriptoin"):
        sotp.solve(dict(CONFIG, transcriptoin="radau"))
    with pytest.raises(sotp.InputError, match="no-such-problem"):
        sotp.solve({"problem": "no-such-problem"})
    with pytest.raises(sotp.InputError, match="solver.name"):
        sotp.solve(CONFIG, {"solver.name": "snopt"})
    # A flat dotted key in a config dict would pass the key check and be read by nothing.
    with pytest.raises(sotp.InputError, match=r"key 'solver.name' contains a '\.'"):
        sotp.solve(dict(CONFIG, **{"solver.name": "nlopt-slsqp"}))
    assert "brachistochrone" in sotp.problems()


def test_the_gil_is_released_during_a_solve():
    # Python keeps running in another thread while a built-in problem is solved: the largest
    # gap between two iterations of this loop stays far below the solve's duration.
    import threading
    import time

    done = {}
    config = {"problem": "cart-pole", "intervals": 1200}  # about 2 s
    worker = threading.Thread(target=lambda: done.setdefault("r", sotp.solve(config)))
    start = time.monotonic()
    worker.start()
    last, gap = start, 0.0
    while worker.is_alive():
        now = time.monotonic()
        gap = max(gap, now - last)
        last = now
        time.sleep(0.001)
    duration = time.monotonic() - start
    assert done["r"].success
    assert duration > 0.5, duration  # long enough for the check to mean something
    assert gap < 0.25 * duration, (gap, duration)
