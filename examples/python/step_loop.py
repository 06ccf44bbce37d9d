"""Steps the contact model in a Python loop and compares it with a plan the command wrote.

    glissade optimize scenarios/emerging_gait.yaml --out out/emerging_gait
    python3 step_loop.py scenarios/emerging_gait.yaml out/emerging_gait/plan.json

The plan's optimizer controls are applied one step at a time with the scenario's stepper
(Stepper.step_into, no allocation per step); the states must be the plan's bit for bit, since
both are the same computation. Prints the largest difference and the contact modes over time.
"""
import sys

import numpy as np

import glissade


def main(scenario_path, plan_path):
    scenario = glissade.load_scenario(scenario_path)
    plan, name, _ = glissade.read_plan(plan_path)
    if name != scenario.name:
        sys.exit(f"{plan_path} is a plan of {name}, not of {scenario.name}")
    stepper = glissade.Stepper(scenario.model, scenario.stepper)
    data = stepper.create_data()
    states = np.empty((plan.knots + 1, stepper.nx))
    states[0] = np.concatenate([plan.q[0], plan.v[0]])
    for k, u in enumerate(plan.control):
        status = stepper.step_into(data, states[k], u, states[k + 1])
        if not status.usable:
            sys.exit(f"step {k}: {status}")
    deviation = np.abs(states - np.hstack([plan.q, plan.v])).max()
    print(f"{plan.knots} steps of {plan.dt} s: largest difference from the plan {deviation:.3g}")
    stance = np.array([[mode != "open" for mode in step] for step in plan.modes])
    for c, contact in enumerate(scenario.model.contacts):
        print(f"{contact.name:>4} " + "".join("#" if s else "." for s in stance[::2, c]))
    return deviation == 0.0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(0 if main(sys.argv[1], sys.argv[2]) else 1)
