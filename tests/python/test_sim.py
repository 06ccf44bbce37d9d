"""Plans executed by the tracking controller (internal stepper and MuJoCo) and the MPC loop."""
import numpy as np
import pytest

import glissade
from conftest import scenario_file

pytestmark = pytest.mark.skipif(not glissade.with_mujoco, reason="built without the MuJoCo component")


@pytest.fixture(scope="module")
def gait():
    scenario = glissade.load_scenario(scenario_file("emerging_gait"))
    return scenario, glissade.optimize_scenario(scenario, max_iterations=10).plan


def test_internal_engine_replays_the_plan_exactly(gait):
    scenario, plan = gait
    options = glissade.TrackingOptions()
    options.engine = glissade.TrackingEngine.INTERNAL
    report = glissade.track_plan(scenario.model, plan, options)
    assert isinstance(report, glissade.TrackingReport)
    assert report.completed and not report.fell and not report.diverged
    np.testing.assert_array_equal(report.executed.q, plan.q)
    assert report.task_relative_error == 0.0 and report.task_executed == report.task_planned > 0.3
    assert isinstance(report.joints, glissade.ErrorStatistics) and report.joints.max == 0.0 and report.joints.samples > 0


def test_mujoco_engine_follows_the_plan(gait):
    scenario, plan = gait
    options = glissade.TrackingOptions()
    assert options.engine == glissade.TrackingEngine.MUJOCO and options.rate > 0 and options.loops == 1
    report = glissade.track_plan(scenario.model, plan)
    assert report.completed and not report.fell
    assert report.task_relative_error < 0.1
    joints = report.joints
    assert 0 < joints.mean <= joints.rms <= joints.max and joints.median <= joints.p95 <= joints.max < 0.3
    assert report.executed.knots == plan.knots
    stiff = glissade.TrackingOptions()
    stiff.kp = 2.0 * np.full(scenario.model.nu, 80.0)
    stiff.kd = np.full(scenario.model.nu, 2.0)
    np.testing.assert_array_equal(stiff.kp, np.full(scenario.model.nu, 160.0))
    assert glissade.track_plan(scenario.model, plan, stiff).completed


def test_the_plan_feedback_policy_executes_in_mujoco(gait):
    scenario, plan = gait
    model = scenario.model
    assert plan.feedback.shape == (plan.knots, model.nu, 2 * model.nv) and np.isfinite(plan.feedback).all()
    options = glissade.TrackingOptions()
    assert options.feedback == glissade.TrackingFeedback.JOINT_PD
    options.feedback = glissade.TrackingFeedback.POLICY
    report = glissade.track_plan(model, plan, options)
    assert report.completed and not report.fell and report.task_relative_error < 0.1
    executed = report.executed
    assert executed.feedback.shape == (0, 0, 0)
    with pytest.raises(ValueError, match="feedback"):
        glissade.track_plan(model, executed, options)


def test_track_plan_refuses_a_plan_of_another_robot(gait, root):
    _, plan = gait
    hopper = glissade.load_robot(str(root / "models" / "hopper" / "hopper.yaml"))
    with pytest.raises(glissade.InputError, match="plan"):
        glissade.track_plan(hopper, plan)


def test_work_past_the_limits_is_refused(gait):
    scenario, plan = gait
    options = glissade.TrackingOptions()
    options.rate, options.loops = 100000.0, 1000
    with pytest.raises(glissade.InputError, match="control ticks"):
        glissade.track_plan(scenario.model, plan, options)
    mpc = glissade.MpcRunOptions()
    mpc.duration = 1e7
    with pytest.raises(glissade.InputError, match="options.duration"):
        glissade.run_mpc(glissade.load_scenario(scenario_file("push_recovery")), mpc)
    with pytest.raises(ValueError, match="threads"):
        glissade.optimize_scenario(scenario, threads=10000)


@pytest.mark.parametrize("engine", [glissade.TrackingEngine.INTERNAL, glissade.TrackingEngine.MUJOCO])
def test_mpc_holds_the_robot_up_as_the_push_starts(engine):
    scenario = glissade.load_scenario(scenario_file("push_recovery"))
    options = glissade.MpcRunOptions()
    assert options.duration < 0 and options.threads < 0
    options.engine = engine
    options.duration = 0.8  # the push starts at 0.5 s
    report = glissade.run_mpc(scenario, options)
    assert isinstance(report, glissade.MpcReport)
    assert report.completed and not report.fell and report.failed_updates == 0 and report.dropped_updates == 0
    assert report.updates == 80 and len(report.compute_ms) == 80 and min(report.compute_ms) > 0
    if engine == glissade.TrackingEngine.INTERNAL:  # each plan 15 ms late: every other update dropped
        late = glissade.run_mpc(glissade.load_scenario(scenario_file("push_recovery"), {"mpc.delay": "0.015"}), options)
        assert late.completed and not late.fell and late.dropped_updates == 40
    assert report.executed.knots == 80 and report.initial_plan.knots > 0
    assert 1e-3 < report.max_deviation < 0.1  # pushed aside, not over
