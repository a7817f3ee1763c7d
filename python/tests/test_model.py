"""sotp.Model against the `sotp model` CLI (to 1e-12) and against identities of rigid-body
dynamics (M qdd + h = tau, forward = inverse^-1, the Jacobian = finite differences of fk)."""

import os

import numpy as np
import pytest

import sotp

Q = [0.3, -0.7, 1.1, 0.4, -1.2, 2.0]
QD = [0.5, -0.2, 0.3, 1.0, -0.4, 0.25]
QDD = [1.0, 0.5, -0.7, 0.2, 0.9, -1.5]


def csv(v):
    return ",".join(repr(float(x)) for x in v)


@pytest.fixture(scope="module")
def rocr6():
    return sotp.Model.load("rocr6")


def test_registered_and_info(rocr6, cli_json):
    assert "rocr6" in sotp.Model.registered()
    info = cli_json("model", "rocr6", "--info")
    assert rocr6.dof == info["dof"] == 6
    assert rocr6.name == info["name"]
    assert rocr6.joint_names == [j["name"] for j in info["joints"]]
    lim = rocr6.limits
    for key in ("lower", "upper", "velocity", "acceleration", "effort"):
        expected = [np.inf if j[key] is None else j[key] for j in info["joints"]]
        expected = [(-x if key == "lower" and np.isinf(x) else x) for x in expected]
        np.testing.assert_array_equal(lim[key], expected)


@pytest.mark.parametrize("q", [Q, [0.0] * 6, [-2.61, 0.47, 0.96, 0.14, -1.57, -2.61]])
def test_fk_equals_cli(rocr6, cli_json, q):
    ref = cli_json("model", "rocr6", "--fk", csv(q))
    p, R = rocr6.fk(q)
    assert p.shape == (3,) and R.shape == (3, 3)
    np.testing.assert_allclose(p, ref["position_mm"], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(R.ravel(), ref["rotation"], rtol=0, atol=1e-12)


@pytest.mark.parametrize("name", ["rocr6", "ur5", "puma560"])
def test_inverse_dynamics_and_fk_equal_cli_for_every_registered_arm(name, cli_json):
    m = sotp.Model.load(name)
    ref = cli_json("model", name, "--id", "--q", csv(Q), "--qd", csv(QD), "--qdd", csv(QDD))
    np.testing.assert_allclose(m.inverse_dynamics(Q, QD, QDD), ref["tau"], rtol=1e-12, atol=1e-12)
    ref = cli_json("model", name, "--fk", csv(Q))
    np.testing.assert_allclose(m.fk(Q)[0], ref["position_mm"], rtol=1e-12, atol=1e-12)


def test_batched_forms_equal_single(rocr6):
    rng = np.random.default_rng(1)
    qs = rng.uniform(-1.5, 1.5, (5, 6))
    qds = rng.uniform(-1, 1, (5, 6))
    qdds = rng.uniform(-1, 1, (5, 6))
    p, R = rocr6.fk(qs)
    assert p.shape == (5, 3) and R.shape == (5, 3, 3)
    J = rocr6.jacobian(qs)
    M = rocr6.mass_matrix(qs)
    tau = rocr6.inverse_dynamics(qs, qds, qdds)
    qdd = rocr6.forward_dynamics(qs, qds, tau)
    assert J.shape == (5, 6, 6) and M.shape == (5, 6, 6) and tau.shape == (5, 6)
    for k in range(5):
        pk, Rk = rocr6.fk(qs[k])
        np.testing.assert_array_equal(p[k], pk)
        np.testing.assert_array_equal(R[k], Rk)
        np.testing.assert_array_equal(J[k], rocr6.jacobian(qs[k]))
        np.testing.assert_array_equal(M[k], rocr6.mass_matrix(qs[k]))
        np.testing.assert_array_equal(tau[k], rocr6.inverse_dynamics(qs[k], qds[k], qdds[k]))
    np.testing.assert_allclose(qdd, qdds, rtol=1e-9, atol=1e-9)
    # An empty batch keeps the shape of one result.
    empty = np.zeros((0, 6))
    p0, R0 = rocr6.fk(empty)
    assert p0.shape == (0, 3) and R0.shape == (0, 3, 3)
    assert rocr6.jacobian(empty).shape == (0, 6, 6)
    assert rocr6.mass_matrix(empty).shape == (0, 6, 6)
    assert rocr6.inverse_dynamics(empty, empty, empty).shape == (0, 6)


def test_mass_matrix_and_bias_reproduce_inverse_dynamics(rocr6):
    M = rocr6.mass_matrix(Q)
    np.testing.assert_allclose(M, M.T, atol=1e-14)
    h = rocr6.inverse_dynamics(Q, QD, np.zeros(6))
    np.testing.assert_allclose(M @ np.asarray(QDD) + h, rocr6.inverse_dynamics(Q, QD, QDD),
                               rtol=1e-11, atol=1e-11)


def test_jacobian_linear_rows_are_fk_derivatives(rocr6):
    J = rocr6.jacobian(Q)
    h = 1e-6
    for i in range(6):
        qp = np.array(Q); qp[i] += h
        qm = np.array(Q); qm[i] -= h
        dp_m = (rocr6.fk(qp)[0] - rocr6.fk(qm)[0]) / 1000.0 / (2 * h)
        np.testing.assert_allclose(J[:3, i], dp_m, atol=1e-8)


def test_tool_acceleration_is_the_time_derivative_of_the_tool_velocity(rocr6):
    q, qd, qdd = (np.asarray(v, dtype=float) for v in (Q, QD, QDD))

    def velocity(t):
        return rocr6.jacobian(q + qd * t + 0.5 * qdd * t * t)[:3] @ (qd + qdd * t)

    h = 1e-5
    fd = (velocity(h) - velocity(-h)) / (2 * h)
    np.testing.assert_allclose(rocr6.tool_acceleration(Q, QD, QDD), fd, rtol=1e-7, atol=1e-9)
    batch = rocr6.tool_acceleration(np.stack([q, q]), np.stack([qd, qd]), np.stack([qdd, qdd]))
    assert batch.shape == (2, 3)
    with pytest.raises(sotp.InputError, match="qdd"):
        rocr6.tool_acceleration(Q, QD, np.zeros(5))


def test_ik_refuses_a_matrix_that_is_no_rotation(rocr6):
    p, R = rocr6.fk(Q)
    with pytest.raises(sotp.InputError, match="rotation: must be finite"):
        rocr6.ik(p, np.full((3, 3), np.nan))
    with pytest.raises(sotp.InputError, match="rotation: not a rotation matrix"):
        rocr6.ik(p, 2 * R)
    with pytest.raises(sotp.InputError, match="rotation: not a rotation matrix"):
        rocr6.ik(p, -R)  # det -1: a reflection


def test_ik_recovers_a_configuration(rocr6):
    p, R = rocr6.fk(Q)
    r = rocr6.ik(p, R, q_seed=np.asarray(Q) + 0.05)
    assert r.ok, r.message
    np.testing.assert_allclose(rocr6.fk(r.q)[0], p, atol=1e-8)
    position_only = rocr6.ik(p, q_seed=np.asarray(Q) + 0.05)
    assert position_only.ok
    np.testing.assert_allclose(rocr6.fk(position_only.q)[0], p, atol=1e-8)
    unreachable = rocr6.ik([5000.0, 0.0, 0.0], R, q_seed=Q)
    assert not unreachable.ok and unreachable.message


def test_urdf_round_trip(rocr6, tmp_path):
    path = tmp_path / "rocr6.urdf"
    assert rocr6.to_urdf(path) is None
    assert "<robot" in rocr6.to_urdf()
    again = sotp.Model.load(str(path))
    assert again.dof == 6
    np.testing.assert_allclose(again.fk(Q)[0], rocr6.fk(Q)[0], atol=1e-9)
    np.testing.assert_allclose(again.inverse_dynamics(Q, QD, QDD),
                               rocr6.inverse_dynamics(Q, QD, QDD), rtol=1e-9, atol=1e-9)


PLANAR = """name: planar2
convention: standard
gravity: [0, 0, -9.81]
joints:
  - {name: j1, a: 0.3, inertial: {mass: 2.0, com: [-0.15, 0, 0], inertia: {ixx: 0.001, iyy: 0.01, izz: 0.01}}}
  - {name: j2, a: 0.2, inertial: {mass: 1.0, com: [-0.1, 0, 0], inertia: {ixx: 0.001, iyy: 0.005, izz: 0.005}}}
"""


def test_dh_yaml_model_matches_planar_geometry_and_cli(tmp_path, cli_json):
    path = tmp_path / "planar2.yaml"
    path.write_text(PLANAR)
    m = sotp.Model.load(str(path))
    assert m.dof == 2 and m.joint_names == ["j1", "j2"]
    q = np.array([0.4, -1.1])
    p, R = m.fk(q)
    expected = 1000 * np.array([0.3 * np.cos(q[0]) + 0.2 * np.cos(q.sum()),
                                0.3 * np.sin(q[0]) + 0.2 * np.sin(q.sum()), 0.0])
    np.testing.assert_allclose(p, expected, atol=1e-9)
    np.testing.assert_allclose(R[:2, :2], [[np.cos(q.sum()), -np.sin(q.sum())],
                                           [np.sin(q.sum()), np.cos(q.sum())]], atol=1e-12)
    ref = cli_json("model", path, "--fk", csv(q))
    np.testing.assert_allclose(p, ref["position_mm"], rtol=1e-12, atol=1e-12)


def test_plugin_model_equals_the_registered_one():
    plugin = os.environ.get("SOTP_ROCR6_PLUGIN")
    assert plugin, "SOTP_ROCR6_PLUGIN not set (run through ctest)"
    m = sotp.Model.load(plugin)
    ref = sotp.Model.load("rocr6")
    assert m.dof == 6
    np.testing.assert_array_equal(m.fk(Q)[0], ref.fk(Q)[0])
    np.testing.assert_array_equal(m.inverse_dynamics(Q, QD, QDD), ref.inverse_dynamics(Q, QD, QDD))


def test_bad_input_is_input_error_naming_the_argument(rocr6):
    with pytest.raises(sotp.InputError, match="q: expected shape"):
        rocr6.fk([0.0, 1.0])
    with pytest.raises(ValueError, match="qd: .*shape"):
        rocr6.inverse_dynamics(Q, [0.0] * 5, QDD)
    with pytest.raises(sotp.InputError, match="q: entry 2 is not finite"):
        rocr6.fk([0, 0, np.nan, 0, 0, 0])
    with pytest.raises(sotp.InputError, match="q: expected an array of numbers"):
        rocr6.fk("abc")
    with pytest.raises(sotp.InputError, match="no-such-robot"):
        sotp.Model.load("no-such-robot")
