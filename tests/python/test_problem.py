"""The problem layer: activations, the library's cost terms, cost terms written in Python, cost
stacks with time windows, stage problems and the finite-difference check of a term."""
import numpy as np
import pytest

import glissade


class PythonJointPositions:
    """r = joint positions (nu,), as glissade.JointPositionTerm, written in Python."""

    depends_on_control = False

    def __init__(self, model):
        self.nq, self.nv, self.nu = model.nq, model.nv, model.nu
        self.residual_size = model.nu

    def residual(self, point):
        return point.x[7:self.nq]

    def jacobians(self, point):
        Rx = np.zeros((self.nu, 2 * self.nv))
        Rx[:, 6:self.nv] = np.eye(self.nu)
        return Rx, None


class PythonControl:
    """r = u (nu,), as glissade.ControlTerm."""

    depends_on_control = True

    def __init__(self, model):
        self.nu, self.ndx = model.nu, 2 * model.nv
        self.residual_size = model.nu

    def residual(self, point):
        return point.u

    def jacobians(self, point):
        return np.zeros((self.nu, self.ndx)), np.eye(self.nu)


class PythonFootHeights:
    """r_c = z of contact sphere c [m], from the contact kinematics the stage computes."""

    needs = ["contact_velocities"]

    def __init__(self, model):
        self.nc, self.nv = model.ncontacts, model.nv
        self.residual_size = model.ncontacts

    def residual(self, point):
        assert isinstance(point, glissade.StagePoint) and point.step is not None
        assert point.contact_position.shape == (3, self.nc)
        np.testing.assert_allclose(point.contact_velocity, point.contact_jacobian @ point.x[-self.nv:], atol=1e-12)
        return point.contact_position[2].copy()

    def jacobians(self, point):
        Rx = np.zeros((self.nc, 2 * self.nv))
        Rx[:, :self.nv] = point.contact_jacobian[2::3]
        return Rx, None


class PythonFrictionPower:
    """r_c = F_t . v_t [W] per contact, as glissade's friction_power, from the step's contact derivatives."""

    depends_on_control = True
    needs = ["step_contact_derivatives"]

    def __init__(self, model, dt):
        self.nc, self.dt = model.ncontacts, dt
        self.residual_size = model.ncontacts

    def parts(self, step):
        f = np.asarray(step.impulses).reshape(self.nc, 3)[:, :2] / self.dt
        y = np.asarray(step.velocities).reshape(self.nc, 3)[:, :2]
        return f, y

    def residual(self, point):
        f, y = self.parts(point.step)
        return np.einsum("ij,ij->i", f, y)

    def jacobians(self, point):
        step = point.step
        f, y = self.parts(step)
        rows = []
        for c in range(self.nc):
            fx, fu = step.d_impulse_dx[3 * c:3 * c + 2] / self.dt, step.d_impulse_du[3 * c:3 * c + 2] / self.dt
            yx, yu = step.d_slip_velocity_dx[2 * c:2 * c + 2], step.d_slip_velocity_du[2 * c:2 * c + 2]
            rows.append((y[c] @ fx + f[c] @ yx, y[c] @ fu + f[c] @ yu))
        return np.array([r[0] for r in rows]), np.array([r[1] for r in rows])


class Raising(PythonJointPositions):
    def residual(self, point):
        raise RuntimeError("this term is broken on purpose")


def small_problem(model, standing, control_term, joints_term, horizon=8):
    running = glissade.CostStack()
    running.add("control", control_term, glissade.Activation.quadratic(1e-3 * np.ones(model.nu)))
    running.add("joints", joints_term, glissade.Activation.quadratic(np.ones(model.nu)), windows=[(0.0, 0.04)])
    terminal = glissade.CostStack()
    goal = standing.copy()
    goal[0] += 0.05
    terminal.add("goal", glissade.StateTerm(model, goal), glissade.Activation.quadratic(100.0 * np.ones(model.ndx)))
    return glissade.StageProblem(model, glissade.StepperOptions(), running, terminal, horizon), running


def test_activations():
    a = glissade.Activation.quadratic(np.array([1.0, 2.0]))
    value, gradient, hessian = a.evaluate(np.array([3.0, -1.0]))
    assert a.size == 2 and value == pytest.approx(11.0)
    np.testing.assert_allclose(a.weights, [1.0, 2.0])
    assert np.all(hessian > 0) and gradient.shape == (2,)
    b = glissade.Activation.bounds(np.ones(2), np.array([-1.0, -1.0]), np.array([1.0, 1.0]))
    assert b.evaluate(np.array([0.5, -0.5]))[0] == 0.0
    assert b.evaluate(np.array([2.0, 0.0]))[0] == pytest.approx(1.0)
    with pytest.raises(ValueError, match="2 entries expected"):
        a.evaluate(np.zeros(3))


def test_library_terms(anymal, standing):
    stepper = glissade.Stepper(anymal)
    rng = np.random.default_rng(3)
    x = glissade.state_integrate(anymal, standing, 0.05 * rng.standard_normal(anymal.ndx))
    u = rng.standard_normal(anymal.nu)
    terms = {
        "state": (glissade.StateTerm(anymal, standing), anymal.ndx, False),
        "control": (glissade.ControlTerm(anymal), anymal.nu, True),
        "joints": (glissade.JointPositionTerm(anymal), anymal.nu, False),
        "torque": (glissade.AppliedTorqueTerm(anymal), anymal.nu, True),
        "height": (glissade.ContactHeightTerm(anymal, 0, 0.1), 1, False),
        "velocity": (glissade.BaseVelocityTerm(anymal, np.array([0.3, 0, 0, 0, 0, 0.1])), 6, False),
        "clearance": (glissade.FootClearanceTerm(anymal, [0, 1, 2, 3], 0.05), 8, False),
    }
    for name, (term, size, on_control) in terms.items():
        assert isinstance(term, glissade.CostTerm)
        assert term.residual_size == size and term.depends_on_control == on_control, name
        check = glissade.check_cost_term(stepper, term, glissade.Activation.quadratic(np.ones(size)), 0.0, x, u)
        assert isinstance(check, glissade.CostTermCheck) and check.evaluated
        assert check.worst < 1e-4, (name, check.residual_x, check.residual_u, check.gradient_x, check.gauss_newton)
        assert check.value >= 0 and max(check.residual_u, check.gradient_u) < 1e-4
    np.testing.assert_array_equal(terms["state"][0].reference, standing)
    np.testing.assert_array_equal(terms["velocity"][0].command, [0.3, 0, 0, 0, 0, 0.1])


def test_python_terms_pass_the_finite_difference_check_and_a_wrong_one_fails(anymal, standing):
    stepper = glissade.Stepper(anymal)
    rng = np.random.default_rng(8)
    x = glissade.state_integrate(anymal, standing, 0.05 * rng.standard_normal(anymal.ndx))
    u = rng.standard_normal(anymal.nu)
    for term in (PythonJointPositions(anymal), PythonControl(anymal), PythonFootHeights(anymal)):
        check = glissade.check_cost_term(stepper, term, glissade.Activation.quadratic(np.ones(term.residual_size)), 0.0, x, u)
        assert check.evaluated and check.worst < 1e-5, type(term).__name__

    # Sliding sideways: the step's contact derivatives reach a Python term.
    sliding = standing.copy()
    sliding[2] -= 0.001
    sliding[anymal.nq + 1] = 2.0
    power = PythonFrictionPower(anymal, stepper.options.dt)
    check = glissade.check_cost_term(stepper, power, glissade.Activation.quadratic(np.ones(4)), 0.0, sliding, u)
    assert check.evaluated and check.value > 0.0 and check.worst < 1e-5

    class WrongSign(PythonJointPositions):
        def jacobians(self, point):
            Rx, Ru = super().jacobians(point)
            return -Rx, Ru

    check = glissade.check_cost_term(stepper, WrongSign(anymal), glissade.Activation.quadratic(np.ones(anymal.nu)), 0.0, x, u)
    assert check.residual_x > 0.5


def test_python_terms_solve_exactly_as_the_library_terms(anymal, standing):
    """The same problem with terms written in Python gives the library's solve, bit for bit."""
    results = []
    for control, joints in ((glissade.ControlTerm(anymal), glissade.JointPositionTerm(anymal)),
                            (PythonControl(anymal), PythonJointPositions(anymal))):
        problem, _ = small_problem(anymal, standing, control, joints)
        options = glissade.SolverOptions()
        options.max_iterations = 4
        options.threads = 2
        solver = glissade.IlqrSolver(problem, options)
        solver.solve(standing)
        results.append((solver.cost, solver.us, solver.xs, solver.cost_parts))
    (cost_lib, us_lib, xs_lib, parts_lib), (cost_py, us_py, xs_py, parts_py) = results
    assert cost_py == cost_lib and parts_py == parts_lib
    np.testing.assert_array_equal(us_py, us_lib)
    np.testing.assert_array_equal(xs_py, xs_lib)


def test_cost_stack_and_stage_problem(anymal, standing):
    stack = glissade.CostStack()
    stack.add("control", glissade.ControlTerm(anymal), glissade.Activation.quadratic(np.ones(anymal.nu)),
              windows=[(0.0, 0.5), (1.0, 1.5)])
    stack.add("python", PythonJointPositions(anymal), glissade.Activation.quadratic(np.ones(anymal.nu)))
    assert len(stack) == 2 and "control" in stack and "nothing" not in stack
    assert stack.names == ["control", "python"]
    assert stack.windows("control") == [(0.0, 0.5), (1.0, 1.5)] and stack.windows("python") == []
    assert isinstance(stack.term("control"), glissade.ControlTerm)
    assert stack.activation("python").size == anymal.nu
    assert stack.python_error("python") == "" and stack.python_error("control") == ""
    with pytest.raises(KeyError):
        stack.term("nothing")
    with pytest.raises(ValueError, match="control"):  # names are unique
        stack.add("control", glissade.ControlTerm(anymal), glissade.Activation.quadratic(np.ones(anymal.nu)))
    with pytest.raises(ValueError, match="residual_size"):
        class Empty:
            residual_size = 0
        stack.add("empty", Empty(), glissade.Activation.quadratic(np.ones(1)))
    costs = glissade.ScenarioCosts(stack, glissade.CostStack())
    assert costs.running.names == ["control", "python"] and len(costs.terminal) == 0
    assert len(glissade.ScenarioCosts().running) == 0
    problem = glissade.StageProblem(anymal, glissade.StepperOptions(), stack, glissade.CostStack(), 10)
    assert isinstance(problem, glissade.ShootingProblem)
    assert (problem.nx, problem.ndx, problem.nu, problem.horizon) == (anymal.nx, anymal.ndx, anymal.nu, 10)
    assert problem.dt == glissade.StepperOptions().dt and problem.start_time == 0.0
    problem.start_time = 2.0
    assert problem.time(3) == pytest.approx(2.0 + 3 * problem.dt)
    assert problem.cost_part_names == ["control", "python"]
    assert problem.stepper_options.dt == problem.dt


def test_a_raising_python_term_is_a_solver_failure_with_its_message(anymal, standing):
    problem, running = small_problem(anymal, standing, glissade.ControlTerm(anymal), Raising(anymal))
    solver = glissade.IlqrSolver(problem)
    status = solver.solve(standing)
    assert status == glissade.SolverStatus.FAILED_INITIAL_ROLLOUT and status.failed and status.description
    error = running.python_error("joints")
    assert error.startswith("RuntimeError: this term is broken on purpose") and "test_problem.py" in error
    assert running.python_error("control") == ""


def test_registry_keys_and_examples():
    keys = glissade.cost_term_keys()
    assert {"goal", "regularization", "base_velocity", "foot_clearance", "joint_limits"} <= set(keys)
    for key in keys:
        assert glissade.cost_term_example(key).strip()
    with pytest.raises(KeyError):
        glissade.cost_term_example("no_such_term")
