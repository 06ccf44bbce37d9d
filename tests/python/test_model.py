"""Robots, the rigid-body kernels and the state manifold."""
import numpy as np
import pytest

import glissade
from conftest import robot_file


def test_load_robot_describes_the_quadruped(anymal):
    assert isinstance(anymal, glissade.Model) and anymal.name == "anymal"
    assert (anymal.nq, anymal.nv, anymal.nu) == (19, 18, 12)
    assert (anymal.nx, anymal.ndx) == (37, 36)
    assert anymal.ncontacts == 4
    assert [c.name for c in anymal.contacts] == ["LF", "LH", "RF", "RH"]
    assert 25.0 < anymal.total_mass < 45.0
    np.testing.assert_array_equal(anymal.gravity, [0.0, 0.0, -9.81])
    assert len(anymal.joint_names) == anymal.nu and anymal.joint_index("LF_KFE") >= 0
    assert anymal.joint_index("no_such_joint") == -1
    assert anymal.contact_index("RH") == 3 and anymal.contact_index("nose") == -1
    assert anymal.body_index(anymal.body_names[1]) == 1 and anymal.nbodies == len(anymal.body_names)
    assert anymal.effort_limit.shape == (12,) and np.all(anymal.effort_limit > 0)
    assert np.all(anymal.velocity_limit > 0)
    assert np.all(anymal.position_lower < anymal.position_upper)
    assert anymal.q_nominal.shape == (19,)
    foot = anymal.contacts[0]
    assert isinstance(foot, glissade.ContactPoint)
    assert foot.radius > 0 and foot.offset.shape == (3,) and 0 <= foot.body < anymal.nbodies
    assert "anymal" in repr(anymal) and "LF" in repr(foot)


def test_bad_robot_file_raises_input_error_naming_file_and_key(tmp_path):
    robot = tmp_path / "robot.yaml"
    robot.write_text("urdf: missing.urdf\nfeet: [a]\n")
    with pytest.raises(glissade.InputError) as error:
        glissade.load_robot(str(robot))
    assert isinstance(error.value, ValueError)
    assert (error.value.file, error.value.key) == (str(robot), "name")
    assert str(error.value) == str(robot) + ": name: a value for this required key (missing)"
    with pytest.raises(ValueError, match="no_such.yaml: a readable robot YAML file"):
        glissade.load_robot(str(tmp_path / "no_such.yaml"))


def test_unknown_key_is_named(tmp_path):
    text = open(robot_file("anymal")).read().replace("urdf:", "urdf_file_typo:", 1)
    robot = tmp_path / "anymal.yaml"
    robot.write_text(text)
    with pytest.raises(glissade.InputError) as error:
        glissade.load_robot(str(robot))
    assert (error.value.file, error.value.key) == (str(robot), "urdf_file_typo")
    assert "one of the keys name, urdf" in error.value.expected


def test_kernels_agree_with_each_other(anymal, standing):
    rng = np.random.default_rng(4)
    data = anymal.create_data()
    assert isinstance(data, glissade.Data)
    q = glissade.integrate(anymal, anymal.q_nominal, 0.3 * rng.standard_normal(anymal.nv))
    v = rng.standard_normal(anymal.nv)
    a = rng.standard_normal(anymal.nv)
    glissade.forward_kinematics(anymal, data, q)
    glissade.crba(anymal, data)
    M = np.array(data.M)
    np.testing.assert_allclose(M, M.T, atol=1e-12)
    assert np.all(np.linalg.eigvalsh(M) > 0)
    h = glissade.nonlinear_effects(anymal, data, v)
    tau = glissade.rnea(anymal, data, v, a)
    np.testing.assert_allclose(tau, M @ a + h, rtol=1e-10, atol=1e-9)
    np.testing.assert_array_equal(data.tau, tau)
    # Contact forces enter as -J^T F.
    glissade.contact_kinematics(anymal, data)
    J = np.array(data.contact_jacobian)
    assert J.shape == (12, anymal.nv) and data.contact_position.shape == (3, 4)
    F = rng.standard_normal(12)
    np.testing.assert_allclose(glissade.rnea(anymal, data, v, a, F), tau - J.T @ F, rtol=1e-10, atol=1e-9)
    T = data.body_placement(0)
    np.testing.assert_allclose(T[:3, 3], q[:3], atol=1e-12)
    with pytest.raises(IndexError):
        data.body_placement(anymal.nbodies)
    with pytest.raises(ValueError, match="v: 18 entries expected"):
        glissade.rnea(anymal, data, v[:5], a)


def test_kernel_derivatives_match_finite_differences(anymal):
    rng = np.random.default_rng(5)
    data = anymal.create_data()
    q = glissade.integrate(anymal, anymal.q_nominal, 0.2 * rng.standard_normal(anymal.nv))
    v = rng.standard_normal(anymal.nv)
    a = rng.standard_normal(anymal.nv)

    def tau_of_q(qq):
        glissade.forward_kinematics(anymal, data, qq)
        return glissade.rnea(anymal, data, v, a)

    def tau_of_v(vv):
        glissade.forward_kinematics(anymal, data, q)
        return glissade.rnea(anymal, data, vv, a)

    def contact_velocity_of_q(qq):
        glissade.forward_kinematics(anymal, data, qq)
        glissade.contact_kinematics(anymal, data)
        return np.array(data.contact_jacobian) @ v

    dq = glissade.finite_difference_jacobian(tau_of_q, q, anymal, input="configuration")
    dv = glissade.finite_difference_jacobian(tau_of_v, v)
    dJv = glissade.finite_difference_jacobian(contact_velocity_of_q, q, anymal, input="configuration")
    glissade.forward_kinematics(anymal, data, q)
    glissade.rnea_derivatives(anymal, data, v, a)
    assert glissade.relative_error(data.dtau_dq, dq) < 1e-6
    assert glissade.relative_error(data.dtau_dv, dv) < 1e-6
    glissade.contact_kinematics(anymal, data)
    glissade.contact_velocity_derivative(anymal, data, v)
    assert glissade.relative_error(data.dcontact_velocity_dq, dJv) < 1e-6


def test_finite_difference_jacobian_is_exact_on_linear_maps_and_checks_its_spaces(anymal):
    A = np.arange(6.0).reshape(2, 3)
    np.testing.assert_allclose(glissade.finite_difference_jacobian(lambda x: A @ x, np.ones(3)), A, atol=1e-8)
    assert glissade.relative_error(A, A) == 0.0
    with pytest.raises(ValueError, match="needs model"):
        glissade.finite_difference_jacobian(lambda x: x, np.ones(3), input="state")
    with pytest.raises(ValueError, match="37 entries expected"):
        glissade.finite_difference_jacobian(lambda x: x, np.ones(3), anymal, input="state")
    with pytest.raises(ValueError, match="'euclidean', 'configuration' or 'state'"):
        glissade.finite_difference_jacobian(lambda x: x, np.ones(3), anymal, input="sphere")


def test_state_manifold_operations_are_inverse(anymal, standing):
    rng = np.random.default_rng(6)
    dq = 0.4 * rng.standard_normal(anymal.nv)
    q1 = glissade.integrate(anymal, anymal.q_nominal, dq)
    assert abs(np.linalg.norm(q1[3:7]) - 1.0) < 1e-12
    np.testing.assert_allclose(glissade.difference(anymal, anymal.q_nominal, q1), dq, atol=1e-12)
    dx = rng.standard_normal(anymal.ndx)
    x1 = glissade.state_integrate(anymal, standing, dx)
    np.testing.assert_allclose(glissade.state_difference(anymal, standing, x1), dx, atol=1e-12)
    with pytest.raises(ValueError, match="x0: 37 entries expected"):
        glissade.state_difference(anymal, standing[:3], x1)


def test_second_robot_loads(root):
    robots = sorted(p.name for p in (root / "models").iterdir() if (p / (p.name + ".yaml")).exists())
    assert "anymal" in robots
    for name in robots:
        model = glissade.load_robot(robot_file(name))
        assert model.nx == model.nq + model.nv and model.ncontacts > 0
