"""The contact step of Algorithm 1 and its exact derivatives, in every contact regime."""
import numpy as np
import pytest

import glissade

R = glissade.ContactRegime


def precise_stepper(model, friction=glissade.FrictionModel.RELAXED):
    options = glissade.StepperOptions()
    options.contact.solver_tolerance = 1e-14
    options.contact.friction = friction
    return glissade.Stepper(model, options)


def pressed(model, standing):
    """Standing 1 mm in the ground (away from the kink of the drift compensation at gap 0)."""
    x = standing.copy()
    x[2] -= 0.001
    return x


def regime_cases(model, standing):
    nq = model.nq
    joints = 5.0 * np.sin(np.arange(model.nu))
    air = standing.copy()
    air[2] += 0.3
    air[nq + 2] = 1.0
    slide = pressed(model, standing)
    slide[nq + 1] = 2.0
    mixed = pressed(model, standing)
    mixed[nq + 0] = 1.0
    mixed[nq + 2] = -0.1
    return [
        ("air", air, np.zeros(model.nu), [R.SEPARATED] * 4),
        ("stick", pressed(model, standing), joints, [R.STICK] * 4),
        ("slide", slide, np.zeros(model.nu), [R.SLIDE] * 4),
        ("mixed", mixed, joints, [R.STICK, R.SLIDE, R.STICK, R.SLIDE]),
    ]


@pytest.mark.parametrize("friction", [glissade.FrictionModel.RELAXED, glissade.FrictionModel.COULOMB])
@pytest.mark.parametrize("case", ["air", "stick", "slide", "mixed"])
def test_step_derivatives_match_finite_differences_in_every_regime(anymal, standing, case, friction):
    stepper = precise_stepper(anymal, friction)
    data = stepper.create_data()
    _, x, u, regimes = next(c for c in regime_cases(anymal, standing) if c[0] == case)
    x_next, A, B, status = stepper.step_derivatives(data, x, u)
    assert status == glissade.StepStatus.OK and status.usable
    assert [c.regime for c in data.contacts] == regimes
    assert all(c.regime_margin > 1e-3 for c in data.contacts)

    def of_state(xx):
        return stepper.step(data, xx, u)[0]

    def of_control(uu):
        return stepper.step(data, x, uu)[0]

    A_fd = glissade.finite_difference_jacobian(of_state, x, anymal, input="state", output="state")
    B_fd = glissade.finite_difference_jacobian(of_control, u, anymal, output="state")
    assert A.shape == (anymal.ndx, anymal.ndx) and B.shape == (anymal.ndx, anymal.nu)
    assert glissade.relative_error(A, A_fd) < 1e-6
    assert glissade.relative_error(B, B_fd) < 1e-6
    np.testing.assert_array_equal(x_next, stepper.step(data, x, u)[0])


def test_step_into_writes_in_place_and_matches_step(anymal, standing):
    stepper = glissade.Stepper(anymal)
    data = stepper.create_data()
    u = 3.0 * np.cos(np.arange(anymal.nu))
    out = np.zeros(anymal.nx)
    address = out.__array_interface__["data"][0]
    assert stepper.step_into(data, standing, u, out) == glissade.StepStatus.OK
    assert out.__array_interface__["data"][0] == address
    np.testing.assert_array_equal(out, stepper.step(data, standing, u)[0])
    A = np.zeros((anymal.ndx, anymal.ndx), order="F")
    B = np.zeros((anymal.ndx, anymal.nu), order="F")
    out2 = np.zeros(anymal.nx)
    assert stepper.step_derivatives_into(data, standing, u, out2, A, B) == glissade.StepStatus.OK
    x_next, A_ref, B_ref, _ = stepper.step_derivatives(data, standing, u)
    np.testing.assert_array_equal(out2, x_next)
    np.testing.assert_array_equal(A, A_ref)
    np.testing.assert_array_equal(B, B_ref)
    with pytest.raises(TypeError):  # a C-ordered A would need a copy: refused rather than silently not written
        stepper.step_derivatives_into(data, standing, u, out2, np.zeros((anymal.ndx, anymal.ndx)), B)
    with pytest.raises(TypeError):  # float32 likewise
        stepper.step_into(data, standing, u, np.zeros(anymal.nx, dtype=np.float32))
    with pytest.raises(ValueError, match="out: 37 entries expected"):
        stepper.step_into(data, standing, u, np.zeros(3))
    # Inputs of other types are converted: a list, a strided view, integers.
    strided = np.zeros(2 * anymal.nx)
    strided[::2] = standing
    for x in (list(standing), strided[::2]):
        assert stepper.step_into(data, x, u, out) == glissade.StepStatus.OK
        np.testing.assert_array_equal(out, stepper.step(data, standing, u)[0])
    stepper.step_into(data, standing, np.zeros(anymal.nu, dtype=int), out)
    np.testing.assert_array_equal(out, stepper.step(data, standing, np.zeros(anymal.nu))[0])
    with pytest.raises(TypeError, match="x: an array of numbers"):
        stepper.step_into(data, "not a state", u, out)
    with pytest.raises(ValueError, match="x: 37 entries expected"):
        stepper.step_into(data, standing.reshape(1, -1), u, out)
    readonly = np.zeros(anymal.nx)
    readonly.flags.writeable = False
    with pytest.raises(ValueError, match="out: a writable array"):
        stepper.step_into(data, standing, u, readonly)


def test_stepper_data_views_reflect_the_last_step(anymal, standing):
    stepper = glissade.Stepper(anymal)
    data = stepper.create_data()
    x = pressed(anymal, standing)
    stepper.step(data, x, np.zeros(anymal.nu))
    assert isinstance(data, glissade.StepperData) and all(isinstance(c, glissade.ContactState) for c in data.contacts)
    impulses = data.impulses
    first = impulses.copy()
    assert impulses.shape == (12,) and np.all(first[2::3] > 0)  # every foot pushes (contact frame: n last)
    assert data.gaps.shape == (4,) and np.all(data.gaps < 0)
    np.testing.assert_array_equal(data.mu, np.full(4, stepper.options.contact.mu))  # flat ground sets none
    assert data.velocities.shape == (12,) and data.contact_jacobian.shape == (12, anymal.nv)
    np.testing.assert_array_equal(data.applied_torque, np.zeros(anymal.nu))
    np.testing.assert_array_equal(data.saturation_slope, 2.0 * np.ones(anymal.nu))  # eq. (7) at u = 0
    assert len(data.frames) == 4 and data.frames[0].shape == (3, 3)
    for i, c in enumerate(data.contacts):  # world impulses are the contact-frame ones rotated by R_i
        np.testing.assert_allclose(c.impulse, data.frames[i] @ first[3 * i:3 * i + 3], atol=1e-12)
        np.testing.assert_allclose(c.velocity, data.frames[i] @ data.velocities[3 * i:3 * i + 3], atol=1e-12)
    assert all(np.allclose(c.normal, [0, 0, 1]) for c in data.contacts)
    assert all(c.gap < 0 and c.velocity.shape == (3,) for c in data.contacts)
    lifted = standing.copy()
    lifted[2] += 0.2
    stepper.step(data, lifted, np.zeros(anymal.nu))
    fresh = stepper.create_data()
    stepper.step(fresh, lifted, np.zeros(anymal.nu))
    np.testing.assert_array_equal(impulses, fresh.impulses)  # the view follows the workspace
    assert np.all(np.abs(impulses) < 1e-2 * np.abs(first).max())


def test_options_saturation_and_validation(anymal, standing):
    options = glissade.StepperOptions()
    assert options.dt > 0 and options.contact.mu > 0 and options.saturate_inputs
    unsaturated = glissade.StepperOptions()
    unsaturated.saturate_inputs = False
    free = glissade.Stepper(anymal, unsaturated)
    free_data = free.create_data()
    free.step(free_data, standing, 1e4 * np.ones(anymal.nu))
    np.testing.assert_array_equal(free_data.applied_torque, 1e4 * np.ones(anymal.nu))
    np.testing.assert_array_equal(free_data.saturation_slope, np.ones(anymal.nu))
    options.warm_start_contacts = False
    options.contact.drift_compensation = True
    options.contact.c1, options.contact.c2, options.contact.c3 = options.contact.c1, options.contact.c2, options.contact.c3
    stepper = glissade.Stepper(anymal, options)
    data = stepper.create_data()
    huge = 1e4 * np.ones(anymal.nu)
    stepper.step(data, standing, huge)
    assert np.all(data.applied_torque < anymal.effort_limit + 1e-9)
    assert np.all(data.saturation_slope < 1e-3)
    bad = glissade.ContactOptions()
    bad.mu = -1.0
    with pytest.raises(ValueError, match="ContactOptions"):
        bad.validate()
    options.contact = bad
    with pytest.raises(ValueError, match="StepperOptions.contact"):
        glissade.Stepper(anymal, options)
    options = glissade.StepperOptions()
    options.dt = 0.0
    with pytest.raises(ValueError, match="dt"):
        glissade.Stepper(anymal, options)
    with pytest.raises(ValueError, match="x: 37 entries expected"):
        glissade.Stepper(anymal).step(data, standing[:10], np.zeros(anymal.nu))
    with pytest.raises(ValueError, match="ground"):
        glissade.ContactOptions().ground = None


def test_enumerations():
    statuses = [glissade.StepStatus.OK, glissade.StepStatus.CONTACT_INEXACT, glissade.StepStatus.MASS_MATRIX_FAILURE,
                glissade.StepStatus.NON_FINITE]
    assert [s.usable for s in statuses] == [True, True, False, False]
    assert set(glissade.StepStatus.__members__) == {s.name for s in statuses}
    regimes = [R.SEPARATED, R.STICK, R.SLIDE, glissade.ContactRegime.BOUNDARY]
    assert set(glissade.ContactRegime.__members__) == {r.name for r in regimes} and len(set(regimes)) == 4
    assert set(glissade.FrictionModel.__members__) == {"RELAXED", "COULOMB"}


def test_saturation_and_gravity_compensation(anymal, standing):
    rng = np.random.default_rng(2)
    u = 30.0 * rng.standard_normal(anymal.nu)
    u_hat, slope = glissade.saturate_input(anymal, u)
    limit = anymal.effort_limit
    np.testing.assert_allclose(u_hat, limit * np.tanh(2.0 * u / limit), rtol=1e-14)  # eq. (7)
    np.testing.assert_allclose(slope, np.diag(glissade.finite_difference_jacobian(
        lambda w: glissade.saturate_input(anymal, w)[0], u)), rtol=1e-6)
    np.testing.assert_allclose(glissade.unsaturate_input(anymal, u_hat), u, rtol=1e-9)
    # The gravity-compensating torques hold the pose: far less motion than with zero torques.
    x = pressed(anymal, standing)
    hold = glissade.unsaturate_input(anymal, glissade.gravity_compensation(anymal, x[:anymal.nq]))
    stepper = glissade.Stepper(anymal)
    data = stepper.create_data()
    held, free = x.copy(), x.copy()
    for _ in range(10):
        held = stepper.step(data, held, hold)[0]
    for _ in range(10):
        free = stepper.step(data, free, np.zeros(anymal.nu))[0]
    drift = np.abs(glissade.state_difference(anymal, x, held)[:anymal.nv]).max()
    fall = np.abs(glissade.state_difference(anymal, x, free)[:anymal.nv]).max()
    assert drift < 0.1 * fall
    raised = glissade.gravity_compensation(anymal, x[:anymal.nq] + np.r_[0, 0, 0.1, np.zeros(anymal.nq - 3)],
                                           glissade.FlatGround(0.1))
    np.testing.assert_allclose(raised, glissade.gravity_compensation(anymal, x[:anymal.nq]), atol=1e-9)


def test_grounds(anymal, standing):
    ground = glissade.FlatGround(0.1)
    assert ground.ground_height == 0.1 and ground.height(3.0, -2.0) == 0.1 and ground.type
    gap, rotation, gradient = ground.frame(np.array([1.0, 2.0, 0.5]), 0.05)
    assert gap == pytest.approx(0.35)
    np.testing.assert_allclose(rotation[:, 2], [0, 0, 1])
    np.testing.assert_allclose(gradient, [0, 0, 1])
    options = glissade.StepperOptions()
    options.contact.ground = ground
    assert options.contact.ground.height(0, 0) == 0.1
    stepper = glissade.Stepper(anymal, options)
    data = stepper.create_data()
    stepper.step(data, standing, np.zeros(anymal.nu))
    np.testing.assert_allclose(data.gaps, -0.1, atol=1e-3)  # feet 10 cm below the raised ground
    assert isinstance(glissade.ContactOptions().ground, glissade.Ground)


def test_a_python_loop_of_steps_matches_rollout_plan(anymal, standing):
    stepper = glissade.Stepper(anymal)
    data = stepper.create_data()
    controls = 2.0 * np.sin(np.arange(20)[:, None] * 0.3 + np.arange(anymal.nu)[None, :])
    x = standing.copy()
    states = [x]
    for u in controls:
        x, status = stepper.step(data, x, u)
        assert status.usable
        states.append(x)
    plan = glissade.rollout_plan(stepper, standing, controls)
    assert isinstance(plan, glissade.Plan)
    np.testing.assert_array_equal(np.hstack([plan.q, plan.v]), np.array(states))
    nc = anymal.ncontacts
    assert plan.contact_positions.shape == (21, nc, 3) and plan.contact_normals.shape == (20, nc, 3)
    assert plan.contact_velocities.shape == (20, nc, 3) and plan.gaps.shape == (20, nc)
    # Flat ground, no friction patch: every contact had the options' mu at every step.
    np.testing.assert_array_equal(plan.friction, np.full((20, nc), stepper.options.contact.mu))
    stepper.step(data, states[-2], controls[-1])
    last = data.contacts
    np.testing.assert_allclose(plan.contact_forces[-1], [c.impulse / plan.dt for c in last], rtol=1e-12, atol=1e-12)
    np.testing.assert_array_equal(plan.contact_velocities[-1], [c.velocity for c in last])
    np.testing.assert_array_equal(plan.contact_normals[-1], [c.normal for c in last])
    assert len(plan.modes) == 20 and set(sum(plan.modes, [])) <= {"open", "stick", "slip"}
    assert plan.status == [glissade.StepStatus.OK] * 20
    np.testing.assert_array_equal(plan.control, controls)
    assert plan.knots == 20 and plan.dt == stepper.options.dt


def test_contact_derivatives_match_finite_differences_while_sliding(anymal, standing):
    """Stepper.contact_derivatives: impulses and slip velocities against central differences in u."""
    stepper = precise_stepper(anymal)
    data = stepper.create_data()
    x = pressed(anymal, standing)
    x[anymal.nq + 1] = 2.0
    u = 5.0 * np.sin(np.arange(anymal.nu))
    *_, status = stepper.step_derivatives(data, x, u)
    assert [c.regime for c in data.contacts] == [R.SLIDE] * 4
    stepper.contact_derivatives(data)
    analytic = np.vstack([data.d_impulse_du, data.d_slip_velocity_du]).copy()
    assert data.d_impulse_dx.shape == (12, stepper.ndx)
    assert data.d_slip_velocity_dx.shape == (8, stepper.ndx)

    def outcome(uu):
        stepper.step(data, x, uu)
        y = np.asarray(data.velocities).reshape(4, 3)[:, :2].ravel()
        return np.concatenate([np.asarray(data.impulses).copy(), y])

    h = 1e-6
    fd = np.column_stack([(outcome(u + h * e) - outcome(u - h * e)) / (2 * h) for e in np.eye(anymal.nu)])
    assert np.abs(analytic - fd).max() < 1e-6 * max(1.0, np.abs(fd).max())
    assert np.abs(analytic[:12]).max() > 1e-4  # the impulses do depend on the torques
