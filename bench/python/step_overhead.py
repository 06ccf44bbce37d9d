"""The cost of calling the contact step from Python: a Python loop of Stepper.step_into (and of
Stepper.step) against the C++ benchmark BM_Step on the same state, interleaved in one run.

    python3 bench/python/step_overhead.py BUILD/bench/glissade_bench [--rounds 7]

State as BM_Step (bench/stepper_bench.cpp): the quadruped's nominal pose pressed 1 mm into the
ground, zero velocity, gravity-compensating controls; every call steps from that same state.
Each round runs BM_Step once (Google Benchmark, its own warm-up and repetitions) and then the
Python loops (warm-up, then timed batches); the figures are medians over the rounds. Target: the
Python loop costs at most 2 us more per call than BM_Step. Refuses to run on a build with
assertions. Exit code 1 when the target is missed.
"""
import argparse
import json
import pathlib
import statistics
import subprocess
import sys
import time

import numpy as np

import glissade

ROOT = pathlib.Path(__file__).resolve().parents[2]
TARGET_NS = 2000.0


def cpp_step_ns(bench):
    """BM_Step's time per iteration [ns], one run of the C++ benchmark."""
    out = subprocess.run([bench, "--benchmark_filter=^BM_Step$", "--benchmark_format=json", "--benchmark_min_time=0.5"],
                         capture_output=True, text=True, check=True).stdout
    (result,) = [b for b in json.loads(out)["benchmarks"] if b["name"] == "BM_Step"]
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6}[result["time_unit"]]
    return result["real_time"] * scale


def python_step_ns(call, calls):
    """Median time per call [ns] of `call` over batches of `calls`, after a warm-up."""
    for _ in range(calls):
        call()
    batches = []
    for _ in range(5):
        start = time.perf_counter_ns()
        for _ in range(calls):
            call()
        batches.append((time.perf_counter_ns() - start) / calls)
    return statistics.median(batches)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("bench", help="the glissade_bench executable of the same build")
    parser.add_argument("--rounds", type=int, default=7)
    parser.add_argument("--calls", type=int, default=20000, help="calls per timed batch")
    args = parser.parse_args()
    if glissade.assertions:
        sys.exit("step_overhead: this glissade module is a build with assertions (Debug); timings would be meaningless")

    model = glissade.load_robot(str(ROOT / "models" / "anymal" / "anymal.yaml"))
    options = glissade.StepperOptions()
    options.dt = 0.01
    stepper = glissade.Stepper(model, options)
    data = stepper.create_data()
    x = np.concatenate([model.q_nominal, np.zeros(model.nv)])
    x[2] -= 0.001
    u = glissade.unsaturate_input(model, glissade.gravity_compensation(model, x[:model.nq]))
    out = np.empty(model.nx)
    assert stepper.step_into(data, x, u, out) == glissade.StepStatus.OK
    assert sum(c.impulse[2] > 0 for c in data.contacts) == 4, "every foot must be in contact, as in BM_Step"

    cpp, into, step = [], [], []
    for _ in range(args.rounds):
        cpp.append(cpp_step_ns(args.bench))
        into.append(python_step_ns(lambda: stepper.step_into(data, x, u, out), args.calls))
        step.append(python_step_ns(lambda: stepper.step(data, x, u), args.calls))
    c, i, s = statistics.median(cpp), statistics.median(into), statistics.median(step)
    print(f"medians of {args.rounds} interleaved rounds, ns per step (min .. max over rounds)")
    print(f"  C++ BM_Step                {c:9.0f}   ({min(cpp):.0f} .. {max(cpp):.0f})")
    print(f"  Python Stepper.step_into   {i:9.0f}   ({min(into):.0f} .. {max(into):.0f})   overhead {i - c:+.0f}")
    print(f"  Python Stepper.step        {s:9.0f}   ({min(step):.0f} .. {max(step):.0f})   overhead {s - c:+.0f}")
    print(f"target: step_into overhead <= {TARGET_NS:.0f} ns: {'met' if i - c <= TARGET_NS else 'MISSED'}")
    return 0 if i - c <= TARGET_NS else 1


if __name__ == "__main__":
    sys.exit(main())
