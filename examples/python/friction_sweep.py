"""Fig. 7 of the paper: the emerging-gait task at several friction coefficients, and the COM-COP
deviation of each plan (the horizontal distance between the centre of mass's ground projection
and the centre of pressure, integrated over the steps with loaded feet [m s]).

The optimizations run concurrently in Python threads (each call releases the GIL).

    python3 friction_sweep.py [--mu 0.3 0.5 0.7 1.0] [--iterations K] [--out friction_sweep.png]
"""
import argparse
import pathlib
import threading

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt  # noqa: E402

import glissade  # noqa: E402

SCENARIO = pathlib.Path(__file__).resolve().parents[2] / "scenarios" / "emerging_gait.yaml"


def sweep(mus, iterations):
    """{mu: OptimizationOutcome}, one optimization per friction coefficient, run concurrently."""
    outcomes = {}

    def run(mu):
        scenario = glissade.load_scenario(str(SCENARIO), {"mu": str(mu)})
        outcomes[mu] = glissade.optimize_scenario(scenario, max_iterations=iterations, threads=1)

    threads = [threading.Thread(target=run, args=(mu,)) for mu in mus]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return outcomes


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--mu", type=float, nargs="+", default=[0.3, 0.5, 0.7, 1.0])
    parser.add_argument("--iterations", type=int, default=-1, help="solver iterations (default: the scenario's)")
    parser.add_argument("--out", default="friction_sweep.png")
    args = parser.parse_args()

    outcomes = sweep(args.mu, args.iterations)
    print(f"{'mu':>5} {'forward [m]':>12} {'lift-offs':>10} {'loaded slip [m]':>16} {'COM-COP [m s]':>14}")
    deviations = []
    for mu in args.mu:
        m = outcomes[mu].metrics
        deviations.append(m.com_cop_deviation)
        print(f"{mu:5.2f} {m.base_displacement[0]:12.3f} {sum(m.lift_off_count):10d} {m.loaded_slip_distance:16.3f} "
              f"{m.com_cop_deviation:14.4f}")

    figure, axes = plt.subplots(figsize=(5, 3.5))
    axes.bar([f"{mu:g}" for mu in args.mu], deviations, color="tab:blue")
    axes.set_xlabel("friction coefficient $\\mu$")
    axes.set_ylabel("integrated COM-COP deviation [m s]")
    axes.set_title("Emerging gait: COM-COP deviation (Fig. 7)")
    figure.tight_layout()
    figure.savefig(args.out, dpi=120)
    print("figure:", args.out)


if __name__ == "__main__":
    main()
