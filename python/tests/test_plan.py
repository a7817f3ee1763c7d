"""sotp.plan against `sotp plan` on the paper's circle: the same summary (every key and value but
the wall times), the same files from result.save, and the arrays matching the CSV files."""

import csv
import json
import logging
import os

import numpy as np
import pytest

import sotp

TIME_KEYS = {"time_s", "total_time_s", "solve_time_s", "pp_s", "tp_s", "execution_s", "total_s",
             "eval_time_s", "solver_time_s", "uniform_time_s", "wall_time_s"}


def strip_times(value):
    """The summary without wall-clock times, which differ from run to run."""
    if isinstance(value, dict):
        return {k: strip_times(v) for k, v in value.items()
                if k not in TIME_KEYS and not k.endswith("_time_s") and k != "config"}
    if isinstance(value, list):
        return [strip_times(v) for v in value]
    return value


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(x) for x in r] for r in rows[1:]])


@pytest.fixture(scope="module")
def circle(source_dir):
    return os.path.join(source_dir, "examples", "rocr6_circle.yaml")


@pytest.fixture(scope="module")
def cli_plan(cli, circle, tmp_path_factory):
    out = tmp_path_factory.mktemp("cli_plan")
    cli("plan", circle, "--out", out, "--no-plots")
    with open(out / "summary.json") as f:
        return out, json.load(f)


@pytest.fixture(scope="module")
def py_plan(circle):
    lines = []
    return sotp.plan(circle, log=lines.append), lines


def test_summary_equals_cli(cli_plan, py_plan):
    _, ref = cli_plan
    result, _ = py_plan
    assert result.status == "ok", result.message
    assert result.summary["status"] == ref["status"] == "ok"
    assert result.summary["tp"]["duration_s"] == pytest.approx(1.870326, abs=5e-7)
    assert strip_times(result.summary) == strip_times(ref)
    assert result.summary["config"] == ref["config"]


def test_save_writes_the_cli_files(cli_plan, py_plan, tmp_path):
    out, _ = cli_plan
    result, _ = py_plan
    written = result.save(tmp_path)
    assert sorted(written) == sorted(f for f in os.listdir(out) if not f.endswith(".png"))
    for name in written:
        if name == "summary.json":
            continue
        header, ref = read_csv(out / name)
        header_py, ours = read_csv(tmp_path / name)
        assert header_py == header, name
        keep = [i for i, h in enumerate(header) if not h.endswith("time_s")]  # wall times
        np.testing.assert_array_equal(ours[:, keep], ref[:, keep], err_msg=name)


def test_arrays_match_the_files(cli_plan, py_plan):
    out, _ = cli_plan
    result, _ = py_plan
    n = result.model.dof
    _, key = read_csv(out / "key_nodes.csv")
    # The CSV files hold 12 significant digits (apps/cli/output.h).
    close = dict(rtol=1e-11, atol=1e-12)
    np.testing.assert_allclose(result.key_s, key[:, 0], **close)
    np.testing.assert_allclose(result.key_q, key[:, 1:1 + n], **close)
    header, traj = read_csv(out / "trajectory.csv")
    tr = result.trajectory
    assert header[:2] == ["t", "s"]
    np.testing.assert_allclose(tr["t"], traj[:, 0], **close)
    np.testing.assert_allclose(tr["q"], traj[:, 2:2 + n], **close)
    assert tr["tau"].shape == (len(tr["t"]), n)
    _, servo = read_csv(out / "servo.csv")
    np.testing.assert_allclose(result.servo["t"], servo[:, 0], **close)
    np.testing.assert_allclose(result.servo["q"], servo[:, 1:1 + n], **close)
    assert result.simulation is not None and result.simulation["q"].shape[1] == n


def test_progress_goes_to_the_callback_and_to_logging(py_plan, circle, caplog):
    _, lines = py_plan
    assert any(line.startswith("Mesh refinement") for line in lines)
    assert any(line.startswith("TP result: solved") for line in lines)
    with caplog.at_level(logging.INFO, logger="sotp"):
        sotp.plan(circle, {"execution.simulate": False})
    assert any("TP result: solved" in r.getMessage() for r in caplog.records)


CIRCLE = {  # examples/rocr6_circle.yaml as a dict, arrays as numpy
    "model": "rocr6",
    "path": {"type": "circle", "center": np.array([250.0, 350.0, 300.0]), "radius": 100,
             "start": [350, 350, 300]},
    "orientation": {"type": "constant"},
    "q0": np.array([-2.61, 0.47, 0.96, 0.14, -1.57, -2.61]),
    "qf": [-2.61, 0.47, 0.96, 0.14, -1.57, -2.61],
    "qmax": [3.12, 2.55, 2.55, 3.12, 3.12, 3.12],
    "pp": {"intervals": 19, "tol_joint_rad": 1.0e-3, "tol_cartesian_mm": 2.0e-3, "guess": "ik"},
    "tp": {"objective": "time-energy", "energy_weight": 1.0, "speed_profile": "constant",
           "intervals_per_phase": 3},
    "execution": {"servo_period_s": 0.004, "simulate": True},
}


def test_dict_config_equals_the_file(cli_plan, circle):
    _, ref = cli_plan
    result = sotp.plan(CIRCLE)
    assert result.summary["config"] == "<dict>"
    assert strip_times(result.summary) == strip_times(ref)


def test_numpy_waypoints_as_the_path():
    cfg = dict(CIRCLE)
    cfg.pop("qf")
    cfg["path"] = {"type": "polyline",
                   "waypoints": np.array([[350.0, 350, 300], [350, 420, 300], [300, 450, 300]]),
                   "blend_radius": 20}
    result = sotp.plan(cfg, {"execution.simulate": False})
    assert result.summary["path"]["type"] == "polyline"
    assert result.status == "ok", result.message
    np.testing.assert_allclose(result.key_s[[0, -1]], [0.0, result.summary["path"]["length_mm"]])


def test_overrides_change_the_plan(cli, circle, tmp_path):
    # The same plan as the CLI's --set of the same keys.
    sets = {"tp.energy_weight": 0.1, "execution.simulate": False, "tp.formulation": "convex"}
    fast = sotp.plan(circle, sets)
    assert fast.status == "ok", fast.message
    assert fast.simulation is None
    assert fast.summary["tp"]["energy_weight"] == 0.1
    cli("plan", circle, "--out", tmp_path, "--no-plots",
        *sum((["--set", f"{k}={str(v).lower()}"] for k, v in sets.items()), []))
    with open(tmp_path / "summary.json") as f:
        assert strip_times(fast.summary) == strip_times(json.load(f))


def test_bad_key_is_input_error(circle):
    with pytest.raises(sotp.InputError, match="tp.formulaton"):
        sotp.plan(circle, {"tp.formulaton": "full"})
    with pytest.raises(ValueError, match="tp.formulation"):
        sotp.plan(circle, {"tp.formulation": "fastest"})
    with pytest.raises(sotp.InputError, match="overrides"):
        sotp.plan(circle, ["tp.formulation=full"])
