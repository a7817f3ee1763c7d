"""Problems written in Python reach the optimum of their built-in C++ twins (to 1e-6, with each
backend that solves the twins, three transcriptions), errors in them name the function, and an
exception raised by a callable reaches the caller."""

import numpy as np
import pytest

import sotp
import twins

# Every backend that takes equality rows and solves these problems in C++: nlopt-mma and
# nlopt-ccsaq take inequality rows only, and nlopt-auglag stops short on the C++ twins too.
BACKENDS = ["ipopt", "ipopt-lbfgs", "nlopt-slsqp"]


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("transcription", ["hermite-simpson", "trapezoidal", "radau"])
@pytest.mark.parametrize("twin,builtin", [(twins.brachistochrone, "brachistochrone"),
                                          (twins.block_move, "block-move")])
def test_python_twin_reaches_the_cpp_optimum(twin, builtin, transcription, backend):
    method = {"transcription": transcription, "intervals": 10, "solver": {"name": backend}}
    cpp = sotp.solve(dict(method, problem=builtin))
    py = sotp.solve(method, problem=twin())
    # The twins succeed or fail together (Ipopt's status may differ between solved and
    # acceptable: exact Hessian in C++, L-BFGS for Python); SLSQP stops Radau's brachistochrone
    # just short of the constraint tolerance (7e-7 > 1e-7) in C++ and in Python alike.
    assert py.success == cpp.success, (cpp.message, py.message)
    assert cpp.success or (builtin, transcription, backend) == (
        "brachistochrone", "radau", "nlopt-slsqp"), cpp.message
    assert py.summary["derivatives"] == "fd-colored"
    assert py.objective == pytest.approx(cpp.objective, rel=1e-6)
    np.testing.assert_allclose(py.phases[0]["x"], cpp.phases[0]["x"], atol=1e-4)


def test_yaml_file_config_for_a_python_problem(tmp_path):
    path = tmp_path / "method.yaml"
    path.write_text("transcription: trapezoidal\nintervals: 12\n")
    r = twins.block_move().solve(str(path))
    assert r.success and r.summary["transcription"] == "trapezoidal"
    assert r.summary["intervals"] == 12 and r.summary["derivatives"] == "fd-colored"


def test_per_function_differences_and_overrides():
    r = twins.block_move().solve({"intervals": 10}, {"derivatives": "ad"})
    assert r.success and r.summary["derivatives"] == "ad"
    assert r.objective == pytest.approx(12.0, rel=1e-3)


def test_user_jacobians():
    # Analytic Jacobians (columns x, v, u, t) give the per-function derivatives ("ad").
    def counted(prob):
        ph = prob.phases[0]
        f, calls = ph.dynamics, {"f": 0, "jac": 0}

        def dynamics(x, u, p, t):
            calls["f"] += 1
            return f(x, u, p, t)
        ph.dynamics = dynamics
        return ph, calls
    prob = twins.block_move()
    ph, exact_calls = counted(prob)

    def dynamics_jacobian(x, u, p, t):
        exact_calls["jac"] += 1
        return [[0, 1, 0, 0], [0, 0, 1, 0]]
    ph.dynamics_jacobian = dynamics_jacobian
    ph.lagrange_jacobian = lambda x, u, p, t: [[0, 0, 2 * u[0], 0]]
    exact = prob.solve({"intervals": 10, "derivatives": "ad"})
    fd_prob = twins.block_move()
    _, fd_calls = counted(fd_prob)
    fd = fd_prob.solve({"intervals": 10, "derivatives": "ad"})
    assert exact.success and exact.objective == pytest.approx(fd.objective, rel=1e-9)
    # The solve used the callables: one dynamics call per Jacobian instead of the 2 x 4 + 1 of
    # central differences.
    assert exact_calls["jac"] > 0
    assert exact_calls["f"] < 0.5 * fd_calls["f"], (exact_calls, fd_calls)
    ph.dynamics_jacobian = lambda x, u, p, t: [[0, 1, 0], [0, 0, 1]]
    with pytest.raises(sotp.InputError, match="dynamics Jacobian: expected 2 x 4 = 8 value"):
        prob.solve({"derivatives": "ad"})


def test_path_and_boundary_constraints():
    prob = twins.block_move()
    ph = prob.phases[0]
    ph.path = [sotp.PathConstraint("speed", lambda x, u, p, t: [x[1]], [-float("inf")], [1.2])]
    r = prob.solve({"intervals": 16})
    assert r.success, r.message
    assert r.phases[0]["x"][:, 1].max() <= 1.2 + 1e-6
    assert r.objective > 12.0  # the speed limit is active (unconstrained peak is 1.5)




def test_two_linked_phases_equal_one():
    # The block move split at t = 0.5 into two phases linked by continuity: on the same nodes
    # (2 x 8 intervals against 16) the NLP is the same, so is its optimum.
    one = twins.block_move().solve({"intervals": 16})
    first, second = twins.block_move().phases[0], twins.block_move().phases[0]
    first.name, second.name = "first", "second"
    first.tf, second.t0 = 0.5, 0.5
    first.xf_lower = first.xf_upper = second.x0_lower = second.x0_upper = None
    first.xf_guess = second.x0_guess = [0.5, 1.5]
    two = sotp.Problem("block-move-2", [first, second]).solve({"intervals": 8})
    assert one.success and two.success, two.message
    assert len(two.phases) == 2 and two.phases[1]["t0"] == 0.5
    assert two.objective == pytest.approx(one.objective, rel=1e-9)
    np.testing.assert_allclose(two.phases[0]["x"][-1], two.phases[1]["x"][0], atol=1e-9)


def test_boundary_constraint_replaces_a_fixed_end():
    # x(tf) = 1 as a boundary row instead of a bound: the same optimum (12, Kelly 2017 §2).
    prob = twins.block_move()
    ph = prob.phases[0]
    ph.xf_lower, ph.xf_upper = [-np.inf, 0.0], [np.inf, 0.0]
    ph.boundary = [sotp.BoundaryConstraint("reach", lambda x0, t0, xf, tf, p: [xf[0]], [1.0],
                                           [1.0])]
    r = prob.solve({"intervals": 20})
    assert r.success, r.message
    assert r.objective == pytest.approx(12.0, rel=1e-6)
    assert r.phases[0]["x"][-1, 0] == pytest.approx(1.0, abs=1e-8)


def test_trajectory_guess_at_the_optimum_needs_few_iterations():
    # The block move's optimum is x = 3t^2 - 2t^3, v = 6t - 6t^2, u = 6 - 12t (Kelly 2017 §2).
    t = np.linspace(0.0, 1.0, 11)
    prob = twins.block_move()
    prob.phases[0].guess = (t, np.stack([3 * t**2 - 2 * t**3, 6 * t - 6 * t**2], axis=1),
                            (6 - 12 * t)[:, None])
    warm = prob.solve({"intervals": 10, "derivatives": "ad"})
    cold = twins.block_move().solve({"intervals": 10, "derivatives": "ad"})
    assert warm.success and warm.objective == pytest.approx(cold.objective, rel=1e-8)
    assert warm.summary["iterations"] < cold.summary["iterations"]
    prob.phases[0].guess = (t, np.zeros((11, 3)), np.zeros((11, 1)))
    with pytest.raises(sotp.InputError, match=r"guess x: expected shape \(11, 2\)"):
        prob.solve()
    x = np.zeros((11, 2))
    x[3, 0] = np.nan
    prob.phases[0].guess = (t, x, np.zeros((11, 1)))
    with pytest.raises(sotp.InputError, match=r"guess x\[3, 0\]: must be finite"):
        prob.solve()
    free = twins.block_move()
    free.phases[0].tf = (0.5, 2.0)
    free.phases[0].tf_guess = np.nan
    with pytest.raises(sotp.InputError, match=r"phase 'block'\.tf_guess: must be finite"):
        free.solve()


def test_maximize_reports_the_maximized_value():
    prob = twins.block_move()
    prob.phases[0].lagrange = lambda x, u, p, t: -u[0] ** 2
    prob.maximize = True
    r = prob.solve({"intervals": 10})
    assert r.success and r.summary["objective"] == r.objective
    assert r.objective == pytest.approx(-12.0, rel=1e-6)


def test_wrong_output_size_names_the_function():
    prob = twins.block_move()
    prob.phases[0].dynamics = lambda x, u, p, t: [x[1]]
    with pytest.raises(sotp.InputError, match="phase 'block' dynamics: expected 2 value"):
        prob.solve()


def test_wrong_output_size_during_the_solve_is_an_input_error():
    prob = twins.block_move()
    calls = []

    def dynamics(x, u, p, t):  # right at the guess, wrong later
        calls.append(1)
        return [x[1], u[0]] if len(calls) < 50 else [x[1]]
    prob.phases[0].dynamics = dynamics
    with pytest.raises(sotp.InputError, match="phase 'block' dynamics: expected 2 value"):
        prob.solve()


def test_phase_sizes_are_bounded_before_allocation():
    for field, value in [("nx", 10**9), ("nu", -1), ("np", 2**70), ("nx", 2.5), ("nx", True)]:
        prob = twins.block_move()
        setattr(prob.phases[0], field, value)
        with pytest.raises(sotp.InputError, match=rf"phase 'block'\.{field}: "):
            prob.solve()


def test_bad_bounds_and_config_name_the_field():
    prob = twins.block_move()
    prob.phases[0].u_lower = [0.0, 1.0]
    with pytest.raises(sotp.InputError, match="u_lower"):
        prob.solve()
    with pytest.raises(sotp.InputError, match="problem"):
        twins.block_move().solve({"problem": "block-move"})


def test_exception_in_a_callable_reaches_the_caller():
    prob = twins.block_move()
    calls = []

    def dynamics(x, u, p, t):
        calls.append(1)
        if len(calls) > 50:
            raise ZeroDivisionError("boom from dynamics")
        return [x[1], u[0]]

    prob.phases[0].dynamics = dynamics
    with pytest.raises(ZeroDivisionError, match="boom"):
        prob.solve()
    # The module is still usable.
    assert twins.block_move().solve().success
