"""glissade: trajectory optimization for legged robots through hard contacts that may slide.

The module mirrors the C++ library (docs/python.md maps it to the headers): robots and their
dynamics (load_robot, Model, Data and the kernels), the contact step and its exact derivatives
(Stepper), the problem layer (cost terms, CostStack, StageProblem; cost terms may be written in
Python), the iLQR solver (IlqrSolver), scenarios and the optimize pipeline (load_scenario,
optimize_scenario), plans as numpy arrays (Plan), execution in MuJoCo and MPC (track_plan,
run_mpc) and the HTML report (Report, Plan.report). SI units; arrays are float64; bad input
raises InputError (a ValueError) naming the file and the key; an output that cannot be written raises
WriteError (an OSError) naming the path and the reason.
"""
import os
from typing import Callable, Optional, Union

import numpy

from glissade import _glissade
from glissade._glissade import *  # noqa: F401,F403  (the library's API)
from glissade._glissade import Model, OptimizationOutcome, Plan, Scenario, Stepper, StepperOptions

from glissade.report import Report

__version__: str = _glissade.__version__

__all__ = [name for name in dir(_glissade) if not name.startswith("_")] + ["Report"]


def optimize_scenario(scenario: Scenario, max_iterations: int = -1, threads: int = -1,
                      callback: Optional[Callable[[dict], None]] = None) -> OptimizationOutcome:
    """Optimizes a scenario from its initial guess, as `glissade optimize` does.

    callback(statistics) is called after every iteration with a dict (as IlqrSolver.set_callback).
    Releases the GIL while it runs.
    Returns an OptimizationOutcome whose plan knows its model (Plan.report works on it) and
    which can write its report (OptimizationOutcome.report).
    """
    outcome = _glissade.optimize_scenario(scenario, max_iterations, threads, callback)
    outcome._scenario = scenario
    return outcome


def rollout_plan(stepper: Stepper, x0: numpy.ndarray, controls: numpy.ndarray) -> Plan:
    """The Plan of controls (N, nu) simulated from x0 with the stepper (it knows its model)."""
    plan = _glissade.rollout_plan(stepper, x0, controls)
    plan._model = stepper.model
    return plan


_stepper_init = Stepper.__init__


def _init_stepper(self, model: Model, options: Optional[StepperOptions] = None) -> None:
    _stepper_init(self, model, options if options is not None else StepperOptions())
    self.model = model


_init_stepper.__doc__ = _stepper_init.__doc__
Stepper.__init__ = _init_stepper


def _outcome_plan(outcome) -> Plan:
    plan = _glissade.OptimizationOutcome._cpp_plan.fget(outcome)
    scenario = getattr(outcome, "_scenario", None)
    if scenario is not None:
        plan._model = scenario.model
        plan._scenario_name = scenario.name
    return plan


def _plan_report(plan: Plan, path: Union[str, os.PathLike], model: Optional[Model] = None) -> str:
    """Writes the report page of this plan to `path` (HTML); returns the path.

    model: the plan's robot, needed unless the plan came from optimize_scenario or rollout_plan.
    """
    return Report.of_plan(plan, model).save(path)


def _outcome_report(outcome: OptimizationOutcome, path: Union[str, os.PathLike]) -> str:
    """Writes the report of this optimization (plan, header metrics, cost history) to `path`."""
    scenario = getattr(outcome, "_scenario", None)
    if scenario is None:
        raise ValueError("this outcome does not know its scenario: make it with glissade.optimize_scenario")
    return Report.of_outcome(scenario, outcome).save(path)


OptimizationOutcome._cpp_plan = OptimizationOutcome.plan
OptimizationOutcome.plan = property(_outcome_plan, doc=OptimizationOutcome._cpp_plan.__doc__)
OptimizationOutcome.report = _outcome_report
Plan.report = _plan_report
